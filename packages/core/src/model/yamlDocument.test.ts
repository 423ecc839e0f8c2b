import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parse } from 'yaml';
import { updateYamlDocument, updateYamlText } from './yamlDocument.ts';
import { dumpYaml } from './yamlSource.ts';

/** A task file as a planner writes it by hand: comments everywhere, own key order, both styles. */
const HAND_WRITTEN = `# yaml-language-server: $schema=../../schema/task.schema.json
# Inspect a part, hand-written by Anna.
id: inspect_part
description: Inspect a part for scratches   # short on purpose

nodes:
  # Where workers start it.
  start:
    type: entry
    callable: true
    parameters:
      object: { type: object, concepts: [Object] }
    sentences:
      en:
        - inspect {object}
        # added after the study
        - check {object} please
        - look at {object}
      de: ["prüfe {object}"]
    next: go    # straight to the robot
    position: { x: 0, y: 0 }

  go:
    position: {x: 200, y: 0}   # position first, on purpose
    type: robot
    skill: inspect
    location: $location_B
    inputs:
      object: object
      for: '"scratches"'
    next: verdict
    on:
      navigation_error: failed

  # Decide on the inspection result.
  verdict:
    type: if
    condition: "object.scratched == false"
    then: done
    else: failed

  # Nobody could inspect it.
  failed:
    type: exception
    message: >-
      The {object} could not be inspected.
  done:
    type: end
    position:
      x: 600
      y: 0
# End of the hand-written part.
`;

type Data = { id: string; nodes: Record<string, Record<string, unknown>> } & Record<string, unknown>;

function edited(edit: (d: Data) => void): { text: string; data: Data } {
  const data = parse(HAND_WRITTEN) as Data;
  edit(data);
  const r = updateYamlDocument(HAND_WRITTEN, data);
  expect(r.preserved).toBe(true);
  expect(parse(r.text)).toEqual(data);
  return { text: r.text, data };
}

/** Lines only in `before` and lines only in `after`, by a longest-common-subsequence line diff. */
function lineDiff(before: string, after: string): { removed: string[]; added: string[] } {
  const a = before.split('\n');
  const b = after.split('\n');
  const lcs = Array.from({ length: a.length + 1 }, () => new Array<number>(b.length + 1).fill(0));
  for (let i = a.length - 1; i >= 0; i--)
    for (let j = b.length - 1; j >= 0; j--)
      lcs[i]![j] = a[i] === b[j] ? lcs[i + 1]![j + 1]! + 1 : Math.max(lcs[i + 1]![j]!, lcs[i]![j + 1]!);
  const removed: string[] = [];
  const added: string[] = [];
  let i = 0;
  let j = 0;
  while (i < a.length || j < b.length) {
    if (i < a.length && j < b.length && a[i] === b[j]) {
      i++;
      j++;
    } else if (j < b.length && (i === a.length || lcs[i]![j + 1]! >= lcs[i + 1]![j]!)) added.push(b[j++]!);
    else removed.push(a[i++]!);
  }
  return { removed, added };
}

