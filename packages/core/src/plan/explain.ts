import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { displayName } from '../kb/names.ts';
import { kindOf } from '../task/kinds/index.ts';
import type { TaskLibrary } from '../task/library.ts';
import {
  honourRobotConcepts,
  type ActionAssessment,
  type ActionQuery,
  type FeasibilityOracle,
  type Refusal,
} from './feasibility.ts';
import type { Plan, PlanStep } from './plan.ts';

/**
 * Why a plan looks the way it does, in the planner's words (issue 16, "Try"): which robots could
 * have done a node by their skills but said no, and why; what the runners-up lost on. Everything
 * people read names robots, places and objects by their display names, never ids.
 */

/** A robot that has the skill at the node's place but refused the node's action. */
export interface NodeRefusal {
  /** Qualified node key, as the plan's steps have it (`to_station/move_object:grab`). */
  readonly key: string;
  readonly nodeId: string;
  readonly taskId: string;
  readonly robot: string;
  /** Where it was asked: the place of the node in the plan. */
  readonly location: string;
  /** In words, with display names: "EdelGold B- weighs 0.35 kg, more than the 0.15 kg DJI Mavic 2 can carry". */
  readonly reason: string;
  /** The same as data (ids), for a reader in another language; absent when the robot said it only in words. */
  readonly refusal?: Refusal;
}

export interface RunnerUpExplained {
  readonly rank: number;
  readonly cost: number;
  /** How much more than the plan it costs. */
  readonly extraCost: number;
  readonly variant: number;
  readonly assignment: readonly string[];
  readonly bindings: Readonly<Record<string, string>>;
  /** Why it lost, in words with display names. */
  readonly why: string;
}

function queryKey(q: ActionQuery): string {
  return JSON.stringify([q.robot, q.skill, q.location, q.inputs, q.robots ?? null]);
}

/**
 * `oracle` asking each distinct question once: a plan tried and then explained (its refusals)
 * costs the robot services no second round trip for what the search asked already.
 */
export function memoizedOracle(oracle: FeasibilityOracle): FeasibilityOracle {
  const asked = new Map<string, Promise<ActionAssessment>>();
  const ask = (query: ActionQuery): Promise<ActionAssessment> => {
    const key = queryKey(query);
    let answer = asked.get(key);
    if (!answer) {
      answer = oracle.assess(query);
      asked.set(key, answer);
      // A failed question is asked again next time.
      answer.catch(() => asked.delete(key));
    }
    return answer;
  };
  // What the search makes of an oracle stays: its name, answers at once from data (nothing to
  // memoize), batches (each question in it asked once), robots known to answer alike, the KB
  // the answers rest on.
  const { name, assessNow, assessAll, interchangeable, model } = oracle;
  return {
    ...(name !== undefined ? { name } : {}),
    ...(assessNow ? { assessNow: (q: ActionQuery) => assessNow.call(oracle, q) } : {}),
    ...(interchangeable ? { interchangeable: interchangeable.bind(oracle) } : {}),
    ...(model ? { model } : {}),
    ...(assessAll
      ? {
          assessAll: async (queries: readonly ActionQuery[]) => {
            const fresh = queries.filter((q) => !asked.has(queryKey(q)));
            if (fresh.length) {
              const batch = assessAll.call(oracle, fresh);
              fresh.forEach((q, i) => {
                const key = queryKey(q);
                const one = batch.then((all) => all[i]!);
                asked.set(key, one);
                one.catch(() => asked.delete(key));
              });
            }
            return Promise.all(queries.map(ask));
          },
        }
      : {}),
    assess: ask,
  };
}

/** Display names of the ids a plan mentions (robots, places, objects), in `lang`. */
export function planNames(kb: KnowledgeBase, ids: Iterable<string>, lang?: string): Record<string, string> {
  const out: Record<string, string> = {};
  for (const id of ids) {
    const thing = kb.getLocation(id) ?? kb.getInstance(id);
    if (thing) out[id] = displayName(thing, lang);
  }
  return out;
}

/**
 * `text` with every id of `names` that stands as a word of its own replaced by its display name,
 * longest first and in one pass (so `Kuka` inside an already named `Kuka cell` is left alone).
 */
