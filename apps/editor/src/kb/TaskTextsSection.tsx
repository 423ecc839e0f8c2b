import { useEffect, useMemo, useRef, useState } from 'react';
import { entryOf, loadTaskFile, type TaskDefinition } from '@skillflow/core';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import { LANGS, type MessageKey } from '../i18n/messages.ts';
import { navigate, routePath } from '../app/router.ts';
import { useEditor } from '../store/editorStore.ts';
import { kindOf, say, spokenNodes } from '../model/registry.ts';
import { HighlightedText } from '../inspector/fields.tsx';
import { useKbFiles, type KbData } from './kbFiles.ts';
import { useKbModel } from './kbModel.ts';
import {
  comparePlaceholders,
  missingTexts,
  nodeTextIn,
  phrasesIn,
  SOURCE_LANG,
  taskTitle,
  unknownParameters,
  withNodeText,
  withPhrases,
  braces,
  mismatchLines,
} from './taskTexts.ts';
import { ChipList } from './widgets.tsx';

/** A node the Wörter tab should scroll to and focus when it opens (the inspector's link sets it). */
let pendingFocus: { readonly task: string; readonly node: string; readonly lang: string } | null = null;

/** Opens the Wörter tab at a node's translation in `lang`. */
export function openTaskText(task: string, node: string, lang: string): void {
  pendingFocus = { task, node, lang };
  navigate({ name: 'kb', tab: 'vocabulary' });
}

/**
 * Opens a task in the editor with one node selected and in view, once the canvas has drawn it
 * (its first render reports React Flow's own, empty, selection).
 */
function openNode(task: string, node: string): void {
  if (!navigate({ name: 'editor', task })) return;
  const ready = () => {
    const s = useEditor.getState();
    return s.status === 'ready' && s.doc?.id === task && s.drawn;
  };
  const show = () => {
    const s = useEditor.getState();
    if (!s.task?.nodes.some((n) => n.id === node)) return;
    s.select([node]);
    s.requestView({ kind: 'focus', ids: [node] });
  };
  if (ready()) {
    show();
    return;
  }
  // Unsubscribed before selecting: the selection is itself a store change.
  const stop = useEditor.subscribe(() => {
    if (!ready()) return;
    stop();
    show();
  });
}

/**
 * One node's text in one further language: typed into a field that checks its placeholders
 * against the source at every key, committed to the file on blur or Enter.
 */
function TranslationInput({
  source,
  value,
  onCommit,
  disabled,
  testid,
  label,
  focus,
}: {
  readonly source: string;
  readonly value: string;
  readonly onCommit: (text: string) => void;
  readonly disabled: boolean;
  readonly testid: string;
  readonly label: string;
  readonly focus: boolean;
}) {
  const t = useT();
  const [text, setText] = useState(value);
  useEffect(() => setText(value), [value]);
  const ref = useRef<HTMLTextAreaElement>(null);
  useEffect(() => {
    if (!focus || !ref.current) return;
    ref.current.scrollIntoView({ block: 'center' });
    ref.current.focus();
  }, [focus]);
  const lines = mismatchLines(comparePlaceholders(source, text), source, t);
  const error = lines.some((l) => l.error);
  const commit = () => text !== value && onCommit(text);
  return (
    <div className="kb-translation">
      <textarea
        ref={ref}
        className={`textarea sm ${error ? 'invalid' : lines.length ? 'warn' : ''} ${text.trim() ? '' : 'missing'}`}
        rows={Math.min(4, Math.max(1, Math.ceil(Math.max(text.length, source.length) / 48)))}
        value={text}
        disabled={disabled}
        aria-label={label}
        aria-invalid={error}
        placeholder={source}
        onChange={(e) => setText(e.target.value)}
        onBlur={commit}
        onKeyDown={(e) => {
          if (e.key === 'Enter' && !e.shiftKey) {
            e.preventDefault();
            commit();
          } else if (e.key === 'Escape') setText(value);
        }}
        data-testid={testid}
      />
      {lines.map((l) => (
        <div
          key={l.text}
          className={l.error ? 'error-text' : 'warning-text'}
          data-testid={`${testid}.${l.error ? 'error' : 'warning'}`}
        >
          <Icon name={l.error ? 'error' : 'warning'} size={12} /> {l.text}
        </div>
      ))}
    </div>
  );
}

/** The task files as the page has them, read by core (a file that does not load is left out; the editor shows why). */
function useTasks(): TaskDefinition[] {
  const sources = useKbModel((s) => s.tasks);
  return useMemo(
    () =>
      sources
        .flatMap((f) => {
          const r = loadTaskFile(f);
          return r.ok ? [r.value.task] : [];
        })
        .sort((a, b) => a.id.localeCompare(b.id)),
    [sources],
  );
}

/**
 * The Wörter tab's texts of every task: per task (by what it does, in the UI language), its
 * `will` and `done` phrases per language, and each node that speaks with its own text (the
 * source, edited in the task) and one field per further language. What is missing is counted; a
 * translation whose placeholders differ from its source's is flagged while it is typed.
 */
