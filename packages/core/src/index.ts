// Public surface of @skillflow/core. Named exports only (no `export *`), so that what other
// packages may use is visible in one place.

export type { CoreIssue, Result } from './issues.ts';
export { ok, fail, formatIssue, exhaustiveSwitchError } from './issues.ts';

export type {
  ConceptId,
  InstanceId,
  LocationId,
  RobotId,
  Capability,
  TaskId,
  LocationVariable,
  LocationTerm,
} from './ids.ts';
export {
  conceptId,
  instanceId,
  locationId,
  robotId,
  capability,
  taskId,
  locationVariable,
  isLocationVariable,
} from './ids.ts';

export type { CapabilitySpec } from './capabilities.ts';
export { CAPABILITIES, capabilitySpec, capabilityOfSkillConcept } from './capabilities.ts';

export type { Skill, Skillset, CollectionMember, RobotCollection } from './skills.ts';
export { skill, skillset } from './skills.ts';
export type { SimpleRequirement, RobotRequirement, TaskRequirement } from './requirements.ts';
export { simpleRequirement, aggregate, formatRobotRequirement, formatTaskRequirement } from './requirements.ts';
export type { LocationBinding, LocationDomains, CollectionMatch } from './matching.ts';
export {
  satisfies,
  skillsetSatisfies,
  robotRequirementDomains,
  collectionMatches,
  collectionSatisfies,
} from './matching.ts';

export type { PropertyValue } from './kb/values.ts';
export type { Concept, Ancestor } from './kb/tbox.ts';
export { TBox } from './kb/tbox.ts';
export type { Instance, Location, Robot, PropertyOrigin, KbChange, InstanceQuery } from './kb/knowledgeBase.ts';
export { KnowledgeBase, valueEquals, inverseChange } from './kb/knowledgeBase.ts';
export type { DroppedChange, RebasedKnowledgeBase, ReadableChange } from './kb/diff.ts';
export { aboxChanges, robotsAdded, rebaseKnowledgeBase, readableChanges, replayChanges } from './kb/diff.ts';
export { BUILTIN_CONCEPTS, BUILTIN_ALIASES } from './kb/builtins.ts';
export { LayeredMap } from './kb/layered.ts';

export type { SourceFile, ParsedYaml } from './model/yamlSource.ts';
export { parseYaml, dumpYaml } from './model/yamlSource.ts';
export { updateYamlText, updateYamlDocument } from './model/yamlDocument.ts';
export type { KnowledgeBaseSources } from './model/loadKnowledgeBase.ts';
export { loadKnowledgeBase, suggest } from './model/loadKnowledgeBase.ts';
export type { ScenarioSources, ScenarioLoad } from './model/loadScenario.ts';
export { loadScenario } from './model/loadScenario.ts';
export { taskWordIssues } from './dialogue/taskWords.ts';
export { editDistance } from './editDistance.ts';
export { MODEL_FILE_SCHEMAS, modelJsonSchema } from './model/schemas.ts';

export type {
  EntitySpan,
  TrainingExample,
  TrainingIntent,
  EntityValue,
  EntityType,
  TrainingCorpus,
  IntentScore,
  ParsedEntity,
  NluParse,
} from './nlu.ts';

// Safe expression language of computation/if nodes and speech templates.
export type {
  Expr,
  Value,
  InstanceRef,
  LocationRef,
  ExprEnv,
  ExprFunction,
  ExprFailure,
  ExprIssue,
  ExprType,
  Template,
  ValueType,
} from './expr/index.ts';
export {
  parse as parseExpression,
  printExpression,
  evaluate as evaluateExpression,
  evaluateCondition,
  instanceRef,
  locationRef,
  exprFailure,
  isRef,
  typeOfValue,
  freeVariables,
  inferType,
  referencedConcepts,
  referencedFunctions,
  parseTemplate,
  renderTemplate,
  formatValue,
} from './expr/index.ts';

