import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { loadKnowledgeBase, type KnowledgeBase } from '@skillflow/core';
import { translator } from '../i18n/useT.ts';
import { say, skillInfo } from '../model/registry.ts';
import { describeEvent, type EventNames } from './describeEvent.ts';
import { parameterName, taskName, valueName } from './runNames.ts';

/** The scenario's real KB (names per language, vocabulary), as the run view builds it from the served files. */
function mrk40(): KnowledgeBase {
  const dir = join(import.meta.dirname, '../../../../models/mrk40');
  const sources = Object.fromEntries(
    ['concepts', 'instances', 'locations', 'robots', 'vocabulary'].map((k) => [
      k,
      { path: `${k}.yaml`, text: readFileSync(join(dir, `${k}.yaml`), 'utf8') },
    ]),
  );
  const r = loadKnowledgeBase(sources);
  if (!r.ok) throw new Error(r.issues.map((i) => i.message).join('\n'));
  return r.value;
}

const kb = mrk40();
const de = translator('de');
const args = { object: 'Watch 0815' };
const names: EventNames = {
  name: (id) => valueName(kb, id, 'de'),
  skill: (s) => {
    const info = skillInfo(s);
    return info ? say(info.label, 'de') : s;
  },
  node: (key) => ({ inspect: 'Prüfung', confirm: 'Bestätigung' })[key] ?? key,
  task: (id) => taskName(kb, id, args, 'de'),
  param: (p) => parameterName(kb, null, p, 'de'),
};
/** An event of run r1 as the server sends it. */
type Event = { readonly type: string; readonly [k: string]: unknown };
const line = (e: Event) => describeEvent({ task: 'r1', ...e }, de, names, 'de');

/** Ids and codes of the events below that must never reach a German planner's eyes. */
const IDS = ['Mavic2', 'Watch 0815', 'Storage', 'KukaCell', 'Workplace', 'inspect_object', 'navigation_error', 'grab'];
const shownIds = (text: string) => IDS.filter((id) => text.includes(id));

const grabFailed = {
  key: 'robot_failed',
  params: {
    robot: 'Mavic2',
    skill: 'grab',
    object: 'Watch 0815',
    location: 'Storage',
    outcome: 'navigation_error',
    detail: 'obstacle on the path',
  },
};
const refused = { key: 'plan_refused', params: { code: 'no_capable_robots', message: 'no robot can grab Watch 0815' } };

