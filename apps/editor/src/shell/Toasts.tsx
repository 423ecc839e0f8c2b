import { useEffect } from 'react';
import { create } from 'zustand';

interface ToastState {
  readonly message: string | null;
  readonly serial: number;
  show(message: string): void;
  clear(): void;
}

/** Short confirmations ("Saved version 3", "Pasted 2 nodes"); one at a time. */
export const useToast = create<ToastState>((set) => ({
  message: null,
  serial: 0,
  show: (message) => set((s) => ({ message, serial: s.serial + 1 })),
  clear: () => set({ message: null }),
}));

export function Toasts() {
  const { message, serial, clear } = useToast();
  // Keyed by serial: the same message shown again is a new toast with its own time on screen.
  return message ? <Toast key={serial} message={message} onDone={clear} /> : null;
}

function Toast({ message, onDone }: { readonly message: string; readonly onDone: () => void }) {
  useEffect(() => {
    const timer = setTimeout(onDone, 2600);
    return () => clearTimeout(timer);
  }, [onDone]);
  return (
    <div className="toast" role="status" data-testid="toast">
      {message}
    </div>
  );
}
