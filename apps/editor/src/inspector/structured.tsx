import { useState } from 'react';
import { entryOf, type ComputationStep, type Parameter, type ParameterType, type TaskNode } from '@skillflow/core';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import { LANGS } from '../i18n/messages.ts';
import { useEditor } from '../store/editorStore.ts';
import { ConceptsInput, ExpressionInput, FieldShell, HighlightedText, type FieldProps } from './fields.tsx';
import { useItemKeys } from './useItemKeys.ts';
import { focusOnMount } from '../shell/focusOnMount.ts';

const PARAM_TYPES: readonly ParameterType[] = ['object', 'location', 'enum', 'number', 'string'];

/** The entry's parameters: name, type, concepts (objects), values (enums), optional. */
export function ParametersField(p: FieldProps) {
  const t = useT();
  const list = Array.isArray(p.value) ? (p.value as Parameter[]) : [];
  const rows = useItemKeys(list.length);
  const put = (i: number, patch: Partial<Parameter>) =>
    p.set(list.map((x, j) => (j === i ? ({ ...x, ...patch } as Parameter) : x)));
  const add = () => {
    let name = 'param';
    for (let k = 2; list.some((x) => x.name === name); k++) name = `param${k}`;
    p.set([...list, { name, label: name, type: 'object', concepts: [] }]);
  };
  return (
    <FieldShell field={p.field} issues={p.issues}>
      <div className="cards-list" data-testid={p.testid}>
        {list.map((x, i) => (
          <div className="mini-card" key={rows.keys[i]} data-testid={`${p.testid}.${i}`}>
            <div className="row">
              <input
                className="input mono grow"
                value={x.name}
                aria-label={t('inspector.parameter.name')}
                onChange={(e) =>
                  put(i, { name: e.target.value, ...(x.label === x.name ? { label: e.target.value } : {}) })
                }
                data-testid={`${p.testid}.${i}.name`}
              />
              <select
                className="select"
                style={{ width: 100 }}
                value={x.type}
                aria-label={t('inspector.parameter.type')}
                onChange={(e) => put(i, { type: e.target.value as ParameterType })}
                data-testid={`${p.testid}.${i}.type`}
              >
                {PARAM_TYPES.map((pt) => (
                  <option key={pt} value={pt}>
                    {pt}
                  </option>
                ))}
              </select>
              <button
                type="button"
                className="btn sm ghost icon"
                aria-label={t('inspector.remove')}
                title={t('inspector.remove')}
                onClick={() => {
                  rows.removed(i);
                  p.set(list.filter((_, j) => j !== i));
                }}
              >
                <Icon name="trash" size={14} />
              </button>
            </div>
            {x.type === 'object' ? (
              <div className="sub-field">
                <span className="muted">{t('inspector.parameter.concepts')}</span>
                <ConceptsInput
                  value={x.concepts}
                  set={(c) => put(i, { concepts: c })}
                  testid={`${p.testid}.${i}.concepts`}
                />
              </div>
            ) : null}
            {x.type === 'enum' ? (
              <div className="sub-field">
                <span className="muted">{t('inspector.parameter.values')}</span>
                <input
                  className="input"
                  value={(x.values ?? []).join(', ')}
                  onChange={(e) =>
                    put(i, {
                      values: e.target.value
                        .split(',')
                        .map((v) => v.trim())
                        .filter(Boolean),
                    })
                  }
                />
              </div>
            ) : null}
            <label className="check">
              <input
                type="checkbox"
                checked={!!x.optional}
                onChange={(e) => put(i, e.target.checked ? { optional: true } : { optional: undefined as never })}
              />
              {t('inspector.parameter.optional')}
            </label>
          </div>
        ))}
        <button type="button" className="btn sm" onClick={add} data-testid={`${p.testid}.add`}>
          <Icon name="plus" size={14} />
          {t('inspector.parameter.add')}
        </button>
      </div>
    </FieldShell>
  );
}

/**
 * Sentences per language, each shown with its `{placeholders}` highlighted and the ones that name
 * no parameter flagged; a click edits a sentence in place.
 */
