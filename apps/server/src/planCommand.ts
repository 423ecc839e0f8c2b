import { spawn } from 'node:child_process';
import { parseArgs } from 'node:util';
import { resolve } from 'node:path';
import {
  entryOf,
  formatIssue,
  modelOracle,
  planTask,
  planWithExternal,
  resolveArgumentNames,
  type ExternalPlanner,
  type Parameter,
  type Plan,
  type PlanningAnswer,
} from '@skillflow/core';
import { DEFAULT_MODELS, loadScenarioDir } from './scenario.ts';
import { FleetGateway } from './execution/fleetGateway.ts';

/**
 * `skillflow plan --models DIR --task T --arg name=value … [--json] [--exhaustive] [--planner-cmd CMD] [--broker URL]`:
 * plans one task call offline against the scenario's robot models (feasibility answered from the
 * robots' data, as the simulated fleet does) and prints the plan.
 */
export async function planCommand(
  args: readonly string[],
  out = process.stdout,
  err = process.stderr,
): Promise<number> {
  const { values } = parseArgs({
    args: [...args],
    options: {
      models: { type: 'string', default: DEFAULT_MODELS },
      task: { type: 'string' },
      arg: { type: 'string', multiple: true, default: [] },
      json: { type: 'boolean', default: false },
      exhaustive: { type: 'boolean', default: false },
      'planner-cmd': { type: 'string' },
      at: { type: 'string', multiple: true, default: [], short: 'l' },
      broker: { type: 'string' },
    },
    strict: true,
  });
  if (!values.task) {
    err.write('skillflow plan: --task T is required\n');
    return 2;
  }
  const callArgs: Record<string, string | number> = {};
  for (const a of values.arg) {
    const eq = a.indexOf('=');
    if (eq <= 0) {
      err.write(`skillflow plan: --arg must be name=value, got '${a}'\n`);
      return 2;
    }
    callArgs[a.slice(0, eq)] = a.slice(eq + 1);
  }
  const scenario = loadScenarioDir(resolve(values.models));
  if (!scenario.ok) {
    for (const i of scenario.issues) err.write(`${formatIssue(i)}\n`);
    return 1;
  }
  const kb = scenario.value.kb.fork();
  // --at "EdelGold B-=Workplace": plan as if an instance were elsewhere (what-if, like §7.4).
  for (const a of values.at) {
    const eq = a.lastIndexOf('=');
    const at = resolveArgumentNames(kb, [WHAT, WHERE], { what: a.slice(0, eq), where: a.slice(eq + 1) });
    if (eq <= 0 || at.issues.length) {
      err.write(
        `skillflow plan: --at needs instance=location, got '${a}'${at.issues.length ? `: ${at.issues.map((i) => i.message).join('; ')}` : ''}\n`,
      );
      return 2;
    }
    kb.setProperty(String(at.args['what']), 'location', String(at.args['where']));
  }
  // Names and synonyms as the dialogue takes them ("gold housing"), each said back as what it meant.
  const entry = scenario.value.library.get(values.task);
  const named = resolveArgumentNames(kb, entry ? (entryOf(entry)?.parameters ?? []) : [], callArgs);
  if (named.issues.length) {
    if (values.json)
      out.write(
        `${JSON.stringify({ ok: false, issue: { code: 'invalid_arguments', message: named.issues.map((i) => i.message).join('; '), arguments: named.issues } }, null, 2)}\n`,
      );
    for (const i of named.issues) err.write(`skillflow plan: --arg ${i.parameter}: ${i.message}\n`);
    return 2;
  }
  Object.assign(callArgs, named.args);
  if (!values.json)
    for (const n of named.named)
      if (n.via !== 'id')
        err.write(`${n.parameter}: '${n.given}' is ${n.name}${n.id !== n.name ? ` (${n.id})` : ''}, by its ${n.via}\n`);
  // With --broker the robot services themselves answer "can you?" over MQTT, and only robots whose
  // services are online take part; without it the robots' models answer.
  let gateway: FleetGateway | undefined;
  if (values.broker) {
    try {
      gateway = await FleetGateway.connect(values.broker);
    } catch (e) {
      err.write(`skillflow plan: cannot reach the broker ${values.broker}: ${(e as Error).message}\n`);
      return 1;
    }
    // Retained connection and factsheet messages arrive right after subscribing.
    await new Promise((r) => setTimeout(r, 500));
    if (gateway.onlineRobots().length === 0) {
      err.write(
        `skillflow plan: no robot service is online on ${values.broker} (start one: skillflow sim-robots --broker ${values.broker})\n`,
      );
      await gateway.close();
      return 1;
    }
  }
  const ctx = gateway
    ? {
        kb,
        library: scenario.value.library,
        oracle: gateway.oracle(),
        robots: gateway.onlineRobots(),
        config: scenario.value.planner,
      }
    : { kb, library: scenario.value.library, oracle: modelOracle(kb), config: scenario.value.planner };
  const call = { task: values.task, args: callArgs };
  const started = performance.now();
  const result = values['planner-cmd']
    ? await planWithExternal(ctx, call, commandPlanner(values['planner-cmd']))
    : await planTask(ctx, call, values.exhaustive ? 'exhaustive' : 'branch-and-bound');
  const ms = performance.now() - started;
  await gateway?.close();
  if (!result.ok) {
    if (values.json) out.write(`${JSON.stringify({ ok: false, issue: result.issue }, null, 2)}\n`);
    err.write(`skillflow plan: ${result.issue.message} [${result.issue.code}]\n`);
    return 1;
  }
  out.write(
    values.json
      ? `${JSON.stringify({ ok: true, plan: result.plan, arguments: named.named, ms: Math.round(ms) }, null, 2)}\n`
      : formatPlan(result.plan, ms),
  );
  return 0;
}

