// The general mechanisms issue 12's paraphrases called for, each on sentences of its own (none of the
// held-out sets): anaphoric pronouns, German -ung nominalisations, German verbal idioms from
// OpenThesaurus, English particle verbs.
import { describe, expect, it } from 'vitest';
import { tokenize, type TrainingCorpus } from '@skillflow/core';
import { EmbeddedNluEngine } from '../embedded/index.ts';
import { FeatureSpace, nominalizedVerb, shapeKey, toShape, type SpanLike } from '../embedded/features.ts';
import { withReferences } from '../embedded/languageModel.ts';
import { bundledLexicon, lexiconKey } from '../lexicon/lexicon.ts';

/** The span of `name` in `text`, as the entity matcher would find it. */
function named(text: string, name: string, entity = 'object'): SpanLike {
  const start = text.indexOf(name);
  return { entity, start, end: start + name.length };
}

function references(text: string, name: string, lang: string): SpanLike[] {
  return withReferences(text, tokenize(text), [named(text, name)], lang, 'object').slice(1);
}

describe('a pronoun after a named object', () => {
  it('points back to that object when it stands in a later clause', () => {
    expect(references('the case is finished, so pack it', 'case', 'en')).toEqual([
      expect.objectContaining({ anaphoric: true }),
    ]);
    expect(references('nimm das Armband und schick es weg', 'Armband', 'de')).toEqual([
      expect.objectContaining({ anaphoric: true }),
    ]);
  });

  it('is an object of its own in the same clause, or when it is a noun phrase', () => {
    expect(references('press the lid onto it', 'lid', 'en')[0]!.anaphoric).toBeUndefined();
    expect(references('the lid is ready, put it on my workpiece', 'lid', 'en').map((r) => r.anaphoric)).toEqual([
      true,
      undefined,
    ]);
  });

  it('fills the object slot but does not make the sentence one about two objects', () => {
    const text = 'the case is finished, so pack it';
    const spans = withReferences(text, tokenize(text), [named(text, 'case')], 'en', 'object');
    const shape = toShape(tokenize(text), spans, 'en');
    expect(shape.filter((t) => t.placeholder)).toHaveLength(2);
    const space = FeatureSpace.build([shape]);
    const features = space.describe(shape, space.vectorize(shape));
    expect(features).toContain('w:__object__');
    expect(features).not.toContain('w:~__object__x2');
    const apart = toShape(
      tokenize('press the lid onto it'),
      [...references('press the lid onto it', 'lid', 'en'), named('press the lid onto it', 'lid')],
      'en',
    );
    const spaceApart = FeatureSpace.build([apart]);
    expect(spaceApart.describe(apart, spaceApart.vectorize(apart))).toContain('w:~__object__x2');
  });
});

describe('a reference by what happened to the object', () => {
  it('is the object slot of the request, and its verb is no word of the request', () => {
    const shapeOf = (text: string, lang: string) =>
      shapeKey(toShape(tokenize(text), withReferences(text, tokenize(text), [], lang, 'object'), lang));
    expect(shapeOf('bring me the one you just weighed', 'en')).toBe('bring me __object__');
    expect(shapeOf('wieg das Ding, das du eben geholt hast, bitte', 'de')).toBe('wieg __object__ bitte');
  });
});

describe('German nouns in -ung', () => {
  it('stand for the stem of their verb', () => {
    expect(nominalizedVerb('Prüfung')).toBe(lexiconKey('prüfen', 'de'));
    expect(nominalizedVerb('Lieferung')).toBe(lexiconKey('liefern', 'de'));
    expect(nominalizedVerb('Verpackung')).toBe(lexiconKey('verpacken', 'de'));
    expect(nominalizedVerb('Kontrolle')).toBeUndefined();
    expect(nominalizedVerb('Sendung'.slice(0, 4))).toBeUndefined();
  });

  it('are corrected to the corpus word of their verb, also as the head of a compound', () => {
    const shapes = ['verpacke das Paket', 'wiege das Paket'].map((t) => toShape(tokenize(t), [], 'de'));
    const space = FeatureSpace.build(shapes);
    expect(space.correct('verpackung')).toBe('verpacke');
    expect(space.correct('geschenkverpackung')).toBe('verpacke');
    expect(space.correct('zeitung')).toBeUndefined();
  });

  it('lead a request to the task of their verb', async () => {
    const corpus: TrainingCorpus = {
      lang: 'de',
      intents: [
        {
          name: 'pack',
          examples: ['verpacke das Paket', 'bitte verpacken', 'kannst du das verpacken'].map((text) => ({
            text,
            entities: [],
          })),
        },
        {
          name: 'weigh',
          examples: ['wiege das Paket', 'bitte wiegen', 'kannst du das wiegen'].map((text) => ({ text, entities: [] })),
        },
      ],
      entities: [],
    };
    const engine = new EmbeddedNluEngine({ outOfScope: false });
    await engine.train([corpus]);
    expect(engine.parse('eine Verpackung bitte', 'de').intent?.name).toBe('pack');
    expect(engine.parse('eine Geschenkverpackung bitte', 'de').intent?.name).toBe('pack');
  });
});

