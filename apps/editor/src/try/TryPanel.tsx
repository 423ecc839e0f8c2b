import { useEffect, useMemo, useState } from 'react';
import { entryOf, withDisplayNames, type NamedArgument, type Parameter, type TaskDefinition } from '@skillflow/core';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import { useEditor } from '../store/editorStore.ts';
import { useScenario } from '../store/scenarioStore.ts';
import { navigate } from '../app/router.ts';
import { Picker, type PickerGroup } from '../inspector/Picker.tsx';
import {
  studio,
  type PlanIssueWire,
  type PlanWire,
  type Preflight,
  type PreflightPath,
  type RefusalWire,
  type RunnerUpWire,
} from '../api/studio.ts';
import { fingerprint, toFileData } from '../model/fileData.ts';
import { nameOf, useKbModel, useLoadedKb, wordsOf } from '../kb/kbModel.ts';
import { useTry, type TryResult } from './tryStore.ts';
import { clearOverlay, useCanvasOverlay, type NodeOverlay } from './overlayStore.ts';
import {
  formatSeconds,
  nodeKeyLabel,
  pathNodes,
  planByNode,
  planRobots,
  runnerUpDifference,
  textIn,
  topNodeOf,
  WORKER_COLOUR,
  WORKER_ROW,
} from './planView.ts';
import { robotColour } from './robotColours.ts';
import { useFleetOrder } from './useFleetOrder.ts';
import { refusalText } from './refusalText.ts';
import { issueTitle } from './issueTitle.ts';
import type { Lang } from '../i18n/messages.ts';
import './studio.css';
import { keyed } from '../shell/keyed.ts';

/**
 * Try a task before anyone asks for it: its parameters as a form (names and synonyms from the KB
 * accepted), the oracle, then the plan of the graph as drawn — robots on the nodes, refusals where
 * they happened, the runners-up and why they lost, every path of the task in a pre-flight — and
 * "Run" on the connected fleet.
 */
