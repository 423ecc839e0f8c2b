import { useEffect, useRef, useState } from 'react';
import { useT } from '../i18n/useT.ts';
import type { NluParse } from '../api/dialogue.ts';
import { useVoice, type TranscriptItem } from './voiceStore.ts';
import { keyed } from '../shell/keyed.ts';

/** The live transcript (Fig. 93): what the worker said and what the system answered, newest last. */
export function Transcript({ example }: { readonly example: string }) {
  const t = useT();
  const items = useVoice((s) => s.items);
  const [details, setDetails] = useState(false);
  const list = useRef<HTMLDivElement>(null);
  // Only the list scrolls to its newest line: scrollIntoView would scroll the page too, and on a
  // portrait tablet the talk button would leave the screen with every reply.
  useEffect(() => {
    const el = list.current;
    if (el && items.length) el.scrollTop = el.scrollHeight;
  }, [items.length]);
  return (
    <section className="voice-card transcript" aria-label={t('voice.transcript')}>
      <header>
        <h2>{t('voice.transcript')}</h2>
        <button
          type="button"
          className="btn small"
          aria-pressed={details}
          onClick={() => setDetails(!details)}
          data-testid="voice.details"
        >
          {details ? t('voice.hideDetails') : t('voice.details')}
        </button>
      </header>
      <div className="transcript-list" ref={list} data-testid="voice.transcript" role="log" aria-live="polite">
        {items.length === 0 ? <p className="muted empty-line">{t('voice.transcript.empty', { example })}</p> : null}
        {items.map((item) => (
          <Line key={item.id} item={item} details={details} />
        ))}
      </div>
    </section>
  );
}

function Line({ item, details }: { readonly item: TranscriptItem; readonly details: boolean }) {
  const t = useT();
  return (
    <div className={`line ${item.from}`} data-testid={`voice.line.${item.from}`} data-key={item.key}>
      <span className="who">{item.from === 'worker' ? t('voice.you') : t('voice.system')}</span>
      <p lang={item.lang}>{item.text}</p>
      {details && item.parse ? <Analysis parse={item.parse} /> : null}
    </div>
  );
}

function Analysis({ parse }: { readonly parse: NluParse }) {
  const t = useT();
  const pct = (c: number) => `${Math.round(c * 100)} %`;
  return (
    <dl className="analysis" data-testid="voice.analysis">
      <dt>{t('voice.intent')}</dt>
      <dd data-testid="voice.analysis.intent">
        {parse.intent ? <code>{parse.intent.name}</code> : t('voice.noIntent')}
      </dd>
      <dt>{t('voice.confidence')}</dt>
      <dd data-testid="voice.analysis.confidence">
        {parse.intent ? pct(parse.intent.confidence) : '–'}
        {parse.ranking.length > 1 ? (
          <span className="muted">
            {' '}
            ·{' '}
            {parse.ranking
              .slice(1, 3)
              .map((r) => `${r.name} ${pct(r.confidence)}`)
              .join(', ')}
          </span>
        ) : null}
      </dd>
      <dt>{t('voice.entities')}</dt>
      <dd data-testid="voice.analysis.entities">
        {parse.entities.length === 0
          ? t('voice.noEntities')
          : keyed(parse.entities, (e) => `${e.entity}=${e.value}`).map(({ key, item: e }) => (
              <span className="entity" key={key} title={pct(e.confidence)}>
                <code>{e.entity}</code> {e.value}
              </span>
            ))}
      </dd>
    </dl>
  );
}
