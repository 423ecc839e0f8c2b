import { useId, useMemo, type ReactNode } from 'react';
import {
  inferType,
  parseExpression,
  parseTemplate,
  freeVariables,
  type ExprType,
  type Parameter,
  type TaskNode,
} from '@skillflow/core';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT, type Translate } from '../i18n/useT.ts';
import { say, skillCatalogue, type FieldDescriptor, type SkillInput } from '../model/registry.ts';
import { useScenario } from '../store/scenarioStore.ts';
import { navigate } from '../app/router.ts';
import { Picker, type PickerGroup } from './Picker.tsx';
import type { ScopeVariable } from './scope.ts';
import { keyed } from '../shell/keyed.ts';

/** What every field widget gets: its value, a setter, the scope and the problems at its path. */
export interface FieldProps<V = unknown> {
  readonly node: TaskNode;
  readonly field: FieldDescriptor;
  readonly value: V;
  readonly set: (value: unknown) => void;
  readonly scope: readonly ScopeVariable[];
  readonly issues: readonly string[];
  readonly testid: string;
  /** Values of sibling fields a widget depends on (the called task of call arguments). */
  readonly extra?: { readonly calledTask?: unknown };
}

const isRecord = (v: unknown): v is Record<string, unknown> => v !== null && typeof v === 'object' && !Array.isArray(v);

function usePickerGroups(
  scope: readonly ScopeVariable[],
  kinds: readonly ('variables' | 'instances' | 'locations' | 'concepts' | 'tasks')[],
  asExpression: boolean,
): PickerGroup[] {
  const t = useT();
  const { instances, locations, concepts, library } = useScenario();
  return useMemo(() => {
    const groups: PickerGroup[] = [];
    for (const k of kinds) {
      if (k === 'variables')
        groups.push({
          title: t('inspector.group.variables'),
          options: scope.map((v) => ({ value: v.name, label: v.name, hint: v.type })),
        });
      if (k === 'instances')
        groups.push({
          title: t('inspector.group.instances'),
          options: instances.map((i) => ({
            value: asExpression ? JSON.stringify(i.id) : i.id,
            label: i.name,
            hint: i.id !== i.name ? i.id : i.concepts.join(', '),
          })),
        });
      if (k === 'locations')
        groups.push({
          title: t('inspector.group.locations'),
          options: locations.map((l) => ({
            value: asExpression ? `location(${JSON.stringify(l.id)})` : l.id,
            label: l.name,
            hint: l.number !== undefined ? String(l.number) : l.id,
          })),
        });
      if (k === 'concepts')
        groups.push({
          title: t('inspector.group.concepts'),
          options: concepts
            .filter((c) => !c.builtin || /Entity$/.test(c.id))
            .map((c) => ({ value: c.id, label: c.id })),
        });
      if (k === 'tasks')
        groups.push({
          title: t('inspector.group.tasks'),
          options: library.map((e) => ({
            value: e.id,
            label: e.id,
            ...(e.description ? { hint: e.description.slice(0, 40) } : {}),
          })),
        });
    }
    return groups;
  }, [kinds, scope, instances, locations, concepts, library, t, asExpression]);
}

/** Live syntax and type feedback of an expression, before validation has run. */
function expressionFeedback(
  source: string,
  scope: readonly ScopeVariable[],
  expects: ExprType | undefined,
  t: Translate,
): { error?: string; type?: ExprType } {
  if (!source.trim()) return {};
  const r = parseExpression(source);
  if (!r.ok) {
    const i = r.issues[0]!;
    return { error: `${i.message} (${i.column})` };
  }
  const known = new Map(scope.map((v) => [v.name, v.type]));
  const unknown = freeVariables(r.ast).filter((v) => !known.has(v));
  if (unknown.length) return { error: t('inspector.expression.unknownVariable', { name: unknown[0]! }) };
  const inferred = inferType(r.ast, known);
  if (inferred.issues.length) return { error: inferred.issues[0]!.message };
  if (
    expects &&
    inferred.type !== 'unknown' &&
    inferred.type !== expects &&
    !(expects === 'instance' && (inferred.type === 'location' || inferred.type === 'string')) &&
    !(expects === 'location' && inferred.type === 'string')
  ) {
    return {
      error: t('inspector.expression.expected', { expected: expects, got: inferred.type }),
      type: inferred.type,
    };
  }
  return { type: inferred.type };
}

