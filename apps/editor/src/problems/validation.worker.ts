/// <reference lib="webworker" />
/**
 * Core's validation, off the page's main thread: the worker builds the scenario's KB and task
 * library from the model files once (parsing every YAML file of a scenario takes a while), then
 * checks each graph it is sent. Messages are plain data (tasks and issues clone as they are).
 */
import {
  loadScenario,
  validateTaskGraph,
  type KnowledgeBase,
  type ScenarioSources,
  type TaskDefinition,
  type TaskLibrary,
} from '@skillflow/core';
import type { ValidatorReply, ValidatorRequest } from './validator.ts';

let model: { kb: KnowledgeBase; library: TaskLibrary } | null = null;

const reply = (m: ValidatorReply) => (self as unknown as DedicatedWorkerGlobalScope).postMessage(m);

self.onmessage = (e: MessageEvent<ValidatorRequest>) => {
  const m = e.data;
  if (m.type === 'load') {
    // Files the scenario does not have come as null; core's loader wants them absent.
    const sources = Object.fromEntries(Object.entries(m.sources).filter(([, v]) => v !== null)) as ScenarioSources;
    const r = loadScenario(sources);
    if (r.kb && r.library) {
      model = { kb: r.kb, library: r.library };
      reply({ type: 'loaded' });
    } else reply({ type: 'failed', message: r.issues.map((i) => i.message).join('\n') });
  } else if (m.type === 'validate') {
    if (!model) return reply({ type: 'issues', id: m.id, issues: [] });
    reply({
      type: 'issues',
      id: m.id,
      issues: validateTaskGraph(m.task as TaskDefinition, { kb: model.kb, library: model.library }),
    });
  }
};
