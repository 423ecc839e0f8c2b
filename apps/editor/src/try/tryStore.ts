import { create } from 'zustand';
import {
  entryOf,
  resolveArgumentNames,
  type ArgumentValue,
  type NamedArgument,
  type Parameter,
  type TaskDefinition,
} from '@skillflow/core';
import { ApiError } from '../api/client.ts';
import { studio, type Oracle, type PlanAnswer, type Preflight } from '../api/studio.ts';
import { fingerprint, toFileData } from '../model/fileData.ts';
import { useKbModel } from '../kb/kbModel.ts';
import { useLang } from '../i18n/useT.ts';
import { useEditor } from '../store/editorStore.ts';
import { planByNode, topNodeOf } from './planView.ts';

/**
 * The Try panel: arguments as a planner types them (names and synonyms), the oracle, and the last
 * answer of `POST /api/plan` and `POST /api/preflight` for the graph as drawn. The answer remembers
 * what it was made for, so the panel can say when the graph or the arguments changed since.
 */
export interface TryResult {
  readonly task: string;
  /** Fingerprint of the graph that was planned, and whether it had unsaved changes. */
  readonly graph: string;
  readonly unsaved: boolean;
  readonly args: Readonly<Record<string, ArgumentValue>>;
  readonly named: readonly NamedArgument[];
  readonly oracle: Oracle;
  readonly answer: PlanAnswer;
  readonly preflight: Preflight | { readonly error: string; readonly missing: boolean } | null;
}

interface TryState {
  readonly open: boolean;
  /** What the planner typed, per task and parameter. */
  readonly args: Readonly<Record<string, Readonly<Record<string, string>>>>;
  readonly oracle: Oracle;
  readonly busy: boolean;
  readonly error: string | null;
  readonly result: TryResult | null;
  /** How many answers (or failures) have come back: a new one is told apart from the last by it. */
  readonly answers: number;
  /** The pre-flight path shown on the canvas. */
  readonly path: number | null;
  setOpen(open: boolean): void;
  setArg(task: string, parameter: string, value: string): void;
  setOracle(oracle: Oracle): void;
  selectPath(index: number | null): void;
  plan(task: TaskDefinition, unsaved: boolean): Promise<void>;
  reset(): void;
}

/** Arguments of a call from what was typed: numbers as numbers, names as the KB ids they mean. */
export function callArguments(
  parameters: readonly Parameter[],
  typed: Readonly<Record<string, string>>,
): { args: Record<string, ArgumentValue>; named: NamedArgument[] } {
  const raw: Record<string, ArgumentValue> = {};
  for (const p of parameters) {
    const v = (typed[p.name] ?? '').trim();
    if (!v) continue;
    raw[p.name] = p.type === 'number' && /^-?\d+(\.\d+)?$/.test(v) ? Number(v) : v;
  }
  const kb = useKbModel.getState().kb;
  if (!kb) return { args: raw, named: [] };
  // The server accepts ids; the page turns names and synonyms into them and says how it read each.
  const r = resolveArgumentNames(kb, parameters, raw);
  return { args: r.args, named: r.named };
}

export const useTry = create<TryState>((set, get) => ({
  open: false,
  args: {},
  oracle: 'model',
  busy: false,
  error: null,
  result: null,
  answers: 0,
  path: null,
  setOpen(open) {
    set({ open });
  },
  setArg(task, parameter, value) {
    set({ args: { ...get().args, [task]: { ...get().args[task], [parameter]: value } } });
  },
  setOracle(oracle) {
    set({ oracle });
  },
  selectPath(index) {
    set({ path: get().path === index ? null : index });
  },
  reset() {
    set({ result: null, path: null, error: null });
  },
  async plan(task, unsaved) {
    const parameters = entryOf(task)?.parameters ?? [];
    const { args, named } = callArguments(parameters, get().args[task.id] ?? {});
    const oracle = get().oracle;
    const draft = toFileData(task);
    // Refusals, reasons and names come back in the planner's language.
    const lang = useLang.getState().lang;
    set({ busy: true, error: null });
    try {
      const [answer, preflight] = await Promise.all([
        studio.plan(task.id, args, { oracle, draft, lang }),
        studio.preflight(task.id, args, draft, lang).catch((e: unknown) => ({
          error: (e as Error).message,
          missing: e instanceof ApiError && e.status === 404 && e.code === 'not_found',
        })),
      ]);
      set({
        busy: false,
        answers: get().answers + 1,
        path: null,
        result: { task: task.id, graph: fingerprint(draft), unsaved, args, named, oracle, answer, preflight },
      });
      // Show what the answer is about: the nodes the plan puts robots or refusals on, or those of the
      // segment no robot can do (a long task's fit would open at its start, far from them).
      const marked = answer.ok
        ? [...planByNode(answer.plan, task).keys()]
        : (answer.issue.unmatched?.actions ?? []).map(topNodeOf).filter((id) => task.nodes.some((n) => n.id === id));
      useEditor.getState().requestView(marked.length ? { kind: 'focus', ids: [...new Set(marked)] } : { kind: 'fit' });
    } catch (e) {
      set({ busy: false, answers: get().answers + 1, error: (e as Error).message });
    }
  },
}));