export function TryPanel() {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const task = useEditor((s) => s.task);
  const dirty = useEditor((s) => s.dirty);
  const { busy, error, result, answers, oracle, setOracle, setOpen, plan, path, selectPath } = useTry();
  const kbStatus = useKbModel((s) => s.status);
  const kb = useLoadedKb();
  const robots = useScenario((s) => s.robots);
  const fleet = useFleetOrder();
  const [starting, setStarting] = useState<string | null>(null);

  const current = result && task && result.task === task.id ? result : null;
  const stale = !!current && !!task && fingerprint(toFileData(task)) !== current.graph;

  // The plan (or the selected pre-flight path) on the canvas while the panel shows it.
  useEffect(() => {
    if (!task || !current) {
      clearOverlay();
      return;
    }
    const name = (id: string) => nameOf(kb, id, lang);
    useCanvasOverlay.setState(
      overlayOf(current, task, path, fleet, name, t('gantt.worker'), (r) => refusalText(r, t, name, kb, lang)),
    );
  }, [current, task, path, fleet, kb, lang, t]);
  useEffect(() => () => clearOverlay(), []);

  if (!task) return null;
  const entry = entryOf(task);
  const parameters = entry?.parameters ?? [];
  const online = robots.filter((r) => (r as { ready?: boolean }).ready ?? r.online).length;

  const run = async () => {
    if (!current) return;
    setStarting('starting');
    try {
      const r = await studio.startRun(task.id, current.args);
      navigate({ name: 'run', id: r.id });
    } catch (e) {
      setStarting((e as Error).message);
    }
  };

  return (
    <aside className="inspector try-panel" data-testid="try" data-answers={answers} aria-busy={busy}>
      <div className="panel-head">
        <Icon name="flask" size={14} />
        <span className="grow">{t('try.title', { task: task.id })}</span>
        <button
          type="button"
          className="btn ghost sm icon"
          onClick={() => setOpen(false)}
          title={t('try.close')}
          aria-label={t('try.close')}
          data-testid="try.close"
        >
          <Icon name="x" size={14} />
        </button>
      </div>
      <div className="scroll">
        <div className="inspector-body">
          {!entry?.callable ? <p className="try-note">{t('try.notCallable')}</p> : null}
          <form
            onSubmit={(e) => {
              e.preventDefault();
              void plan(task, dirty);
            }}
          >
            {parameters.length === 0 ? <p className="muted">{t('try.noParameters')}</p> : null}
            {parameters.map((p) => (
              <ArgumentField
                key={p.name}
                task={task.id}
                parameter={p}
                named={namedIn(
                  current?.named.find((n) => n.parameter === p.name),
                  kb,
                  lang,
                )}
                problem={argumentProblem(current?.answer.ok === false ? current.answer.issue : undefined, p.name)}
              />
            ))}
            <div className="field">
              <div className="field-label">{t('try.oracle')}</div>
              <fieldset className="segmented" aria-label={t('try.oracle')}>
                <button
                  type="button"
                  aria-pressed={oracle === 'model'}
                  className={oracle === 'model' ? 'on' : ''}
                  onClick={() => setOracle('model')}
                  data-testid="try.oracle.model"
                >
                  {t('try.oracle.model')}
                </button>
                <button
                  type="button"
                  aria-pressed={oracle === 'fleet'}
                  className={oracle === 'fleet' ? 'on' : ''}
                  onClick={() => setOracle('fleet')}
                  data-testid="try.oracle.fleet"
                >
                  {t('try.oracle.fleet', { n: online })}
                </button>
              </fieldset>
              <div className="help">{oracle === 'model' ? t('try.oracle.modelHelp') : t('try.oracle.fleetHelp')}</div>
            </div>
            <div className="row try-actions">
              <button
                type="submit"
                className="btn primary"
                disabled={busy || kbStatus === 'loading'}
                data-testid="try.plan"
              >
                <Icon name="flask" size={14} />
                {busy ? t('try.planning') : t('try.plan')}
              </button>
              {entry?.callable ? (
                <button
                  type="button"
                  className="btn"
                  disabled={!current?.answer.ok || dirty || stale || starting === 'starting'}
                  title={
                    dirty ? t('try.run.saveFirst') : !current?.answer.ok ? t('try.run.planFirst') : t('try.run.help')
                  }
                  onClick={() => void run()}
                  data-testid="try.run"
                >
                  <Icon name="start-run" size={14} />
                  {t('try.run')}
                </button>
              ) : null}
            </div>
            {dirty ? <p className="help">{t('try.run.saveFirst')}</p> : null}
            {starting && starting !== 'starting' ? (
              <p className="error-text">{t('try.run.failed', { message: starting })}</p>
            ) : null}
          </form>
          {error ? (
            <div className="try-error" data-testid="try.error">
              {t('try.failed', { message: error })}
            </div>
          ) : null}
          {current ? (
            <ResultView result={current} stale={stale} task={task} fleet={fleet} path={path} onPath={selectPath} />
          ) : null}
        </div>
      </div>
    </aside>
  );
}

/** How the page read an argument, by the name in the page's language (the KB's, not the resolver's default). */
function namedIn(
  n: NamedArgument | undefined,
  kb: ReturnType<typeof useKbModel.getState>['kb'],
  lang: Lang,
): string | undefined {
  return n ? nameOf(kb, n.id, lang) : undefined;
}

function argumentProblem(issue: PlanIssueWire | undefined, parameter: string): string | undefined {
  return issue?.arguments?.find((a) => a.parameter === parameter)?.message;
}