export function FieldShell({
  field,
  issues,
  children,
  htmlFor,
  hint,
}: {
  readonly field: FieldDescriptor;
  readonly issues: readonly string[];
  readonly children: ReactNode;
  readonly htmlFor?: string;
  readonly hint?: ReactNode;
}) {
  const lang = useLang((s) => s.lang);
  return (
    <div className="field">
      <label htmlFor={htmlFor}>
        {say(field.label, lang)}
        {field.required ? <span className="req">*</span> : null}
      </label>
      {children}
      {hint}
      {keyed(issues, (m) => m).map(({ key, item: m }) => (
        <div className="error-text" key={key}>
          {m}
        </div>
      ))}
      {!issues.length && !hint ? <div className="help">{say(field.help, lang)}</div> : null}
    </div>
  );
}

export function ExpressionInput({
  id,
  value,
  set,
  scope,
  expects,
  testid,
  invalid,
  placeholder,
}: {
  id?: string;
  value: string;
  set: (v: string) => void;
  scope: readonly ScopeVariable[];
  expects?: ExprType;
  testid: string;
  invalid?: boolean;
  placeholder?: string;
}) {
  const t = useT();
  const groups = usePickerGroups(scope, ['variables', 'instances', 'locations'], true);
  const fb = expressionFeedback(value, scope, expects, t);
  return (
    <>
      <div className="row">
        <input
          id={id}
          className={`input mono grow ${fb.error || invalid ? 'invalid' : ''}`}
          value={value}
          spellCheck={false}
          placeholder={placeholder ?? t('inspector.expression.help')}
          onChange={(e) => set(e.target.value)}
          data-testid={testid}
          aria-invalid={!!fb.error || invalid}
        />
        <Picker groups={groups} onPick={(v) => set(value ? `${value} ${v}` : v)} testid={testid} />
      </div>
      {fb.error ? (
        <div className="error-text" data-testid={`${testid}.error`}>
          {fb.error}
        </div>
      ) : fb.type ? (
        <div className="ok-text" data-testid={`${testid}.type`}>
          {t('inspector.expression.ok', { type: fb.type })}
        </div>
      ) : null}
    </>
  );
}

function ExpressionField(p: FieldProps) {
  const expects = p.field.type === 'expression' ? p.field.expects : undefined;
  return (
    <FieldShell field={p.field} issues={p.issues}>
      <ExpressionInput
        value={typeof p.value === 'string' ? p.value : ''}
        set={(v) => p.set(v)}
        scope={p.scope}
        {...(expects ? { expects } : {})}
        testid={p.testid}
        invalid={p.issues.length > 0}
      />
    </FieldShell>
  );
}

function LocationTermField(p: FieldProps) {
  const t = useT();
  const locations = useScenario((s) => s.locations);
  const value = typeof p.value === 'string' ? p.value : '';
  const groups = usePickerGroups(
    p.scope.filter((v) => v.type === 'location' || v.type === 'unknown'),
    ['locations'],
    false,
  );
  const withVars: PickerGroup[] = [
    {
      title: t('inspector.group.variables'),
      options: p.scope
        .filter((v) => v.type === 'location' || v.type === 'unknown')
        .map((v) => ({ value: `$${v.name}`, label: `$${v.name}`, hint: v.type })),
    },
    { title: t('inspector.group.openVariable'), options: [{ value: '$location_B', label: '$location_B' }] },
    ...groups,
  ];
  const known = value.startsWith('$') ? t('inspector.group.openVariable') : locations.find((l) => l.id === value)?.name;
  return (
    <FieldShell
      field={p.field}
      issues={p.issues}
      hint={known && !p.issues.length ? <div className="help">{known}</div> : undefined}
    >
      <div className="row">
        <input
          className={`input mono grow ${p.issues.length ? 'invalid' : ''}`}
          value={value}
          spellCheck={false}
          onChange={(e) => p.set(e.target.value)}
          data-testid={p.testid}
        />
        <Picker groups={withVars} onPick={(v) => p.set(v)} testid={p.testid} />
      </div>
    </FieldShell>
  );
}

