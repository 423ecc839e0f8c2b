/// <reference lib="webworker" />
/**
 * What an edit of the knowledge base would break, checked by core off the main thread: the
 * whole scenario (KB files as edited, every task file) is loaded the way the server loads it, and
 * the issues come back as plain data. Loading every task takes a few hundred milliseconds.
 */
import { loadScenario, type CoreIssue, type ScenarioSources } from '@skillflow/core';

export interface KbCheckRequest {
  readonly id: number;
  readonly sources: ScenarioSources;
}
export interface KbCheckReply {
  readonly id: number;
  readonly issues: readonly (CoreIssue & { readonly task?: string; readonly node?: string })[];
}

self.onmessage = (e: MessageEvent<KbCheckRequest>) => {
  const { id, sources } = e.data;
  let issues: KbCheckReply['issues'];
  try {
    issues = loadScenario(sources).issues;
  } catch (err) {
    issues = [{ code: 'check_failed', message: (err as Error).message, severity: 'error' }];
  }
  (self as unknown as DedicatedWorkerGlobalScope).postMessage({ id, issues } satisfies KbCheckReply);
};