/** One parameter: free text (a name or synonym is fine), with the KB's candidates to pick from. */
function ArgumentField({
  task,
  parameter: p,
  named,
  problem,
}: {
  task: string;
  parameter: Parameter;
  named: string | undefined;
  problem: string | undefined;
}) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const kb = useKbModel((s) => s.kb);
  const value = useTry((s) => s.args[task]?.[p.name] ?? '');
  const setArg = useTry((s) => s.setArg);
  const groups = useMemo((): PickerGroup[] => {
    if (p.type === 'enum')
      return [{ title: t('try.values'), options: (p.values ?? []).map((v) => ({ value: v, label: v })) }];
    if (!kb) return [];
    if (p.type === 'location')
      return [
        {
          title: t('inspector.group.locations'),
          options: [...kb.getLocations()].map((l) => ({
            value: nameOf(kb, l.id, lang),
            label: nameOf(kb, l.id, lang),
            hint: l.id,
          })),
        },
      ];
    if (p.type === 'object') {
      const fits = [...kb.getInstances()].filter(
        (i) => !kb.getLocation(i.id) && !kb.getRobot(i.id) && p.concepts.every((c) => kb.isA(i.id, c)),
      );
      return [
        {
          title: p.concepts.join(' ∧ ') || t('inspector.group.instances'),
          options: fits.map((i) => ({
            value: nameOf(kb, i.id, lang),
            label: nameOf(kb, i.id, lang),
            hint: wordsOf(kb, i.id, lang).slice(1, 3).join(', ') || i.id,
          })),
        },
      ];
    }
    return [];
  }, [p, kb, lang, t]);
  const id = `try-arg-${p.name}`;
  return (
    <div className="field">
      <label htmlFor={id}>
        {p.label || p.name}
        {!p.optional ? <span className="req">*</span> : null}
        <span className="muted">{p.type === 'object' && p.concepts.length ? p.concepts.join(', ') : p.type}</span>
      </label>
      <div className="row">
        <input
          id={id}
          className={`input grow ${problem ? 'invalid' : ''}`}
          value={value}
          inputMode={p.type === 'number' ? 'decimal' : undefined}
          placeholder={p.type === 'object' || p.type === 'location' ? t('try.namePlaceholder') : ''}
          onChange={(e) => setArg(task, p.name, e.target.value)}
          data-testid={`try.arg.${p.name}`}
        />
        {groups.length ? (
          <Picker groups={groups} onPick={(v) => setArg(task, p.name, v)} testid={`try.arg.${p.name}`} />
        ) : null}
      </div>
      {problem ? (
        <div className="error-text">{problem}</div>
      ) : named && named !== value.trim() ? (
        <div className="ok-text">{t('try.understood', { name: named })}</div>
      ) : null}
    </div>
  );
}

/** The canvas overlay of a result: the plan's robots, bindings and refusals, or the selected path. */
function overlayOf(
  result: TryResult,
  task: TaskDefinition,
  path: number | null,
  fleet: readonly string[],
  name: (id: string) => string,
  worker: string,
  refusal: (r: RefusalWire) => string,
) {
  const nodes: Record<string, NodeOverlay> = {};
  const at = (id: string): NodeOverlay => (nodes[id] ??= {});
  if (result.answer.ok) {
    for (const [id, v] of planByNode(result.answer.plan, task)) {
      nodes[id] = {
        robots: v.robots.map((r) =>
          r === WORKER_ROW
            ? { id: r, name: worker, colour: WORKER_COLOUR }
            : { id: r, name: name(r), colour: robotColour(r, fleet) },
        ),
        bindings: v.bindings.map((b) => ({ variable: b.variable, location: name(b.location) })),
        refusals: v.refusals.map((r) => ({ robot: name(r.robot), reason: refusal(r) })),
      };
    }
  } else {
    // Nothing feasible: the actions of the segment no robot can do are what the canvas points at.
    for (const k of result.answer.issue.unmatched?.actions ?? []) {
      const id = topNodeOf(k);
      if (task.nodes.some((n) => n.id === id)) nodes[id] = { ...at(id), highlighted: true };
    }
  }
  let dim = !result.answer.ok && Object.keys(nodes).length > 0;
  const p =
    path !== null && result.preflight && 'paths' in result.preflight
      ? result.preflight.paths.find((x) => x.index === path)
      : undefined;
  if (p) {
    dim = true;
    for (const id of pathNodes(p, task)) nodes[id] = { ...at(id), highlighted: true };
  }
  return { task: task.id, nodes, dim, resolve: null };
}