describe('a German compound whose head the corpus does not know', () => {
  it('is corrected to the corpus word its modifier begins with', () => {
    const shapes = ['verpacke das Paket', 'wiege das Paket', 'bring das Paket'].map((t) =>
      toShape(tokenize(t), [], 'de'),
    );
    const space = FeatureSpace.build(shapes);
    expect(space.correct('wiegejob')).toBe('wiege');
    expect(space.correct('verpackauftrag')).toBe('verpacke');
    // A known head still wins, and a compound of unknown parts stays unknown.
    expect(space.correct('stapelpaket')).toBe('paket');
    expect(space.correct('kaffeetasse')).toBeUndefined();
  });

  it('leads a request to the task of the modifier', async () => {
    const corpus: TrainingCorpus = {
      lang: 'de',
      intents: [
        { name: 'pack', examples: ['verpacke das Paket', 'bitte verpacken'].map((text) => ({ text, entities: [] })) },
        { name: 'weigh', examples: ['wiege das Paket', 'bitte wiegen'].map((text) => ({ text, entities: [] })) },
      ],
      entities: [],
    };
    const engine = new EmbeddedNluEngine({ outOfScope: false });
    await engine.train([corpus]);
    expect(engine.parse('ein Wiegeauftrag bitte', 'de').intent?.name).toBe('weigh');
    expect(engine.parse('ein Verpackjob bitte', 'de').intent?.name).toBe('pack');
  });
});

describe('German verbal idioms (OpenThesaurus)', () => {
  const de = bundledLexicon('de')!;
  const shareASense = (a: string, b: string) =>
    de.senses(lexiconKey(a, 'de')).some((s) => de.senses(lexiconKey(b, 'de')).includes(s));

  it('are stored by their fixed part, without the verb, in the synonym set of the verbs they mean', () => {
    expect(shareASense('unter die Lupe', 'untersuchen')).toBe(true);
    expect(shareASense('auf Herz und Nieren', 'prüfen')).toBe(true);
    expect(de.senses(lexiconKey('unter die Lupe nehmen', 'de'))).toEqual([]);
  });

  it('give their concepts to a request whose verb moved to the front', () => {
    const text = 'nimm den Deckel bitte mal unter die Lupe';
    const shape = toShape(tokenize(text), [named(text, 'Deckel')], 'de', de);
    const phrase = shape.find((t) => t.folded === 'unter')!.concepts!.filter((c) => c.phrase);
    const untersuchen = de.senses(lexiconKey('untersuchen', 'de'));
    expect(phrase.some((c) => untersuchen.includes(c.id))).toBe(true);
  });
});

describe('an English particle right after the verb', () => {
  const features = (text: string, name: string) => {
    const shape = toShape(tokenize(text), [named(text, name)], 'en');
    const space = FeatureSpace.build([shape]);
    return space.describe(shape, space.vectorize(shape));
  };

  it('is part of the verb, not a word of its own', () => {
    const f = features('hand over the lid', 'lid');
    expect(f).toContain('w:~v:hand over');
    expect(f).toContain('w:~v:hand');
    expect(f).not.toContain('w:over');
  });

  it('elsewhere is a word as before', () => {
    const f = features('bring the lid over here', 'lid');
    expect(f).toContain('w:over');
    expect(f.some((x) => x.startsWith('w:~v:bring '))).toBe(false);
  });
});
