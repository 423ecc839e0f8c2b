// Mistakes a planner makes while modelling (issue 14) are caught by validation, each with file,
// line, node id and a "did you mean" where a near name exists, before any worker asks.
import { describe, expect, it } from 'vitest';
import { formatIssue } from '../issues.ts';
import { loadTaskLibrary } from './loadTaskLibrary.ts';
import { loadKnowledgeBase } from '../model/loadKnowledgeBase.ts';
import { modelOracle } from '../plan/feasibility.ts';
import { planTask } from '../plan/plan.ts';
import { kbOf } from './testing.ts';

const kb = kbOf({
  concepts: `
Part: { parents: [Object, GraspableEntity, StorableEntity], properties: { weight_kg: null } }
Panel: { parents: [Part, PaintableEntity] }
Bracket: { parents: [Part, PressableEntity] }
Crate: { parents: [Object, GraspableEntity] }
Arm: { parents: [Robot, GrabSkill] }
Press: { parents: [Robot, PressSkill] }
Cart: { parents: [Robot, MoveSkill, StoreSkill] }
`,
  locations: 'Intake: { name: intake bay }\nBooth: {}\nDock: {}\n',
  instances: `
panel1: { concepts: [Panel], properties: { location: Intake, weight_kg: 2, serial: A1 } }
bracket1: { concepts: [Bracket], properties: { location: Intake, weight_kg: 1, serial: B1 } }
crate1: { concepts: [Crate], properties: { location: Dock } }
`,
  robots: `
arm: { concepts: [Arm], location: Intake, locations: [Intake] }
press: { concepts: [Press], location: Booth, locations: [Booth] }
cart: { concepts: [Cart], location: Dock, locations: ['*'] }
`,
});

function problems(text: string): string[] {
  const { issues } = loadTaskLibrary([{ path: 'tasks/t.yaml', text }], kb);
  return issues.map((i) => `${i.severity === 'warning' ? 'warning: ' : ''}${formatIssue(i)}`);
}

const task = (params: string, nodes: string) => `id: t
nodes:
  start:
    type: entry
${params ? `    parameters:\n${params}` : ''}    next: a
${nodes}  done: { type: end }
`;

