// A robot node can say which robots may do it, by concept (`robots: [StationaryGrabber]`), and the
// planner honours it: other robots are refused for that action, with the reason in the plan.
import { describe, expect, it } from 'vitest';
import { modelOracle } from '../plan/feasibility.ts';
import { planningProblem, planTask, planWithExternal } from '../plan/plan.ts';
import { kindOf } from './kinds/index.ts';
import { loadTaskFile, saveTaskFile } from './taskFile.ts';
import { kbOf, libraryOf } from './testing.ts';

const kb = kbOf({
  concepts: `
Part: { parents: [Object, GraspableEntity] }
StationaryGrabber: { parents: [Robot, GrabSkill] }
MobileGrabber: { parents: [Robot, MoveSkill, GrabSkill] }
`,
  locations: 'Rack: { position: [0, 0] }\nTable: { position: [12, 0] }\n',
  instances: 'part1: { concepts: [Part], properties: { location: Table } }\n',
  robots: `
rover: { concepts: [MobileGrabber], location: Table, locations: ['*'], properties: { durations: { grab: 1 } } }
fixed: { concepts: [StationaryGrabber], location: Table, locations: [Table], properties: { durations: { grab: 30 } } }
`,
});

const task = (robots: string) => `# yaml-language-server: $schema=../../schema/task.schema.json
id: pick
nodes:
  start:
    type: entry
    parameters:
      part:
        type: object
        concepts:
          - Part
    next: grab
  grab:
    type: robot
    skill: grab
    location: Table
    inputs:
      object: part
    next: done${robots}
  done:
    type: end
`;
const restricted = task('\n    robots:\n      - StationaryGrabber');

describe('robot nodes restricted to robots of a concept', () => {
  it('is read and written in canonical form', () => {
    const r = loadTaskFile({ path: 'tasks/pick.yaml', text: restricted });
    if (!r.ok) throw new Error(JSON.stringify(r.issues));
    expect(r.value.task.nodes.find((n) => n.id === 'grab')).toMatchObject({ robots: ['StationaryGrabber'] });
    expect(saveTaskFile(r.value.task)).toBe(restricted);
    // The editor's inspector has a field for it.
    const node = r.value.task.nodes.find((n) => n.id === 'grab')!;
    expect(
      kindOf(node)
        .fields(node)
        .find((f) => f.path[0] === 'robots'),
    ).toMatchObject({
      type: 'concepts',
      filePath: ['robots'],
      required: false,
      label: { en: 'Only robots', de: 'Nur Roboter' },
    });
  });

  it('the planner gives the action only to a robot of the concept, says why the others were refused, and branch-and-bound still equals exhaustive search', async () => {
    const free = await planTask(
      { kb, library: libraryOf(kb, { pick: task('') }), oracle: modelOracle(kb) },
      { task: 'pick', args: { part: 'part1' } },
    );
    if (!free.ok) throw new Error(free.issue.message);
    expect(free.plan.steps.map((s) => s.robot)).toEqual(['rover']);
    const library = libraryOf(kb, { pick: restricted });
    const plans = await Promise.all(
      (['branch-and-bound', 'exhaustive'] as const).map((m) =>
        planTask({ kb, library, oracle: modelOracle(kb) }, { task: 'pick', args: { part: 'part1' } }, m),
      ),
    );
    for (const p of plans) {
      if (!p.ok) throw new Error(p.issue.message);
      expect(p.plan.steps.map((s) => s.robot)).toEqual(['fixed']);
      expect(p.plan.infeasible.flatMap((c) => c.reasons)).toContain(
        'rover: grab part1 at Table: the task allows only StationaryGrabber here, and rover is none',
      );
    }
    const [bb, ex] = plans as [Extract<(typeof plans)[0], { ok: true }>, Extract<(typeof plans)[0], { ok: true }>];
    expect(bb.plan.cost.total).toBe(ex.plan.cost.total);
  });

  it('when no robot of the concept can do it, planning says every way was refused and why', async () => {
    const onlyRover = kbOf({
      concepts:
        'Part: { parents: [Object, GraspableEntity] }\nStationaryGrabber: { parents: [Robot, GrabSkill] }\nMobileGrabber: { parents: [Robot, MoveSkill, GrabSkill] }\n',
      locations: 'Table: {}\n',
      instances: 'part1: { concepts: [Part], properties: { location: Table } }\n',
      robots: "rover: { concepts: [MobileGrabber], location: Table, locations: ['*'] }\n",
    });
    const r = await planTask(
      { kb: onlyRover, library: libraryOf(onlyRover, { pick: restricted }), oracle: modelOracle(onlyRover) },
      { task: 'pick', args: { part: 'part1' } },
    );
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.issue.code).toBe('all_infeasible');
    expect(r.issue.message).toBe(
      'every way that the robots could take was refused: rover: grab part1 at Table: the task allows only StationaryGrabber here, and rover is none',
    );
  });
});

describe('an external planner', () => {
  it('sees the restriction in the problem, and an answer that ignores it is refused', async () => {
    const library = libraryOf(kb, { pick: restricted });
    const built = planningProblem({ kb, library, oracle: modelOracle(kb) }, { task: 'pick', args: { part: 'part1' } });
    if (!built.ok) throw new Error(built.issue.message);
    expect(built.problem.variants[0]!.segments[0]!.actions[0]).toMatchObject({
      skill: 'grab',
      robots: ['StationaryGrabber'],
    });
    const r = await planWithExternal(
      { kb, library, oracle: modelOracle(kb) },
      { task: 'pick', args: { part: 'part1' } },
      async () => ({ variant: 0, assignment: ['rover'], bindings: {} }),
    );
    expect(r).toEqual({
      ok: false,
      issue: {
        code: 'invalid_planner_answer',
        message: 'rover cannot grab at Table: the task allows only StationaryGrabber here, and rover is none',
      },
    });
  });
});
