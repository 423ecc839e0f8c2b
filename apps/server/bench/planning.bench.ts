// Task life cycle and planning benchmarks (issues: task graphs, assignment).
// - Simulation + requirement enumeration: the largest bundled task and generated tasks with 8
//   nested / 8 sequential skill selectors; laziness is the ratio "first variant / all variants".
// - Planning: every MRK4.0 callable task, branch-and-bound next to exhaustive search (both with
//   the caches a running server has), the first plan with empty caches, and a generated factory of
//   200 robots, 40 locations and a task with 6 selectors and 4 turnovers, where exhaustive search
//   is run with a node budget.
import { join } from 'node:path';
import {
  DEFAULT_PLANNER_CONFIG,
  initializeTask,
  modelOracle,
  planTask,
  SearchMemo,
  SimulationCache,
  simulateVariants,
  type KnowledgeBase,
  type PlannerConfig,
  type TaskLibrary,
} from '@skillflow/core';
import { kbOf, libraryOf } from '../../../packages/core/src/task/testing.ts';
import { medianMs, percentile, type BenchRow, type BenchSuite } from '../../../scripts/benchKit.ts';
import { loadScenarioDir } from '../src/scenario.ts';

const REPO = new URL('../../../', import.meta.url).pathname;

function enumerate(
  kb: KnowledgeBase,
  library: TaskLibrary,
  task: string,
  args: Record<string, string>,
  limit = Infinity,
): number {
  const init = initializeTask(library, kb, { task, args });
  if (!init.ok) throw new Error(JSON.stringify(init.issues));
  let n = 0;
  for (const o of simulateVariants(library, kb, init.value)) {
    if (o.kind === 'variant' && ++n >= limit) break;
  }
  return n;
}

/** A small KB where every location has a part that any skill may act on. */
function genericKb(locations: number, robotsYaml = ''): KnowledgeBase {
  const locs = Array.from(
    { length: locations },
    (_, i) => `L${i}: { position: [${(i % 8) * 5}, ${Math.floor(i / 8) * 5}] }`,
  ).join('\n');
  const parts = Array.from(
    { length: locations },
    (_, i) => `part${i}: { concepts: [Part], properties: { location: L${i}, weight_kg: 1 } }`,
  ).join('\n');
  const concepts = `Part: { parents: [Object, GraspableEntity, StorableEntity, PaintableEntity, InspectableEntity, PressableEntity] }
Mover: { parents: [Robot, MoveSkill, StoreSkill] }
Manipulator: { parents: [Robot, MoveSkill, GrabSkill, StoreSkill] }
Grabber: { parents: [Robot, GrabSkill] }
Painter: { parents: [Robot, PaintSkill] }
Inspector: { parents: [Robot, InspectSkill] }
Press: { parents: [Robot, PressSkill] }
`;
  return kbOf({ concepts, locations: locs, instances: parts, ...(robotsYaml ? { robots: robotsYaml } : {}) });
}

/** Depth-8 nesting: each selector's first branch holds the next selector (2^8 ways). */
function nestedSelectors(depth: number): string {
  const nodes: string[] = ['  start: { type: entry, next: s0 }', '  done: { type: end }'];
  let counter = 0;
  const build = (level: number, next: string): string => {
    if (level === depth) {
      const id = `leaf${counter++}`;
      nodes.push(
        `  ${id}: { type: robot, skill: press, location: L${counter % 8}, inputs: { object: '"part${counter % 8}"' }, next: ${next} }`,
      );
      return id;
    }
    const id = `s${counter++}`;
    const a = build(level + 1, next);
    const b = build(level + 1, next);
    nodes.push(`  ${id}: { type: selector, branches: [${a}, ${b}], next: ${next} }`);
    return id;
  };
  const first = build(0, 'done');
  nodes[0] = `  start: { type: entry, next: ${first} }`;
  return `id: nested\nnodes:\n${nodes.join('\n')}\n`;
}

