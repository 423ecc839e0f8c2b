import { useMemo, useState } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import { useEditor } from '../store/editorStore.ts';
import { useCatalogue } from '../store/catalogue.ts';
import { nameOf, useKbModel } from '../kb/kbModel.ts';
import { useTry } from './tryStore.ts';
import { formatSeconds, ganttRows, topNodeOf } from './planView.ts';
import { Gantt } from './Gantt.tsx';
import { robotColour } from './robotColours.ts';
import { useFleetOrder } from './useFleetOrder.ts';

/**
 * The chosen plan over time under the canvas: the Gantt chart of the Try panel's plan, collapsible.
 * Clicking an action selects its node.
 */
export function PlanDock() {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const task = useEditor((s) => s.task);
  const select = useEditor((s) => s.select);
  const requestView = useEditor((s) => s.requestView);
  const result = useTry((s) => s.result);
  const open = useTry((s) => s.open);
  const kb = useKbModel((s) => s.kb);
  const names = useCatalogue();
  const fleet = useFleetOrder();
  const [shown, setShown] = useState(true);
  const plan = open && result && task && result.task === task.id && result.answer.ok ? result.answer.plan : null;
  const chart = useMemo(() => (plan ? ganttRows(plan) : null), [plan]);
  if (!plan || !chart) return null;
  const travelS = chart.rows.reduce((n, r) => n + r.travelS, 0);
  return (
    <section className={`plan-dock ${shown ? 'open' : ''}`} data-testid="plan.dock">
      <button type="button" className="panel-head" onClick={() => setShown(!shown)} aria-expanded={shown}>
        <Icon name={shown ? 'chevron-down' : 'chevron-right'} size={14} />
        <span>{t('gantt.title')}</span>
        <span className="badge neutral">{formatSeconds(chart.endS)}</span>
        {plan.travel ? (
          <span className="badge neutral">{t('gantt.travelTotal', { time: formatSeconds(travelS) })}</span>
        ) : (
          <span className="badge warning">{t('gantt.noTravel')}</span>
        )}
        <span className="grow" />
      </button>
      {shown ? (
        <div className="scroll">
          <Gantt
            rows={chart.rows}
            endS={chart.endS}
            colour={(r) => robotColour(r, fleet)}
            name={(id) => nameOf(kb, id, lang)}
            skillLabel={names.skillLabel}
            onStep={(key) => {
              const id = topNodeOf(key);
              select([id]);
              requestView({ kind: 'focus', ids: [id] });
            }}
          />
        </div>
      ) : null}
    </section>
  );
}
