// Text primitives shared by the embedded NLU engine (apps/server) and the dialogue (core): one
// tokenizer, one stemmer, one bounded edit distance with one typo tolerance, one phrase matcher.
export type { Token } from './tokens.ts';
export { foldWord, foldedWords, hasDigit, normalizeWord, tokenize } from './tokens.ts';
export { baseLanguage, stem } from './stem.ts';
export { NUMBER_WORDS, numberWordValue } from './numberWords.ts';
export { allowedEdits, editDistance, typoDistance } from './editDistance.ts';
export type { AnnotatedSurface, EntityMatch, EntityMatcherInput, EntityReading } from './phraseMatcher.ts';
export { EntityMatcher } from './phraseMatcher.ts';
export type { ReferenceSpan } from './references.ts';
export { hasRelativeReference, referenceSpans, referenceWords } from './references.ts';
export type { SelfRepair, TextRange } from './selfRepair.ts';
export { selfRepairs, withoutReparanda } from './selfRepair.ts';
export { questionTag, withoutQuestionTag } from './questionTags.ts';
export { heardText } from './heard.ts';