function ResultView({
  result,
  stale,
  task,
  fleet,
  path,
  onPath,
}: {
  result: TryResult;
  stale: boolean;
  task: TaskDefinition;
  fleet: readonly string[];
  path: number | null;
  onPath: (i: number | null) => void;
}) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const kb = useKbModel((s) => s.kb);
  const a = result.answer;
  // The page's KB names things in the current language; the plan's own names cover what it does not know yet.
  const name = (id: string) => {
    const n = nameOf(kb, id, lang);
    return n === id && a.ok && a.plan.names?.[id] ? a.plan.names[id]! : n;
  };
  return (
    <div className="try-result" data-testid="try.result" data-ok={a.ok ? 'true' : 'false'}>
      <p className="try-basis" data-testid="try.basis">
        {t(result.unsaved ? 'try.basis.unsaved' : 'try.basis.saved')}{' '}
        {t(
          (a.ok && a.plan.basis ? a.plan.basis.oracle : result.oracle) === 'fleet'
            ? 'try.usedOracle.fleet'
            : 'try.usedOracle.model',
        )}
        {a.ok && a.plan.basis
          ? ` ${t('try.robotsConsidered', { robots: a.plan.basis.robots.map(name).join(', ') || '–' })}`
          : ''}
        {a.ok && a.plan.basis?.queuedS && Object.keys(a.plan.basis.queuedS).length ? (
          <span data-testid="try.queued">
            {' '}
            {t('try.queued', {
              list: Object.entries(a.plan.basis.queuedS)
                .map(([r, s]) => `${name(r)} ${formatSeconds(s)}`)
                .join(', '),
            })}
          </span>
        ) : null}
      </p>
      {stale ? (
        <p className="try-stale" data-testid="try.stale">
          <Icon name="warning" size={13} /> {t('try.stale')}
        </p>
      ) : null}
      {a.ok ? (
        <PlanSummary plan={a.plan} task={task} fleet={fleet} name={name} lang={lang} />
      ) : (
        <IssueView issue={a.issue} task={task} name={name} />
      )}
      <PreflightView preflight={result.preflight} task={task} path={path} onPath={onPath} />
    </div>
  );
}

