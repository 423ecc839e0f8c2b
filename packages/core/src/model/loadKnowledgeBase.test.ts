import { describe, expect, it } from 'vitest';
import { formatIssue } from '../issues.ts';
import { loadKnowledgeBase } from './loadKnowledgeBase.ts';

function load(files: { concepts?: string; instances?: string; locations?: string; robots?: string }) {
  const sources: Record<string, { path: string; text: string }> = {};
  for (const [k, text] of Object.entries(files)) sources[k] = { path: `${k}.yaml`, text };
  return loadKnowledgeBase(sources);
}

function issuesOf(files: Parameters<typeof load>[0]) {
  const r = load(files);
  expect(r.ok).toBe(false);
  if (r.ok) return [];
  return r.issues.map((i) => ({ code: i.code, file: i.file, line: i.line, message: i.message }));
}

describe('loadKnowledgeBase: every error names file, line and what is wrong', () => {
  it('a YAML syntax error', () => {
    expect(issuesOf({ concepts: 'A:\n  parents: [Object\nB: {}\n' })).toEqual([
      { code: 'yaml_syntax', file: 'concepts.yaml', line: 3, message: expect.stringContaining('YAML syntax error') },
    ]);
  });

  it('a duplicate key inside one file', () => {
    expect(issuesOf({ instances: 'a: { concepts: [Object] }\na: { concepts: [Object] }\n' })[0]).toMatchObject({
      code: 'yaml_syntax',
      line: 2,
      message: expect.stringContaining('duplicated mapping key'),
    });
  });

  it('a malformed entry: unknown key and wrong type', () => {
    const issues = issuesOf({ concepts: 'A:\n  parents: [Object]\n  propreties: {}\nB:\n  parents: Object\n' });
    expect(issues).toEqual([
      { code: 'invalid_shape', file: 'concepts.yaml', line: 3, message: "unknown key 'propreties'" },
      { code: 'invalid_shape', file: 'concepts.yaml', line: 5, message: 'expected array, got string "Object"' },
    ]);
  });

  it('an unknown parent concept, with a suggestion', () => {
    expect(issuesOf({ concepts: 'Screw:\n  parents: [Object]\nWood_screw:\n  parents:\n    - Scerw\n' })).toEqual([
      {
        code: 'unknown_parent',
        file: 'concepts.yaml',
        line: 5,
        message: "concept 'Wood_screw': unknown parent concept 'Scerw' (did you mean 'Screw'?)",
      },
    ]);
  });

  it('a cycle in inheritance, and self-inheritance', () => {
    const issues = issuesOf({
      concepts: 'A: { parents: [B] }\nB: { parents: [C] }\nC: { parents: [A] }\nD: { parents: [D] }\n',
    });
    expect(issues).toEqual([
      { code: 'inheritance_cycle', file: 'concepts.yaml', line: 4, message: "concept 'D' inherits from itself" },
      { code: 'inheritance_cycle', file: 'concepts.yaml', line: 1, message: 'inheritance cycle: A → B → C → A' },
    ]);
  });

  it('an instance of an unknown concept', () => {
    expect(issuesOf({ instances: '\nx:\n  concepts: [Object, Hosing]\n' })).toEqual([
      { code: 'unknown_concept', file: 'instances.yaml', line: 3, message: "'x': unknown concept 'Hosing'" },
    ]);
  });

  it('a duplicate id across files (instances, locations and robots share one namespace)', () => {
    const issues = issuesOf({
      concepts: 'Bot: { parents: [Robot, MoveSkill] }',
      locations: 'Storage: {}\n',
      instances: 'Storage: { concepts: [Object] }\n',
      robots:
        'bot: { concepts: [Bot], location: Storage, locations: [Storage] }\nx: { concepts: [Bot], location: Storage, locations: [Storage] }\n',
    });
    expect(issues).toEqual([
      {
        code: 'duplicate_id',
        file: 'instances.yaml',
        line: 1,
        message: expect.stringContaining("'Storage' is already defined as a location"),
      },
    ]);
  });

  it('redefining a built-in concept', () => {
    expect(issuesOf({ concepts: 'Robot: { parents: [] }\n' })[0]).toMatchObject({ code: 'builtin_redefined', line: 1 });
  });

  it('overriding a property no ancestor declares', () => {
    expect(issuesOf({ concepts: 'A:\n  parents: [Object]\n  override:\n    colour: red\n' })).toEqual([
      {
        code: 'override_undeclared',
        file: 'concepts.yaml',
        line: 4,
        message: "concept 'A' overrides 'colour', which none of its ancestors declares",
      },
    ]);
  });

  it('a qualified property naming a concept that does not declare it', () => {
    expect(issuesOf({ instances: 'x:\n  concepts: [Object]\n  properties:\n    Robot.size: 3\n' })[0]).toMatchObject({
      code: 'unknown_origin',
      line: 4,
    });
  });

  it('unknown locations of objects and robots', () => {
    const issues = issuesOf({
      concepts: 'Bot: { parents: [Robot, MoveSkill] }',
      locations: 'Storage: {}\n',
      instances: 'x:\n  concepts: [Object]\n  properties:\n    location: Storge\n',
      robots: 'bot:\n  concepts: [Bot]\n  location: Nowhere\n  locations: [Storage, Mars]\n',
    });
    expect(issues.map((i) => [i.code, i.file, i.line])).toEqual([
      ['unknown_location', 'robots.yaml', 4],
      ['unknown_location', 'robots.yaml', 3],
      ['unknown_location', 'instances.yaml', 4],
    ]);
    expect(issues[2]!.message).toBe("'x': unknown location 'Storge' (did you mean 'Storage'?)");
  });

  it('robot skills that its concepts do not provide, missing locations, and non-robots', () => {
    const issues = issuesOf({
      concepts: 'Bot: { parents: [Robot, MoveSkill, GrabSkill] }\nThing: { parents: [Object] }\n',
      locations: 'L: {}\n',
      robots:
        'a:\n  concepts: [Bot]\n  location: L\n  skills:\n    move: [L]\n    paint: [L]\nb:\n  concepts: [Thing]\n  location: L\n',
    });
    expect(issues.map((i) => i.code)).toEqual(['skill_not_provided', 'skill_without_locations', 'not_a_robot']);
    expect(issues[0]!.message).toBe("robot 'a': lists skill 'paint', but its concepts provide only move, grab");
    expect(issues[0]!.line).toBe(6);
  });

  it('reports every problem of every file at once and returns no KB', () => {
    const r = load({
      concepts: 'A: { parents: [Nope] }\n',
      instances: 'x: { concepts: [Missing] }\n',
      locations: 'L: { position: [1] }\n',
    });
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.issues.map((i) => `${i.file}:${i.code}`)).toEqual([
      'locations.yaml:invalid_shape',
      'concepts.yaml:unknown_parent',
      'instances.yaml:unknown_concept',
    ]);
    expect('value' in r).toBe(false);
  });

  it('formats issues as file:line: message [code]', () => {
    const r = load({ concepts: '\nA: { parents: [Nope] }\n' });
    expect(r.ok ? [] : r.issues.map(formatIssue)).toEqual([
      "concepts.yaml:2: A.parents.0: concept 'A': unknown parent concept 'Nope' [unknown_parent]",
    ]);
  });

  it('accepts empty files and comments-only files', () => {
    expect(load({ concepts: '', instances: '# nothing yet\n' }).ok).toBe(true);
  });

  it('refuses non-data YAML tags instead of executing or constructing anything', () => {
    const r = load({ instances: 'x: !!js/function "function(){}"\n' });
    expect(r.ok).toBe(false);
  });
});