/** The two sides of `--at instance=location`, read like parameters. */
const WHAT: Parameter = { name: 'what', label: 'object', type: 'object', concepts: [] };
const WHERE: Parameter = { name: 'where', label: 'location', type: 'location', concepts: [] };

/** An external planner as a subprocess: problem JSON on stdin, answer JSON on stdout (§6.3.3). */
function commandPlanner(command: string): ExternalPlanner {
  return (problem) =>
    new Promise<PlanningAnswer>((done, fail) => {
      const child = spawn(command, { shell: true, stdio: ['pipe', 'pipe', 'inherit'] });
      let text = '';
      child.stdout.on('data', (d) => (text += d));
      child.on('error', fail);
      child.on('close', (code) => {
        if (code !== 0) return fail(new Error(`'${command}' exited with ${code}`));
        try {
          done(JSON.parse(text) as PlanningAnswer);
        } catch {
          fail(new Error(`'${command}' did not print a JSON answer`));
        }
      });
      child.stdin.end(JSON.stringify(problem));
    });
}

const pad = (s: string | number, n: number) => String(s).padEnd(n);
const fmt = (n: number) => (Math.round(n * 10) / 10).toFixed(1);

/** The plan as a readable table: who does what where and when, the cost, and the alternatives. */
export function formatPlan(plan: Plan, ms: number): string {
  const lines: string[] = [];
  const args = Object.entries(plan.args)
    .map(([k, v]) => `${k} = ${v}`)
    .join(', ');
  lines.push(`Plan for ${plan.task}(${args})`);
  if (plan.variant.choices.length) lines.push(`Way: ${plan.variant.choices.join('; ')}`);
  const bindings = Object.entries(plan.bindings);
  if (bindings.length) lines.push(`Bound: ${bindings.map(([k, v]) => `${k} = ${v}`).join(', ')}`);
  lines.push('');
  lines.push(`${pad('#', 4)}${pad('start s', 9)}${pad('end s', 9)}${pad('robot', 14)}${pad('action', 34)}location`);
  plan.steps.forEach((s, i) => {
    const object = typeof s.inputs['object'] === 'string' ? ` ${s.inputs['object']}` : '';
    const par = s.parallelGroup ? ' ∥' : '';
    lines.push(
      `${pad(i + 1, 4)}${pad(fmt(s.startS), 9)}${pad(fmt(s.endS), 9)}${pad(s.robot, 14)}${pad(`${s.skill}${object}${par}`, 34)}${s.location}`,
    );
  });
  for (const w of plan.worker.steps)
    lines.push(
      `    ${pad(fmt(w.startS), 9)}${pad(fmt(w.endS), 9)}${pad('the worker', 14)}${w.text['en'] ?? Object.values(w.text)[0] ?? w.node}`,
    );
  const robotsPart = plan.cost.perRobot.length
    ? `Σ runtime × robot cost: ${plan.cost.perRobot.map((p) => `${p.robot} ${fmt(p.runtimeS)} s × ${p.robotCost.toFixed(2)}`).join(', ')}`
    : '';
  const workerPart = plan.worker.steps.length
    ? `the worker ${fmt(plan.worker.seconds)} s × ${fmt(plan.worker.weight)}`
    : '';
  lines.push('');
  lines.push(`Cost ${fmt(plan.cost.total)} = ${[robotsPart, workerPart].filter(Boolean).join(' + ') || 'nothing'}`);
  lines.push(`Estimated duration ${fmt(plan.estimatedDurationS)} s`);
  if (plan.worker.note) lines.push(plan.worker.note);
  if (plan.runnersUp.length) {
    lines.push('');
    lines.push('Runners-up:');
    for (const r of plan.runnersUp) lines.push(`  ${pad(r.rank, 3)}${pad(fmt(r.cost), 9)}${r.why}`);
  }
  if (plan.infeasible.length) {
    lines.push('');
    lines.push('Refused by the robots:');
    const seen = new Set<string>();
    for (const c of plan.infeasible)
      for (const reason of c.reasons)
        if (!seen.has(reason)) {
          seen.add(reason);
          lines.push(`  ${reason}`);
        }
  }
  const st = plan.stats;
  lines.push('');
  lines.push(
    `Search (${st.method}): ${st.variants} variants (${st.variantsPruned} pruned), ${st.nodesExplored} assignments explored, ${st.nodesPruned} pruned by the bound, ${st.candidatesEvaluated} complete candidates, ${st.infeasible} refused, ${st.feasibilityQueries} feasibility queries, ${Math.round(ms)} ms`,
  );
  return `${lines.join('\n')}\n`;
}