function PlanSummary({
  plan,
  task,
  fleet,
  name,
  lang,
}: {
  plan: PlanWire;
  task: TaskDefinition;
  fleet: readonly string[];
  name: (id: string) => string;
  lang: Lang;
}) {
  const t = useT();
  const kb = useKbModel((s) => s.kb);
  const select = useEditor((s) => s.select);
  const requestView = useEditor((s) => s.requestView);
  const robots = planRobots(plan);
  const focus = (key: string) => {
    const id = topNodeOf(key);
    select([id]);
    requestView({ kind: 'focus', ids: [id] });
  };
  const refusals = plan.refusals ?? [];
  const byNode = new Map<string, RefusalWire[]>();
  for (const r of refusals) {
    const id = topNodeOf(r.key);
    const list = byNode.get(id) ?? [];
    if (!list.some((x) => x.robot === r.robot && x.reason === r.reason)) list.push(r);
    byNode.set(id, list);
  }
  const bindings = Object.entries(plan.bindings);
  return (
    <>
      <div className="try-figures">
        <div>
          <b data-testid="try.duration">{formatSeconds(plan.estimatedDurationS)}</b>
          <span>{t('try.duration')}</span>
        </div>
        <div>
          <b>{plan.cost.total.toFixed(1)}</b>
          <span>{t('try.cost')}</span>
        </div>
        <div>
          <b>{plan.steps.length}</b>
          <span>{t('try.actions')}</span>
        </div>
      </div>
      {robots.length ? <h3 className="try-h">{t('try.legend')}</h3> : null}
      <ul className="try-legend" data-testid="try.legend">
        {robots.map((r) => {
          const cost = plan.cost.perRobot.find((p) => p.robot === r);
          return (
            <li key={r} data-testid={`try.robot.${r}`}>
              <span className="swatch" style={{ background: robotColour(r, fleet) }} />
              <span className="grow">{name(r)}</span>
              {cost ? <span className="muted">{formatSeconds(cost.runtimeS)}</span> : null}
            </li>
          );
        })}
      </ul>
      {bindings.length ? (
        <>
          <h3 className="try-h">{t('try.bindings')}</h3>
          <ul className="try-list" data-testid="try.bindings">
            {bindings.map(([v, l]) => (
              <li key={v}>
                <span className="mono">{v}</span> = <b>{name(l)}</b>
              </li>
            ))}
          </ul>
        </>
      ) : null}
      <h3 className="try-h">
        {t('try.refusals', { n: refusals.length ? [...byNode.values()].reduce((n, l) => n + l.length, 0) : 0 })}
      </h3>
      {refusals.length === 0 ? (
        <p className="muted">{plan.refusals ? t('try.noRefusals') : t('try.refusalsMissing')}</p>
      ) : (
        <ul className="try-list" data-testid="try.refusals">
          {[...byNode].map(([node, list]) => (
            <li key={node} className="try-refusal" data-testid={`try.refusal.${node}`}>
              <button type="button" className="linklike" onClick={() => focus(node)} title={node}>
                {nodeKeyLabel(node, task)}
              </button>
              <ul>
                {list.map((r) => (
                  <li key={r.robot + r.reason}>
                    <b>{name(r.robot)}</b>: {refusalText(r, t, name, kb, lang)}
                  </li>
                ))}
              </ul>
            </li>
          ))}
        </ul>
      )}
      <h3 className="try-h">{t('try.runnersUp', { n: plan.runnersUp.length })}</h3>
      {plan.runnersUp.length === 0 ? (
        <p className="muted">{t('try.noRunnersUp')}</p>
      ) : (
        <ol className="try-list try-runners" data-testid="try.runnersUp">
          {plan.runnersUp.map((r) => (
            <li key={r.rank} data-testid={`try.runnerUp.${r.rank}`}>
              <div className="row">
                <span className="rank">#{r.rank}</span>
                <span className="grow">
                  {[...new Set(r.assignment.filter((x) => x !== '·'))].map((x) => (
                    <span key={x} className="mini-robot" style={{ borderColor: robotColour(x, fleet) }}>
                      {name(x)}
                    </span>
                  ))}
                </span>
                <span className="muted" title={r.cost.toFixed(1)}>
                  +{(r.extraCost ?? r.cost - plan.cost.total).toFixed(1)}
                </span>
              </div>
              <div className="why" title={r.why}>
                {lang === 'en' ? r.why : runnerUpWords(plan, r, t, name)}
              </div>
              {Object.keys(r.bindings).length ? (
                <div className="muted">
                  {Object.entries(r.bindings)
                    .map(([v, l]) => `${v} = ${name(l)}`)
                    .join(', ')}
                </div>
              ) : null}
            </li>
          ))}
        </ol>
      )}
      <WorkerView plan={plan} name={name} lang={lang} />
      {plan.messages?.length ? (
        <>
          <h3 className="try-h">{t('try.spoken')}</h3>
          <ul className="try-list">
            {keyed(plan.messages, (m) => `${m.node}:${m.text}`).map(({ key, item: m }) => (
              <li key={key}>
                <span className="muted">{nodeKeyLabel(m.node, task)}</span> “
                {plan.names ? withDisplayNames(m.text, plan.names) : m.text}”
              </li>
            ))}
          </ul>
        </>
      ) : null}
      <span hidden data-lang={lang} />
    </>
  );
}

/**
 * Why a runner-up lost, in the page's language: the server's reason is an English sentence, so the
 * other languages say it from the plan's data (extra cost, which robots instead of which, places).
 */
function runnerUpWords(
  plan: PlanWire,
  r: RunnerUpWire,
  t: ReturnType<typeof useT>,
  name: (id: string) => string,
): string {
  const d = runnerUpDifference(plan, r);
  const list = (ids: readonly string[]) => ids.map(name).join(', ');
  const parts: string[] = [];
  if (d.insteadOfWorker) parts.push(t('try.runnerUp.insteadOfWorker', { uses: list(d.uses) }));
  else if (d.uses.length && d.insteadOf.length)
    parts.push(t('try.runnerUp.uses', { uses: list(d.uses), instead: list(d.insteadOf) }));
  else if (d.uses.length) parts.push(t('try.runnerUp.also', { uses: list(d.uses) }));
  else if (d.insteadOf.length) parts.push(t('try.runnerUp.without', { instead: list(d.insteadOf) }));
  else if (d.otherWay) parts.push(t('try.runnerUp.otherWay'));
  if (d.otherBindings.length)
    parts.push(
      t('try.runnerUp.binds', {
        bindings: d.otherBindings.map((b) => `${b.variable} = ${name(b.location)}`).join(', '),
      }),
    );
  const cost = t('try.runnerUp.costsMore', { cost: formatCost(d.extraCost) });
  return parts.length ? `${cost} (${parts.join('; ')})` : cost;
}

