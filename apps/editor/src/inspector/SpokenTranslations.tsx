import { taskNodeText } from '@skillflow/core';
import { Icon } from '../icons/Icon.tsx';
import { useT } from '../i18n/useT.ts';
import { LANGS, type MessageKey } from '../i18n/messages.ts';
import { routePath } from '../app/router.ts';
import { useLoadedKb } from '../kb/kbModel.ts';
import { comparePlaceholders, mismatchLines, SOURCE_LANG } from '../kb/taskTexts.ts';
import { openTaskText } from '../kb/TaskTextsSection.tsx';

/**
 * Beside a spoken node's own text (which the inspector edits): what the worker hears in the other
 * languages, from the scenario's words, flagged when the placeholders no longer match the text as
 * edited, and a link to where they are edited (the Wörter tab).
 */
export function SpokenTranslations({
  task,
  node,
  source,
}: {
  readonly task: string;
  readonly node: string;
  readonly source: string;
}) {
  const t = useT();
  const kb = useLoadedKb();
  const others = LANGS.filter((l) => l !== SOURCE_LANG);
  if (!others.length) return null;
  return (
    <div className="field spoken-translations" data-testid="inspector.translations">
      <div className="field-label">{t('kb.texts.inspector')}</div>
      {others.map((l) => {
        const text = kb ? taskNodeText(kb.vocabulary, task, node, l) : undefined;
        const lines = text ? mismatchLines(comparePlaceholders(source, text), source, t) : [];
        return (
          <div key={l} className="spoken-translation" data-testid={`inspector.translation.${l}`}>
            <span className="lang-pill" title={t(`kb.texts.lang.${l}` as MessageKey)}>
              {l.toUpperCase()}
            </span>
            <div className="grow">
              {text ? (
                <span className="text">„{text}“</span>
              ) : (
                <span className="muted">{t('kb.texts.inspectorMissing')}</span>
              )}
              {lines.map((x) => (
                <div key={x.text} className={x.error ? 'error-text' : 'warning-text'}>
                  <Icon name={x.error ? 'error' : 'warning'} size={12} /> {x.text}
                </div>
              ))}
            </div>
          </div>
        );
      })}
      <a
        className="link-sm"
        href={routePath({ name: 'kb', tab: 'vocabulary' })}
        onClick={(e) => {
          e.preventDefault();
          openTaskText(task, node, others[0]!);
        }}
        data-testid="inspector.translations.edit"
      >
        <Icon name="external-link" size={12} /> {t('kb.texts.edit')}
      </a>
    </div>
  );
}