describe('validation catches modelling mistakes before anything runs', () => {
  it('an unknown location named in an expression, with the id it was close to or the name it is', () => {
    expect(
      problems(
        task(
          '',
          `  a: { type: if, condition: 'location("Boot") == location("intake bay")', then: done, else: b }
  b: { type: computation, steps: [{ set: x, value: 'instance("panel")' }], next: done }
`,
        ),
      ),
    ).toEqual([
      `tasks/t.yaml:6: nodes.a.condition: node 'a': 'location("Boot") == location("intake bay")' names no location 'Boot' (did you mean 'Booth'?) [unknown_location]`,
      `tasks/t.yaml:6: nodes.a.condition: node 'a': 'location("Boot") == location("intake bay")' names no location 'intake bay' ('intake bay' is what Intake is called; location() takes the id: location("Intake")) [unknown_location]`,
      `tasks/t.yaml:7: nodes.b.steps.0.value: node 'b': 'instance("panel")' names no instance 'panel' (did you mean 'panel1'?) [unknown_instance]`,
    ]);
  });

  it("an unknown property, checked against the concepts the parameter's type allows", () => {
    expect(
      problems(
        task(
          '      part: { type: object, concepts: [Part] }\n      where: { type: location }\n',
          `  a: { type: computation, steps: [{ set: A, value: part.locaton }, { set: w, value: part.wieght_kg }, { set: s, value: part.serial }, { set: p, value: where.positon }], next: b }
  b: { type: interaction, say: "{part.colour}", next: done }
`,
        ),
      ),
    ).toEqual([
      "tasks/t.yaml:9: nodes.a.steps.0.value: node 'a': 'part.locaton': a Part has no property 'locaton' (did you mean 'location'?) [unknown_property]",
      "tasks/t.yaml:9: nodes.a.steps.1.value: node 'a': 'part.wieght_kg': a Part has no property 'wieght_kg' (did you mean 'weight_kg'?) [unknown_property]",
      "tasks/t.yaml:9: nodes.a.steps.3.value: node 'a': 'where.positon': a Location has no property 'positon' (did you mean 'position'?) [unknown_property]",
      "warning: tasks/t.yaml:10: nodes.b.say: node 'b': 'part.colour': not every Part has 'colour' (no concept of theirs declares it; 'bracket1' has none, so reading it fails for it); declare it in a concept [undeclared_property]",
    ]);
  });

  it('a property every instance of the type has counts, though no concept declares it; after an is-test (an if node, or the left of and/or), the narrower concept counts', () => {
    expect(
      problems(
        task(
          '      part: { type: object, concepts: [Part] }\n',
          `  a: { type: if, condition: part is Panel, then: b, else: done }
  b: { type: interaction, say: "{part.serial} in {part.colour}", next: c }
  c: { type: if, condition: part is not Panel or part.colour == "red", then: done, else: done }
`,
        ),
      ),
    ).toEqual([]);
  });

  it('a skill applied to an object whose concepts cannot take it, per parameter type', () => {
    expect(
      problems(
        task(
          '      crate: { type: object, concepts: [Crate] }\n      part: { type: object, concepts: [Part] }\n',
          `  a: { type: robot, skill: press, location: Booth, inputs: { object: crate }, next: b }
  b: { type: robot, skill: press, location: Booth, inputs: { object: part }, next: c }
  c: { type: if, condition: part is PressableEntity, then: d, else: done }
  d: { type: robot, skill: press, location: Booth, inputs: { object: part }, next: e }
  e: { type: robot, skill: press, location: Booth, inputs: { object: '"panel1"' }, next: done }
`,
        ),
      ),
    ).toEqual([
      "tasks/t.yaml:9: nodes.a.inputs.object: node 'a': no Crate is a PressableEntity, so 'crate' cannot be pressed (add PressableEntity to the concepts of 'crate', or check 'crate is PressableEntity' before) [not_manipulable]",
      "warning: tasks/t.yaml:10: nodes.b.inputs.object: node 'b': not every Part is a PressableEntity ('panel1' is not), so 'part' may not be pressed (add PressableEntity to the concepts of 'part', or check 'part is PressableEntity' before) [maybe_not_manipulable]",
      `tasks/t.yaml:13: nodes.e.inputs.object: node 'e': '"panel1"' is not a PressableEntity, so it cannot be pressed [not_manipulable]`,
    ]);
  });

  it("a robot node followed by another robot's node with no turnover, when no single robot could do both", () => {
    const grabThenPress = (between: string) =>
      task(
        '      part: { type: object, concepts: [Bracket] }\n',
        `  a: { type: robot, skill: grab, location: Intake, inputs: { object: part }, next: ${between ? 'h' : 'b'} }
${between}  b: { type: robot, skill: press, location: Booth, inputs: { object: part }, next: done }
`,
      );
    expect(problems(grabThenPress(''))).toEqual([
      "warning: tasks/t.yaml:9: nodes.b: node 'b': no single robot can grab at Intake (node 'a') and press at Booth, and no turnover lies between them; put a turnover node between them so that another robot takes over (grab at Intake: arm; press at Booth: press) [no_robot_for_segment]",
    ]);
    expect(problems(grabThenPress('  h: { type: turnover, next: b }\n'))).toEqual([]);
  });

  it('a robot node no robot of the fleet can do at all, and a robot concept nobody is', () => {
    expect(
      problems(
        task(
          '',
          `  a: { type: robot, skill: grab, location: Dock, inputs: { object: '"crate1"' }, next: b }
  b: { type: robot, skill: move, location: Dock, robots: [Arm], next: c }
  c: { type: robot, skill: move, location: Dock, robots: [Cartt], next: done }
`,
        ),
      ),
    ).toEqual([
      "tasks/t.yaml:8: nodes.c.robots.0: node 'c': robots: unknown concept 'Cartt' (did you mean 'Cart'?) [unknown_concept]",
      "warning: tasks/t.yaml:6: nodes.a.location: node 'a': no robot can grab at Dock; grab is offered by arm (at Intake) [no_capable_robot]",
      "warning: tasks/t.yaml:7: nodes.b.robots: node 'b': no robot that is a Arm can move at Dock; move is offered by cart (at Intake, Booth, Dock, not a Arm) [no_capable_robot]",
    ]);
  });
});