const formatCost = (n: number) => (Math.round(n * 10) / 10).toFixed(1);

/** The worker as a participant of the plan: what it asks of them, what that costs, and why. */
function WorkerView({ plan, name, lang }: { plan: PlanWire; name: (id: string) => string; lang: Lang }) {
  const t = useT();
  const w = plan.worker;
  if (!w || (!w.steps.length && !w.note)) return null;
  const walk = w.steps.reduce((n, s) => n + s.walkS, 0);
  return (
    <>
      <h3 className="try-h">{t('try.worker')}</h3>
      <div className="try-worker" data-testid="try.worker" data-asked={w.steps.length ? 'true' : 'false'}>
        {w.location ? <p className="muted">{t('try.worker.at', { location: name(w.location) })}</p> : null}
        {w.steps.length ? (
          <>
            <ul className="try-list">
              {w.steps.map((s) => (
                <li key={s.key} data-testid={`try.worker.step.${s.key}`}>
                  “{textIn(s.text, lang)}” <span className="muted">{formatSeconds(s.seconds)}</span>
                </li>
              ))}
            </ul>
            <p data-testid="try.worker.cost">
              {t('try.worker.asked', {
                time: formatSeconds(w.seconds),
                walk: formatSeconds(walk),
                weight: w.weight,
                cost: formatCost(w.cost),
              })}
            </p>
          </>
        ) : (
          <p data-testid="try.worker.note">{lang === 'en' && w.note ? w.note : t('try.worker.notAsked')}</p>
        )}
        {w.steps.length && w.note && lang === 'en' ? (
          <p className="why" data-testid="try.worker.note">
            {w.note}
          </p>
        ) : null}
      </div>
    </>
  );
}

/** Why nothing could be planned: the message, the arguments, and which requirement no robot meets. */
function IssueView({
  issue,
  task,
  name,
}: {
  issue: PlanIssueWire;
  task: TaskDefinition;
  name: (id: string) => string;
}) {
  const t = useT();
  const select = useEditor((s) => s.select);
  const requestView = useEditor((s) => s.requestView);
  const u = issue.unmatched;
  // The segment's actions by the node of this task they are in (a subtask call holds several).
  const where = new Map<string, number>();
  for (const k of u?.actions ?? []) where.set(topNodeOf(k), (where.get(topNodeOf(k)) ?? 0) + 1);
  return (
    <div className="try-issue" data-testid="try.issue" data-code={issue.code}>
      <h3>
        <Icon name="error" size={14} /> {t(issueTitle(issue.code))}
      </h3>
      {/* With the structured explanation below, the planner's long sentence is there to expand. */}
      {u ? (
        <details className="try-raw">
          <summary>{t('try.fullMessage')}</summary>
          <p data-testid="try.issue.message">{issue.message}</p>
        </details>
      ) : (
        <p data-testid="try.issue.message">{issue.message}</p>
      )}
      {u ? (
        <div className="try-unmatched" data-testid="try.unmatched">
          {u.requirement ? (
            <p>
              {t('try.unmatched.segment', { segment: u.segment ?? '–' })} <code>{u.requirement}</code>
            </p>
          ) : null}
          {where.size ? (
            <p className="muted" data-testid="try.unmatched.nodes">
              {t('try.unmatched.in')}{' '}
              {[...where].map(([id, n], i) => (
                <span key={id}>
                  {i ? ', ' : ''}
                  <button
                    type="button"
                    className="linklike"
                    title={(u.actions ?? []).filter((k) => topNodeOf(k) === id).join(', ')}
                    onClick={() => {
                      select([id]);
                      requestView({ kind: 'focus', ids: [id] });
                    }}
                  >
                    {nodeKeyLabel(id, task)}
                  </button>
                  {n > 1 ? ` (${t('try.unmatched.count', { n })})` : ''}
                </span>
              ))}
            </p>
          ) : null}
          {u.closest.length ? (
            <>
              <h3 className="try-h">{t('try.closest')}</h3>
              <ul className="try-list" data-testid="try.closest">
                {u.closest.map((m) => (
                  <li key={m.robot} data-testid={`try.closest.${m.robot}`}>
                    <b>{name(m.robot)}</b>
                    <div className="ok-text">{t('try.meets', { what: m.meets.join(', ') || '–' })}</div>
                    <div className="error-text">{t('try.lacks', { what: m.lacks.join(', ') || '–' })}</div>
                  </li>
                ))}
              </ul>
            </>
          ) : null}
        </div>
      ) : null}
      {issue.infeasible?.length ? (
        <ul className="try-list">
          {[...new Set(issue.infeasible.flatMap((c) => c.reasons))].slice(0, 8).map((r) => (
            <li key={r}>{r}</li>
          ))}
        </ul>
      ) : null}
      {issue.issues?.length ? (
        <ul className="try-list" data-testid="try.issues">
          {keyed(issue.issues, (i) => `${i.node ?? ''}:${i.message}`).map(({ key, item: i }) => (
            <li key={key}>
              {i.node ? <span className="mono">{i.node}: </span> : null}
              {i.message}
            </li>
          ))}
        </ul>
      ) : null}
    </div>
  );
}

