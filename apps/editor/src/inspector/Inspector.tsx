import { useEffect, useMemo, useState, type ReactNode } from 'react';
import type { TaskNode } from '@skillflow/core';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import { useEditor } from '../store/editorStore.ts';
import { handlesOf, kindOf, readNodeField, say, spokenField, type FieldDescriptor } from '../model/registry.ts';
import { connectChanges, renameChange, updateNodeFieldChanges } from '../model/edits.ts';
import { edgeId } from '../canvas/toFlow.ts';
import type { Problem } from '../problems/problems.ts';
import { FIELD_WIDGETS, type FieldProps } from './fields.tsx';
import { BranchesField, ParametersField, SentencesField, StepsField } from './structured.tsx';
import { variablesInScope } from './scope.ts';
import { SpokenTranslations } from './SpokenTranslations.tsx';

const samePrefix = (path: readonly (string | number)[] | undefined, prefix: readonly (string | number)[]) =>
  !!path && prefix.every((p, i) => path[i] === p);

/**
 * The selected node's form, generated from its kind's field descriptors (one widget per field
 * type), with the problems that point into each field shown under it.
 */
export function Inspector({ problems }: { readonly problems: readonly Problem[] }) {
  const t = useT();
  const { task, selectedNodes, selectedEdges, apply } = useEditor();
  let body: ReactNode;
  if (!task) body = null;
  else if (selectedNodes.length === 1 && task.nodes.some((n) => n.id === selectedNodes[0])) {
    const node = task.nodes.find((n) => n.id === selectedNodes[0])!;
    body = (
      <NodeForm
        key={node.id}
        node={node}
        problems={problems.filter((p) => p.node === node.id || p.edgeSource === node.id)}
      />
    );
  } else if (selectedNodes.length > 1) {
    body = (
      <div className="empty" data-testid="inspector.many">
        <p>{t('inspector.many', { n: selectedNodes.length })}</p>
      </div>
    );
  } else if (selectedEdges.length === 1) {
    const owner = task.nodes.find((n) => handlesOf(n).some((h) => edgeId(n.id, h.id) === selectedEdges[0]));
    const h = owner ? handlesOf(owner).find((x) => edgeId(owner.id, x.id) === selectedEdges[0]) : undefined;
    body =
      owner && h ? (
        <EdgeInfo
          label={h.label}
          source={owner.id}
          target={h.target ?? ''}
          onDisconnect={() => apply(connectChanges(task, owner.id, h.id, undefined), { select: [] })}
        />
      ) : null;
  } else
    body = (
      <div className="empty" data-testid="inspector.nothing">
        <Icon name="pointer" size={32} />
        <p>{t('inspector.nothing')}</p>
      </div>
    );
  return (
    <aside className="inspector" data-testid="inspector" onBlur={() => useEditor.getState().seal()}>
      <div className="panel-head">
        <span className="grow">{t('inspector.title')}</span>
      </div>
      <div className="scroll">{body}</div>
    </aside>
  );
}

function EdgeInfo({
  label,
  source,
  target,
  onDisconnect,
}: {
  label: { en: string; de: string };
  source: string;
  target: string;
  onDisconnect: () => void;
}) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  return (
    <div className="inspector-body" data-testid="inspector.edge">
      <p>{t('inspector.edge', { label: say(label, lang), source, target })}</p>
      <button type="button" className="btn sm danger" onClick={onDisconnect} data-testid="inspector.edge.disconnect">
        <Icon name="x" size={14} />
        {t('inspector.disconnect')}
      </button>
    </div>
  );
}

function IdField({ node }: { readonly node: TaskNode }) {
  const t = useT();
  const { task, apply } = useEditor();
  const [value, setValue] = useState<string>(node.id);
  useEffect(() => setValue(node.id), [node.id]);
  const taken = value !== node.id && !!task?.nodes.some((n) => n.id === value);
  const problem = !value.trim() ? t('inspector.idInvalid') : taken ? t('inspector.idTaken', { id: value }) : null;
  const commit = () => {
    if (problem || value === node.id) {
      setValue(node.id);
      return;
    }
    apply([renameChange(node.id, value)], { select: [value] });
  };
  return (
    <div className="field">
      <label htmlFor="inspector-id">{t('inspector.id')}</label>
      <input
        id="inspector-id"
        className={`input mono ${problem ? 'invalid' : ''}`}
        value={value}
        spellCheck={false}
        onChange={(e) => setValue(e.target.value)}
        onBlur={commit}
        onKeyDown={(e) => e.key === 'Enter' && commit()}
        data-testid="inspector.field.id"
      />
      {problem ? <div className="error-text">{problem}</div> : null}
    </div>
  );
}

