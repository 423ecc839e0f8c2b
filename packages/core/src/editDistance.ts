// The edit distance lives with the other text primitives (text/editDistance.ts); this path stays
// for the model loader's "did you mean …?" and other existing importers.
export { editDistance } from './text/editDistance.ts';