describe('YAML traps get one right message, not a cascade', () => {
  it('skill: true (a YAML boolean) names the skills and says how to quote', () => {
    const text = task('', '  a: { type: robot, skill: true, location: Booth, next: done }\n');
    expect(problems(text)).toEqual([
      `tasks/t.yaml:6: nodes.a.skill: node 'a': expected a skill (move, grab, store, place, paint, glue, inspect, magnetize, press, drill, screw, cut, engrave), got the YAML boolean true (YAML reads an unquoted true as a boolean; write skill: "true" for the text) [invalid_shape]`,
    ]);
    // A call of the unreadable task is not reported again as a call of an unknown task.
    const caller = `id: caller\nnodes:\n  start: { type: entry, next: c }\n  c: { type: call, task: t, next: done }\n  done: { type: end }\n`;
    const { issues } = loadTaskLibrary(
      [
        { path: 'tasks/t.yaml', text },
        { path: 'tasks/caller.yaml', text: caller },
      ],
      kb,
    );
    expect(issues.map((i) => i.code)).toEqual(['invalid_shape']);
  });

  it('other text fields that YAML read as numbers or booleans say to quote them', () => {
    expect(problems(task('', '  a: { type: robot, skill: move, location: 12, next: done }\n'))).toEqual([
      `tasks/t.yaml:6: nodes.a.location: node 'a': expected text, got number 12 (YAML reads an unquoted 12 as a number; write location: "12" for the text) [invalid_shape]`,
    ]);
  });

  it('a tab in locations.yaml is reported once, without knock-on unknown locations in robots.yaml', () => {
    const r = loadKnowledgeBase({
      locations: { path: 'locations.yaml', text: 'Intake:\n  name: intake\nBooth:\n\tname: booth\n' },
      robots: { path: 'robots.yaml', text: 'arm: { concepts: [Arm], location: Intake, locations: [Intake, Booth] }\n' },
      concepts: { path: 'concepts.yaml', text: 'Arm: { parents: [Robot, GrabSkill] }\n' },
    });
    expect(r.ok ? [] : r.issues.map(formatIssue)).toEqual([
      'locations.yaml:4: YAML syntax error: a tab where YAML needs spaces: indent with spaces only (Tabs are not allowed as indentation) [yaml_syntax]',
    ]);
  });
});

describe('planning says which requirement no robot meets', () => {
  it('no_capable_robots names the segment, its nodes and the robots that came closest', async () => {
    const text = task(
      '      part: { type: object, concepts: [Bracket] }\n',
      `  a: { type: robot, skill: grab, location: Intake, inputs: { object: part }, next: b }
  b: { type: robot, skill: press, location: Booth, inputs: { object: part }, next: done }
`,
    );
    const { library } = loadTaskLibrary([{ path: 'tasks/t.yaml', text }], kb);
    const r = await planTask({ kb, library, oracle: modelOracle(kb) }, { task: 't', args: { part: 'bracket1' } });
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.issue.code).toBe('no_capable_robots');
    expect(r.issue.message).toBe(
      "no robot or group of robots has the skills at the places this task needs: no robot can do {(grab, {Intake}), (press, {Booth})} alone (the work of 'a', 'b', with no turnover between); closest: arm (has grab at Intake; lacks press at Booth), press (has press at Booth; lacks grab at Intake)",
    );
    expect(r.issue).toMatchObject({
      unmatched: {
        segment: 0,
        requirement: '{(grab, {Intake}), (press, {Booth})}',
        actions: ['a', 'b'],
        closest: [
          { robot: 'arm', meets: ['grab at Intake'], lacks: ['press at Booth'] },
          { robot: 'press', meets: ['press at Booth'], lacks: ['grab at Intake'] },
        ],
      },
    });
  });
});
