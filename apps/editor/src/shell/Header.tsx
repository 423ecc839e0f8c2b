import type { MouseEvent } from 'react';
import { Icon } from '../icons/Icon.tsx';
import { LANGS } from '../i18n/messages.ts';
import { useLang, useT } from '../i18n/useT.ts';
import { navigate, routePath, type Route } from '../app/router.ts';
import { scenarioName, useScenario } from '../store/scenarioStore.ts';
import { useSession } from './SessionGate.tsx';
import { useEditor } from '../store/editorStore.ts';

interface NavItem {
  readonly name: Exclude<Route['name'], 'run'>;
  readonly ready: boolean;
}

/** Views in navigation order; the later ones are placeholders until their issue lands. */
const NAV: readonly NavItem[] = [
  { name: 'editor', ready: true },
  { name: 'scenario', ready: true },
  { name: 'runs', ready: true },
  { name: 'kb', ready: true },
  { name: 'export', ready: true },
  { name: 'voice', ready: true },
  { name: 'floor', ready: true },
];

export function Header({ route }: { readonly route: Route }) {
  const t = useT();
  const { lang, setLang } = useLang();
  const dir = useScenario((s) => s.dir);
  const session = useSession();
  const openTask = useEditor((s) => s.doc?.id);
  // A run's page belongs to the run list.
  const current = route.name === 'run' ? 'runs' : route.name;
  const go = (e: MouseEvent, to: Route) => {
    e.preventDefault();
    navigate(to);
  };
  return (
    <header className="header">
      <div className="brand">
        <img src="/favicon.svg" width={22} height={22} alt="" />
        {t('app.title')}
      </div>
      {dir ? (
        <span className="scenario-chip" title={dir} data-testid="header.scenario">
          {t('header.scenario')} <b>{scenarioName(dir)}</b>
        </span>
      ) : null}
      <nav className="nav" aria-label="Views">
        {NAV.map((item) => {
          const to: Route =
            item.name === 'editor'
              ? openTask
                ? { name: 'editor', task: openTask }
                : { name: 'editor' }
              : ({ name: item.name } as Route);
          const label = t(`nav.${item.name}`);
          return (
            <a
              key={item.name}
              href={routePath(to)}
              className={`${current === item.name ? 'active' : ''} ${item.ready ? '' : 'disabled'}`}
              aria-current={current === item.name ? 'page' : undefined}
              title={item.ready ? label : `${label} (${t('nav.soon')})`}
              data-testid={`nav.${item.name}`}
              onClick={(e) => go(e, to)}
            >
              <Icon name={item.name} size={15} />
              {label}
            </a>
          );
        })}
      </nav>
      <div className="spacer" />
      {session?.user ? <span className="header-user">{t('login.signedInAs', { user: session.user })}</span> : null}
      <fieldset className="lang-switch" aria-label={t('lang.label')}>
        {LANGS.map((l) => (
          <button
            type="button"
            key={l}
            aria-pressed={lang === l}
            title={t(`lang.${l}`)}
            data-testid={`lang.${l}`}
            onClick={() => setLang(l)}
          >
            {l.toUpperCase()}
          </button>
        ))}
      </fieldset>
    </header>
  );
}