/** `{expression}` placeholders marked in a template or sentence; `known` decides which are fine. */
export function HighlightedText({
  text,
  known,
}: {
  readonly text: string;
  readonly known: (inner: string) => boolean;
}) {
  const parts: ReactNode[] = [];
  let last = 0;
  for (const m of text.matchAll(/\{([^{}]*)\}/g)) {
    if (m.index! > last) parts.push(text.slice(last, m.index));
    const ok = known(m[1]!);
    parts.push(
      <span
        key={m.index}
        className={`ph ${ok ? 'ok' : 'bad'}`}
        data-placeholder={m[1]}
        data-known={ok ? 'true' : 'false'}
      >
        {m[0]}
      </span>,
    );
    last = m.index! + m[0].length;
  }
  if (last < text.length) parts.push(text.slice(last));
  return <>{parts}</>;
}

function TemplateField(p: FieldProps) {
  const t = useT();
  const value = typeof p.value === 'string' ? p.value : '';
  const parsed = parseTemplate(value);
  const scopeNames = new Set(p.scope.map((v) => v.name));
  const local = !parsed.ok ? parsed.issues[0]!.message : null;
  const okExpr = (inner: string) => {
    const r = parseExpression(inner);
    return r.ok && freeVariables(r.ast).every((v) => scopeNames.has(v));
  };
  return (
    <FieldShell
      field={p.field}
      issues={local ? [local, ...p.issues] : p.issues}
      hint={
        value.includes('{') ? (
          <div className="preview" data-testid={`${p.testid}.preview`}>
            <HighlightedText text={value} known={okExpr} />
          </div>
        ) : undefined
      }
    >
      <textarea
        className={`textarea ${local || p.issues.length ? 'invalid' : ''}`}
        rows={2}
        value={value}
        onChange={(e) => p.set(e.target.value)}
        data-testid={p.testid}
        placeholder={t('inspector.template.help')}
      />
    </FieldShell>
  );
}

function EnumField(p: FieldProps) {
  const lang = useLang((s) => s.lang);
  if (p.field.type !== 'enum') return null;
  const value = typeof p.value === 'string' ? p.value : (p.field.options[0]?.value ?? '');
  return (
    <FieldShell field={p.field} issues={p.issues}>
      <select className="select" value={value} onChange={(e) => p.set(e.target.value)} data-testid={p.testid}>
        {p.field.options.map((o) => (
          <option key={o.value} value={o.value}>
            {say(o.label, lang)}
          </option>
        ))}
      </select>
    </FieldShell>
  );
}

function NumberField(p: FieldProps) {
  if (p.field.type !== 'number') return null;
  const f = p.field;
  return (
    <FieldShell field={f} issues={p.issues}>
      <div className="row">
        <input
          className={`input grow ${p.issues.length ? 'invalid' : ''}`}
          type="number"
          value={typeof p.value === 'number' ? p.value : ''}
          {...(f.min !== undefined ? { min: f.min } : {})}
          {...(f.max !== undefined ? { max: f.max } : {})}
          step={f.integer ? 1 : 'any'}
          onChange={(e) =>
            p.set(
              e.target.value === ''
                ? undefined
                : f.integer
                  ? Math.round(Number(e.target.value))
                  : Number(e.target.value),
            )
          }
          data-testid={p.testid}
        />
        {f.unit ? <span className="muted">{f.unit}</span> : null}
      </div>
    </FieldShell>
  );
}