export function TaskTextsSection() {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const file = useKbFiles((s) => s.files.vocabulary)!;
  const edit = useKbFiles((s) => s.edit);
  const data = file.data;
  const editable = file.status === 'ready';
  const tasks = useTasks();
  // Tasks saved in the editor since the page loaded the scenario's texts: read them again.
  useEffect(() => {
    void useKbModel.getState().load(true);
  }, []);
  const [focus] = useState(() => {
    const f = pendingFocus;
    pendingFocus = null;
    return f;
  });
  const speaking = tasks.filter((task) => spokenNodes(task).length > 0 || entryOf(task)?.callable);
  const missing = new Map(speaking.map((task) => [task.id, missingTexts(data, task, LANGS)]));
  const total = [...missing.values()].reduce((n, m) => n + m.phrases.length + m.nodes.length, 0);
  const change = (recipe: (d: KbData) => KbData) => edit('vocabulary', recipe);
  const langName = (l: string) => t(`kb.texts.lang.${l}` as MessageKey);

  return (
    <section className="section kb-texts" data-testid="kb.texts">
      <header>
        <h2>{t('kb.texts.title')}</h2>
        <p>{t('kb.texts.help')}</p>
        <p>
          {total ? (
            <span className="badge warning" data-testid="kb.texts.missing">
              {t('kb.texts.missing', { n: total })}
            </span>
          ) : (
            <span className="badge success" data-testid="kb.texts.missing">
              {t('kb.texts.complete')}
            </span>
          )}
        </p>
      </header>
      {speaking.length === 0 ? <p className="muted pad">{t('kb.texts.noTasks')}</p> : null}
      {speaking.map((task) => {
        const m = missing.get(task.id)!;
        const lacking = m.phrases.length + m.nodes.length;
        const title = taskTitle(data, task, lang);
        const params = entryOf(task)?.parameters.map((p) => p.name) ?? [];
        return (
          <div className="kb-texts-task" key={task.id} data-testid={`kb.texts.task.${task.id}`}>
            <h3>
              <span className={title ? '' : 'mono'}>{title ?? task.id}</span>
              {title ? <span className="mono muted">{task.id}</span> : null}
              {lacking ? (
                <span className="badge warning" data-testid={`kb.texts.task.${task.id}.missing`}>
                  {t('kb.texts.missing', { n: lacking })}
                </span>
              ) : null}
            </h3>
            <div className="table-wrap">
              <table className="grid kb-table kb-texts-table">
                <thead>
                  <tr>
                    <th />
                    {LANGS.map((l) => (
                      <th key={l}>{l.toUpperCase()}</th>
                    ))}
                  </tr>
                </thead>
                <tbody>
                  {entryOf(task)?.callable
                    ? (['will', 'done'] as const).map((which) => (
                        <tr key={which} data-testid={`kb.texts.${task.id}.${which}`}>
                          <th title={t(`kb.texts.${which}Help`)}>{t(`kb.texts.${which}`)}</th>
                          {LANGS.map((l) => {
                            const phrases = phrasesIn(data, task.id, which, l);
                            const wrong = [...new Set(phrases.flatMap((p) => unknownParameters(task, p)))];
                            return (
                              <td key={l} className="wide-cell">
                                <ChipList
                                  values={phrases}
                                  onChange={(w) => change((d) => withPhrases(d, task.id, which, l, w))}
                                  disabled={!editable}
                                  testid={`kb.texts.${task.id}.${which}.${l}`}
                                  placeholder={t('kb.texts.phraseHint')}
                                  phrases
                                />
                                {wrong.length ? (
                                  <div className="error-text" data-testid={`kb.texts.${task.id}.${which}.${l}.error`}>
                                    <Icon name="error" size={12} />{' '}
                                    {t('kb.texts.unknownParameter', {
                                      placeholders: braces(wrong),
                                      params: params.length ? braces(params) : t('kb.texts.none'),
                                    })}
                                  </div>
                                ) : null}
                              </td>
                            );
                          })}
                        </tr>
                      ))
                    : null}
                  {spokenNodes(task).map(({ node, text }) => {
                    const name = node.label || node.id;
                    return (
                      <tr key={node.id} data-testid={`kb.texts.node.${task.id}.${node.id}`}>
                        <th>
                          <a
                            className="kb-texts-node"
                            href={routePath({ name: 'editor', task: task.id })}
                            onClick={(e) => {
                              e.preventDefault();
                              openNode(task.id, node.id);
                            }}
                            title={t('kb.texts.openNode', { node: name })}
                            data-testid={`kb.texts.node.${task.id}.${node.id}.open`}
                          >
                            <Icon name={kindOf(node).palette.icon} size={13} />
                            <span>{name}</span>
                          </a>
                          <span className="muted kb-texts-kind">{say(kindOf(node).palette.label, lang)}</span>
                        </th>
                        {LANGS.map((l) =>
                          l === SOURCE_LANG ? (
                            <td
                              key={l}
                              className="wide-cell kb-source"
                              title={t('kb.texts.source')}
                              data-testid={`kb.texts.node.${task.id}.${node.id}.source`}
                            >
                              <HighlightedText text={text} known={() => true} />
                            </td>
                          ) : (
                            <td key={l} className="wide-cell">
                              <TranslationInput
                                source={text}
                                value={nodeTextIn(data, task.id, node.id, l)}
                                onCommit={(x) => change((d) => withNodeText(d, task.id, node.id, l, x))}
                                disabled={!editable}
                                label={t('kb.texts.translationFor', { node: name, lang: langName(l) })}
                                testid={`kb.texts.node.${task.id}.${node.id}.${l}`}
                                focus={focus?.task === task.id && focus.node === node.id && focus.lang === l}
                              />
                            </td>
                          ),
                        )}
                      </tr>
                    );
                  })}
                </tbody>
              </table>
            </div>
          </div>
        );
      })}
    </section>
  );
}
