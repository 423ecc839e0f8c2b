/** One finding of a validator. An empty list of problems means the file is valid. */
export interface ValidationProblem {
  /**
   * `yaml`/`xml`: the text does not parse; `schema`: Rasa's pykwalify schema rejects it; `reader`: Rasa
   * would warn about or skip part of it while reading; `structure`: a TRSX structure rule is broken.
   */
  readonly source: 'yaml' | 'xml' | 'schema' | 'reader' | 'structure';
  /** Where: a pykwalify path (`/nlu/3/intent`) or an element path (`/project/samples/sample[4]`). */
  readonly path: string;
  readonly message: string;
}