export function SentencesField(p: FieldProps) {
  const t = useT();
  const uiLang = useLang((s) => s.lang);
  const task = useEditor((s) => s.task);
  const value = (p.value && typeof p.value === 'object' ? p.value : {}) as Record<string, string[]>;
  const langs = [...new Set([...LANGS, ...Object.keys(value)])];
  const [lang, setLang] = useState<string>(langs.includes(uiLang) ? uiLang : langs[0]!);
  const [editing, setEditing] = useState<number | null>(null);
  const params = new Set((task ? (entryOf(task)?.parameters ?? []) : []).map((x) => x.name));
  const list = value[lang] ?? [];
  const rows = useItemKeys(list.length);
  const setList = (l: string[]) => {
    const next = { ...value, [lang]: l };
    if (l.length === 0) delete next[lang];
    p.set(next);
  };
  return (
    <FieldShell field={p.field} issues={p.issues}>
      <div className="tabs" role="tablist" aria-label={t('inspector.sentences.language')}>
        {langs.map((l) => (
          <button
            type="button"
            key={l}
            role="tab"
            aria-selected={l === lang}
            className={l === lang ? 'active' : ''}
            onClick={() => {
              setLang(l);
              setEditing(null);
            }}
            data-testid={`${p.testid}.lang.${l}`}
          >
            {l.toUpperCase()} <span className="muted">{(value[l] ?? []).length}</span>
          </button>
        ))}
      </div>
      <ul className="sentences" data-testid={`${p.testid}.${lang}`}>
        {list.map((s, i) => (
          <li key={rows.keys[i]} className={editing === i ? 'editing' : ''}>
            {editing === i ? (
              <input
                className="input"
                ref={focusOnMount}
                value={s}
                onChange={(e) => setList(list.map((x, j) => (j === i ? e.target.value : x)))}
                onBlur={() => setEditing(null)}
                onKeyDown={(e) => (e.key === 'Enter' || e.key === 'Escape') && setEditing(null)}
                data-testid={`${p.testid}.${lang}.${i}.input`}
              />
            ) : (
              <button
                type="button"
                className="sentence"
                onClick={() => setEditing(i)}
                data-testid={`${p.testid}.${lang}.${i}`}
              >
                <HighlightedText text={s} known={(name) => params.has(name)} />
              </button>
            )}
            <button
              type="button"
              className="btn sm ghost icon"
              aria-label={t('inspector.remove')}
              onClick={() => {
                rows.removed(i);
                setList(list.filter((_, j) => j !== i));
              }}
            >
              <Icon name="x" size={12} />
            </button>
          </li>
        ))}
      </ul>
      {list.some((s) => [...s.matchAll(/\{([^{}]*)\}/g)].some((m) => !params.has(m[1]!))) ? (
        <div className="error-text" data-testid={`${p.testid}.unknown`}>
          {[
            ...new Set(
              list.flatMap((s) => [...s.matchAll(/\{([^{}]*)\}/g)].map((m) => m[1]!).filter((n) => !params.has(n))),
            ),
          ]
            .map((n) => t('inspector.sentences.unknown', { name: n }))
            .join(' · ')}
        </div>
      ) : null}
      <button
        type="button"
        className="btn sm"
        onClick={() => {
          setList([...list, '']);
          setEditing(list.length);
        }}
        data-testid={`${p.testid}.add`}
      >
        <Icon name="plus" size={14} />
        {t('inspector.sentences.add')}
      </button>
    </FieldShell>
  );
}

const OPS: readonly ComputationStep['op'][] = ['set', 'increment', 'find', 'write'];

function blankStep(op: ComputationStep['op']): ComputationStep {
  switch (op) {
    case 'set':
      return { op, variable: '', value: '' };
    case 'increment':
      return { op, variable: '', by: '1' };
    case 'find':
      return { op, variable: '', concepts: [], where: {} };
    case 'write':
      return { op, instance: '', property: '', value: '' };
  }
}

