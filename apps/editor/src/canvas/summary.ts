import type { TaskNode } from '@skillflow/core';
import type { Lang } from '../i18n/messages.ts';
import { kindOf, readNodeField, say, skillInfo, spokenField, type FieldDescriptor } from '../model/registry.ts';

/** One line of key parameters on a node card. */
export interface SummaryLine {
  readonly label?: string;
  readonly value: string;
  readonly mono?: boolean;
  readonly icon?: string;
  /** The language of a translated text (a spoken node's text from the vocabulary), shown as a small tag. */
  readonly tag?: string;
  readonly tagTitle?: string;
}

/** A spoken node's text in the UI language, when the vocabulary has it (see `translationOf`). */
export interface CardTranslation {
  readonly text: string;
  readonly lang: string;
  /** What the tag says when pointed at ("German, from the vocabulary"). */
  readonly title: string;
}

const isRecord = (v: unknown): v is Record<string, unknown> => v !== null && typeof v === 'object' && !Array.isArray(v);

/**
 * What a field shows on the card, by field type (not by node kind): the key parameters of any
 * node are its fields read through the registry's descriptors. Empty fields show nothing.
 */
function fieldLines(node: TaskNode, field: FieldDescriptor, lang: Lang): SummaryLine[] {
  const value = readNodeField(node, field.path);
  const label = say(field.label, lang);
  switch (field.type) {
    case 'text':
    case 'skill':
    case 'branches':
      return []; // the title, the header and the handles show these
    case 'expression':
      return typeof value === 'string' && value ? [{ label, value, mono: true }] : [];
    case 'location-term':
      return typeof value === 'string' && value ? [{ value, mono: true, icon: 'location' }] : [];
    case 'template':
      return typeof value === 'string' && value ? [{ value: `“${value}”` }] : [];
    case 'enum': {
      const option = field.options.find((o) => o.value === value);
      return option && field.options[0]?.value !== value ? [{ label, value: say(option.label, lang) }] : [];
    }
    case 'number':
      return typeof value === 'number' ? [{ label, value: `${value}${field.unit ? ` ${field.unit}` : ''}` }] : [];
    case 'boolean':
      return value === true ? [{ value: label }] : [];
    case 'task-ref':
      return typeof value === 'string' && value ? [{ value, mono: true, icon: 'call' }] : [];
    case 'concepts':
      return Array.isArray(value) && value.length ? [{ label, value: value.join(', ') }] : [];
    case 'parameters':
      return Array.isArray(value) && value.length
        ? [{ label, value: value.map((p) => (isRecord(p) ? String(p['name']) : '')).join(', '), mono: true }]
        : [];
    case 'sentences':
      return isRecord(value) && Object.keys(value).length
        ? [
            {
              label,
              value: Object.entries(value)
                .map(([l, s]) => `${l} ${Array.isArray(s) ? s.length : 0}`)
                .join(' · '),
            },
          ]
        : [];
    case 'computation-steps':
      return Array.isArray(value) ? value.map((s) => ({ value: stepText(s), mono: true })) : [];
    case 'skill-inputs':
      return isRecord(value)
        ? field.inputs
            .filter((i) => typeof value[i.name] === 'string')
            .map((i) => ({ label: say(i.label, lang), value: String(value[i.name]), mono: true }))
        : [];
    case 'call-arguments':
      return isRecord(value) ? Object.entries(value).map(([k, v]) => ({ label: k, value: String(v), mono: true })) : [];
  }
}

/** A text in the quotation marks of its language (German „…“). */
function quoted(text: string, lang: string): string {
  return lang.toLowerCase().startsWith('de') ? `„${text}“` : `“${text}”`;
}

/** A computation step as one line, in the notation of the file (`A = object.location`). */
function stepText(s: unknown): string {
  if (!isRecord(s)) return '';
  switch (s['op']) {
    case 'set':
      return `${s['variable']} = ${s['value']}`;
    case 'increment':
      return `${s['variable']} += ${s['by']}`;
    case 'find':
      return `${s['variable']} = find ${Array.isArray(s['concepts']) ? s['concepts'].join(' ∧ ') : ''}`;
    case 'write':
      return `${s['of']}.${s['property']} := ${s['value']}`;
    default:
      return JSON.stringify(s);
  }
}

/** The key parameters of a node, at most `max` lines (the last one says how many more there are). */
export function summaryLines(
  node: TaskNode,
  lang: Lang,
  max: number,
  more: (n: number) => string,
  translation?: CardTranslation,
): SummaryLine[] {
  // The spoken field shows what the worker hears in the UI language, tagged as a translation.
  const spoken = translation ? spokenField(node)?.path.join('.') : undefined;
  const lines = kindOf(node)
    .fields(node)
    .flatMap((f) =>
      spoken !== undefined && translation && f.path.join('.') === spoken
        ? [
            {
              value: quoted(translation.text, translation.lang),
              tag: translation.lang.toUpperCase(),
              tagTitle: translation.title,
            },
          ]
        : fieldLines(node, f, lang),
    );
  if (lines.length <= max) return lines;
  return [...lines.slice(0, max - 1), { value: more(lines.length - max + 1) }];
}

/** The card's header text: the kind, or for a robot node the skill it uses. */
export function headerText(node: TaskNode, lang: Lang): string {
  const kind = kindOf(node);
  const field = kind.fields(node).find((f) => f.type === 'skill');
  const skill = field ? readNodeField(node, field.path) : undefined;
  if (typeof skill === 'string' && skill) return skillInfo(skill) ? say(skillInfo(skill)!.label, lang) : skill;
  return say(kind.palette.label, lang);
}