/** Eight selectors one after another, three ways each (3^8 ways). */
function sequentialSelectors(count: number): string {
  const nodes: string[] = ['  start: { type: entry, next: s0 }', '  done: { type: end }'];
  for (let i = 0; i < count; i++) {
    const next = i + 1 < count ? `s${i + 1}` : 'done';
    nodes.push(`  s${i}: { type: selector, branches: [a${i}, b${i}, c${i}], next: ${next} }`);
    nodes.push(
      `  a${i}: { type: robot, skill: press, location: L${i}, inputs: { object: '"part${i}"' }, next: ${next} }`,
    );
    nodes.push(`  b${i}: { type: robot, skill: move, location: L${i}, next: b${i}x }`);
    nodes.push(
      `  b${i}x: { type: robot, skill: press, location: L${i}, inputs: { object: '"part${i}"' }, next: ${next} }`,
    );
    nodes.push(
      `  c${i}: { type: robot, skill: paint, location: L${i}, inputs: { object: '"part${i}"', colour: '"red"' }, next: ${next} }`,
    );
  }
  return `id: sequential\nnodes:\n${nodes.join('\n')}\n`;
}

/** Deterministic pseudo-random numbers (the bench must be repeatable). */
function prng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s ^ (s >>> 15), 0x2c1b3c6d) + 0x6d2b79f5) >>> 0;
    return s / 2 ** 32;
  };
}

/** 200 robots over 40 locations: stationary grabbers, painters, inspectors and presses at every location, plus mobile movers and manipulators. */
function factory(robots: number, locations: number): { kb: KnowledgeBase; library: TaskLibrary } {
  const rnd = prng(42);
  const lines: string[] = [];
  // Four stations per location (grabber, painter, inspector, press) make 160 robots; the other 40
  // are mobile movers and manipulators that start anywhere.
  const stationary = ['Grabber', 'Painter', 'Inspector', 'Press'];
  for (let i = 0; i < robots; i++) {
    const station = i < locations * stationary.length;
    const kind = station ? stationary[i % stationary.length]! : i % 2 ? 'Mover' : 'Manipulator';
    const mobile = !station;
    const home = station ? `L${Math.floor(i / stationary.length)}` : `L${Math.floor(rnd() * locations)}`;
    const where = mobile ? "['*']" : `[${home}]`;
    const grab = 5 + Math.floor(rnd() * 20);
    lines.push(
      `r${String(i).padStart(3, '0')}: { concepts: [${kind}], location: ${home}, locations: ${where}, properties: { payload_kg: ${rnd() < 0.2 ? 0.5 : 20}, durations: { grab: ${grab}, store: ${3 + Math.floor(rnd() * 10)}, paint: 40, inspect: 25, press: 15, move_per_m: ${(0.5 + rnd()).toFixed(2)} } } }`,
    );
  }
  const kb = genericKb(locations, lines.join('\n'));
  // 6 selectors, 4 turnovers (5 robot segments), two open locations.
  const task = `id: factory_job
nodes:
  start: { type: entry, next: fetch }
  fetch: { type: selector, branches: [f_drive, f_local], next: t1 }
  f_drive: { type: robot, skill: move, location: L1, next: f_grab }
  f_grab: { type: robot, skill: grab, location: L1, inputs: { object: '"part1"' }, next: t1 }
  f_local: { type: robot, skill: grab, location: L1, inputs: { object: '"part1"' }, next: t1 }
  t1: { type: turnover, next: carry }
  carry: { type: selector, branches: [c_go, c_here], next: t2 }
  c_go: { type: robot, skill: move, location: L1, next: c_store }
  c_store: { type: robot, skill: store, location: L1, inputs: { object: '"part1"' }, next: c_drive }
  c_drive: { type: robot, skill: move, location: $P, next: t2 }
  c_here: { type: robot, skill: store, location: L1, inputs: { object: '"part1"' }, next: c_here_drive }
  c_here_drive: { type: robot, skill: move, location: $P, next: t2 }
  t2: { type: turnover, next: unload }
  unload: { type: selector, branches: [u_local, u_drive], next: t3 }
  u_local: { type: robot, skill: grab, location: $P, inputs: { object: '"part1"' }, next: t3 }
  u_drive: { type: robot, skill: move, location: $P, next: u_grab }
  u_grab: { type: robot, skill: grab, location: $P, inputs: { object: '"part1"' }, next: t3 }
  t3: { type: turnover, next: treat }
  treat: { type: selector, branches: [paint, press], next: check }
  paint: { type: robot, skill: paint, location: $P, inputs: { object: '"part1"', colour: '"blue"' }, next: check }
  press: { type: robot, skill: press, location: $P, inputs: { object: '"part1"' }, next: check }
  check: { type: selector, branches: [insp_near, insp_far], next: t4 }
  insp_near: { type: robot, skill: press, location: L7, inputs: { object: '"part7"' }, next: t4 }
  insp_far: { type: robot, skill: inspect, location: L8, inputs: { object: '"part8"' }, next: t4 }
  t4: { type: turnover, next: finish }
  finish: { type: selector, branches: [fin_a, fin_b], next: done }
  fin_a: { type: robot, skill: move, location: $Q, next: done }
  fin_b: { type: robot, skill: inspect, location: L9, inputs: { object: '"part9"' }, next: done }
  done: { type: end }
`;
  return { kb, library: libraryOf(kb, { factory_job: task }) };
}

