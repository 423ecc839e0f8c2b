// Skill matching and assignment on the MRK4.0 scenario (thesis §6.3, §7.4).
import { join } from 'node:path';
import { writeFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { describe, expect, it } from 'vitest';
import {
  collectionMatches,
  initializeTask,
  modelOracle,
  planTask,
  SearchMemo,
  SimulationCache,
  simulateAll,
  type Plan,
} from '@skillflow/core';
import { loadScenarioDir } from '../src/scenario.ts';
import { REPO, runCli } from './helpers.ts';

const r = loadScenarioDir(join(REPO, 'models/mrk40'));
if (!r.ok) throw new Error(JSON.stringify(r.issues, null, 2));
const { kb, library, planner } = r.value;
const atWorkplace = kb.fork();
atWorkplace.setProperty('EdelGold B-', 'location', 'Workplace');
const ctx = { kb: atWorkplace, library, oracle: modelOracle(atWorkplace), config: planner };

async function plan(
  task: string,
  args: Record<string, string>,
  method: 'branch-and-bound' | 'exhaustive' = 'branch-and-bound',
): Promise<Plan> {
  const p = await planTask(ctx, { task, args }, method);
  if (!p.ok) throw new Error(JSON.stringify(p.issue));
  return p.plan;
}

describe('§7.4: inspect_object(EdelGold B-) at the Workplace', () => {
  it('the collections for "one robot does both transports" are {MobiPick or Mavic} × {YuMi or Kuka}', () => {
    const init = initializeTask(library, atWorkplace, { task: 'inspect_object', args: { object: 'EdelGold B-' } });
    if (!init.ok) throw new Error('init');
    const tr1 = simulateAll(library, atWorkplace, init.value).variants.find((v) =>
      v.assumptions.includes('$location_B ≠ Workplace'),
    )!;
    expect(tr1.requirement).toHaveLength(3);
    const collections = new Set<string>();
    for (const m of collectionMatches(atWorkplace.robotCollection(), tr1.requirement))
      collections.add([...new Set(m.assignment)].sort().join(', '));
    // The thesis's list, with Kuka where it names Sawyer (Table 4 lets only Kuka and YuMi inspect).
    expect([...collections].sort()).toEqual([
      'Kuka, Mavic2',
      'Kuka, Mavic2, MobiPick',
      'Kuka, MobiPick',
      'Mavic2, MobiPick, YuMi',
      'Mavic2, YuMi',
      'MobiPick, YuMi',
    ]);
  });

  it('rejects the Mavic candidates in the feasibility check: the housing is too heavy', async () => {
    const p = await plan('inspect_object', { object: 'EdelGold B-' });
    const reasons = p.infeasible.flatMap((c) => c.reasons);
    expect(reasons).toContain(
      'Mavic2: store EdelGold B- at Workplace: EdelGold B- weighs 0.35 kg, more than the 0.15 kg Mavic2 can carry',
    );
    expect(p.steps.some((s) => s.robot === 'Mavic2' && s.skill !== 'move')).toBe(false);
  });

  it('chooses the cheapest remaining candidate and binds location_B to the inspecting robot’s station', async () => {
    const p = await plan('inspect_object', { object: 'EdelGold B-' });
    const inspect = p.steps.find((s) => s.skill === 'inspect')!;
    expect(p.bindings['$location_B']).toBe(atWorkplace.getProperty(inspect.robot, 'location'));
    expect(inspect.location).toBe(p.bindings['$location_B']);
    const reference = await plan('inspect_object', { object: 'EdelGold B-' }, 'exhaustive');
    expect(p.cost.total).toBe(reference.cost.total);
    expect(p.segments.map((s) => s.robot)).toEqual(reference.segments.map((s) => s.robot));
    // Every runner-up costs at least as much, and they are ranked.
    const costs = [p.cost.total, ...p.runnersUp.map((x) => x.cost)];
    expect([...costs].sort((a, b) => a - b)).toEqual(costs);
    expect(p.stats.nodesPruned).toBeGreaterThan(0);
    expect(p.stats.candidatesEvaluated).toBeLessThan(reference.stats.candidatesEvaluated);
  });

  it('schedules the steps: nothing starts before what it depends on, a robot does one thing at a time', async () => {
    const p = await plan('inspect_object', { object: 'EdelGold B-' });
    const end = new Map(p.steps.map((s) => [s.key, s.endS]));
    for (const s of p.steps) for (const d of s.dependsOn) expect(s.startS).toBeGreaterThanOrEqual(end.get(d)!);
    const byRobot = new Map<string, { startS: number; endS: number }[]>();
    for (const s of p.steps) byRobot.set(s.robot, [...(byRobot.get(s.robot) ?? []), s]);
    for (const list of byRobot.values())
      for (let i = 1; i < list.length; i++) expect(list[i]!.startS).toBeGreaterThanOrEqual(list[i - 1]!.endS);
    // The execution graph has only robot actions: selectors and turnovers are gone.
    expect(new Set(p.steps.map((s) => s.skill))).toEqual(new Set(['move', 'grab', 'store', 'inspect']));
  });
});

describe('branch-and-bound equals exhaustive on every bundled callable task', () => {
  const calls: [string, Record<string, string>][] = [
    ['bring_object', { object: 'Precise Clock A3' }],
    ['inspect_object', { object: 'EdelGold B-' }],
    ['ship_object', { x: 'Watch 0815' }],
    ['glue_objects', { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' }],
    ['bring_matching_screws', { housing: 'EdelGold B-', clockwork: 'Precise Clock A3' }],
    ['move_object', { object: 'brown leather band', target: 'Workplace' }],
  ];
  for (const [task, args] of calls) {
    it(task, async () => {
      const bb = await plan(task, args);
      const ex = await plan(task, args, 'exhaustive');
      const summary = (p: Plan) => ({
        cost: p.cost.total,
        variant: p.variant.index,
        robots: p.segments.map((s) => s.robot),
        bindings: p.bindings,
      });
      expect(summary(bb)).toEqual(summary(ex));
      expect(bb.stats.candidatesEvaluated).toBeLessThanOrEqual(ex.stats.candidatesEvaluated);
    }, 60_000);
  }

  it('the drone brings the light clockwork, which the payload allows', async () => {
    const p = await plan('bring_object', { object: 'Precise Clock A3' });
    expect(p.steps.filter((s) => s.skill !== 'move').map((s) => s.robot)).toContain('Mavic2');
  });

  it('glue_objects binds the gluing station to YuMi’s cell, the only place anyone glues', async () => {
    const p = await plan('glue_objects', { part: 'Crystalclear 45mm', workpiece: 'EdelGold B-' });
    expect(p.bindings['$location_G']).toBe('YuMiCell');
    expect(p.steps.find((s) => s.skill === 'glue')!.robot).toBe('YuMi');
  });
});

describe('skillflow plan', () => {
  it('prints the plan as a table', async () => {
    const out = await runCli([
      'plan',
      '--models',
      'models/mrk40',
      '--task',
      'inspect_object',
      '--arg',
      'object=EdelGold B-',
      '--at',
      'EdelGold B-=Workplace',
    ]);
    expect(out.code).toBe(0);
    expect(out.stdout).toContain('Plan for inspect_object(object = EdelGold B-)');
    expect(out.stdout).toMatch(/Bound: \$location_B = (KukaCell|YuMiCell)/);
    expect(out.stdout).toContain('Runners-up:');
    expect(out.stdout).toContain('Refused by the robots:');
    expect(out.stdout).toMatch(/Search \(branch-and-bound\): \d+ variants/);
  });

  it('prints JSON with --json, and a spoken-ready error for bad arguments', async () => {
    const out = await runCli(['plan', '--task', 'ship_object', '--arg', 'x=Watch 0815', '--json']);
    expect(out.code).toBe(0);
    const json = JSON.parse(out.stdout) as { ok: boolean; plan: Plan };
    expect(json.plan.steps.at(-1)!.location).toBe('Shipping');
    const bad = await runCli(['plan', '--task', 'ship_object', '--arg', 'x=EdelGold B-']);
    expect(bad.code).toBe(1);
    expect(bad.stderr).toContain(
      "'EdelGold B-' cannot be used as the finished watch: it is not a FinishedWristwatch [invalid_arguments]",
    );
  });

  it('plugs in an external planner over stdin/stdout, and refuses a wrong answer', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'planner-'));
    // A trivial external planner: first variant, MobiPick for every segment.
    const good = join(dir, 'good.mjs');
    writeFileSync(
      good,
      `let t='';process.stdin.on('data',d=>t+=d).on('end',()=>{const p=JSON.parse(t);const v=p.variants[0];process.stdout.write(JSON.stringify({variant:v.index,assignment:v.segments.map(()=> 'MobiPick'),bindings:{}}))});`,
    );
    const ok = await runCli([
      'plan',
      '--task',
      'bring_object',
      '--arg',
      'object=Precise Clock A3',
      '--planner-cmd',
      `node ${good}`,
    ]);
    expect(ok.stderr).toBe('');
    expect(ok.code).toBe(0);
    expect(ok.stdout).toMatch(/MobiPick\s+grab Precise Clock A3/);
    const bad = join(dir, 'bad.mjs');
    writeFileSync(
      bad,
      `let t='';process.stdin.on('data',d=>t+=d).on('end',()=>{const p=JSON.parse(t);const v=p.variants[0];process.stdout.write(JSON.stringify({variant:v.index,assignment:v.segments.map(()=> 'Kuka'),bindings:{}}))});`,
    );
    const refused = await runCli([
      'plan',
      '--task',
      'bring_object',
      '--arg',
      'object=Precise Clock A3',
      '--planner-cmd',
      `node ${bad}`,
    ]);
    expect(refused.code).toBe(1);
    expect(refused.stderr).toMatch(/segment 0: Kuka does not satisfy .* \[invalid_planner_answer\]/);
  });
});