function BooleanField(p: FieldProps) {
  const lang = useLang((s) => s.lang);
  return (
    <div className="field">
      <label className="check">
        <input
          type="checkbox"
          checked={p.value === true}
          onChange={(e) => p.set(e.target.checked)}
          data-testid={p.testid}
        />
        {say(p.field.label, lang)}
      </label>
      <div className="help">{say(p.field.help, lang)}</div>
    </div>
  );
}

function TextField(p: FieldProps) {
  const multiline = p.field.type === 'text' && p.field.multiline;
  const value = typeof p.value === 'string' ? p.value : '';
  const set = (v: string) => p.set(v === '' ? undefined : v);
  return (
    <FieldShell field={p.field} issues={p.issues}>
      {multiline ? (
        <textarea
          className="textarea"
          rows={2}
          value={value}
          onChange={(e) => set(e.target.value)}
          data-testid={p.testid}
        />
      ) : (
        <input className="input" value={value} onChange={(e) => set(e.target.value)} data-testid={p.testid} />
      )}
    </FieldShell>
  );
}

function SkillField(p: FieldProps) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const robots = useScenario((s) => s.robots);
  const value = typeof p.value === 'string' ? p.value : '';
  const skills = skillCatalogue();
  return (
    <FieldShell field={p.field} issues={p.issues}>
      <select className="select" value={value} onChange={(e) => p.set(e.target.value)} data-testid={p.testid}>
        {!skills.some((s) => s.skill === value) ? <option value={value}>{value || t('inspector.pick')}</option> : null}
        {skills.map((s) => {
          const offered = robots.some((r) => (r.skills[s.skill]?.length ?? 0) > 0);
          return (
            <option key={s.skill} value={s.skill}>
              {say(s.label, lang)}
              {offered ? '' : ` (${t('palette.offeredByNone')})`}
            </option>
          );
        })}
      </select>
    </FieldShell>
  );
}

function TaskRefField(p: FieldProps) {
  const t = useT();
  const library = useScenario((s) => s.library);
  const value = typeof p.value === 'string' ? p.value : '';
  return (
    <FieldShell field={p.field} issues={p.issues}>
      <div className="row">
        <select
          className={`select grow ${p.issues.length ? 'invalid' : ''}`}
          value={value}
          onChange={(e) => p.set(e.target.value)}
          data-testid={p.testid}
        >
          {!library.some((e) => e.id === value) ? <option value={value}>{value || t('inspector.pick')}</option> : null}
          {library.map((e) => (
            <option key={e.id} value={e.id}>
              {e.id}
            </option>
          ))}
        </select>
        {value ? (
          <button
            type="button"
            className="btn sm icon"
            title={t('inspector.openCalled', { task: value })}
            aria-label={t('inspector.openCalled', { task: value })}
            onClick={() => navigate({ name: 'editor', task: value })}
            data-testid={`${p.testid}.open`}
          >
            <Icon name="call" size={14} />
          </button>
        ) : null}
      </div>
    </FieldShell>
  );
}

export function ConceptsInput({
  value,
  set,
  testid,
}: {
  value: readonly string[];
  set: (v: string[]) => void;
  testid: string;
}) {
  const groups = usePickerGroups([], ['concepts'], false);
  return (
    <div className="row" style={{ flexWrap: 'wrap' }}>
      {value.map((c) => (
        <span className="chip" key={c}>
          {c}
          <button type="button" aria-label={`remove ${c}`} onClick={() => set(value.filter((x) => x !== c))}>
            <Icon name="x" size={11} />
          </button>
        </span>
      ))}
      <Picker groups={groups} onPick={(c) => !value.includes(c) && set([...value, c])} testid={testid} />
    </div>
  );
}

