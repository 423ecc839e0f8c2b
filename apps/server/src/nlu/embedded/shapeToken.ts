// A token of a sentence's shape (features.ts): a word, or the placeholder of an entity occurrence.
// Its own module so that the shape's rewriters (requestFrames.ts) and the featuriser share it.

export interface ShapeToken {
  /** Folded word, or the placeholder name for an entity occurrence. */
  readonly folded: string;
  /** NFKC lower-case word (equals `folded` for placeholders). */
  readonly norm: string;
  readonly placeholder: boolean;
  /** Snowball stem of `folded` (equals `folded` for placeholders and unstemmed words). */
  readonly stem: string;
  /** Stemmed as German: separable and prefixed verbs give extra features. */
  readonly german?: boolean;
  /** Lexicon synsets of the word (or of a term it starts, or of its separable verb) with their hypernym level. */
  readonly concepts?: readonly Concept[];
  /** The word itself is in the lexicon: a real word, spelt right, so never "corrected" into another. */
  readonly lexical?: boolean;
  /** A placeholder for a pronoun that points back to an object the sentence named before (see languageModel.ts). */
  readonly anaphoric?: boolean;
  /** A placeholder for a reference word ("it", "this housing"), not for a name the knowledge base knows. */
  readonly reference?: boolean;
  /** The first token after a clause pause (, ; :), where the text was given. */
  readonly clauseStart?: boolean;
}

export interface Concept {
  readonly id: number;
  /** 0: a sense of the word; 1, 2: a hypernym that many levels up. */
  readonly level: number;
  /** Of a term of several words or of a joined separable verb, not of the word alone. */
  readonly phrase?: boolean;
}
