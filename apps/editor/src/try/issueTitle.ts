import type { MessageKey } from '../i18n/messages.ts';

const ISSUE_TITLES: Readonly<Record<string, MessageKey>> = {
  invalid_arguments: 'try.issue.invalid_arguments',
  invalid_task: 'try.issue.invalid_task',
  simulation_failed: 'try.issue.simulation_failed',
  no_capable_robots: 'try.issue.no_capable_robots',
  all_infeasible: 'try.issue.all_infeasible',
};

/** Why the planner found no plan, as a title by its issue code (the Try panel's, and a run's that was refused). */
export function issueTitle(code: string | undefined): MessageKey {
  return (
    (code !== undefined && Object.hasOwn(ISSUE_TITLES, code) ? ISSUE_TITLES[code] : undefined) ?? 'try.notFeasible'
  );
}
