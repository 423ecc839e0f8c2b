import { useCallback, useEffect, useMemo, useState, type FormEvent } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import { useServerEvents, type ServerEvent } from '../api/events.ts';
import { dialogueApi } from '../api/dialogue.ts';
import { useScenario } from '../store/scenarioStore.ts';
import { PushToTalk } from './PushToTalk.tsx';
import { Transcript } from './Transcript.tsx';
import { TaskCards, WorkerSteps } from './TaskCards.tsx';
import { SuccessChart } from './SuccessChart.tsx';
import { browserRecognitionAvailable, browserRecognizer, serverRecognizer, type Recognizer } from './recognition.ts';
import { lightsOf, useVoice } from './voiceStore.ts';
import { WorkpieceCard } from '../floor/WorkpieceCard.tsx';
import { useFloorLive } from '../floor/useFloorLive.ts';
import './voice.css';

type RecognizerChoice = 'browser' | 'server' | 'none';
const CHOICE_KEY = 'skillflow.voice.recognizer';

/**
 * The worker's voice tab (thesis §5.2, ch. 8 Fig. 92/93; issue 11): push-to-talk, status lights,
 * the answers the dialogue waits for as buttons, the worker's own steps, the tasks with their
 * progress and feedback, the live transcript and the success-rate chart. Laid out for a tablet at
 * arm's length, in portrait and landscape.
 */
export function VoicePage() {
  const t = useT();
  const connect = useVoice((s) => s.connect);
  const onServerEvent = useVoice((s) => s.onServerEvent);
  useEffect(() => connect(), [connect]);
  useFloorLive();
  useServerEvents(useCallback((e: ServerEvent) => onServerEvent(e), [onServerEvent]));

  const [engine, setEngine] = useState<string | null>(null);
  useEffect(() => {
    let live = true;
    dialogueApi
      .speechEngine()
      .then((r) => live && setEngine(r.engine))
      .catch(() => undefined);
    return () => {
      live = false;
    };
  }, []);
  const browser = browserRecognitionAvailable();
  const offered: RecognizerChoice[] = [
    ...(browser ? (['browser'] as const) : []),
    ...(engine ? (['server'] as const) : []),
    'none',
  ];
  const [chosen, setChosen] = useState<RecognizerChoice | null>(
    () => (localStorage.getItem(CHOICE_KEY) as RecognizerChoice | null) ?? null,
  );
  const choice: RecognizerChoice = chosen && offered.includes(chosen) ? chosen : offered[0]!;
  const recognizer: Recognizer | null = useMemo(
    () => (choice === 'browser' ? browserRecognizer() : choice === 'server' ? serverRecognizer() : null),
    [choice],
  );
  const dir = useScenario((s) => s.dir);
  const workshop = useScenario((s) => s.instances.some((i) => i.concepts.includes('Workpiece')));
  const library = useScenario((s) => s.library);
  const lang = useLang((s) => s.lang);
  const example = useMemo(() => exampleSentence(library, lang), [library, lang]);

  return (
    <div className="voice" data-testid="view.voice" data-scenario={dir}>
      <div className="voice-main">
        <StatusRow
          recognizers={offered}
          choice={choice}
          engine={engine}
          onChoose={(c) => {
            localStorage.setItem(CHOICE_KEY, c);
            setChosen(c);
          }}
        />
        <PushToTalk recognizer={recognizer} />
        <Notice />
        <Answers />
        <WorkerSteps />
        <TypeBox />
        <TaskCards />
      </div>
      <div className="voice-side">
        {workshop ? <WorkpieceCard compact /> : null}
        <Transcript example={example} />
        <SuccessChart />
      </div>
      <span className="sr-only">{t('voice.title')}</span>
    </div>
  );
}

/** A sentence of a callable task, for the empty transcript's "say, e.g." hint. */
function exampleSentence(library: ReturnType<typeof useScenario.getState>['library'], lang: string): string {
  // The sentence with the fewest gaps reads best as an example ("bring mir …", not "befestige … … mit …").
  const gaps = (x: string) => (x.match(/\{\w+\}/g) ?? []).length;
  const all = library.filter((x) => x.callable).flatMap((x) => x.sentences[lang] ?? []);
  const s =
    all.reduce<string | undefined>((best, x) => (best === undefined || gaps(x) < gaps(best) ? x : best), undefined) ??
    '';
  return s.replace(/\{\w+\}(\s+\{\w+\})*/g, '…');
}

