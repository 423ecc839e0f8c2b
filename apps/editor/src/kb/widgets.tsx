import { useEffect, useId, useState, type KeyboardEvent, type ReactNode } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useT } from '../i18n/useT.ts';
import { LANGS } from '../i18n/messages.ts';
import { keyed } from '../shell/keyed.ts';

/** A partial update of a file entry; `undefined` removes the key. */
export type Patch<T> = { [K in keyof T]?: T[K] | undefined };

/**
 * A list of words as chips, with a field to add one (Enter or comma) and suggestions. Phrases
 * (`phrases`) may hold a comma, so only Enter adds one.
 */
export function ChipList({
  values,
  onChange,
  suggestions = [],
  placeholder,
  testid,
  disabled,
  phrases = false,
}: {
  readonly values: readonly string[];
  readonly onChange: (v: string[]) => void;
  readonly suggestions?: readonly string[];
  readonly placeholder?: string;
  readonly testid: string;
  readonly disabled?: boolean;
  readonly phrases?: boolean;
}) {
  const t = useT();
  const [text, setText] = useState('');
  const list = useId();
  const add = () => {
    const v = text.trim();
    if (v && !values.includes(v)) onChange([...values, v]);
    setText('');
  };
  const onKey = (e: KeyboardEvent<HTMLInputElement>) => {
    if (e.key === 'Enter' || (e.key === ',' && !phrases)) {
      e.preventDefault();
      add();
    } else if (e.key === 'Backspace' && !text && values.length) onChange(values.slice(0, -1));
  };
  return (
    <div className={`chip-input ${disabled ? 'disabled' : ''}`} data-testid={testid}>
      {disabled && values.length === 0 ? <span className="muted">{t('kb.none')}</span> : null}
      {keyed(values, (v) => v).map(({ key, item: v, index: i }) => (
        <span className="chip" key={key} data-testid={`${testid}.chip`}>
          {v}
          {!disabled ? (
            <button
              type="button"
              onClick={() => onChange(values.filter((_, k) => k !== i))}
              aria-label={t('kb.remove', { what: v })}
              title={t('kb.remove', { what: v })}
            >
              <Icon name="x" size={11} />
            </button>
          ) : null}
        </span>
      ))}
      {!disabled ? (
        <>
          <input
            value={text}
            onChange={(e) => setText(e.target.value)}
            onKeyDown={onKey}
            onBlur={add}
            placeholder={values.length ? '' : placeholder}
            list={suggestions.length ? list : undefined}
            data-testid={`${testid}.input`}
          />
          {suggestions.length ? (
            <datalist id={list}>
              {suggestions
                .filter((s) => !values.includes(s))
                .map((s) => (
                  <option key={s} value={s} />
                ))}
            </datalist>
          ) : null}
        </>
      ) : null}
    </div>
  );
}

/** A property value as typed: empty = declared without a value, numbers and true/false as such, JSON for lists and maps. */
export function parseValue(text: string): unknown {
  const s = text.trim();
  if (s === '') return null;
  if (s === 'true') return true;
  if (s === 'false') return false;
  if (/^-?\d+(\.\d+)?(e-?\d+)?$/i.test(s)) return Number(s);
  if ((s.startsWith('[') && s.endsWith(']')) || (s.startsWith('{') && s.endsWith('}'))) {
    try {
      return JSON.parse(s);
    } catch {
      return text;
    }
  }
  return text;
}

export function showValue(v: unknown): string {
  if (v === null || v === undefined) return '';
  if (typeof v === 'string') return v;
  if (typeof v === 'number' || typeof v === 'boolean') return String(v);
  return JSON.stringify(v);
}

/** Text field that commits on blur or Enter (one edit per field visit, not per key). */
export function CommitInput({
  value,
  onCommit,
  testid,
  placeholder,
  className = 'input',
  type = 'text',
  disabled,
  ariaLabel,
}: {
  readonly value: string;
  readonly onCommit: (v: string) => void;
  readonly testid?: string;
  readonly placeholder?: string;
  readonly className?: string;
  readonly type?: string;
  readonly disabled?: boolean;
  readonly ariaLabel?: string;
}) {
  const [text, setText] = useState(value);
  useEffect(() => setText(value), [value]);
  const commit = () => text !== value && onCommit(text);
  return (
    <input
      className={className}
      type={type}
      value={text}
      disabled={disabled}
      placeholder={placeholder}
      aria-label={ariaLabel}
      onChange={(e) => setText(e.target.value)}
      onBlur={commit}
      onKeyDown={(e) => {
        if (e.key === 'Enter') {
          e.preventDefault();
          commit();
        } else if (e.key === 'Escape') setText(value);
      }}
      data-testid={testid}
    />
  );
}