describe('the run timeline in German', () => {
  const cases: [string, Event, string, string?][] = [
    [
      'task_starting',
      {
        type: 'speech',
        text: 'Starting inspect object.',
        message: { key: 'task_starting', params: { task: 'inspect_object' } },
      },
      '“Beginne: Uhr 0815 prüfen.”',
    ],
    [
      'task_done',
      {
        type: 'speech',
        text: 'Done: inspect object.',
        message: { key: 'task_done', params: { task: 'inspect_object' } },
      },
      '“Fertig: Uhr 0815 prüfen.”',
    ],
    [
      'task_pausing',
      { type: 'speech', text: '…', message: { key: 'task_pausing', params: { task: 'inspect_object' } } },
      '“Halte an: Uhr 0815 prüfen.”',
    ],
    [
      'task_continuing',
      { type: 'speech', text: '…', message: { key: 'task_continuing', params: { task: 'inspect_object' } } },
      '“Mache weiter: Uhr 0815 prüfen.”',
    ],
    [
      'robot_coming',
      { type: 'speech', text: '…', message: { key: 'robot_coming', params: { robot: 'Mavic2' } } },
      '“DJI Mavic 2 kommt zu Ihrem Arbeitsplatz.”',
    ],
    [
      'robot_not_responding',
      { type: 'speech', text: '…', message: { key: 'robot_not_responding', params: { robot: 'Mavic2' } } },
      '“DJI Mavic 2 antwortet nicht; ich suche einen anderen Weg.”',
    ],
    [
      'robot_awaited',
      { type: 'speech', text: '…', message: { key: 'robot_awaited', params: { robot: 'Mavic2' } } },
      '“Ich warte, bis DJI Mavic 2 wieder da ist.”',
    ],
    [
      'waiting_for_robot',
      {
        type: 'task_state',
        state: 'running',
        reason: 'waiting for Mavic2 to come back',
        why: { key: 'waiting_for_robot', params: { robot: 'Mavic2' } },
      },
      'Aufgabe läuft — wartet, bis DJI Mavic 2 wieder da ist',
    ],
    [
      'plan_refused',
      { type: 'task_state', state: 'failed', reason: refused.params.message, why: refused },
      'Aufgabe fehlgeschlagen — Kein Roboter kann einen Teil dieser Aufgabe',
      'no robot can grab Watch 0815',
    ],
    [
      'cannot_do',
      { type: 'speech', text: '…', message: { key: 'cannot_do', params: { problem: refused } } },
      '“Das kann ich nicht: Kein Roboter kann einen Teil dieser Aufgabe.”',
    ],
    [
      'robot_failed',
      { type: 'transfer_of_control', step: 'inspect', reason: '…', why: grabFailed, options: ['retry'] },
      'Braucht eine Entscheidung bei Prüfung: DJI Mavic 2 konnte Uhr 0815 am Ort Lager nicht greifen: Navigationsfehler',
      'obstacle on the path',
    ],
    [
      'decision_needed',
      { type: 'speech', text: '…', message: { key: 'decision_needed', params: { problem: grabFailed } } },
      '“Problem: DJI Mavic 2 konnte Uhr 0815 am Ort Lager nicht greifen: Navigationsfehler. Die Aufgabe wartet auf eine Entscheidung.”',
    ],
    [
      'robot_lost',
      {
        type: 'task_state',
        state: 'blocked',
        reason: '…',
        why: {
          key: 'robot_lost',
          params: { robot: 'Mavic2', skill: 'move', location: 'Workplace', ...refused.params },
        },
      },
      'Aufgabe wartet auf eine Entscheidung — DJI Mavic 2 konnte am Ort Arbeitsplatz nicht fahren: keine Verbindung, und kein anderer Roboter kann übernehmen (Kein Roboter kann einen Teil dieser Aufgabe)',
      'no robot can grab Watch 0815',
    ],
    [
      'worker_unconfirmed',
      {
        type: 'transfer_of_control',
        step: 'confirm',
        reason: '…',
        why: {
          key: 'worker_unconfirmed',
          params: { node: 'confirm', text: { en: 'Put the watch down', de: 'Legen Sie die Uhr ab' }, timeoutS: 30 },
        },
        options: ['retry'],
      },
      'Braucht eine Entscheidung bei Bestätigung: niemand hat den Werkerschritt „Legen Sie die Uhr ab“ innerhalb von 30 s bestätigt',
    ],
    [
      'action_aborted',
      {
        type: 'task_state',
        state: 'failed',
        reason: '…',
        why: {
          key: 'action_aborted',
          params: { robot: 'Mavic2', skill: 'grab', location: 'Storage', outcome: 'navigation_error' },
        },
      },
      'Aufgabe fehlgeschlagen — abgebrochen: DJI Mavic 2 konnte am Ort Lager nicht greifen (Navigationsfehler)',
    ],
    [
      'aborted',
      { type: 'task_state', state: 'failed', reason: 'aborted', why: { key: 'aborted', params: {} } },
      'Aufgabe fehlgeschlagen — abgebrochen',
    ],
    [
      'cancelled_on_request',
      {
        type: 'task_state',
        state: 'cancelled',
        reason: 'cancelled on request',
        why: { key: 'cancelled_on_request', params: {} },
      },
      'Aufgabe abgebrochen — auf Wunsch abgebrochen',
    ],
    [
      'task_raised',
      {
        type: 'task_state',
        state: 'failed',
        reason: 'Die Prüfung fand einen Mangel.',
        why: { key: 'task_raised', params: { message: 'Die Prüfung fand einen Mangel.' } },
      },
      'Aufgabe fehlgeschlagen — Die Prüfung fand einen Mangel.',
    ],
    [
      'step_outcome',
      {
        type: 'node_state',
        node: 'inspect',
        kind: 'robot',
        state: 'failed',
        detail: 'navigation_error: obstacle on the path',
        why: { key: 'step_outcome', params: { outcome: 'navigation_error', detail: 'obstacle on the path' } },
      },
      'Prüfung fehlgeschlagen — Navigationsfehler',
      'obstacle on the path',
    ],
    [
      'step_skipped',
      {
        type: 'node_state',
        node: 'inspect',
        kind: 'robot',
        state: 'left',
        detail: 'skipped',
        why: { key: 'step_skipped', params: {} },
      },
      'Prüfung verlassen — übersprungen',
    ],
    [
      'step_cancelled',
      {
        type: 'node_state',
        node: 'inspect',
        kind: 'robot',
        state: 'failed',
        detail: 'cancelled',
        why: { key: 'step_cancelled', params: {} },
      },
      'Prüfung fehlgeschlagen — abgebrochen',
    ],
    [
      'step_timed_out',
      {
        type: 'node_state',
        node: 'confirm',
        kind: 'interaction',
        state: 'failed',
        detail: 'timed out',
        why: { key: 'step_timed_out', params: {} },
      },
      'Bestätigung fehlgeschlagen — Zeit abgelaufen',
    ],
    [
      'kb_conflict',
      {
        type: 'kb_conflict',
        step: 'inspect',
        reason: "'Watch 0815' is at Workplace, not at KukaCell",
        why: {
          key: 'kb_conflict',
          params: {
            robot: 'Kuka',
            skill: 'inspect',
            object: 'Watch 0815',
            location: 'KukaCell',
            code: 'object_not_there',
            message: "'Watch 0815' is at Workplace, not at KukaCell",
          },
        },
      },
      'Die Wissensbasis widerspricht bei Prüfung: laut Wissensbasis ist Uhr 0815 nicht am Ort Kuka-Zelle',
      "'Watch 0815' is at Workplace, not at KukaCell",
    ],
  ];

  it.each(cases)('%s: in German with display names, the robot’s or planner’s own words aside', (_, e, text, detail) => {
    const l = line(e);
    expect(l.text).toBe(text);
    expect(shownIds(l.text)).toEqual([]);
    expect(l.detail).toBe(detail);
  });

  it('says outcomes, KB properties and arguments in words; an outcome a robot invents stays its code', () => {
    const failed = line({
      type: 'action_state',
      step: 'inspect',
      robot: 'Mavic2',
      status: 'failed',
      outcome: 'navigation_error',
      detail: 'obstacle on the path',
    });
    expect(failed.text).toBe('DJI Mavic 2: Prüfung fehlgeschlagen (Navigationsfehler)');
    expect(failed.detail).toBe('obstacle on the path');
    expect(
      line({ type: 'action_state', step: 'inspect', robot: 'Kuka', status: 'failed', outcome: 'gripper_slipped' }).text,
    ).toBe('Kuka: Prüfung fehlgeschlagen (gripper_slipped)');
    const moved = line({
      type: 'kb_change',
      change: {
        type: 'property_set',
        instance: 'Watch 0815',
        property: 'location',
        before: 'Storage',
        after: 'Mavic2',
      },
    });
    expect(moved.text).toBe('Uhr 0815: Ort Lager → DJI Mavic 2');
    const created = line({ type: 'task_created', call: { task: 'inspect_object', args } });
    expect(created.text).toBe('Uhr 0815 prüfen gestartet (Objekt = Uhr 0815)');
    for (const l of [failed, moved, created]) expect(shownIds(l.text)).toEqual([]);
  });

  it('renders an event of a server without messages as before: its English text as it is', () => {
    expect(line({ type: 'speech', text: 'Starting inspect object.' }).text).toBe('“Starting inspect object.”');
    expect(line({ type: 'task_state', state: 'failed', reason: 'cancelled on request' }).text).toBe(
      'Aufgabe fehlgeschlagen — cancelled on request',
    );
    const blocked = line({
      type: 'transfer_of_control',
      step: 'inspect',
      reason: 'Mavic2 could not grab Watch 0815 at Storage: error',
      options: ['retry'],
    });
    expect(blocked.text).toBe(
      'Braucht eine Entscheidung bei Prüfung: Mavic2 could not grab Watch 0815 at Storage: error',
    );
    expect(blocked.detail).toBeUndefined();
    // A model text the server gives in the planner's language too is shown in it.
    expect(
      line({
        type: 'speech',
        node: 'shipped',
        text: 'The Watch 0815 is at the shipping station.',
        texts: { en: 'The Watch 0815 is at the shipping station.', de: 'Uhr 0815 ist an der Versandstation.' },
      }).text,
    ).toBe('“Uhr 0815 ist an der Versandstation.”');
    // A message of a newer server this page does not know yet: the English text, not a blank.
    expect(line({ type: 'speech', text: 'Charging.', message: { key: 'charging', params: {} } }).text).toBe(
      '“Charging.”',
    );
  });
});