function StatusRow({
  recognizers,
  choice,
  engine,
  onChoose,
}: {
  readonly recognizers: readonly RecognizerChoice[];
  readonly choice: RecognizerChoice;
  readonly engine: string | null;
  readonly onChoose: (c: RecognizerChoice) => void;
}) {
  const t = useT();
  const state = useVoice();
  const lights = lightsOf(state);
  const label = (c: RecognizerChoice) =>
    c === 'browser'
      ? t('voice.recognizer.browser')
      : c === 'server'
        ? t('voice.recognizer.server', { engine: engine ?? '' })
        : t('voice.recognizer.none');
  return (
    <div className="status-row">
      <div className="lights" data-testid="voice.lights">
        <Light on={lights.listening} kind="listening" label={t('voice.light.listening')} />
        <Light on={lights.processing} kind="processing" label={t('voice.light.processing')} />
        <Light on={lights.waiting} kind="waiting" label={t('voice.light.waiting')} />
      </div>
      <div className="status-tools">
        {recognizers.length > 1 ? (
          <label className="recognizer">
            <span>{t('voice.recognizer')}</span>
            <select
              className="input"
              value={choice}
              onChange={(e) => onChoose(e.target.value as RecognizerChoice)}
              data-testid="voice.recognizer"
            >
              {recognizers.map((c) => (
                <option key={c} value={c}>
                  {label(c)}
                </option>
              ))}
            </select>
          </label>
        ) : null}
        <button
          type="button"
          className={`btn icon-btn ${state.muted ? 'muted-on' : ''}`}
          aria-pressed={state.muted}
          title={state.muted ? t('voice.unmute') : t('voice.mute')}
          aria-label={state.muted ? t('voice.unmute') : t('voice.mute')}
          onClick={state.toggleMute}
          data-testid="voice.mute"
        >
          <Icon name={state.muted ? 'volume-off' : 'volume-on'} size={22} />
        </button>
      </div>
      {!state.connected ? (
        <p className="offline-note" data-testid="voice.offline">
          {t('voice.connection.offline')}
        </p>
      ) : null}
    </div>
  );
}

function Light({ on, kind, label }: { readonly on: boolean; readonly kind: string; readonly label: string }) {
  return (
    <span
      className={`light ${kind} ${on ? 'on' : ''}`}
      data-testid={`voice.light.${kind}`}
      data-on={on ? 'true' : 'false'}
    >
      <span className="lamp" aria-hidden />
      {label}
    </span>
  );
}

function Notice() {
  const notice = useVoice((s) => s.notice);
  if (!notice) return null;
  return (
    <p className="voice-notice" role="alert" data-testid="voice.notice">
      {notice}
    </p>
  );
}

/** Buttons for what the dialogue waits for: yes/no, one of the offered values, or any answer. */
function Answers() {
  const t = useT();
  const answer = useVoice((s) => s.answer);
  const inFlight = useVoice((s) => s.inFlight);
  const say = useVoice((s) => s.say);
  if (answer.kind === 'none') return null;
  return (
    <section
      className="voice-card answers"
      aria-label={t('voice.question')}
      data-testid="voice.answers"
      data-kind={answer.kind}
    >
      <div className="answer-row">
        {answer.kind === 'yes_no' ? (
          <>
            <button
              type="button"
              className="btn big good"
              disabled={inFlight > 0}
              onClick={() => say(t('voice.yesWord'))}
              data-testid="voice.yes"
            >
              <Icon name="check" size={22} />
              {t('voice.yes')}
            </button>
            <button
              type="button"
              className="btn big bad"
              disabled={inFlight > 0}
              onClick={() => say(t('voice.noWord'))}
              data-testid="voice.no"
            >
              <Icon name="x" size={22} />
              {t('voice.no')}
            </button>
          </>
        ) : null}
        {answer.kind === 'choice'
          ? answer.options.map((o) => (
              <button
                key={o}
                type="button"
                className="btn big choice"
                disabled={inFlight > 0}
                onClick={() => say(o)}
                data-testid="voice.choice"
              >
                {o}
              </button>
            ))
          : null}
        {answer.kind === 'open' ? (
          <span className="muted">
            {t('voice.question')}: {t('voice.talkHint')}
          </span>
        ) : null}
        {answer.kind !== 'yes_no' ? (
          <button
            type="button"
            className="btn big ghost"
            disabled={inFlight > 0}
            onClick={() => say(t('voice.cancelWord'))}
            data-testid="voice.cancel"
          >
            {t('voice.cancel')}
          </button>
        ) : null}
      </div>
    </section>
  );
}

/** The text field that always works (no microphone, a noisy hall, a browser without recognition). */
function TypeBox() {
  const t = useT();
  const say = useVoice((s) => s.say);
  const [text, setText] = useState('');
  const submit = (e: FormEvent) => {
    e.preventDefault();
    if (!text.trim()) return;
    say(text);
    setText('');
  };
  return (
    <form className="typebox" onSubmit={submit}>
      <input
        className="input"
        value={text}
        onChange={(e) => setText(e.target.value)}
        placeholder={t('voice.type')}
        aria-label={t('voice.type')}
        enterKeyHint="send"
        autoComplete="off"
        data-testid="voice.input"
      />
      <button type="submit" className="btn big primary" disabled={!text.trim()} data-testid="voice.send">
        <Icon name="send" size={20} />
        {t('voice.send')}
      </button>
    </form>
  );
}
