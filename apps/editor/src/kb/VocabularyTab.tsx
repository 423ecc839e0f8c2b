import { useMemo, useState } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useT } from '../i18n/useT.ts';
import { LANGS } from '../i18n/messages.ts';
import { useScenario } from '../store/scenarioStore.ts';
import { useKbFiles, type KbData } from './kbFiles.ts';
import { ChipList, CommitInput } from './widgets.tsx';
import { TaskTextsSection } from './TaskTextsSection.tsx';

type Words = Readonly<Record<string, string | readonly string[]>>;
interface Vocabulary {
  readonly values?: Readonly<Record<string, Words>>;
  readonly labels?: Readonly<Record<string, Readonly<Record<string, string>>>>;
}

const asList = (w: string | readonly string[] | undefined): string[] =>
  w === undefined ? [] : typeof w === 'string' ? [w] : [...w];

/**
 * The scenario's words per language: what workers say for each enum value (the first word is the
 * one the dialogue speaks), how parameter labels are called in each language, and the tasks' own
 * texts (`TaskTextsSection`). Names and synonyms of instances and locations are edited on their
 * own tabs.
 */
export function VocabularyTab() {
  const t = useT();
  const file = useKbFiles((s) => s.files.vocabulary)!;
  const edit = useKbFiles((s) => s.edit);
  const library = useScenario((s) => s.library);
  const data = file.data as Vocabulary;
  const editable = file.status === 'ready';
  const [newValue, setNewValue] = useState('');
  const [newLabel, setNewLabel] = useState('');
  const values = data.values ?? {};
  const labels = data.labels ?? {};
  const setVocab = (patch: Partial<Vocabulary>) =>
    edit('vocabulary', (d: KbData) => {
      const next: Record<string, unknown> = { ...d, ...patch };
      for (const [k, v] of Object.entries(next))
        if (v && typeof v === 'object' && !Object.keys(v).length) delete next[k];
      return next;
    });
  const setWords = (value: string, lang: string, words: string[]) => {
    const entry: Record<string, string | string[]> = { ...(values[value] as Record<string, string | string[]>) };
    if (words.length) entry[lang] = words.length === 1 ? words[0]! : words;
    else delete entry[lang];
    setVocab({ values: { ...values, [value]: entry } });
  };
  const setLabel = (label: string, lang: string, text: string) => {
    const entry: Record<string, string> = { ...labels[label] };
    if (text.trim()) entry[lang] = text.trim();
    else delete entry[lang];
    setVocab({ labels: { ...labels, [label]: entry } });
  };
  // Labels the tasks use that have no word in some language yet: what a planner should add.
  const usedLabels = useMemo(
    () => [...new Set(library.flatMap((e) => e.parameters.map((p) => p.label)).filter(Boolean))].sort(),
    [library],
  );
  const missing = usedLabels.filter((l) => !labels[l] || LANGS.some((lang) => lang !== 'en' && !labels[l]![lang]));

  return (
    <div className="kb-vocab scroll" data-testid="kb.vocabulary">
      <section className="section">
        <header>
          <h2>{t('kb.vocab.values')}</h2>
          <p>{t('kb.vocab.valuesHelp')}</p>
        </header>
        <div className="table-wrap">
          <table className="grid kb-table" data-testid="kb.vocab.valuesTable">
            <thead>
              <tr>
                <th>{t('kb.vocab.value')}</th>
                {LANGS.map((l) => (
                  <th key={l}>{l.toUpperCase()}</th>
                ))}
                <th />
              </tr>
            </thead>
            <tbody>
              {Object.entries(values).map(([v, words]) => (
                <tr key={v} data-testid={`kb.vocab.value.${v}`}>
                  <th className="mono">{v}</th>
                  {LANGS.map((l) => (
                    <td key={l} className="wide-cell">
                      <ChipList
                        values={asList(words[l])}
                        onChange={(w) => setWords(v, l, w)}
                        disabled={!editable}
                        testid={`kb.vocab.value.${v}.${l}`}
                        placeholder={t('kb.vocab.wordsHint')}
                      />
                    </td>
                  ))}
                  <td>
                    {editable ? (
                      <button
                        type="button"
                        className="btn ghost sm icon"
                        onClick={() =>
                          setVocab({ values: Object.fromEntries(Object.entries(values).filter(([k]) => k !== v)) })
                        }
                        aria-label={t('kb.remove', { what: v })}
                        title={t('kb.remove', { what: v })}
                      >
                        <Icon name="trash" size={13} />
                      </button>
                    ) : null}
                  </td>
                </tr>
              ))}
              {Object.keys(values).length === 0 ? (
                <tr>
                  <td colSpan={LANGS.length + 2} className="muted">
                    {t('kb.vocab.noValues')}
                  </td>
                </tr>
              ) : null}
            </tbody>
          </table>
        </div>
        {editable ? (
          <form
            className="row pad"
            onSubmit={(e) => {
              e.preventDefault();
              const v = newValue.trim();
              if (!v || values[v]) return;
              setVocab({ values: { ...values, [v]: {} } });
              setNewValue('');
            }}
          >
            <input
              className="input"
              value={newValue}
              onChange={(e) => setNewValue(e.target.value)}
              placeholder={t('kb.vocab.newValue')}
              data-testid="kb.vocab.newValue"
            />
            <button className="btn sm" type="submit" disabled={!newValue.trim() || !!values[newValue.trim()]}>
              <Icon name="plus" size={13} />
              {t('inspector.add')}
            </button>
          </form>
        ) : null}
      </section>

      <section className="section">
        <header>
          <h2>{t('kb.vocab.labels')}</h2>
          <p>{t('kb.vocab.labelsHelp')}</p>
        </header>
        <div className="table-wrap">
          <table className="grid kb-table" data-testid="kb.vocab.labelsTable">
            <thead>
              <tr>
                <th>{t('kb.vocab.label')}</th>
                {LANGS.map((l) => (
                  <th key={l}>{l.toUpperCase()}</th>
                ))}
                <th />
              </tr>
            </thead>
            <tbody>
              {Object.entries(labels).map(([label, words]) => (
                <tr key={label} data-testid={`kb.vocab.label.${label}`}>
                  <th>{label}</th>
                  {LANGS.map((l) => (
                    <td key={l}>
                      <CommitInput
                        className="input sm"
                        value={words[l] ?? ''}
                        placeholder={l === 'en' ? label : ''}
                        onCommit={(x) => setLabel(label, l, x)}
                        disabled={!editable}
                        testid={`kb.vocab.label.${label}.${l}`}
                      />
                    </td>
                  ))}
                  <td>
                    {editable ? (
                      <button
                        type="button"
                        className="btn ghost sm icon"
                        onClick={() =>
                          setVocab({ labels: Object.fromEntries(Object.entries(labels).filter(([k]) => k !== label)) })
                        }
                        aria-label={t('kb.remove', { what: label })}
                        title={t('kb.remove', { what: label })}
                      >
                        <Icon name="trash" size={13} />
                      </button>
                    ) : null}
                  </td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
        {editable ? (
          <form
            className="row pad"
            onSubmit={(e) => {
              e.preventDefault();
              const v = newLabel.trim();
              if (!v || labels[v]) return;
              setVocab({ labels: { ...labels, [v]: {} } });
              setNewLabel('');
            }}
          >
            <input
              className="input"
              value={newLabel}
              onChange={(e) => setNewLabel(e.target.value)}
              placeholder={t('kb.vocab.newLabel')}
              list="kb-missing-labels"
              data-testid="kb.vocab.newLabel"
            />
            <datalist id="kb-missing-labels">
              {missing.map((l) => (
                <option key={l} value={l} />
              ))}
            </datalist>
            <button className="btn sm" type="submit" disabled={!newLabel.trim() || !!labels[newLabel.trim()]}>
              <Icon name="plus" size={13} />
              {t('inspector.add')}
            </button>
            {missing.length ? (
              <span className="help">{t('kb.vocab.missing', { labels: missing.join(', ') })}</span>
            ) : null}
          </form>
        ) : null}
      </section>

      <TaskTextsSection />
    </div>
  );
}