function ConceptsField(p: FieldProps) {
  return (
    <FieldShell field={p.field} issues={p.issues}>
      <ConceptsInput
        value={Array.isArray(p.value) ? (p.value as string[]) : []}
        set={(v) => p.set(v)}
        testid={p.testid}
      />
    </FieldShell>
  );
}

function SkillInputsField(p: FieldProps) {
  const inputId = useId();
  const lang = useLang((s) => s.lang);
  if (p.field.type !== 'skill-inputs') return null;
  const inputs: readonly SkillInput[] = p.field.inputs;
  const value = isRecord(p.value) ? (p.value as Record<string, string>) : {};
  const set = (name: string, v: string) => {
    const next = { ...value };
    if (v === '') delete next[name];
    else next[name] = v;
    p.set(next);
  };
  return (
    <div className="field-set">
      {inputs.map((i) => (
        <div className="field" key={i.name}>
          <label htmlFor={`${inputId}-${i.name}`}>
            {say(i.label, lang)}
            {i.required ? <span className="req">*</span> : null}
            <span className="muted mono">{i.expects}</span>
          </label>
          <ExpressionInput
            id={`${inputId}-${i.name}`}
            value={value[i.name] ?? ''}
            set={(v) => set(i.name, v)}
            scope={p.scope}
            expects={i.expects}
            testid={`${p.testid}.${i.name}`}
            invalid={p.issues.length > 0 && !(i.name in value)}
          />
          <div className="help">{say(i.description, lang)}</div>
        </div>
      ))}
      {keyed(p.issues, (m) => m).map(({ key, item: m }) => (
        <div className="error-text" key={key}>
          {m}
        </div>
      ))}
    </div>
  );
}

function CallArgumentsField(p: FieldProps) {
  const library = useScenario((s) => s.library);
  const value = isRecord(p.value) ? (p.value as Record<string, string>) : {};
  const ref = typeof p.extra?.calledTask === 'string' ? p.extra.calledTask : undefined;
  // The called task's parameters, as the server lists them (GET /api/library).
  const params = (ref ? (library.find((e) => e.id === ref)?.parameters ?? []) : []) as readonly (Parameter & {
    optional?: boolean;
  })[];
  const names = [...new Set([...params.map((x) => x.name), ...Object.keys(value)])];
  const set = (name: string, v: string) => {
    const next = { ...value };
    if (v === '') delete next[name];
    else next[name] = v;
    p.set(next);
  };
  const inputId = useId();
  return (
    <FieldShell field={p.field} issues={p.issues}>
      {names.map((name) => {
        const param = params.find((x) => x.name === name);
        return (
          <div className="field" key={name} style={{ marginBottom: 8 }}>
            <label className="sub" htmlFor={`${inputId}-${name}`}>
              <span className="mono">{name}</span>
              {param && !param.optional ? <span className="req">*</span> : null}
              {param ? <span className="muted">{param.type}</span> : null}
            </label>
            <ExpressionInput
              id={`${inputId}-${name}`}
              value={value[name] ?? ''}
              set={(v) => set(name, v)}
              scope={p.scope}
              testid={`${p.testid}.${name}`}
            />
          </div>
        );
      })}
    </FieldShell>
  );
}

export const FIELD_WIDGETS: Readonly<Record<FieldDescriptor['type'], ((p: FieldProps) => ReactNode) | undefined>> = {
  expression: ExpressionField,
  'location-term': LocationTermField,
  template: TemplateField,
  enum: EnumField,
  number: NumberField,
  boolean: BooleanField,
  text: TextField,
  skill: SkillField,
  'task-ref': TaskRefField,
  concepts: ConceptsField,
  'skill-inputs': SkillInputsField,
  'call-arguments': CallArgumentsField,
  // Structured editors live in their own modules (filled in by Inspector.tsx).
  parameters: undefined,
  sentences: undefined,
  'computation-steps': undefined,
  branches: undefined,
};