const comments = (text: string) =>
  text
    .split('\n')
    .filter((l) => l.trimStart().startsWith('#') || / #/.test(l))
    .map((l) => l.slice(l.indexOf('#')));

describe('updateYamlText: an editor save keeps what people wrote', () => {
  it('unchanged data gives back the text byte for byte', () => {
    expect(updateYamlText(HAND_WRITTEN, parse(HAND_WRITTEN))).toBe(HAND_WRITTEN);
  });

  it('moving nodes changes only their position lines, in the style each was written in', () => {
    const { text } = edited((d) => {
      d.nodes['go']!['position'] = { x: 250, y: 40 };
      d.nodes['start']!['position'] = { x: -10.5, y: 0 };
      d.nodes['done']!['position'] = { x: 640, y: 0 };
    });
    expect(lineDiff(HAND_WRITTEN, text)).toEqual({
      removed: [
        '    position: { x: 0, y: 0 }',
        '    position: {x: 200, y: 0}   # position first, on purpose',
        '      x: 600',
      ],
      added: [
        '    position: { x: -10.5, y: 0 }',
        '    position: {x: 250, y: 40}   # position first, on purpose',
        '      x: 640',
      ],
    });
  });

  it('a changed expression keeps its quotes; a new quoted value gets what it needs', () => {
    const { text } = edited((d) => {
      d.nodes['verdict']!['condition'] = 'object.scratched == true';
      (d.nodes['go']!['inputs'] as Record<string, string>)['for'] = '"dents"';
    });
    expect(lineDiff(HAND_WRITTEN, text)).toEqual({
      removed: ['      for: \'"scratches"\'', '    condition: "object.scratched == false"'],
      added: ['      for: \'"dents"\'', '    condition: "object.scratched == true"'],
    });
  });

  it('a new node goes after the node before it in the data, spaced like its neighbours; the end comment stays last', () => {
    const { text } = edited((d) => {
      d.nodes['verdict']!['then'] = 'note';
      d.nodes['note'] = { type: 'log', message: 'Inspected {object}', next: 'done', position: { x: 500, y: 100 } };
    });
    expect(lineDiff(HAND_WRITTEN, text)).toEqual({
      removed: ['    then: done'],
      added: [
        '    then: note',
        '',
        '  note:',
        '    type: log',
        '    message: Inspected {object}',
        '    next: done',
        '    position:',
        '      x: 500',
        '      y: 100',
      ],
    });
    expect(text.endsWith('      y: 100\n# End of the hand-written part.\n')).toBe(true);
    expect(comments(text)).toEqual(comments(HAND_WRITTEN));
  });

  it('a removed node takes its lines and the comment right above it, nothing else', () => {
    const { text } = edited((d) => {
      delete d.nodes['failed'];
      d.nodes['verdict']!['else'] = 'done';
      (d.nodes['go']!['on'] as Record<string, string>)['navigation_error'] = 'done';
    });
    expect(lineDiff(HAND_WRITTEN, text)).toEqual({
      removed: [
        '      navigation_error: failed',
        '    else: failed',
        '',
        '  # Nobody could inspect it.',
        '  failed:',
        '    type: exception',
        '    message: >-',
        '      The {object} could not be inspected.',
      ],
      added: ['      navigation_error: done', '    else: done'],
    });
  });

  it('removing the first node also removes the comment above it, which the parent line holds', () => {
    const { text } = edited((d) => {
      delete d.nodes['start'];
    });
    expect(text).toContain('nodes:\n  go:\n    position: {x: 200, y: 0}');
    expect(text).not.toContain('Where workers start it');
  });

  it('renaming a node and the transition to it changes two lines; the node keeps its place and comment', () => {
    const { text } = edited((d) => {
      const { verdict, ...rest } = d.nodes;
      d.nodes = Object.fromEntries(Object.entries({ ...rest, check: verdict! }));
      d.nodes['go']!['next'] = 'check';
    });
    expect(lineDiff(HAND_WRITTEN, text)).toEqual({
      removed: ['    next: verdict', '  verdict:'],
      added: ['    next: check', '  check:'],
    });
  });

  it('lists: a removed sentence goes alone, a comment above the next one stays, flow lists stay flow', () => {
    const { text } = edited((d) => {
      const sentences = d.nodes['start']!['sentences'] as Record<string, string[]>;
      sentences['en']!.splice(0, 1);
      sentences['en']!.push('have a look at {object}');
      sentences['de']!.push('kontrolliere {object}');
    });
    expect(lineDiff(HAND_WRITTEN, text)).toEqual({
      removed: ['        - inspect {object}', '      de: ["prüfe {object}"]'],
      added: ['        - have a look at {object}', '      de: ["prüfe {object}", "kontrolliere {object}"]'],
    });
    expect(comments(text)).toEqual(comments(HAND_WRITTEN));
  });

  it('a new field goes after the field before it in the data; removed fields go alone', () => {
    const { text } = edited((d) => {
      const go = d.nodes['go']!;
      d.nodes['go'] = { position: go['position'], type: 'robot', label: 'Inspect it', ...go };
      delete d.nodes['go']!['on'];
      d.nodes['go']!['retry'] = 2;
    });
    expect(lineDiff(HAND_WRITTEN, text)).toEqual({
      removed: ['    on:', '      navigation_error: failed'],
      added: ['    label: Inspect it', '    retry: 2'],
    });
    expect(text).toContain('    type: robot\n    label: Inspect it\n    skill: inspect');
  });

  it('values that would read back as something else are quoted; block text stays block text', () => {
    const { text } = edited((d) => {
      d['id'] = 'on';
      d['description'] = '12';
      d.nodes['done']!['type'] = 'end: really';
      d.nodes['start']!['callable'] = false;
      d.nodes['failed']!['message'] =
        'The {object} could not be inspected, although three robots tried very hard for a long time, and nobody knows what happened.';
    });
    expect(text).toContain('id: "on"\ndescription: "12"   # short on purpose\n');
    expect(text).toContain('    type: "end: really"\n');
    expect(text).toContain(
      '    message: >-\n      The {object} could not be inspected, although three robots tried very hard for a long time, and nobody knows what\n      happened.\n',
    );
  });

  it('a value that changes kind (text to list, list to empty) is rewritten in canonical style', () => {
    const { text } = edited((d) => {
      d.nodes['verdict']!['condition'] = ['a', 'b'];
      (d.nodes['start']!['sentences'] as Record<string, unknown>)['en'] = [];
    });
    expect(text).toContain('    condition:\n      - a\n      - b\n');
    expect(text).toContain('      en: []\n');
  });

  it('a file without content, or one that does not parse, gets the canonical text', () => {
    const data = { id: 'x', nodes: { a: { type: 'end' } } };
    expect(updateYamlText('', data)).toBe(dumpYaml(data));
    expect(updateYamlText('# just a comment\n', data)).toBe(`# just a comment\n${dumpYaml(data)}`);
    expect(updateYamlDocument('id: [x\n', data)).toEqual({ text: dumpYaml(data), preserved: false });
  });

  it('keeps Windows line ends', () => {
    const text = updateYamlText('a: 1 # one\r\nb: 2\r\n', { a: 1, b: 3, c: 4 });
    expect(text).toBe('a: 1 # one\r\nb: 3\r\nc: 4\r\n');
  });

  it('any new data, however different, reads back exactly (and keeps the header comment)', () => {
    const key = fc.oneof(
      fc.constantFrom('id', 'nodes', 'start', 'go', 'type', 'next', 'position', 'x', 'y', 'en', 'on', 'yes'),
      fc.string({ maxLength: 6 }),
    );
    const scalar = fc.oneof(
      fc.string({ maxLength: 30 }),
      fc.integer(),
      fc.double({ noNaN: true, noDefaultInfinity: true }),
      fc.boolean(),
      fc.constant(null),
      fc.constantFrom('on', '12', 'a: b', '- x', '#c', ' lead', 'x\ny', 'true', ''),
    );
    const value = fc.letrec<{ v: unknown }>((tie) => ({
      v: fc.oneof(
        { depthSize: 'small' },
        scalar,
        fc.array(tie('v'), { maxLength: 4 }),
        fc.dictionary(key, tie('v'), { maxKeys: 5 }),
      ),
    })).v;
    // Small edits of the hand-written file: set, delete or add at a random path.
    const edit = fc.tuple(
      fc.array(fc.nat(), { minLength: 1, maxLength: 4 }),
      fc.constantFrom('set', 'delete', 'add'),
      value,
      key,
    );
    fc.assert(
      fc.property(fc.array(edit, { minLength: 1, maxLength: 5 }), (edits) => {
        const data = parse(HAND_WRITTEN) as unknown;
        for (const [path, op, v, k] of edits) applyEdit(data, path, op, JSON.parse(JSON.stringify(v)) as unknown, k);
        const r = updateYamlDocument(HAND_WRITTEN, data);
        expect(parse(r.text)).toEqual(data);
        expect(r.preserved).toBe(true);
        expect(r.text.startsWith('# yaml-language-server')).toBe(true);
      }),
      { numRuns: 300 },
    );
    fc.assert(
      fc.property(fc.dictionary(key, value, { minKeys: 1, maxKeys: 6 }), (data) => {
        const r = updateYamlDocument(HAND_WRITTEN, data);
        expect(parse(r.text)).toEqual(JSON.parse(JSON.stringify(data)));
        expect(r.preserved).toBe(true);
      }),
      { numRuns: 200 },
    );
  });
});

/** Walks `path` (each step picks a child by index modulo the count) and edits there. */
function applyEdit(root: unknown, path: number[], op: 'set' | 'delete' | 'add', value: unknown, key: string): void {
  let node = root;
  for (const step of path.slice(0, -1)) {
    const children = childrenOf(node);
    if (!children.length) break;
    node = children[step % children.length]![1];
  }
  const last = path.at(-1)!;
  if (Array.isArray(node)) {
    if (op === 'add' || node.length === 0) node.splice(last % (node.length + 1), 0, value);
    else if (op === 'delete') node.splice(last % node.length, 1);
    else node[last % node.length] = value;
  } else if (node !== null && typeof node === 'object') {
    const obj = node as Record<string, unknown>;
    const keys = Object.keys(obj);
    if (op === 'add' || keys.length === 0) obj[key] = value;
    else if (op === 'delete') delete obj[keys[last % keys.length]!];
    else obj[keys[last % keys.length]!] = value;
  }
}

function childrenOf(node: unknown): [string | number, unknown][] {
  if (Array.isArray(node)) return node.map((v, i) => [i, v]);
  if (node !== null && typeof node === 'object') return Object.entries(node);
  return [];
}
