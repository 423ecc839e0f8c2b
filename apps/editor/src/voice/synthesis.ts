/**
 * The system's replies spoken with the browser's speech synthesis, in the reply's language, one
 * after another. Muting stops what is being said. Pressing the talk button stops it too (the
 * worker interrupts; the microphone must not hear the system).
 */
const TAGS = { en: 'en-US', de: 'de-DE' } as const;

export function speechTag(lang: 'en' | 'de'): string {
  return TAGS[lang];
}

function synth(): SpeechSynthesis | undefined {
  return (globalThis as { speechSynthesis?: SpeechSynthesis }).speechSynthesis;
}

export function synthesisAvailable(): boolean {
  return synth() !== undefined && typeof SpeechSynthesisUtterance !== 'undefined';
}

/** A voice of the language, the platform's default one first. */
function voiceFor(tag: string): SpeechSynthesisVoice | undefined {
  const voices = synth()?.getVoices() ?? [];
  const lang = tag.slice(0, 2).toLowerCase();
  const fitting = voices.filter((v) => v.lang.toLowerCase().replace('_', '-').startsWith(lang));
  return (
    fitting.find((v) => v.lang.toLowerCase() === tag.toLowerCase() && v.default) ??
    fitting.find((v) => v.lang.toLowerCase() === tag.toLowerCase()) ??
    fitting[0]
  );
}

export function speak(text: string, lang: 'en' | 'de'): void {
  const s = synth();
  if (!s || !text.trim() || typeof SpeechSynthesisUtterance === 'undefined') return;
  const u = new SpeechSynthesisUtterance(text);
  u.lang = TAGS[lang];
  const voice = voiceFor(u.lang);
  if (voice) u.voice = voice;
  s.speak(u);
}

export function hush(): void {
  synth()?.cancel();
}
