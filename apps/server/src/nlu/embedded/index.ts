export { EmbeddedNluEngine, type EmbeddedNluOptions, type FeatureContribution } from './engine.ts';