function PreflightView({
  preflight,
  task,
  path,
  onPath,
}: {
  preflight: Preflight | { error: string; missing: boolean } | null;
  task: TaskDefinition;
  path: number | null;
  onPath: (i: number | null) => void;
}) {
  const t = useT();
  if (!preflight) return null;
  if ('error' in preflight)
    return (
      <>
        <h3 className="try-h">{t('try.preflight')}</h3>
        <p className="muted" data-testid="try.preflight.unavailable">
          {preflight.missing ? t('try.preflight.missing') : t('try.failed', { message: preflight.error })}
        </p>
      </>
    );
  const failing = preflight.paths.filter((p) => !p.ok).length;
  return (
    <>
      <h3 className="try-h">{t('try.preflight.count', { n: preflight.paths.length, failing })}</h3>
      <p className="help">{t('try.preflight.help')}</p>
      <ul className="try-paths" data-testid="try.paths">
        {preflight.paths.map((p) => (
          <PathItem key={p.index} p={p} task={task} active={path === p.index} onClick={() => onPath(p.index)} />
        ))}
      </ul>
      {preflight.truncated ? <p className="muted">{t('try.preflight.truncated')}</p> : null}
    </>
  );
}

function PathItem({
  p,
  task,
  active,
  onClick,
}: {
  p: PreflightPath;
  task: TaskDefinition;
  active: boolean;
  onClick: () => void;
}) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const kb = useKbModel((s) => s.kb);
  const nodes = pathNodes(p, task);
  return (
    <li
      className={`try-path ${active ? 'active' : ''} ${p.ok ? 'ok' : 'fail'}`}
      data-testid={`try.path.${p.index}`}
      data-ok={p.ok ? 'true' : 'false'}
    >
      <button type="button" className="try-path-head" onClick={onClick} aria-pressed={active}>
        <Icon name={p.ok ? 'check-circle' : 'error'} size={14} />
        <span className="grow">{p.choices.length ? p.choices.join(' · ') : t('try.path.only')}</span>
        <span className="muted">{t('try.path.nodes', { n: nodes.length })}</span>
      </button>
      {active || !p.ok ? (
        <div className="try-path-body">
          {p.problem ? <div className="error-text">{p.problem.message}</div> : null}
          <div>
            <span className="muted">{t('try.path.requirement')}</span> <code>{p.requirement || '∅'}</code>
          </div>
          {p.kbChanges.length ? (
            <ul>
              {keyed(p.kbChanges, (c) => `${c.instance}.${c.property}`).map(({ key, item: c }) => (
                <li key={key}>
                  {c.name ?? nameOf(kb, c.instance, lang)}.{c.property}: {show(c.from, kb, lang)} →{' '}
                  {show(c.to, kb, lang)}
                </li>
              ))}
            </ul>
          ) : (
            <div className="muted">{t('try.path.noChanges')}</div>
          )}
        </div>
      ) : null}
    </li>
  );
}

function show(v: unknown, kb: ReturnType<typeof useKbModel.getState>['kb'], lang: Lang): string {
  if (v === undefined || v === null) return '–';
  if (typeof v === 'string') return nameOf(kb, v, lang);
  return JSON.stringify(v);
}