const suite: BenchSuite = {
  name: 'Task life cycle and planning',
  async run() {
    const rows: BenchRow[] = [];
    const mrk = loadScenarioDir(join(REPO, 'models/mrk40'));
    if (!mrk.ok) throw new Error('models/mrk40 does not load');
    const { library, planner } = mrk.value;
    const kb = mrk.value.kb.fork();
    kb.setProperty('EdelGold B-', 'location', 'Workplace');

    // ── unfold + simulate + requirements ──
    const largest = { task: 'glue_objects', args: { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' } };
    const n = enumerate(kb, library, largest.task, largest.args);
    const all = await medianMs(() => enumerate(kb, library, largest.task, largest.args), 7, 1);
    const first = await medianMs(() => enumerate(kb, library, largest.task, largest.args, 1), 15, 2);
    rows.push({ name: `simulate all ${n} variants of glue_objects (largest bundled)`, value: all, unit: 'ms' });
    rows.push({
      name: 'glue_objects: first variant (lazy)',
      value: first,
      unit: 'ms',
      reference: 'all variants',
      ratio: first / all,
    });
    const g = genericKb(16);
    const nested = libraryOf(g, { nested: nestedSelectors(8) });
    const nn = enumerate(g, nested, 'nested', {});
    const nestedMs = await medianMs(() => enumerate(g, nested, 'nested', {}), 7, 1);
    const nestedFirst = await medianMs(() => enumerate(g, nested, 'nested', {}, 1), 15, 2);
    rows.push({ name: `8 nested selectors: simulate all ${nn} variants`, value: nestedMs, unit: 'ms' });
    rows.push({
      name: '8 nested selectors: first variant (lazy)',
      value: nestedFirst,
      unit: 'ms',
      reference: 'all variants',
      ratio: nestedFirst / nestedMs,
    });
    const seq = libraryOf(g, { sequential: sequentialSelectors(8) });
    const sn = enumerate(g, seq, 'sequential', {});
    const seqMs = await medianMs(() => enumerate(g, seq, 'sequential', {}), 3, 1);
    rows.push({
      name: `8 sequential selectors × 3: simulate all ${sn} variants`,
      value: seqMs,
      unit: 'ms',
      reference: '8 nested, per variant',
      ratio: seqMs / sn / (nestedMs / nn),
    });

    // ── planning: MRK4.0 ──
    // Repeated plans of a call, as a running server makes them: simulation and the search's
    // analysis cached (exact), the robots' answers asked each time. Exhaustive search on the same
    // footing (same caches), so the ratio is the search's. "cold": the first plan of the call
    // with empty caches (simulation, analysis, everything).
    const calls: [string, Record<string, string>][] = [
      ['bring_object', { object: 'Precise Clock A3' }],
      ['inspect_object', { object: 'EdelGold B-' }],
      ['ship_object', { x: 'Watch 0815' }],
      ['glue_objects', { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' }],
      ['bring_matching_screws', { housing: 'EdelGold B-', clockwork: 'Precise Clock A3' }],
    ];
    const ctx = { kb, library, oracle: modelOracle(kb), config: planner };
    for (const [task, args] of calls) {
      let bbStats = '';
      const cold = await medianMs(
        () => planTask({ ...ctx, cache: new SimulationCache(), memo: new SearchMemo() }, { task, args }),
        5,
        1,
      );
      const bb = await medianMs(
        async () => {
          const p = await planTask(ctx, { task, args });
          if (p.ok)
            bbStats = `${p.plan.stats.nodesExplored} nodes, ${p.plan.stats.variantsPruned}/${p.plan.stats.variants} variants cut`;
        },
        25,
        3,
      );
      const ex = await medianMs(() => planTask(ctx, { task, args }, 'exhaustive'), 3, 1);
      rows.push({
        name: `plan ${task} p50: branch-and-bound (${bbStats})`,
        value: bb,
        unit: 'ms',
        reference: 'exhaustive',
        ratio: bb / ex,
      });
      rows.push({ name: `  ${task}: exhaustive p50`, value: ex, unit: 'ms' });
      rows.push({
        name: `  ${task}: cold (first plan, empty caches)`,
        value: cold,
        unit: 'ms',
        reference: 'repeated p50',
        ratio: cold / bb,
      });
    }

    // The first plan of a call with arguments not planned before, as a running server makes it:
    // the simulation is new, the search memo keeps what earlier calls of the task worked out
    // (requirements name skills and places, not objects). Timed up to the end of the search's
    // preparation (the search itself is the rows above and below; these arguments' searches
    // range from 100 to 492,024 nodes). Each run plans other arguments.
    const others: Record<string, string>[] = [
      { part: 'Crystalclear 40mm', workpiece: 'EdelGold B-' },
      { part: 'Crystalclear 45mm', workpiece: 'EdelSilver C' },
      { part: 'EdelGold B-', workpiece: 'Crystalclear 45mm' },
      { part: 'Crystalclear 40mm', workpiece: 'EdelSilver C' },
    ];
    const served = { ...ctx, memo: new SearchMemo() };
    await planTask(served, { task: 'glue_objects', args: { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' } });
    const prepared: number[] = [];
    for (let k = 0; k < 8; k++) {
      const t0 = performance.now();
      let at = NaN;
      await planTask(
        {
          ...served,
          cache: new SimulationCache(),
          trace: (phase) => {
            if (phase === 'prepared') at = performance.now() - t0;
          },
        },
        { task: 'glue_objects', args: others[k % others.length]! },
      );
      prepared.push(at);
    }
    rows.push({
      name: 'glue_objects: new arguments, simulated and prepared p50 (memo kept)',
      value: percentile(prepared, 50),
      unit: 'ms',
    });
    // The hard arguments: the silver housing may be grabbed by Baxter's metal gripper (the gold one
    // only by textile ones), so most transport segments have one robot more and the search space
    // is 15 times the gold housing's; 337 of 344 variants have a bound below the optimum.
    const hard = { part: 'Crystalclear 40mm', workpiece: 'EdelSilver C' };
    let hardStats = '';
    const hardMs = await medianMs(
      async () => {
        const p = await planTask(ctx, { task: 'glue_objects', args: hard });
        if (p.ok)
          hardStats = `${p.plan.stats.nodesExplored} nodes, ${p.plan.stats.variantsPruned}/${p.plan.stats.variants} variants cut, space ${p.plan.stats.searchSpace.toExponential(2)}`;
      },
      3,
      1,
    );
    rows.push({ name: `plan glue_objects {40mm, EdelSilver C} p50 (${hardStats})`, value: hardMs, unit: 'ms' });

    // ── planning: generated factory ──
    const f = factory(200, 40);
    const config: PlannerConfig = { ...DEFAULT_PLANNER_CONFIG, runnersUp: 3 };
    const fctx = { kb: f.kb, library: f.library, oracle: modelOracle(f.kb), config };
    let info = '';
    const fcold = await medianMs(
      () =>
        planTask({ ...fctx, cache: new SimulationCache(), memo: new SearchMemo() }, { task: 'factory_job', args: {} }),
      3,
      1,
    );
    const bbMs = await medianMs(
      async () => {
        const p = await planTask(fctx, { task: 'factory_job', args: {} });
        if (!p.ok) throw new Error(p.issue.message);
        info = `${p.plan.stats.variants} variants, ${p.plan.stats.nodesExplored} nodes, ${p.plan.stats.nodesPruned} pruned, space ${p.plan.stats.searchSpace.toExponential(2)}`;
      },
      15,
      3,
    );
    const budget = 200_000;
    let exNodes = 0;
    const exMs = await medianMs(
      async () => {
        const p = await planTask(
          { ...fctx, config: { ...config, maxNodes: budget } },
          { task: 'factory_job', args: {} },
          'exhaustive',
        );
        if (p.ok) exNodes = p.plan.stats.nodesExplored;
      },
      1,
      0,
    );
    rows.push({
      name: `factory 200 robots/40 locations, 6 selectors/4 turnovers: B&B p50 (${info})`,
      value: bbMs,
      unit: 'ms',
    });
    rows.push({
      name: `  exhaustive, stopped after ${exNodes} nodes (budget)`,
      value: exMs,
      unit: 'ms',
      reference: 'B&B complete',
      ratio: exMs / bbMs,
    });
    rows.push({
      name: '  factory: cold (first plan, empty caches)',
      value: fcold,
      unit: 'ms',
      reference: 'repeated p50',
      ratio: fcold / bbMs,
    });
    return rows;
  },
};

export default suite;
