import { taskWordIssues } from '../dialogue/taskWords.ts';
import type { CoreIssue } from '../issues.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { DEFAULT_PLANNER_CONFIG, loadPlannerConfig, type PlannerConfig } from '../plan/config.ts';
import type { TaskLibrary } from '../task/library.ts';
import { loadTaskLibrary } from '../task/loadTaskLibrary.ts';
import { loadKnowledgeBase, type KnowledgeBaseSources } from './loadKnowledgeBase.ts';
import { parseYaml, type SourceFile } from './yamlSource.ts';

/** The texts of a scenario (`models/<scenario>/`): KB files, planner settings and task files. */
export interface ScenarioSources extends KnowledgeBaseSources {
  readonly planner?: SourceFile;
  /** `tasks/<id>.yaml`, in the order their messages should come. */
  readonly tasks?: readonly SourceFile[];
}

/** A scenario as far as it could be loaded, with every problem found. */
export interface ScenarioLoad {
  /** No errors: the scenario can be planned and run (warnings do not count). */
  readonly ok: boolean;
  /** Absent when the KB files have errors (then the tasks cannot be checked either). */
  readonly kb?: KnowledgeBase;
  /** The tasks that could be read; absent without a KB. */
  readonly library?: TaskLibrary;
  /** The planner settings, or the defaults when there is no (valid) planner file. */
  readonly planner: PlannerConfig;
  /** Errors and warnings (`severity: 'warning'`), each with file and line. */
  readonly issues: readonly CoreIssue[];
}

/**
 * Assembles a scenario from its texts, with no I/O (the server reads the folder, the browser
 * has the texts already): the knowledge base, the task library validated against it, and the
 * planner settings.
 */
export function loadScenario(sources: ScenarioSources): ScenarioLoad {
  const { planner: plannerFile, tasks = [], ...kbSources } = sources;
  if (!Object.values(kbSources).some((f) => f !== undefined)) {
    return {
      ok: false,
      planner: DEFAULT_PLANNER_CONFIG,
      issues: [
        {
          code: 'empty_scenario',
          message: 'a scenario needs at least one of concepts.yaml, instances.yaml, locations.yaml, robots.yaml',
          severity: 'error',
        },
      ],
    };
  }
  const kb = loadKnowledgeBase(kbSources);
  if (!kb.ok) return { ok: false, planner: DEFAULT_PLANNER_CONFIG, issues: kb.issues };
  const { library, issues: taskIssues } = loadTaskLibrary(tasks, kb.value);
  const planner = plannerFile
    ? loadPlannerConfig(plannerFile, (id) => kb.value.getLocation(id) !== undefined)
    : { ok: true as const, value: DEFAULT_PLANNER_CONFIG };
  // The dialogue speaks the vocabulary's task words: they must name what the library has.
  const vocabularyYaml = kbSources.vocabulary ? parseYaml(kbSources.vocabulary) : undefined;
  const wordIssues = taskWordIssues(
    kb.value.vocabulary,
    library,
    kbSources.vocabulary?.path,
    vocabularyYaml?.ok ? (path) => vocabularyYaml.parsed.lineOf(path) : undefined,
  );
  const issues = [...taskIssues, ...wordIssues, ...(planner.ok ? [] : planner.issues)];
  return {
    ok: planner.ok && !issues.some((i) => i.severity !== 'warning'),
    kb: kb.value,
    library,
    planner: planner.ok ? planner.value : DEFAULT_PLANNER_CONFIG,
    issues,
  };
}
