import { useEffect, useMemo, useRef, useState } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useT } from '../i18n/useT.ts';
import { focusOnMount } from '../shell/focusOnMount.ts';

export interface PickerOption {
  readonly value: string;
  readonly label: string;
  readonly hint?: string;
}
export interface PickerGroup {
  readonly title: string;
  readonly options: readonly PickerOption[];
}

/**
 * A button that opens a filtered, grouped list (variables in scope, KB instances, locations,
 * concepts, tasks) and hands back the chosen value.
 */
export function Picker({
  groups,
  onPick,
  testid,
  label,
}: {
  readonly groups: readonly PickerGroup[];
  readonly onPick: (v: string) => void;
  readonly testid: string;
  readonly label?: string;
}) {
  const t = useT();
  const [open, setOpen] = useState(false);
  const [q, setQ] = useState('');
  const ref = useRef<HTMLDivElement>(null);
  useEffect(() => {
    if (!open) return;
    const onDown = (e: MouseEvent) => !ref.current?.contains(e.target as Node) && setOpen(false);
    document.addEventListener('mousedown', onDown);
    return () => document.removeEventListener('mousedown', onDown);
  }, [open]);
  const shown = useMemo(() => {
    const s = q.trim().toLowerCase();
    return groups
      .map((g) => ({
        ...g,
        options: g.options
          .filter((o) => !s || o.label.toLowerCase().includes(s) || o.value.toLowerCase().includes(s))
          .slice(0, 80),
      }))
      .filter((g) => g.options.length);
  }, [groups, q]);
  return (
    <div ref={ref} style={{ position: 'relative', flex: 'none' }}>
      <button
        type="button"
        className="btn sm icon"
        onClick={() => setOpen(!open)}
        title={label ?? t('inspector.pick')}
        aria-label={label ?? t('inspector.pick')}
        data-testid={`${testid}.pick`}
      >
        <Icon name="chevron-down" size={14} />
      </button>
      {open ? (
        <div className="menu picker" style={{ right: 0, top: 30 }} data-testid={`${testid}.picker`}>
          <input
            className="input"
            ref={focusOnMount}
            placeholder={t('inspector.pick')}
            value={q}
            onChange={(e) => setQ(e.target.value)}
          />
          <div className="picker-list">
            {shown.map((g) => (
              <div key={g.title}>
                <div className="picker-group">{g.title}</div>
                {g.options.map((o) => (
                  <button
                    type="button"
                    key={g.title + o.value}
                    onClick={() => {
                      onPick(o.value);
                      setOpen(false);
                      setQ('');
                    }}
                    data-testid={`${testid}.option.${o.value}`}
                  >
                    <span className="grow">{o.label}</span>
                    {o.hint ? <span className="muted mono">{o.hint}</span> : null}
                  </button>
                ))}
              </div>
            ))}
          </div>
        </div>
      ) : null}
    </div>
  );
}