export function withDisplayNames(text: string, names: Readonly<Record<string, string>>): string {
  const ids = Object.keys(names)
    .filter((id) => id !== names[id] && id.length > 0)
    .sort((a, b) => b.length - a.length);
  if (!ids.length) return text;
  const escaped = ids.map((id) => id.replace(/[.*+?^${}()|[\]\\]/g, '\\$&'));
  const pattern = new RegExp(`(?<![\\p{L}\\p{N}_])(?:${escaped.join('|')})(?![\\p{L}\\p{N}_])`, 'gu');
  return text.replace(pattern, (id) => names[id] ?? id);
}

/** The ids a plan's texts may mention: its robots, places and the instances its actions handle. */
export function idsOfPlan(kb: KnowledgeBase, plan: Plan, robots: Iterable<string>): Set<string> {
  const ids = new Set<string>(robots);
  for (const l of kb.getLocations()) ids.add(l.id);
  for (const s of plan.steps) {
    ids.add(s.robot);
    for (const v of Object.values(s.inputs)) if (typeof v === 'string' && kb.getInstance(v)) ids.add(v);
  }
  for (const v of Object.values(plan.args)) if (typeof v === 'string' && kb.getInstance(v)) ids.add(v);
  return ids;
}

export interface ExplainContext {
  readonly kb: KnowledgeBase;
  /** The library the plan was made from (with a draft in it, if one was tried). */
  readonly library: TaskLibrary;
  /** The oracle the plan was made with; a {@link memoizedOracle} answers what the search asked already. */
  readonly oracle: FeasibilityOracle;
  /** The robots the plan could choose from. */
  readonly robots: readonly string[];
  readonly lang?: string;
}

/**
 * The refusals per node of a plan: for each step, every other robot of the fleet whose skillset
 * has the step's skill at the step's place is asked (through `oracle`, the robot node's `robots`
 * honoured) and each "no" is listed on that node. With the {@link memoizedOracle} the plan was
 * made with, what the search asked already is not asked again.
 */
export async function refusalsOf(ctx: ExplainContext, plan: Plan): Promise<NodeRefusal[]> {
  const oracle = honourRobotConcepts(ctx.kb, ctx.oracle);
  const names = planNames(ctx.kb, idsOfPlan(ctx.kb, plan, ctx.robots), ctx.lang);
  const fleet = ctx.robots.flatMap((id) => {
    const r = ctx.kb.getRobot(id);
    return r ? [r] : [];
  });
  const out: NodeRefusal[] = [];
  // All questions at once: over MQTT each is a round trip to a robot service.
  const asked: Promise<void>[] = [];
  for (const step of plan.steps) {
    const robots = actionOf(ctx.library, step)?.robots;
    for (const r of fleet) {
      if (r.id === step.robot || !r.skillset.get(step.skill as never)?.locations.has(step.location as never)) continue;
      const query = {
        robot: r.id,
        skill: step.skill,
        location: step.location,
        inputs: step.inputs,
        ...(robots ? { robots } : {}),
      };
      asked.push(
        oracle.assess(query).then((answer) => {
          if (!answer.feasible)
            out.push({
              key: step.key,
              nodeId: step.node,
              taskId: step.task,
              robot: r.id,
              location: step.location,
              reason: withDisplayNames(answer.reason ?? `${r.id} refused`, names),
              ...(answer.refusal ? { refusal: answer.refusal } : {}),
            });
        }),
      );
    }
  }
  await Promise.all(asked);
  const order = new Map(plan.steps.map((s, i) => [s.key, i]));
  return out.sort(
    (a, b) => order.get(a.key)! - order.get(b.key)! || (a.robot < b.robot ? -1 : a.robot > b.robot ? 1 : 0),
  );
}

/** The runners-up with what each costs more and why it lost, in words with display names. */
export function explainRunnersUp(
  kb: KnowledgeBase,
  plan: Plan,
  robots: readonly string[],
  lang?: string,
): RunnerUpExplained[] {
  const names = planNames(kb, idsOfPlan(kb, plan, robots), lang);
  return plan.runnersUp.map((r) => ({
    rank: r.rank,
    cost: r.cost,
    extraCost: Math.round((r.cost - plan.cost.total) * 1000) / 1000,
    variant: r.variant,
    assignment: r.assignment,
    bindings: r.bindings,
    why: withDisplayNames(r.why, names),
  }));
}

function actionOf(
  library: TaskLibrary,
  step: PlanStep,
): ReturnType<NonNullable<ReturnType<typeof kindOf>['action']>> | undefined {
  const node = library.get(step.task)?.nodes.find((n) => n.id === step.node);
  return node ? kindOf(node).action?.(node) : undefined;
}
