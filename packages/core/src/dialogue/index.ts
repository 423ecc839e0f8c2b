// The dialogue manager (thesis §5.2): a pure state machine between the NLU engine and the task
// executor. Named exports only; packages/core/src/index.ts re-exports them.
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
  ConfidenceBand,
} from './types.ts';
export {
  step,
  initialDialogueState,
  expectsAnswer,
  checkDialogueConfig,
  confidenceBand,
  requestArguments,
  requestIntent,
  DEFAULT_DIALOGUE_CONFIG,
} from './manager.ts';
export { EMPTY_MEMORY } from './grounding.ts';
export { modelSpeech } from './modelText.ts';
export type { DialogueMessageKey, GridDirection } from './messages.ts';
export { DIALOGUE_MESSAGES, DIALOGUE_LEXICON } from './messages.ts';
export { gridFromCells } from './grounding.ts';
export { describeRequest, taskTitle } from './arguments.ts';
