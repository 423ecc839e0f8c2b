import { robotRequirementDomains } from '../matching.ts';
import { formatRobotRequirement, type RobotRequirement } from '../requirements.ts';
import type { Skillset } from '../skills.ts';

/** A robot that almost could: which simple requirements of the segment it meets and which it lacks. */
export interface NearMiss {
  readonly robot: string;
  /** `grab at Storage`, … */
  readonly meets: readonly string[];
  readonly lacks: readonly string[];
}

/** Why no robot collection fits a task (the planner's `no_capable_robots`), for people to act on. */
export interface UnmatchedRequirement {
  readonly variant: number;
  /** The segment no robot can do alone; absent when each can be done but not together (shared places). */
  readonly segment?: number;
  /** `{(grab, {Storage}), (inspect, {KukaCell})}` */
  readonly requirement?: string;
  /** Its robot actions (qualified node ids). */
  readonly actions?: readonly string[];
  /** The robots that came closest, fewest lacks first. */
  readonly closest: readonly NearMiss[];
  /** The whole explanation, one sentence. */
  readonly message: string;
}

interface SegmentView {
  readonly index: number;
  readonly requirement: RobotRequirement;
  readonly actions: readonly { readonly key: string }[];
}

/**
 * Which segment's requirement no robot meets, and which robots came closest (Definition 6 per
 * simple requirement), over the variants seen; the variant whose best robot lacks least wins, so
 * the message points at the smallest change to the model or the fleet.
 */
export function explainUnmatched(
  variants: readonly { readonly index: number; readonly segments: readonly SegmentView[] }[],
  fleet: readonly { readonly id: string; readonly skillset: Skillset }[],
): UnmatchedRequirement | undefined {
  let best: (UnmatchedRequirement & { score: number }) | undefined;
  for (const v of variants) {
    for (const s of v.segments) {
      if (fleet.some((r) => robotRequirementDomains(r.skillset, s.requirement) !== null)) continue;
      const closest = fleet
        .map((r): NearMiss => {
          const meets: string[] = [];
          const lacks: string[] = [];
          for (const sr of s.requirement) {
            const text = `${sr.capability} at ${[...sr.locations].join(', ')}`;
            (robotRequirementDomains(r.skillset, [sr]) !== null ? meets : lacks).push(text);
          }
          return { robot: r.id, meets, lacks };
        })
        .filter((m) => m.meets.length > 0)
        .sort(
          (a, b) => a.lacks.length - b.lacks.length || b.meets.length - a.meets.length || (a.robot < b.robot ? -1 : 1),
        )
        .slice(0, 3);
      const score = closest[0]?.lacks.length ?? Infinity;
      if (best && best.score <= score) continue;
      const requirement = formatRobotRequirement(s.requirement);
      const actions = s.actions.map((a) => a.key);
      const near = closest.length
        ? `; closest: ${closest.map((m) => `${m.robot} (has ${m.meets.join(' and ')}; lacks ${m.lacks.join(' and ')})`).join(', ')}`
        : '; no robot has any of these skills there';
      best = {
        variant: v.index,
        segment: s.index,
        requirement,
        actions,
        closest,
        score,
        message: `no robot can do ${requirement} alone (the work of ${actions.map((a) => `'${a}'`).join(', ')}, with no turnover between)${near}`,
      };
    }
  }
  if (best) {
    const { score: _score, ...rest } = best;
    return rest;
  }
  const first = variants[0];
  if (!first) return undefined;
  return {
    variant: first.index,
    closest: [],
    message:
      'every part of the task has robots that can do it, but no choice of them agrees on the places the task leaves open',
  };
}
