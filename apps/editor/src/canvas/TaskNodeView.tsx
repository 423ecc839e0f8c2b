import { memo, type CSSProperties } from 'react';
import { Handle, Position, type NodeProps } from '@xyflow/react';
import { Icon } from '../icons/Icon.tsx';
import { CONTAINER } from './geometry.ts';
import type { HandleView, TaskFlowNode, TaskNodeData } from './toFlow.ts';
import { CanvasOverlay } from '../try/CanvasOverlay.tsx';
import { keyed } from '../shell/keyed.ts';

function MarksBadge({ data }: { readonly data: TaskNodeData }) {
  const m = data.marks;
  if (!m || (m.errors.length === 0 && m.warnings.length === 0)) return null;
  const error = m.errors.length > 0;
  const all = [...m.errors, ...m.warnings];
  return (
    <span
      className={`tnode-marks ${error ? 'error' : 'warning'}`}
      title={all.join('\n')}
      data-testid={`canvas.node.${data.node.id}.problems`}
    >
      <Icon name={error ? 'error' : 'warning'} size={12} />
      {all.length}
    </span>
  );
}

function OutHandle({
  nodeId,
  h,
  style,
}: {
  readonly nodeId: string;
  readonly h: HandleView;
  readonly style: CSSProperties;
}) {
  const cls = [
    'thandle',
    `thandle-${h.kind}`,
    h.connected ? 'connected' : 'open',
    h.problem ? 'faulty' : '',
    h.adds ? 'adds' : '',
  ].join(' ');
  return (
    <Handle
      type="source"
      position={Position.Right}
      id={h.id}
      className={cls}
      style={style}
      data-testid={`canvas.handle.${nodeId}.${h.id}`}
      title={h.label}
    />
  );
}

/** A node card: kind colour and icon, title, key parameters, one labelled handle per transition. */
export const TaskNodeView = memo(function TaskNodeView({ id, data, selected }: NodeProps<TaskFlowNode>) {
  const errors = (data.marks?.errors.length ?? 0) > 0;
  const warnings = !errors && (data.marks?.warnings.length ?? 0) > 0;
  return (
    <div
      className={`tnode ${selected ? 'selected' : ''} ${errors ? 'has-errors' : ''} ${warnings ? 'has-warnings' : ''}`}
      style={{ '--kind-colour': data.colour, width: data.width, height: data.height } as CSSProperties}
      data-testid={`canvas.node.${id}`}
      data-kind={data.node.type}
    >
      {data.inputY !== null ? (
        <Handle
          type="target"
          position={Position.Left}
          id="in"
          className="thandle thandle-in"
          style={{ top: data.inputY }}
        />
      ) : null}
      <div className="tnode-header">
        <span className="tnode-icon">
          <Icon name={data.icon} size={14} />
        </span>
        <span className="tnode-kind">{data.header}</span>
        <MarksBadge data={data} />
      </div>
      <div className="tnode-title" title={data.idHint ? `${data.title} (${data.idHint})` : data.title}>
        <span className="text">{data.title}</span>
        {data.idHint ? <span className="tnode-id">{data.idHint}</span> : null}
      </div>
      {keyed(data.lines, (l) => `${l.label ?? ''}:${l.value}`).map(({ key, item: l }) => (
        <div
          className="tnode-line"
          key={key}
          title={l.label ? `${l.label}: ${l.value}` : l.tagTitle ? `${l.value}\n${l.tagTitle}` : l.value}
        >
          {l.icon ? <Icon name={l.icon} size={12} /> : null}
          {l.label ? <span className="k">{l.label}</span> : null}
          <span className={`v ${l.mono ? 'mono' : ''}`}>{l.value}</span>
          {l.tag ? (
            <span className="lang-pill tnode-lang" title={l.tagTitle} data-testid={`canvas.node.${id}.lang`}>
              {l.tag}
            </span>
          ) : null}
        </div>
      ))}
      {data.handles.length ? (
        <div className="tnode-handles">
          {data.handles.map((h) => (
            <div className={`tnode-handle-row ${h.problem ? 'faulty' : ''} ${h.connected ? '' : 'open'}`} key={h.id}>
              <span>{h.label}</span>
              <OutHandle nodeId={id} h={h} style={{ top: h.y }} />
            </div>
          ))}
        </div>
      ) : null}
      <CanvasOverlay id={id} />
    </div>
  );
});

/** A skill selector or parallel node: a box around its branches, branch handles on the inside left. */
export const ContainerNodeView = memo(function ContainerNodeView({ id, data, selected }: NodeProps<TaskFlowNode>) {
  const errors = (data.marks?.errors.length ?? 0) > 0;
  const branch = data.handles.filter((h) => h.kind === 'branch');
  const out = data.handles.filter((h) => h.kind !== 'branch');
  return (
    <div
      className={`tcontainer ${selected ? 'selected' : ''} ${errors ? 'has-errors' : ''}`}
      style={{ '--kind-colour': data.colour, width: data.width, height: data.height } as CSSProperties}
      data-testid={`canvas.node.${id}`}
      data-kind={data.node.type}
    >
      <Handle
        type="target"
        position={Position.Left}
        id="in"
        className="thandle thandle-in"
        style={{ top: CONTAINER.header / 2 }}
      />
      <div className="container-header">
        <span className="tnode-icon">
          <Icon name={data.icon} size={14} />
        </span>
        <span className="tnode-kind">{data.header}</span>
        <span className="container-title">{data.title}</span>
        <MarksBadge data={data} />
        {out.map((h) => (
          <span className="container-out" key={h.id}>
            {h.label}
            <OutHandle nodeId={id} h={h} style={{ top: h.y }} />
          </span>
        ))}
      </div>
      {branch.map((h) => (
        <div
          className={`container-branch ${h.adds ? 'adds' : ''} ${h.problem ? 'faulty' : ''}`}
          key={h.id}
          style={{ top: h.y }}
        >
          <span>{h.adds ? `+ ${h.label}` : h.label}</span>
          <OutHandle nodeId={id} h={h} style={{ top: '50%', left: CONTAINER.handleColumn - 22 }} />
        </div>
      ))}
      <CanvasOverlay id={id} />
    </div>
  );
});
