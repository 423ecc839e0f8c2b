// Public surface of @skillflow/nlu-export: training corpus generation from the task models and the
// knowledge base (thesis §5.1.2), the Rasa 3.x and Cerence/Nuance Mix (TRSX) exporters (§5.1.3,
// §5.1.4), validators for both formats, and the held-out file reader. Pure: functions take models
// and return strings/objects; writing files is the CLI's job. Named exports only.

export type {
  CorpusOptions,
  CorpusReport,
  CorpusStats,
  CorpusWarning,
  EntityKind,
  IntentTemplates,
  SentenceSegment,
  SentenceTemplate,
} from './corpus.ts';
export {
  buildCorpus,
  buildCorpora,
  buildCorpusReport,
  buildCorpusReports,
  callableTasks,
  corpusLanguages,
  entityNames,
  entityKindOfParameter,
  inferEntityKind,
  parseSentence,
} from './corpus.ts';

export type { OverlapWarning } from './overlap.ts';
export { checkIntentOverlap, examplePattern } from './overlap.ts';

export type { RasaExport, RasaExportOptions, RasaExportWarning } from './rasa.ts';
export { exportRasa, renderRasaExample, defaultRasaPipeline } from './rasa.ts';
export type { RasaEntity, RasaExample, RasaNluData } from './rasaReader.ts';
export { readRasaNlu, parseRasaExample, RASA_ENTITY_REGEX } from './rasaReader.ts';
export {
  validateRasaNlu,
  validateRasaDomain,
  validateRasaConfig,
  RASA_TRAINING_DATA_FORMAT_VERSION,
} from './validateRasa.ts';
export type { CompiledSchema, SchemaProblem } from './pykwalify.ts';
export { compilePykwalifySchema, validatePykwalify } from './pykwalify.ts';
export { NLU_SCHEMA_YAML, RESPONSES_SCHEMA_YAML, DOMAIN_SCHEMA_YAML, MODEL_CONFIG_SCHEMA_YAML } from './rasaSchemas.ts';

export type { TrsxExportOptions, TrsxNames } from './trsx.ts';
export {
  exportTrsx,
  trsxNames,
  trsxSamples,
  trsxSegments,
  mixLocale,
  mixName,
  TRSX_NAMESPACE,
  TRSX_ONTOLOGY_BASE,
  MIX_CARDINAL_NUMBER,
} from './trsx.ts';
export type { TrsxAnnotation, TrsxDocument, TrsxSample } from './trsxRead.ts';
export { parseTrsx, validateTrsx, isPredefinedConcept } from './trsxRead.ts';

export type { ValidationProblem } from './problems.ts';

export type { HeldOutUtterance } from './heldout.ts';
export { parseHeldOut } from './heldout.ts';

export type { Token } from './text.ts';
export {
  normalizeText,
  codePointOffset,
  utf16Offset,
  rasaWhitespaceTokens,
  rasaTokenAligned,
  germanDeclensions,
} from './text.ts';

export type { HeldOutRequest, HeldOutRequestSet } from './paraphrases.ts';
export { parseHeldOutRequests, trainingSentencesMatching } from './paraphrases.ts';
