import { createContext, useContext, useEffect, useState, type FormEvent, type ReactNode } from 'react';
import { api, ApiError, type Session } from '../api/client.ts';
import { useT } from '../i18n/useT.ts';
import { focusOnMount } from './focusOnMount.ts';

const SessionContext = createContext<Session | null>(null);

/** Who is signed in; null on a server without authentication. */
export function useSession(): Session | null {
  return useContext(SessionContext);
}

/**
 * Asks the server who we are before anything else loads. A server with authentication answers 401
 * until the planner signs in (a session cookie); one without (loopback, no configuration) has no
 * `/api/session` or answers with `auth: false`, and the app opens straight away.
 */
export function SessionGate({ children }: { readonly children: ReactNode }) {
  const [state, setState] = useState<
    { kind: 'checking' } | { kind: 'login' } | { kind: 'in'; session: Session | null }
  >({ kind: 'checking' });
  useEffect(() => {
    let live = true;
    api
      .session()
      .then((s) => live && setState({ kind: 'in', session: s }))
      .catch((e: unknown) => {
        if (!live) return;
        if (e instanceof ApiError && e.status === 401) setState({ kind: 'login' });
        else setState({ kind: 'in', session: null });
      });
    return () => {
      live = false;
    };
  }, []);
  if (state.kind === 'checking') return null;
  if (state.kind === 'login') return <LoginForm onDone={(session) => setState({ kind: 'in', session })} />;
  return <SessionContext.Provider value={state.session}>{children}</SessionContext.Provider>;
}

function LoginForm({ onDone }: { readonly onDone: (s: Session) => void }) {
  const t = useT();
  const [user, setUser] = useState('');
  const [password, setPassword] = useState('');
  const [error, setError] = useState<string | null>(null);
  const [busy, setBusy] = useState(false);
  const submit = async (e: FormEvent) => {
    e.preventDefault();
    setBusy(true);
    setError(null);
    try {
      await api.login(user, password);
      onDone(await api.session());
    } catch (err) {
      setError(
        err instanceof ApiError && (err.status === 401 || err.status === 403)
          ? t('login.failed')
          : (err as Error).message,
      );
    } finally {
      setBusy(false);
    }
  };
  return (
    <div className="centered" style={{ background: 'var(--bg)' }}>
      <form className="login" onSubmit={(e) => void submit(e)} data-testid="login.form">
        <h1>{t('login.title')}</h1>
        <div className="field">
          <label htmlFor="login-user">{t('login.user')}</label>
          <input
            id="login-user"
            className="input"
            autoComplete="username"
            value={user}
            onChange={(e) => setUser(e.target.value)}
            data-testid="login.user"
            ref={focusOnMount}
          />
        </div>
        <div className="field">
          <label htmlFor="login-password">{t('login.password')}</label>
          <input
            id="login-password"
            className="input"
            type="password"
            autoComplete="current-password"
            value={password}
            onChange={(e) => setPassword(e.target.value)}
            data-testid="login.password"
          />
        </div>
        {error ? (
          <p className="error-text" role="alert" data-testid="login.error" style={{ color: 'var(--danger)' }}>
            {error}
          </p>
        ) : null}
        <button
          className="btn primary"
          type="submit"
          disabled={busy || !user}
          style={{ width: '100%' }}
          data-testid="login.submit"
        >
          {t('login.submit')}
        </button>
      </form>
    </div>
  );
}
