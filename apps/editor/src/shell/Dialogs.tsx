import { useEffect, useRef, useState, type FormEvent, type ReactNode } from 'react';
import { create } from 'zustand';
import { useT } from '../i18n/useT.ts';

/**
 * In-app dialogs (never `window.prompt`): a question with an answer, awaited by the caller.
 * `validate` returns the problem with the input in words, or null when it is fine.
 */
type Request =
  | {
      kind: 'prompt';
      title: string;
      label: string;
      initial: string;
      confirm: string;
      validate: (v: string) => string | null;
      resolve: (v: string | null) => void;
    }
  | {
      kind: 'confirm';
      title: string;
      body: ReactNode;
      confirm: string;
      danger: boolean;
      resolve: (ok: boolean) => void;
    }
  | { kind: 'alert'; title: string; body: ReactNode; resolve: () => void };

const useDialogs = create<{ current: Request | null }>(() => ({ current: null }));

export const dialogs = {
  prompt: (o: {
    title: string;
    label: string;
    initial?: string;
    confirm: string;
    validate?: (v: string) => string | null;
  }) =>
    new Promise<string | null>((resolve) =>
      useDialogs.setState({ current: { kind: 'prompt', initial: '', validate: () => null, ...o, resolve } }),
    ),
  confirm: (o: { title: string; body: ReactNode; confirm: string; danger?: boolean }) =>
    new Promise<boolean>((resolve) =>
      useDialogs.setState({ current: { kind: 'confirm', danger: false, ...o, resolve } }),
    ),
  alert: (o: { title: string; body: ReactNode }) =>
    new Promise<void>((resolve) => useDialogs.setState({ current: { kind: 'alert', ...o, resolve } })),
};

function close() {
  useDialogs.setState({ current: null });
}

export function DialogHost() {
  const current = useDialogs((s) => s.current);
  if (!current) return null;
  return <DialogView key={current.title + current.kind} request={current} />;
}

function DialogView({ request }: { readonly request: Request }) {
  const t = useT();
  const [value, setValue] = useState(request.kind === 'prompt' ? request.initial : '');
  const [touched, setTouched] = useState(false);
  const input = useRef<HTMLInputElement>(null);
  const confirm = useRef<HTMLButtonElement>(null);
  // The dialog takes the focus: a prompt on its text (selected, to type over), otherwise on its answer.
  useEffect(() => {
    if (input.current) {
      input.current.focus();
      input.current.select();
    } else confirm.current?.focus();
  }, []);
  const cancel = () => {
    close();
    if (request.kind === 'prompt') request.resolve(null);
    else if (request.kind === 'confirm') request.resolve(false);
    else request.resolve();
  };
  const problem = request.kind === 'prompt' ? request.validate(value) : null;
  const submit = (e: FormEvent) => {
    e.preventDefault();
    setTouched(true);
    if (request.kind === 'prompt') {
      if (problem) return;
      close();
      request.resolve(value);
    } else if (request.kind === 'confirm') {
      close();
      request.resolve(true);
    } else {
      close();
      request.resolve();
    }
  };
  return (
    // biome-ignore lint/a11y/noStaticElementInteractions: a press on the backdrop is the pointer's way to cancel; the keyboard's is Escape and the Cancel button
    <div
      className="backdrop"
      onMouseDown={(e) => e.target === e.currentTarget && cancel()}
      onKeyDown={(e) => e.key === 'Escape' && cancel()}
    >
      <form
        className="dialog"
        role="dialog"
        aria-modal="true"
        aria-labelledby="dialog-title"
        onSubmit={submit}
        data-testid="dialog"
      >
        <header>
          <h2 id="dialog-title">{request.title}</h2>
        </header>
        <div className="body">
          {request.kind === 'prompt' ? (
            <div className="field">
              <label htmlFor="dialog-input">{request.label}</label>
              <input
                id="dialog-input"
                ref={input}
                className={`input mono ${touched && problem ? 'invalid' : ''}`}
                value={value}
                spellCheck={false}
                onChange={(e) => {
                  setValue(e.target.value);
                  setTouched(true);
                }}
                data-testid="dialog.input"
              />
              {touched && problem ? (
                <div className="error-text" data-testid="dialog.error">
                  {problem}
                </div>
              ) : null}
            </div>
          ) : (
            <div style={{ color: 'var(--text-2)' }}>{request.body}</div>
          )}
        </div>
        <footer>
          {request.kind !== 'alert' ? (
            <button type="button" className="btn" onClick={cancel} data-testid="dialog.cancel">
              {t('dialog.cancel')}
            </button>
          ) : null}
          <button
            type="submit"
            className={`btn ${request.kind === 'confirm' && request.danger ? 'danger' : 'primary'}`}
            ref={confirm}
            data-testid="dialog.confirm"
          >
            {request.kind === 'alert' ? t('dialog.ok') : request.confirm}
          </button>
        </footer>
      </form>
    </div>
  );
}
