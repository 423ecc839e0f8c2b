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
  useEffect(() => {
    if (!message) return;
    const timer = setTimeout(clear, 2600);
    return () => clearTimeout(timer);
  }, [message, serial, clear]);
  return message ? (
    <div className="toast" role="status" data-testid="toast">
      {message}
    </div>
  ) : null;
}