// Task graphs (§4.5) and their life cycle up to requirements (§6.1–6.2).
export type {
  NodeId,
  Expression,
  ParameterType,
  Parameter,
  EntryNode,
  EndNode,
  RobotNode,
  TurnoverNode,
  InteractionNode,
  ComputationStep,
  ComputationNode,
  IfNode,
  SelectorNode,
  ParallelNode,
  CallNode,
  ExceptionNode,
  LogNode,
  TaskNode,
  NodeType,
  TaskDefinition,
  Transition,
} from './task/model.ts';
export { nodeId } from './task/model.ts';
export { NODE_TYPES, transitionsOf, entryOf } from './task/kinds/index.ts';
// Node kinds (§4.5), declared once each in task/kinds/: schema, transitions, validation, simulation, palette, fields.
export type { LocalizedText } from './localized.ts';
export { localized } from './localized.ts';
export type { NodeOfType } from './task/kinds/index.ts';
export {
  NODE_KINDS,
  NODE_KIND_LIST,
  kindOf,
  kindOfType,
  handlesOf,
  connectHandle,
  createNode,
  calledTasks,
  entriesOf,
  isEntry,
} from './task/kinds/index.ts';
export type {
  NodeKind,
  NodeCategory,
  NodeIcon,
  NodePalette,
  HandleKind,
  FieldPath,
  NodeHandle,
  ConnectOptions,
  FieldOption,
  FieldSpec,
  FieldType,
  FieldDescriptor,
  CreateNodeOptions,
  NodeBaseFields,
  VariableDeclaration,
  NodeBlock,
  NodeValidationContext,
  SimulationPath,
  StepResult,
  RecordedAction,
  StepContext,
} from './task/kinds/types.ts';
export { NODE_CATEGORIES, NODE_ICONS } from './task/kinds/types.ts';
export { readNodeField, writeNodeField } from './task/kinds/fields.ts';
export { UNCONNECTED } from './task/kinds/shared.ts';
export type { SkillInput, SkillOutcome, SkillInfo } from './task/skillCatalogue.ts';
export { skillCatalogue, skillInfo, outcomeLabel } from './task/skillCatalogue.ts';
export type {
  NodePosition,
  NodeAddChange,
  NodeRemoveChange,
  NodeUpdateChange,
  NodeMoveChange,
  NodeRenameChange,
  TransitionSetChange,
  TaskProperties,
  TaskUpdateChange,
  TaskChange,
} from './task/changes.ts';
export {
  applyTaskChanges,
  invertTaskChanges,
  addNodeChanges,
  removeNodesChanges,
  connectChanges,
  updateNodeFieldChanges,
  pasteNodesChanges,
} from './task/changes.ts';
export type {
  ActionInputType,
  ActionInputSpec,
  ActionContext,
  EffectResult,
  RobotActionSpec,
} from './task/robotActions.ts';
export { robotActionSpec, ROBOT_ACTION_SPECS, whereIs } from './task/robotActions.ts';
export type { ActionLimit } from './task/robotActions.ts';
export { TASK_FUNCTION_NAMES } from './task/functions.ts';
export { taskFileSchema, taskNodeSchema } from './task/schema.ts';
export type { TaskFile, TaskFileNode } from './task/schema.ts';
export type { LoadedTask } from './task/taskFile.ts';
export { loadTaskFile, saveTaskFile } from './task/taskFile.ts';
export { taskFromFileData, taskToFileData, TASK_FILE_HEADER } from './task/taskFile.ts';
export type { TaskIssue } from './task/taskIssue.ts';
export { TaskLibrary } from './task/library.ts';
export { loadTaskLibrary } from './task/loadTaskLibrary.ts';
export { validateLibrary, validateTask } from './task/validate.ts';
export type { TaskLookup, TaskLocator, TaskGraphContext } from './task/validate.ts';
export { validateTaskGraph, parameterExprType } from './task/validate.ts';
export type { ITaxClass } from './task/itax.ts';
export { classifyTask } from './task/itax.ts';
export type { ArgumentValue, TaskCall, InitializedTask } from './task/initialize.ts';
export type { ArgumentIssue } from './task/argumentIssue.ts';
export { initializeTask, bindArguments, describeParameter } from './task/initialize.ts';
export { resolveArgumentNames } from './task/argumentNames.ts';
export type { NamedArgument } from './task/argumentNames.ts';
export type {
  PlannedAction,
  RobotSegment,
  VariantChoice,
  LocationConstraints,
  SpeechEvent,
  NodeVisit,
  WorkerStepSpec,
  KbWrite,
  ExecutionVariant,
  SimulationProblem,
  SimulationOutcome,
  SimulationOptions,
} from './task/simulate.ts';
export { simulateVariants, simulateAll, toValue, toProperty } from './task/simulate.ts';

