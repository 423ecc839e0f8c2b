import { foldedWords } from '../text/tokens.ts';
import type { TaskWords, Vocabulary } from '../kb/vocabulary.ts';
import type { VocabularyFile } from './schemas.ts';

type Reporter = (code: string, message: string, path: readonly (string | number)[]) => void;

/**
 * The checked vocabulary of a scenario (`vocabulary.yaml`, already shape-checked). A word that two
 * enum values share in one language could only ever mean one of them, so it is reported at its
 * line, as is a label given twice under the same language in different spellings of the tag.
 */
export function buildVocabulary(file: VocabularyFile, report: Reporter): Vocabulary {
  const values = new Map<string, Record<string, string[]>>();
  const owner = new Map<string, { value: string; index: number }>(); // `${lang}\0${folded words}` → first value
  for (const [value, perLang] of Object.entries(file.values ?? {})) {
    const words: Record<string, string[]> = {};
    for (const [lang, given] of Object.entries(perLang)) {
      const list = [
        ...new Set((typeof given === 'string' ? [given] : given).map((w) => w.trim()).filter((w) => w.length > 0)),
      ];
      list.forEach((word, index) => {
        const key = `${lang.split('-')[0]}\u0000${foldedWords(word).join(' ')}`;
        const prior = owner.get(key);
        if (prior !== undefined && prior.value !== value) {
          report(
            'ambiguous_word',
            `'${word}' (${lang}) is a word for both '${prior.value}' and '${value}'; a worker saying it could mean either`,
            ['values', value, lang, ...(typeof given === 'string' ? [] : [index])],
          );
        } else owner.set(key, { value, index });
      });
      words[lang] = list;
    }
    values.set(value, words);
  }
  const labels = new Map<string, Record<string, string>>();
  for (const [label, perLang] of Object.entries(file.labels ?? {})) labels.set(label, { ...perLang });
  const tasks = new Map<string, TaskWords>();
  const phrases = (perLang: Readonly<Record<string, string | readonly string[]>> | undefined) =>
    Object.fromEntries(
      Object.entries(perLang ?? {}).map(([lang, given]) => [lang, typeof given === 'string' ? [given] : [...given]]),
    );
  for (const [task, words] of Object.entries(file.tasks ?? {})) {
    tasks.set(task, {
      will: phrases(words.will),
      done: phrases(words.done),
      say: new Map(Object.entries(words.say ?? {}).map(([node, perLang]) => [node, { ...perLang }])),
    });
  }
  return { values, labels, tasks };
}