/** Properties as rows of name and value; a new row at the bottom. */
export function PropertyTable({
  value,
  onChange,
  testid,
  disabled,
  emptyText,
}: {
  readonly value: Readonly<Record<string, unknown>>;
  readonly onChange: (v: Record<string, unknown>) => void;
  readonly testid: string;
  readonly disabled?: boolean;
  readonly emptyText?: string;
}) {
  const t = useT();
  const [key, setKey] = useState('');
  const [val, setVal] = useState('');
  const entries = Object.entries(value);
  const rename = (from: string, to: string) => {
    const name = to.trim();
    if (!name || name === from || name in value) return;
    onChange(Object.fromEntries(entries.map(([k, v]) => (k === from ? [name, v] : [k, v]))));
  };
  const add = () => {
    const name = key.trim();
    if (!name || name in value) return;
    onChange({ ...value, [name]: parseValue(val) });
    setKey('');
    setVal('');
  };
  const onEnter = (e: KeyboardEvent<HTMLInputElement>) => {
    if (e.key !== 'Enter') return;
    e.preventDefault();
    add();
  };
  return (
    <table className="prop-table" data-testid={testid}>
      <tbody>
        {entries.length === 0 && disabled ? (
          <tr>
            <td className="muted" colSpan={3}>
              {emptyText ?? t('kb.none')}
            </td>
          </tr>
        ) : null}
        {entries.map(([k, v]) => (
          <tr key={k} data-testid={`${testid}.row.${k}`}>
            <td>
              {disabled ? (
                <span className="mono">{k}</span>
              ) : (
                <CommitInput
                  className="input mono sm"
                  value={k}
                  onCommit={(n) => rename(k, n)}
                  ariaLabel={t('kb.propertyName')}
                />
              )}
            </td>
            <td>
              {disabled ? (
                <span>{showValue(v)}</span>
              ) : (
                <CommitInput
                  className="input sm"
                  value={showValue(v)}
                  placeholder={t('kb.noValue')}
                  onCommit={(x) => onChange({ ...value, [k]: parseValue(x) })}
                  testid={`${testid}.value.${k}`}
                  ariaLabel={t('kb.propertyValue', { name: k })}
                />
              )}
            </td>
            <td>
              {!disabled ? (
                <button
                  type="button"
                  className="btn ghost sm icon"
                  onClick={() => onChange(Object.fromEntries(entries.filter(([x]) => x !== k)))}
                  aria-label={t('kb.remove', { what: k })}
                  title={t('kb.remove', { what: k })}
                >
                  <Icon name="trash" size={13} />
                </button>
              ) : null}
            </td>
          </tr>
        ))}
        {!disabled ? (
          <tr className="new-row">
            <td>
              <input
                className="input mono sm"
                value={key}
                placeholder={t('kb.propertyName')}
                onChange={(e) => setKey(e.target.value)}
                onKeyDown={onEnter}
                data-testid={`${testid}.newKey`}
              />
            </td>
            <td>
              <input
                className="input sm"
                value={val}
                placeholder={t('kb.propertyValueHint')}
                onChange={(e) => setVal(e.target.value)}
                onKeyDown={onEnter}
                data-testid={`${testid}.newValue`}
              />
            </td>
            <td>
              <button
                type="button"
                className="btn sm icon"
                onClick={add}
                disabled={!key.trim() || key.trim() in value}
                aria-label={t('kb.addProperty')}
                title={t('kb.addProperty')}
                data-testid={`${testid}.add`}
              >
                <Icon name="plus" size={13} />
              </button>
            </td>
          </tr>
        ) : null}
      </tbody>
    </table>
  );
}

type Names = string | Readonly<Record<string, string>> | undefined;
type Synonyms = readonly string[] | Readonly<Record<string, readonly string[]>> | undefined;

/**
 * Display name and synonyms, for every language or per language (en, de): the two forms the
 * model files allow. Switching to "per language" starts each language from the common words.
 */