// Skill matching, assignment with costs, plans (§6.3).
export type { ActionQuery, ActionAssessment, FeasibilityOracle, Refusal, RefusalCode } from './plan/feasibility.ts';
export {
  assessFromModel,
  refusalText,
  REFUSAL_CODES,
  estimateSeconds,
  honourRobotConcepts,
  modelOracle,
  DEFAULT_ACTION_SECONDS,
  DEFAULT_SECONDS_PER_METRE,
} from './plan/feasibility.ts';
export type { PlannerConfig } from './plan/config.ts';
export { plannerConfigSchema, DEFAULT_PLANNER_CONFIG, loadPlannerConfig, workerLocation } from './plan/config.ts';
export type { FleetRobot, CostBreakdown } from './plan/cost.ts';
export { buildFleet, assignmentCost, actionSeconds, walkSegment } from './plan/cost.ts';
export type {
  Candidate,
  InfeasibleCandidate,
  SearchStats,
  SearchResult,
  SearchMethod,
  SearchInput,
} from './plan/search.ts';
export { searchAssignments, compare as compareCandidates } from './plan/search.ts';
export type {
  PlanStep,
  PlanTravel,
  RunnerUp,
  Plan,
  PlanIssue,
  PlanningContext,
  PlanningProblem,
  PlanningAnswer,
  ExternalPlanner,
} from './plan/plan.ts';
export type { NearMiss, UnmatchedRequirement } from './plan/unmatched.ts';
export { planTask, planningProblem, planWithExternal, fleetOf } from './plan/plan.ts';
export { SimulationCache, type SimulatedCall } from './plan/cache.ts';
export { SearchMemo } from './plan/searchMemo.ts';
export type { NodeRefusal, RunnerUpExplained, ExplainContext } from './plan/explain.ts';
export {
  memoizedOracle,
  refusalsOf,
  explainRunnersUp,
  planNames,
  idsOfPlan,
  withDisplayNames,
} from './plan/explain.ts';
export type { Preflight, PreflightPath, PreflightAction, PreflightOptions } from './plan/preflight.ts';
export { preflightTask } from './plan/preflight.ts';

// Dialogue manager (§5.2): a pure state machine from NLU results to task starts and speech.
export type {
  DialogueLang,
  GridCell,
  WorkspaceGrid,
  DialogueConfig,
  DialogueContext,
  UtteranceInput,
  AnswerInput,
  FeedbackInput,
  TaskEventInput,
  CancelInput,
  DialogueInput,
  DialogueTaskEvent,
  SpeechReply,
  DialogueEffect,
  DialogueStepResult,
  DialoguePhase,
  RequestOutcome,
  GroundingKind,
  GroundedArgument,
  EnquiryAnswer,
  UtteranceRecord,
  PendingRequest,
  DiscourseMemory,
  RunningRequest,
  DialogueState,
  DialogueMessageKey,
  GridDirection,
  ConfidenceBand,
} from './dialogue/index.ts';
export {
  step as dialogueStep,
  initialDialogueState,
  expectsAnswer as dialogueExpectsAnswer,
  checkDialogueConfig,
  DEFAULT_DIALOGUE_CONFIG,
  DIALOGUE_MESSAGES,
  DIALOGUE_LEXICON,
  gridFromCells,
  describeRequest,
  taskTitle,
  confidenceBand,
  requestArguments,
  requestIntent,
  EMPTY_MEMORY,
  modelSpeech,
} from './dialogue/index.ts';
export type { Token, AnnotatedSurface, EntityMatch, EntityMatcherInput, EntityReading } from './text/index.ts';
export type { ReferenceSpan } from './text/index.ts';
export type { SelfRepair, TextRange } from './text/index.ts';
export {
  tokenize,
  foldWord,
  foldedWords,
  hasDigit,
  normalizeWord,
  baseLanguage,
  stem,
  allowedEdits,
  typoDistance,
  EntityMatcher,
  referenceSpans,
  referenceWords,
  selfRepairs,
  withoutReparanda,
  questionTag,
  withoutQuestionTag,
  heardText,
} from './text/index.ts';
export type { Nameable } from './kb/names.ts';
export { displayName, namesIn, allNames, commonSynonyms } from './kb/names.ts';
export type { Vocabulary, TaskWords } from './kb/vocabulary.ts';
export {
  EMPTY_VOCABULARY,
  valueWords,
  valueSurfaces,
  spokenValue,
  spokenLabelOf,
  taskPhrases,
  taskNodeText,
} from './kb/vocabulary.ts';
export type { VocabularyFile } from './model/schemas.ts';
export { vocabularyFileSchema } from './model/schemas.ts';
export { followTaskRenames, type FollowedRenames, type TaskRename } from './kb/taskWordRenames.ts';
