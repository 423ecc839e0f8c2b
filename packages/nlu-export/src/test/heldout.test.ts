import { describe, expect, it } from 'vitest';
import { buildCorpora, normalizeText, parseHeldOut } from '../index.ts';
import { loadMrk40, readRepoFile } from './helpers.ts';

describe('models/mrk40/nlu/heldout.yaml', () => {
  const { utterances, problems } = parseHeldOut(readRepoFile('models/mrk40/nlu/heldout.yaml'));
  const { kb, library } = loadMrk40();
  const corpora = new Map(buildCorpora(kb, library).map((c) => [c.lang, c]));

  it('parses, with exact spans', () => {
    expect(problems).toEqual([]);
    for (const u of utterances) for (const e of u.entities) expect(e.end).toBeGreaterThan(e.start);
  });

  it('has at least 100 English and 50 German utterances, some out of scope', () => {
    const en = utterances.filter((u) => u.lang === 'en');
    const de = utterances.filter((u) => u.lang === 'de');
    expect(en.filter((u) => u.intent !== null).length).toBeGreaterThanOrEqual(100);
    expect(de.filter((u) => u.intent !== null).length).toBeGreaterThanOrEqual(50);
    expect(en.filter((u) => u.intent === null).length).toBeGreaterThanOrEqual(3);
    expect(de.filter((u) => u.intent === null).length).toBeGreaterThanOrEqual(3);
    // Every callable task is covered in both languages.
    for (const lang of ['en', 'de']) {
      expect(new Set(utterances.filter((u) => u.lang === lang && u.intent).map((u) => u.intent))).toEqual(
        new Set(corpora.get(lang)!.intents.map((i) => i.name)),
      );
    }
  });

  it('names only intents, entities and values of the corpus, each allowed for its intent', () => {
    for (const u of utterances) {
      const corpus = corpora.get(u.lang);
      expect(corpus, u.lang).toBeDefined();
      if (u.intent === null) {
        expect(u.entities).toEqual([]);
        continue;
      }
      const intent = corpus!.intents.find((i) => i.name === u.intent);
      expect(intent, `${u.text}: intent ${u.intent}`).toBeDefined();
      const allowed = new Set(intent!.examples.flatMap((e) => e.entities.map((s) => `${s.entity}\u0000${s.value}`)));
      for (const e of u.entities) {
        const entity = corpus!.entities.find((x) => x.name === e.entity);
        expect(entity, `${u.text}: entity ${e.entity}`).toBeDefined();
        expect(
          entity!.values.some((v) => v.value === e.value),
          `${u.text}: value ${e.value}`,
        ).toBe(true);
        expect(allowed.has(`${e.entity}\u0000${e.value}`), `${u.text}: ${e.value} is a value ${u.intent} takes`).toBe(
          true,
        );
      }
    }
  });

  it('is held out: no text equals a generated training example', () => {
    const key = (s: string) => normalizeText(s).toLocaleLowerCase();
    const training = new Set(
      [...corpora.values()].flatMap((c) => c.intents.flatMap((i) => i.examples.map((e) => key(e.text)))),
    );
    const leaked = utterances.filter((u) => training.has(key(u.text))).map((u) => u.text);
    expect(leaked).toEqual([]);
    // And no utterance is in the file twice.
    expect(new Set(utterances.map((u) => `${u.lang}\u0000${key(u.text)}`)).size).toBe(utterances.length);
  });
});