export function NamesEditor({
  name,
  synonyms,
  onChange,
  testid,
  disabled,
  perLanguageAllowed = true,
}: {
  readonly name: Names;
  readonly synonyms: Synonyms;
  readonly onChange: (name: Names, synonyms: Synonyms) => void;
  readonly testid: string;
  readonly disabled?: boolean;
  readonly perLanguageAllowed?: boolean;
}) {
  const t = useT();
  const perLang =
    (name !== undefined && typeof name === 'object') || (synonyms !== undefined && !Array.isArray(synonyms));
  const nameFor = (lang: string): string => (typeof name === 'string' ? name : (name?.[lang] ?? ''));
  const synFor = (lang: string): readonly string[] =>
    Array.isArray(synonyms) ? synonyms : ((synonyms as Record<string, readonly string[]> | undefined)?.[lang] ?? []);
  const toPerLang = () => {
    const n = Object.fromEntries(LANGS.map((l) => [l, nameFor(l)]).filter(([, v]) => v)) as Record<string, string>;
    const s = Object.fromEntries(LANGS.map((l) => [l, [...synFor(l)]]).filter(([, v]) => v.length)) as Record<
      string,
      string[]
    >;
    onChange(Object.keys(n).length ? n : undefined, Object.keys(s).length ? s : undefined);
  };
  const toCommon = () => {
    const first = LANGS.map(nameFor).find((x) => x);
    const all = [...new Set(LANGS.flatMap((l) => synFor(l)))];
    onChange(first || undefined, all.length ? all : undefined);
  };
  const setName = (lang: string | null, v: string) => {
    if (lang === null) return onChange(v.trim() || undefined, synonyms);
    const n = { ...(typeof name === 'object' ? name : {}), [lang]: v.trim() };
    if (!v.trim()) delete (n as Record<string, string>)[lang];
    onChange(Object.keys(n).length ? n : undefined, synonyms);
  };
  const setSyn = (lang: string | null, v: string[]) => {
    if (lang === null) return onChange(name, v.length ? v : undefined);
    const s = { ...(synonyms && !Array.isArray(synonyms) ? synonyms : {}), [lang]: v } as Record<string, string[]>;
    if (!v.length) delete s[lang];
    onChange(name, Object.keys(s).length ? s : undefined);
  };
  return (
    <div className="names-editor" data-testid={testid}>
      {perLanguageAllowed && !disabled ? (
        <label className="check sm-check">
          <input
            type="checkbox"
            checked={perLang}
            onChange={(e) => (e.target.checked ? toPerLang() : toCommon())}
            data-testid={`${testid}.perLanguage`}
          />
          {t('kb.perLanguage')}
        </label>
      ) : null}
      {(perLang ? LANGS : [null]).map((lang) => (
        <div className="names-row" key={lang ?? 'all'}>
          <span className="lang-tag">{lang ? lang.toUpperCase() : t('kb.allLanguages')}</span>
          <div className="names-fields">
            <CommitInput
              value={lang ? nameFor(lang) : typeof name === 'string' ? name : ''}
              onCommit={(v) => setName(lang, v)}
              placeholder={t('kb.displayName')}
              disabled={!!disabled}
              testid={`${testid}.name.${lang ?? 'all'}`}
              ariaLabel={t('kb.displayName')}
            />
            <ChipList
              values={lang ? synFor(lang) : Array.isArray(synonyms) ? synonyms : []}
              onChange={(v) => setSyn(lang, v)}
              placeholder={t('kb.synonymsHint')}
              testid={`${testid}.synonyms.${lang ?? 'all'}`}
              disabled={!!disabled}
            />
          </div>
        </div>
      ))}
    </div>
  );
}

/** A labelled block of the detail panes. */
export function Field({
  label,
  help,
  children,
  testid,
}: {
  readonly label: ReactNode;
  readonly help?: ReactNode;
  readonly children: ReactNode;
  readonly testid?: string;
}) {
  return (
    <div className="field" data-testid={testid}>
      <div className="field-label">{label}</div>
      {children}
      {help ? <div className="help">{help}</div> : null}
    </div>
  );
}

/** The head of a KB entry's form: its name, what else to show beside it, and Delete when it may be edited. */
export function FormHead({
  title,
  children,
  onDelete,
  deleteTestid,
}: {
  readonly title: ReactNode;
  readonly children?: ReactNode;
  /** Absent: the entry cannot be deleted here (read only, or built in). */
  readonly onDelete?: (() => void) | undefined;
  readonly deleteTestid: string;
}) {
  const t = useT();
  return (
    <header className="kb-form-head">
      {title}
      {children}
      <span className="grow" />
      {onDelete ? (
        <button type="button" className="btn sm danger" onClick={onDelete} data-testid={deleteTestid}>
          <Icon name="trash" size={13} />
          {t('tasks.delete')}
        </button>
      ) : null}
    </header>
  );
}
