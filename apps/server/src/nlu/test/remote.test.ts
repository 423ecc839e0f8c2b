import { describe, expect, it } from 'vitest';
import { fromMix, fromRasa } from '../remote.ts';

describe('results of remote NLU engines as ours', () => {
  it("maps Rasa's /model/parse answer (documented sample)", () => {
    const parse = fromRasa(
      {
        text: 'zwei Milchkaffee bitte',
        intent: { name: 'order_coffee', confidence: 0.97 },
        entities: [{ entity: 'coffee_type', start: 5, end: 16, value: 'cafe_au_lait', confidence_entity: 0.99 }],
        intent_ranking: [
          { name: 'order_coffee', confidence: 0.97 },
          { name: 'goodbye', confidence: 0.03 },
        ],
      },
      'de',
    );
    expect(parse).toEqual({
      text: 'zwei Milchkaffee bitte',
      lang: 'de',
      intent: { name: 'order_coffee', confidence: 0.97 },
      ranking: [
        { name: 'order_coffee', confidence: 0.97 },
        { name: 'goodbye', confidence: 0.03 },
      ],
      entities: [
        { entity: 'coffee_type', value: 'cafe_au_lait', start: 5, end: 16, text: 'Milchkaffee', confidence: 0.99 },
      ],
    });
    expect(fromRasa({ text: 'hm', intent: { name: 'nlu_fallback', confidence: 0.4 } }, 'en').intent).toBeNull();
  });

  it("maps Mix's InterpretResult (documented sample)", () => {
    const parse = fromMix(
      {
        literal: "i'd like an americano",
        interpretations: [
          {
            singleIntentInterpretation: {
              intent: 'ORDER_COFFEE',
              confidence: 1.0,
              entities: {
                COFFEE_TYPE: {
                  entities: [
                    {
                      textRange: { startIndex: 12, endIndex: 21 },
                      confidence: 0.9480499,
                      stringValue: 'americano',
                      literal: 'americano',
                    },
                  ],
                },
              },
            },
          },
        ],
      },
      'en',
    );
    expect(parse.intent).toEqual({ name: 'ORDER_COFFEE', confidence: 1 });
    expect(parse.entities).toEqual([
      { entity: 'COFFEE_TYPE', value: 'americano', start: 12, end: 21, text: 'americano', confidence: 0.9480499 },
    ]);
  });
});