function NodeForm({ node, problems }: { readonly node: TaskNode; readonly problems: readonly Problem[] }) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const { task, apply } = useEditor();
  const kind = kindOf(node);
  const scope = useMemo(() => (task ? variablesInScope(task) : []), [task]);
  const fields = kind.fields(node);
  const spokenKey = spokenField(node)?.path.join('.');
  const used = new Set<string>();
  const render = (field: FieldDescriptor) => {
    const key = field.path.join('.');
    const prefix = ['nodes', node.id, ...field.filePath];
    const issues = problems.filter((p) => samePrefix(p.path, prefix) && !(p.path!.length === 2 && prefix.length > 2));
    issues.forEach((p) => {
      used.add(p.id);
    });
    const set = (value: unknown) => {
      const current = useEditor.getState().task;
      if (!current?.nodes.some((n) => n.id === node.id)) return;
      apply(updateNodeFieldChanges(current, node.id, field.path, value), { key: `${node.id}:${key}` });
    };
    const taskRef = fields.find((f) => f.type === 'task-ref');
    const props: FieldProps = {
      node,
      field,
      value: readNodeField(node, field.path),
      set,
      scope,
      issues: issues.map((p) => p.message),
      testid: `inspector.field.${key}`,
      ...(taskRef ? { extra: { calledTask: readNodeField(node, taskRef.path) } } : {}),
    };
    let widget: ReactNode;
    if (field.type === 'parameters') widget = <ParametersField {...props} />;
    else if (field.type === 'sentences') widget = <SentencesField {...props} />;
    else if (field.type === 'computation-steps') widget = <StepsField {...props} />;
    else if (field.type === 'branches') widget = <BranchesField {...props} nodes={task?.nodes ?? []} />;
    else {
      const W = FIELD_WIDGETS[field.type];
      widget = W ? <W {...props} /> : null;
    }
    // The source text is edited here; its other languages are shown beside it (edited in the Wörter tab).
    const spoken = task && spokenKey === key && typeof props.value === 'string';
    return (
      <div key={key}>
        {widget}
        {spoken ? <SpokenTranslations task={task.id} node={node.id} source={props.value as string} /> : null}
      </div>
    );
  };
  const rendered = fields.map(render);
  const rest = problems.filter((p) => !used.has(p.id));
  const handles = handlesOf(node);
  return (
    <div className="inspector-body" data-testid={`inspector.node.${node.id}`}>
      <div className="inspector-kind" style={{ '--kind-colour': kind.palette.colour } as React.CSSProperties}>
        <span className="kind-icon">
          <Icon name={kind.palette.icon} size={18} />
        </span>
        <div style={{ minWidth: 0 }}>
          <div className="kind-name">{say(kind.palette.label, lang)}</div>
          <div className="kind-help">{say(kind.palette.help, lang)}</div>
        </div>
      </div>
      {rest.length ? (
        <div className="inspector-problems" data-testid="inspector.problems">
          {rest.map((p) => (
            <div key={p.id} className={`problem-line ${p.severity}`}>
              <Icon name={p.severity === 'error' ? 'error' : 'warning'} size={13} />
              <span>{p.message}</span>
            </div>
          ))}
        </div>
      ) : null}
      <IdField node={node} />
      {rendered}
      {handles.length ? (
        <>
          <div className="field-group">{t('inspector.transitions')}</div>
          <ul className="transitions">
            {handles
              .filter((h) => !fields.some((f) => f.filePath[0] === h.path[0] && f.type !== 'text'))
              .map((h) => (
                <li key={h.id}>
                  <span className="muted">{say(h.label, lang)}</span>
                  <select
                    className={`select mono ${h.required && !h.target ? 'invalid' : ''}`}
                    value={h.target ?? ''}
                    onChange={(e) => {
                      const current = useEditor.getState().task;
                      if (current) apply(connectChanges(current, node.id, h.id, e.target.value || undefined));
                    }}
                    data-testid={`inspector.transition.${h.id}`}
                  >
                    <option value="">{h.adds ? '+' : t('inspector.unconnected')}</option>
                    {(task?.nodes ?? [])
                      .filter((n) => n.id !== node.id)
                      .map((n) => (
                        <option key={n.id} value={n.id}>
                          {n.id}
                        </option>
                      ))}
                  </select>
                </li>
              ))}
          </ul>
        </>
      ) : null}
    </div>
  );
}
