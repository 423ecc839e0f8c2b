import yaml from 'js-yaml';
import type { NluParse, ParsedEntity, TrainingCorpus } from '@skillflow/core';
import { exportRasa } from '@skillflow/nlu-export';
import type { NluEngine } from './engine.ts';

/** Rasa's `/model/parse` answer (NoEmulator format), the parts we read. */
export interface RasaParseResult {
  readonly text: string;
  readonly intent?: { readonly name: string; readonly confidence: number } | null;
  readonly intent_ranking?: readonly { readonly name: string; readonly confidence: number }[];
  readonly entities?: readonly {
    readonly entity: string;
    readonly start: number;
    readonly end: number;
    readonly value: unknown;
    readonly confidence_entity?: number | null;
  }[];
}

/** Rasa's result as ours: `end` is exclusive in both; a missing entity confidence counts as 1. */
export function fromRasa(result: RasaParseResult, lang: string): NluParse {
  const ranking = (result.intent_ranking ?? (result.intent ? [result.intent] : []))
    .filter((r) => r.name !== 'nlu_fallback')
    .map((r) => ({ name: r.name, confidence: r.confidence }));
  const top =
    result.intent && result.intent.name !== 'nlu_fallback'
      ? { name: result.intent.name, confidence: result.intent.confidence }
      : null;
  const entities: ParsedEntity[] = (result.entities ?? []).map((e) => ({
    entity: e.entity,
    value: typeof e.value === 'string' ? e.value : JSON.stringify(e.value),
    start: e.start,
    end: e.end,
    text: result.text.slice(e.start, e.end),
    confidence: e.confidence_entity ?? 1,
  }));
  return { text: result.text, lang, intent: top, ranking, entities };
}

/**
 * A running Rasa server (`rasa run --enable-api`), one per language: parses over `/model/parse`;
 * `train` sends the Rasa export of the corpus to `/model/train` and loads the model it returns
 * (`PUT /model`). Rasa keeps one language per project, hence one URL per language.
 */
export class RasaHttpEngine implements NluEngine {
  readonly kind = 'rasa-http';
  constructor(
    private readonly urls: Readonly<Record<string, string>>,
    private readonly token?: string,
  ) {}

  async train(corpora: readonly TrainingCorpus[]): Promise<void> {
    for (const corpus of corpora) {
      const url = this.urls[corpus.lang];
      if (!url) continue;
      const files = exportRasa(corpus).files;
      const pick = (suffix: string) => Object.entries(files).find(([p]) => p.endsWith(suffix))?.[1] ?? '';
      const data = {
        ...(yaml.load(pick('config.yml')) as object),
        ...(yaml.load(pick('domain.yml')) as object),
        ...(yaml.load(pick('nlu.yml')) as object),
      };
      const trained = await fetch(`${url}/model/train${this.#query()}`, {
        method: 'POST',
        headers: { 'content-type': 'application/yaml' },
        body: yaml.dump(data),
      });
      if (!trained.ok) throw new Error(`Rasa ${url} could not train: ${trained.status} ${await trained.text()}`);
      const model = trained.headers.get('filename');
      if (model) {
        const loaded = await fetch(`${url}/model${this.#query()}`, {
          method: 'PUT',
          headers: { 'content-type': 'application/json' },
          body: JSON.stringify({ model_file: `models/${model}` }),
        });
        if (!loaded.ok) throw new Error(`Rasa ${url} could not load ${model}: ${loaded.status}`);
      }
    }
  }

  async parse(text: string, lang: string): Promise<NluParse> {
    const url = this.urls[lang] ?? this.urls[lang.slice(0, 2)];
    if (!url) return { text, lang, intent: null, ranking: [], entities: [] };
    const res = await fetch(`${url}/model/parse${this.#query()}`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ text }),
    });
    if (!res.ok) throw new Error(`Rasa ${url} answered ${res.status}`);
    return fromRasa((await res.json()) as RasaParseResult, lang);
  }

  #query(): string {
    return this.token ? `?token=${encodeURIComponent(this.token)}` : '';
  }
}

/** Mix NLUaaS `InterpretResult` JSON (lowerCamel proto3 names), the parts we read. */
export interface MixInterpretResult {
  readonly literal: string;
  readonly interpretations?: readonly {
    readonly singleIntentInterpretation?: {
      readonly intent: string;
      readonly confidence: number;
      readonly entities?: Readonly<
        Record<
          string,
          {
            readonly entities?: readonly {
              readonly textRange?: { readonly startIndex: number; readonly endIndex: number };
              readonly confidence?: number;
              readonly stringValue?: string;
              readonly literal?: string;
            }[];
          }
        >
      >;
    };
  }[];
}

/**
 * Mix's interpretation as ours. Mix names intents and entities in capitals when the project does;
 * our exporter writes them as the corpus has them, so names map through unchanged. Entities come
 * as a map keyed by entity name; an empty `stringValue` (freeform) falls back to the literal.
 */
export function fromMix(result: MixInterpretResult, lang: string): NluParse {
  const interpretations = (result.interpretations ?? []).flatMap((i) =>
    i.singleIntentInterpretation ? [i.singleIntentInterpretation] : [],
  );
  const ranking = interpretations
    .filter((i) => i.intent !== 'NO_MATCH')
    .map((i) => ({ name: i.intent, confidence: i.confidence }));
  const best = interpretations[0];
  const entities: ParsedEntity[] = [];
  for (const [name, list] of Object.entries(best?.entities ?? {})) {
    for (const e of list.entities ?? []) {
      const start = e.textRange?.startIndex ?? 0;
      const end = e.textRange?.endIndex ?? start;
      entities.push({
        entity: name,
        value: e.stringValue || e.literal || result.literal.slice(start, end),
        start,
        end,
        text: result.literal.slice(start, end),
        confidence: e.confidence ?? 1,
      });
    }
  }
  return { text: result.literal, lang, intent: ranking[0] ?? null, ranking, entities };
}

/**
 * Cerence Mix at run time. Its NLUaaS API is gRPC (`nuance.nlu.v1.Runtime/Interpret`, OAuth2
 * client credentials); this adapter takes the transport as a function so a deployment plugs in
 * its gRPC client with its credentials and model URN per language. Training happens in Mix
 * itself from our TRSX export, so `train` does nothing here. Untestable on this machine (no
 * Mix account); the result mapping is tested with the documented sample.
 */
export class MixEngine implements NluEngine {
  readonly kind = 'cerence-mix';
  constructor(private readonly interpret: (text: string, lang: string) => Promise<MixInterpretResult>) {}
  train(): void {}
  async parse(text: string, lang: string): Promise<NluParse> {
    return fromMix(await this.interpret(text, lang), lang);
  }
}
