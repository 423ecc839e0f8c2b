import { Icon } from '../icons/Icon.tsx';
import { useT } from '../i18n/useT.ts';
import type { MessageKey } from '../i18n/messages.ts';

/** The place of a view that a later release fills (runs, knowledge base, voice tab). */
export function ComingSoon({ route }: { readonly route: 'runs' | 'kb' | 'voice' }) {
  const t = useT();
  return (
    <div className="centered">
      <div className="empty" data-testid={`view.${route}`}>
        <Icon name={route} size={40} />
        <h2>{t(`nav.${route}` as MessageKey)}</h2>
        <p>{t('nav.soon')}</p>
      </div>
    </div>
  );
}
