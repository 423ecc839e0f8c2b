import { useCallback, useEffect, useRef } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { useLang, useT } from '../i18n/useT.ts';
import type { Recognizer } from './recognition.ts';
import { speechTag } from './synthesis.ts';
import { useVoice } from './voiceStore.ts';

/** Keys that type text: a space there is a space, not the talk button. */
function typing(target: EventTarget | null): boolean {
  const el = target as HTMLElement | null;
  if (!el) return false;
  const tag = el.tagName;
  return tag === 'INPUT' || tag === 'TEXTAREA' || tag === 'SELECT' || el.isContentEditable;
}

/**
 * The push-to-talk button (thesis §5.2.2, Fig. 92's box): the microphone is open only while the
 * button — or the space bar — is held; releasing it sends what was heard to the dialogue.
 */
export function PushToTalk({ recognizer }: { readonly recognizer: Recognizer | null }) {
  const t = useT();
  const lang = useLang((s) => s.lang);
  const mic = useVoice((s) => s.mic);
  const partial = useVoice((s) => s.partial);
  const held = useRef(false);

  const start = useCallback(() => {
    if (!recognizer || held.current) return;
    held.current = true;
    const { setMic, say, setNotice } = useVoice.getState();
    setMic('listening');
    recognizer.start(speechTag(lang), {
      partial: (text) => {
        if (useVoice.getState().mic !== 'off') useVoice.setState({ partial: text });
      },
      final: (text) => {
        setMic('off');
        if (text) say(text);
        else setNotice(t('voice.heardNothing'));
      },
      error: (code, message) => {
        held.current = false;
        setMic('off');
        setNotice(
          code === 'not-allowed' || code === 'service-not-allowed'
            ? t('voice.micDenied')
            : t('voice.recognitionError', { error: message ? `${code}: ${message}` : code }),
        );
      },
    });
  }, [recognizer, lang, t]);

  const stop = useCallback(() => {
    if (!held.current) return;
    held.current = false;
    // Between release and the final words the system is processing (the light says so).
    if (useVoice.getState().mic === 'listening') useVoice.setState({ mic: 'finishing' });
    recognizer?.stop();
  }, [recognizer]);

  useEffect(() => {
    const down = (e: KeyboardEvent) => {
      if (e.code !== 'Space' || typing(e.target) || e.ctrlKey || e.altKey || e.metaKey) return;
      e.preventDefault();
      if (!e.repeat) start();
    };
    const up = (e: KeyboardEvent) => {
      if (e.code !== 'Space' || typing(e.target)) return;
      e.preventDefault();
      stop();
    };
    // Leaving the window with the key held must not leave the microphone open.
    const blur = () => stop();
    window.addEventListener('keydown', down);
    window.addEventListener('keyup', up);
    window.addEventListener('blur', blur);
    return () => {
      window.removeEventListener('keydown', down);
      window.removeEventListener('keyup', up);
      window.removeEventListener('blur', blur);
    };
  }, [start, stop]);

  // Leaving the voice tab with the button or key held must not leave the microphone open either.
  useEffect(
    () => () => {
      if (!held.current) return;
      held.current = false;
      recognizer?.stop();
      useVoice.getState().setMic('off');
    },
    [recognizer],
  );

  const listening = mic === 'listening';
  return (
    <div className="ptt">
      <button
        type="button"
        className={`ptt-button ${listening ? 'on' : ''}`}
        disabled={!recognizer}
        aria-pressed={listening}
        data-testid="voice.talk"
        onPointerDown={(e) => {
          if (e.button !== 0) return;
          e.preventDefault();
          e.currentTarget.setPointerCapture(e.pointerId);
          start();
        }}
        onPointerUp={stop}
        onPointerCancel={stop}
        onContextMenu={(e) => e.preventDefault()}
        // The space bar is handled on the window (held = open); a click from the keyboard does nothing.
        onKeyDown={(e) => {
          if (e.key === 'Enter') e.preventDefault();
        }}
      >
        <Icon name="voice" size={56} />
        <span>{listening ? t('voice.release') : t('voice.talk')}</span>
      </button>
      <div className="ptt-hint" data-testid="voice.partial" aria-live="polite">
        {!recognizer
          ? t('voice.noMic')
          : listening || mic === 'finishing'
            ? partial || t('voice.listening')
            : t('voice.talkHint')}
      </div>
    </div>
  );
}