/** The steps of a computation node: set, increment, find, write, each with its own fields. */
export function StepsField(p: FieldProps) {
  const t = useT();
  const steps = Array.isArray(p.value) ? (p.value as ComputationStep[]) : [];
  const rows = useItemKeys(steps.length);
  const put = (i: number, s: ComputationStep) => p.set(steps.map((x, j) => (j === i ? s : x)));
  return (
    <FieldShell field={p.field} issues={p.issues}>
      <div className="cards-list" data-testid={p.testid}>
        {steps.map((s, i) => (
          <div className="mini-card" key={rows.keys[i]}>
            <div className="row">
              <select
                className="select"
                style={{ width: 110 }}
                value={s.op}
                onChange={(e) =>
                  put(i, {
                    ...blankStep(e.target.value as ComputationStep['op']),
                    ...('variable' in s && e.target.value !== 'write' ? { variable: s.variable } : {}),
                  } as ComputationStep)
                }
                data-testid={`${p.testid}.${i}.op`}
              >
                {OPS.map((o) => (
                  <option key={o} value={o}>
                    {t(`inspector.step.${o}`)}
                  </option>
                ))}
              </select>
              {s.op !== 'write' ? (
                <input
                  className="input mono grow"
                  placeholder={t('inspector.step.variable')}
                  value={s.variable}
                  onChange={(e) => put(i, { ...s, variable: e.target.value })}
                  data-testid={`${p.testid}.${i}.variable`}
                />
              ) : (
                <input
                  className="input mono grow"
                  placeholder={t('inspector.step.property')}
                  value={s.property}
                  onChange={(e) => put(i, { ...s, property: e.target.value })}
                />
              )}
              <button
                type="button"
                className="btn sm ghost icon"
                aria-label={t('inspector.remove')}
                onClick={() => {
                  rows.removed(i);
                  p.set(steps.filter((_, j) => j !== i));
                }}
              >
                <Icon name="trash" size={14} />
              </button>
            </div>
            {s.op === 'set' ? (
              <ExpressionInput
                value={s.value}
                set={(v) => put(i, { ...s, value: v })}
                scope={p.scope}
                testid={`${p.testid}.${i}.value`}
              />
            ) : null}
            {s.op === 'increment' ? (
              <ExpressionInput
                value={s.by}
                set={(v) => put(i, { ...s, by: v })}
                scope={p.scope}
                expects="number"
                testid={`${p.testid}.${i}.by`}
              />
            ) : null}
            {s.op === 'find' ? (
              <>
                <ConceptsInput
                  value={s.concepts}
                  set={(c) => put(i, { ...s, concepts: c })}
                  testid={`${p.testid}.${i}.concepts`}
                />
                <ExpressionInput
                  value={s.nearestTo ?? ''}
                  set={(v) => put(i, v ? { ...s, nearestTo: v } : (({ nearestTo: _n, ...rest }) => rest)(s))}
                  scope={p.scope}
                  expects="location"
                  testid={`${p.testid}.${i}.nearest`}
                  placeholder={t('inspector.step.nearest')}
                />
              </>
            ) : null}
            {s.op === 'write' ? (
              <>
                <ExpressionInput
                  value={s.instance}
                  set={(v) => put(i, { ...s, instance: v })}
                  scope={p.scope}
                  expects="instance"
                  testid={`${p.testid}.${i}.of`}
                  placeholder={t('inspector.step.of')}
                />
                <ExpressionInput
                  value={s.value}
                  set={(v) => put(i, { ...s, value: v })}
                  scope={p.scope}
                  testid={`${p.testid}.${i}.value`}
                />
              </>
            ) : null}
          </div>
        ))}
        <button
          type="button"
          className="btn sm"
          onClick={() => p.set([...steps, blankStep('set')])}
          data-testid={`${p.testid}.add`}
        >
          <Icon name="plus" size={14} />
          {t('inspector.step.add')}
        </button>
      </div>
    </FieldShell>
  );
}

/** The first node of each branch of a selector or parallel node, in order. */
export function BranchesField(p: FieldProps & { readonly nodes: readonly TaskNode[] }) {
  const t = useT();
  const list = Array.isArray(p.value) ? (p.value as string[]) : [];
  const rows = useItemKeys(list.length);
  const others = p.nodes.filter((n) => n.id !== p.node.id);
  return (
    <FieldShell field={p.field} issues={p.issues}>
      <div className="cards-list" data-testid={p.testid}>
        {list.map((b, i) => (
          <div className="row" key={rows.keys[i]}>
            <span className="muted" style={{ width: 20 }}>
              {i + 1}
            </span>
            <select
              className="select grow"
              value={b}
              onChange={(e) => p.set(list.map((x, j) => (j === i ? e.target.value : x)))}
            >
              {!others.some((n) => n.id === b) ? <option value={b}>{b || t('inspector.unconnected')}</option> : null}
              {others.map((n) => (
                <option key={n.id} value={n.id}>
                  {n.id}
                </option>
              ))}
            </select>
            <button
              type="button"
              className="btn sm ghost icon"
              aria-label={t('inspector.remove')}
              onClick={() => {
                rows.removed(i);
                p.set(list.filter((_, j) => j !== i));
              }}
            >
              <Icon name="trash" size={14} />
            </button>
          </div>
        ))}
      </div>
    </FieldShell>
  );
}
