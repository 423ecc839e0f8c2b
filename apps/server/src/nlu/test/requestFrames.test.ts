// A request wrapped in a wish, plea or causative frame is read as the request it states
// (embedded/requestFrames.ts), on sentences of a parcel room of their own (none of the held-out sets).
import { describe, expect, it } from 'vitest';
import { stem, tokenize, type TrainingCorpus } from '@skillflow/core';
import { EmbeddedNluEngine } from '../embedded/index.ts';
import { FeatureSpace, shapeKey, toShape, type SpanLike } from '../embedded/features.ts';
import { englishBaseOf, germanInfinitiveOf } from '../embedded/requestFrames.ts';
import { bundledLexicon } from '../lexicon/lexicon.ts';

function stated(text: string, name: string, lang: string): string {
  const start = text.indexOf(name);
  const spans: SpanLike[] = start < 0 ? [] : [{ entity: 'object', start, end: start + name.length }];
  return shapeKey(toShape(tokenize(text), spans, lang, bundledLexicon(lang), true, text));
}

describe('the verb of a frame complement', () => {
  it('is the base form of an English past participle, as the stemmer and the lexicon know it', () => {
    const lexicon = bundledLexicon('en');
    const bases = ['weighed', 'stapled', 'wrapped', 'carried', 'sent', 'labelled'].map(
      (w) => englishBaseOf(w, lexicon)!,
    );
    expect(bases.map((b) => stem(b, 'en'))).toEqual(
      ['weigh', 'staple', 'wrap', 'carry', 'send', 'label'].map((b) => stem(b, 'en')),
    );
    expect(englishBaseOf('red', lexicon)).toBeUndefined();
  });

  it('is the infinitive of a German participle, zu-infinitive or verb at the end of a clause', () => {
    expect(
      ['gewogen', 'verpackt', 'abgeholt', 'zugeklebt', 'aufzuheben', 'etikettiert', 'wiegst'].map(germanInfinitiveOf),
    ).toEqual(['wogen', 'verpacken', 'abholen', 'zukleben', 'aufheben', 'etikettieren', 'wiegen']);
  });
});

describe('a request in a frame', () => {
  it('is read as the request it states, the verb first', () => {
    expect(stated("I'd like the parcel to be weighed first", 'parcel', 'en')).toBe('weigh the __object__ first');
    expect(stated('could I ask you to label the parcel', 'parcel', 'en')).toBe('label the __object__');
    expect(stated('please have the parcel wrapped', 'parcel', 'en')).toBe('wrap the __object__');
    expect(stated('ich hätte gern, dass das Paket gewogen wird', 'Paket', 'de')).toBe('wogen das __object__');
    expect(stated('darf ich dich bitten, das Paket zu verpacken', 'Paket', 'de')).toBe('verpacken das __object__');
    // The addressee before the pause is no part of the request; a recipient passive states one too.
    expect(stated('Tom, bitte den Kollegen, das Paket zu verpacken', 'Paket', 'de')).toBe('verpacken das __object__');
    expect(stated('er will das Paket geschickt bekommen', 'Paket', 'de')).toBe('schicken das __object__');
  });

  it('leaves plain wishes and goals alone', () => {
    expect(stated("I'd like the parcel", 'parcel', 'en')).toBe('i d like the __object__');
    expect(stated('I need the parcel to my desk', 'parcel', 'en')).toBe('i need the __object__ to my desk');
    expect(stated('ich hätte gern das Paket', 'Paket', 'de')).toBe('ich haette gern das __object__');
    expect(stated('bitte das Paket verpacken', 'Paket', 'de')).toBe('bitte das __object__ verpacken');
  });

  it('leads the request to the task of the stated verb, not to the one of the wish', async () => {
    // "the parcel" is a name of the corpus's one object, as a task's object parameter would be.
    const examples = (texts: string[]) =>
      texts.map((text) => {
        const start = text.indexOf('parcel');
        return { text, entities: [{ entity: 'object', value: 'parcel', start, end: start + 'parcel'.length }] };
      });
    const corpus: TrainingCorpus = {
      lang: 'en',
      intents: [
        {
          name: 'fetch',
          examples: examples(["I'd like the parcel", 'I want the parcel', 'fetch the parcel', 'bring the parcel']),
        },
        {
          name: 'weigh',
          examples: examples(['weigh the parcel', 'please weigh the parcel', 'can you weigh the parcel']),
        },
      ],
      entities: [{ name: 'object', values: [{ value: 'parcel', synonyms: [] }] }],
    };
    const engine = new EmbeddedNluEngine({ outOfScope: false });
    await engine.train([corpus]);
    expect(engine.parse("I'd like the parcel", 'en').intent?.name).toBe('fetch');
    expect(engine.parse("I'd like the parcel to be weighed", 'en').intent?.name).toBe('weigh');
    expect(engine.parse('I want the parcel weighed', 'en').intent?.name).toBe('weigh');
  });
});

describe('a German separable particle at the end', () => {
  it('joins the verb of its own clause, not the first word of the sentence', () => {
    const text = 'ich denke, das Paket ist fertig, pack es bitte ein';
    const shape = toShape(tokenize(text), [], 'de', null, true, text);
    const space = FeatureSpace.build([shape]);
    const features = space.describe(shape, space.vectorize(shape));
    expect(features).toContain('w:~v:einpack');
    expect(features).not.toContain('w:~v:eindenk');
  });

  it('joins the infinitive of a strong verb whose imperative changes its vowel', () => {
    const text = 'das Paket wackelt, sieh bitte nach';
    const shape = toShape(tokenize(text), [], 'de', null, true, text);
    const space = FeatureSpace.build([shape]);
    expect(space.describe(shape, space.vectorize(shape))).toContain(`w:~v:${stem('nachsehen', 'de')}`);
  });
});
