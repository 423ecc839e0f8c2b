import { Icon } from '../icons/Icon.tsx';
import { WORKER_ROW } from './planView.ts';
import { useT } from '../i18n/useT.ts';
import type { MessageKey } from '../i18n/messages.ts';
import { useCanvasOverlay } from './overlayStore.ts';
import './studio-canvas.css';

/**
 * A plan's or a run's marks on one node card (rendered inside the card by the canvas): robot chips
 * in the robots' colours and bound locations above it, refusals as a badge, the run state as a
 * frame around it, a blocked task's choices under it.
 */
export function CanvasOverlay({ id }: { readonly id: string }) {
  const t = useT();
  const o = useCanvasOverlay((s) => s.nodes[id]);
  const dim = useCanvasOverlay((s) => s.dim);
  const resolve = useCanvasOverlay((s) => s.resolve);
  if (!o && !dim) return null;
  const dimmed = dim && !o?.highlighted;
  return (
    <>
      {dimmed ? <div className="ov-veil" /> : null}
      {o?.highlighted && dim ? <div className="ov-path" data-testid={`canvas.node.${id}.path`} /> : null}
      {o?.state ? (
        <div
          className={`ov-frame ov-${o.state}`}
          data-testid={`canvas.node.${id}.run`}
          data-run-state={o.state}
          title={t(`run.state.${o.state}` as MessageKey)}
        />
      ) : null}
      {o?.state === 'done' ? (
        <span className="ov-done" aria-hidden>
          <Icon name="check" size={11} />
        </span>
      ) : null}
      {o && (o.robots?.length || o.bindings?.length) ? (
        <div className="ov-chips" data-testid={`canvas.node.${id}.plan`}>
          {o.robots?.map((r) => (
            <span
              key={r.id}
              className="ov-robot"
              style={{ background: r.colour }}
              data-robot={r.id}
              title={t('try.robotOnNode', { robot: r.name })}
            >
              <Icon name={r.id === WORKER_ROW ? 'interaction' : 'robot'} size={11} />
              {r.name}
            </span>
          ))}
          {o.bindings?.map((b) => (
            <span
              key={b.variable}
              className="ov-binding"
              title={t('try.bindingHelp', { variable: b.variable, location: b.location })}
            >
              <Icon name="location" size={11} />
              <span className="mono">{b.variable}</span> = {b.location}
            </span>
          ))}
        </div>
      ) : null}
      {o?.refusals?.length ? (
        <span
          className="ov-refusals"
          title={o.refusals.map((r) => `${r.robot}: ${r.reason}`).join('\n')}
          data-testid={`canvas.node.${id}.refusals`}
        >
          <Icon name="x" size={11} />
          {o.refusals.length}
        </span>
      ) : null}
      {o?.detail || o?.choices ? (
        <div className={`ov-below ${o.choices ? 'blocked' : ''}`} data-testid={`canvas.node.${id}.detail`}>
          {o.detail ? <div className="ov-detail">{o.detail}</div> : null}
          {o.choices ? (
            <div className="ov-choices nodrag nopan" data-testid={`canvas.node.${id}.choices`}>
              <div className="ov-reason">{o.choices.reason}</div>
              <div className="row">
                {o.choices.options.map((a) => (
                  <button
                    type="button"
                    key={a}
                    className={`btn sm ${a === 'abort' ? 'danger' : a === 'retry' ? 'primary' : ''}`}
                    disabled={!resolve}
                    onClick={() => resolve?.(a)}
                    data-testid={`run.resolve.${a}`}
                  >
                    {t(`run.resolve.${a}` as MessageKey)}
                  </button>
                ))}
              </div>
            </div>
          ) : null}
        </div>
      ) : null}
    </>
  );
}