describe('the simulation cache on the MRK4.0 tasks', () => {
  it('keeps inspect_object’s simulation while robots drive around and the housing comes back; re-simulates when it stays away', async () => {
    const live = kb.fork();
    live.setProperty('EdelGold B-', 'location', 'Workplace');
    const cache = new SimulationCache();
    const call = { task: 'inspect_object', args: { object: 'EdelGold B-' } };
    const ctx = () => ({
      kb: live,
      library,
      oracle: modelOracle(live),
      config: planner,
      cache,
      memo: new SearchMemo(),
    });
    const first = await planTask(ctx(), call);
    // Robots move (what every executed task does): the simulation did not depend on where they are.
    live.setProperty('MobiPick', 'location', 'Shipping');
    live.setProperty('Mavic2', 'location', 'KukaCell');
    const moved = await planTask(ctx(), call);
    expect(cache.misses).toBe(1);
    expect(cache.hits).toBe(1);
    // …but the plan did: MobiPick now drives from Shipping, as a fresh plan says.
    const fresh = await planTask({ ...ctx(), cache: new SimulationCache() }, call);
    expect(moved).toEqual(fresh);
    expect(moved).not.toEqual(first);
    // The housing is inspected and brought back: a new object with the same content.
    live.setProperty('EdelGold B-', 'location', 'KukaCell');
    live.setProperty('EdelGold B-', 'location', 'Workplace');
    await planTask(ctx(), call);
    expect(cache.misses).toBe(1);
    // It stays at Storage: the simulation must run again, and its plan starts there.
    live.setProperty('EdelGold B-', 'location', 'Storage');
    const elsewhere = await planTask(ctx(), call);
    expect(cache.misses).toBe(2);
    if (!elsewhere.ok) throw new Error(elsewhere.issue.message);
    expect(elsewhere.plan.steps.find((s) => s.skill === 'grab')!.location).toBe('Storage');
  });
});
