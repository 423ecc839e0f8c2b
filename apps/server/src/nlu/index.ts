export type { NluEngine } from './engine.ts';
export { EmbeddedNluEngine, type EmbeddedNluOptions, type FeatureContribution } from './embedded/index.ts';
export { NearestNeighbourEngine } from './baseline.ts';
export {
  evaluateEngine,
  type EntityScores,
  type EvaluateOptions,
  type EvaluationError,
  type EvaluationReport,
  type HeldOutExample,
} from './evaluate.ts';
export { expectedCalibrationError, percentile, type ConfidenceOutcome } from './metrics.ts';
