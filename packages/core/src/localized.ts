/** Text in the languages planners and workers use (English and German), for display only. */
export interface LocalizedText {
  readonly en: string;
  readonly de: string;
}

/** A `LocalizedText` from its English and German wording. */
export function localized(en: string, de: string): LocalizedText {
  return { en, de };
}
