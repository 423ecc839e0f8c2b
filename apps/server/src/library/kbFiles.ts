import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import {
  aboxChanges,
  dumpYaml,
  followTaskRenames,
  loadKnowledgeBase,
  parseYaml,
  rebaseKnowledgeBase,
  replayChanges,
  taskWordIssues,
  updateYamlText,
  validateLibrary,
  type CoreIssue,
  type DroppedChange,
  type FollowedRenames,
  type KbChange,
  type KnowledgeBase,
  type KnowledgeBaseSources,
  type SourceFile,
  type TaskIssue,
  type TaskRename,
} from '@skillflow/core';
import { HttpError } from '../http/errors.ts';
import { KB_FILES } from '../scenario.ts';
import { writeFileAtomic } from './atomicWrite.ts';
import { versionOf, type LibraryIssue, type LibraryStore } from './libraryStore.ts';
import type { LiveTaskLibrary } from './liveLibrary.ts';
import { watchModelFolder } from './libraryWatcher.ts';
import { readScenarioSources, type ScenarioFileKind } from './scenarioSources.ts';

/** The knowledge-base files of a scenario folder (`concepts.yaml` …), one kind each. */
export type KbFileKind = (typeof KB_FILES)[number];

export function isKbFileKind(kind: string): kind is KbFileKind {
  return (KB_FILES as readonly string[]).includes(kind);
}

/** What the event stream carries about the KB files. */
export type KbFileEvent =
  | {
      readonly type: 'kb_file_changed';
      readonly kind: KbFileKind;
      readonly version: string;
      readonly by: 'editor' | 'disk';
      readonly user?: string;
    }
  /** A KB file changed on disk into something the server refused; it keeps `version`, the last good one. */
  | {
      readonly type: 'kb_file_invalid';
      readonly kind: KbFileKind;
      readonly file: string;
      readonly version: string;
      readonly issues: readonly LibraryIssue[];
    };

export interface KbFileSnapshot {
  readonly kind: KbFileKind;
  readonly file: string;
  readonly version: string;
  /** The file's YAML data (`{}` for a file that does not exist yet). */
  readonly data: unknown;
}

/** What a change of a KB file does to the tasks: per task, the problems it would newly have. */
export interface KbImpact {
  readonly tasks: readonly { readonly task: string; readonly issues: readonly LibraryIssue[] }[];
}

export interface KbCheck {
  /** Problems of the KB files themselves, with file and line; any of them refuses the save. */
  readonly issues: readonly LibraryIssue[];
  readonly impact: KbImpact;
  /** Whether a save would go through: no KB problem and no task error (warnings do not block). */
  readonly ok: boolean;
}

export interface KbSaved {
  readonly version: string;
  readonly issues: readonly LibraryIssue[];
  readonly impact: KbImpact;
  /** What the running system had changed and the new live KB keeps or drops (see `rebaseKnowledgeBase`). */
  readonly execution: {
    readonly kept: number;
    readonly dropped: readonly { readonly instance: string; readonly why: string }[];
  };
}

/** The changes execution made to the live KB, as the execution store keeps them across restarts. */
/** What a rename did to the task's words in `vocabulary.yaml`. */
export interface WordsFollowed {
  readonly moved: FollowedRenames['moved'];
  /** Why words that would have moved were left where they were. */
  readonly refused?: string;
}

export interface KbChangeLog {
  loadKbChanges(): KbChange[];
  appendKbChange(change: KbChange): void;
}

export interface KbFilesOptions {
  readonly scenarioDir: string;
  readonly displayPath: (path: string) => string;
  readonly library: LiveTaskLibrary;
  /** The task library's store: KB saves run in its queue, one after the other with task saves. */
  readonly store: LibraryStore;
  /** The KB the server runs on now. */
  readonly live: () => KnowledgeBase;
  /** Puts `kb` in place of the live KB everywhere (executor, routes, validation, NLU). */
  readonly swap: (kb: KnowledgeBase) => void;
  readonly changeLog?: KbChangeLog;
  readonly onEvent: (event: KbFileEvent) => void;
}

interface Entry {
  readonly kind: KbFileKind;
  readonly path: string;
  readonly file: string;
  /** '' for a file that does not exist. */
  text: string;
  version: string;
  refused?: string;
}

/** A candidate set of KB texts: loaded, the library checked against it, its impact measured. */
interface Candidate {
  readonly kb?: KnowledgeBase;
  readonly check: KbCheck;
}

/**
 * The scenario's KB files as versioned documents (issue 16, "Knowledge base in the browser"): read
 * one with its version; check what a change would break; save it the comment-keeping way through
 * the library's writer (one queue, atomic writes) after validating the whole scenario with it; and
 * then swap the server's live KB for the reloaded one with execution's changes kept. Hand edits of
 * the files (the watcher) take the same way.
 */
export class KnowledgeFiles {
  readonly #o: KbFilesOptions;
  readonly #entries = new Map<KbFileKind, Entry>();
  /** The KB as the files say, without what execution changed: what the live KB is rebased from. */
  #files: KnowledgeBase;

  private constructor(options: KbFilesOptions, files: KnowledgeBase) {
    this.#o = options;
    this.#files = files;
  }

  /** Reads every KB file; `files` is the KB loaded from them before execution's changes were applied. */
  static async open(options: KbFilesOptions, files: KnowledgeBase): Promise<KnowledgeFiles> {
    const kb = new KnowledgeFiles(options, files);
    for (const kind of KB_FILES) {
      const path = join(options.scenarioDir, `${kind}.yaml`);
      const text = (await readText(path)) ?? '';
      kb.#entries.set(kind, { kind, path, file: options.displayPath(path), text, version: versionOf(text) });
    }
    return kb;
  }

  /** The texts the live KB was loaded from (the browser loads the same KB from them). */
  source(kind: KbFileKind): SourceFile | null {
    const e = this.#entries.get(kind)!;
    return e.text === '' ? null : { path: e.file, text: e.text };
  }

  get(kind: string): KbFileSnapshot {
    const e = this.#entry(kind);
    return { kind: e.kind, file: e.file, version: e.version, data: dataOf(e) };
  }

  /** What saving `data` as the `kind` file would break, without saving. */
  check(kind: string, data: unknown): Promise<KbCheck> {
    return this.#o.store.exclusive(() => this.#candidate(this.#entry(kind), textFor(this.#entry(kind), data)).check);
  }

  /** Saves `data` over version `ifMatch`: validated, written keeping comments, then live. */
  save(kind: string, ifMatch: string | undefined, data: unknown, user?: string): Promise<KbSaved> {
    return this.#o.store.exclusive(async () => {
      const entry = this.#entry(kind);
      checkVersion(entry, ifMatch);
      const text = textFor(entry, data);
      const candidate = this.#candidate(entry, text);
      if (!candidate.check.ok || !candidate.kb) throw refused(entry, candidate.check);
      let execution: KbSaved['execution'] = { kept: 0, dropped: [] };
      if (text !== entry.text || entry.refused !== undefined)
        execution = await this.#write(entry, text, candidate.kb, user);
      return { version: entry.version, issues: candidate.check.issues, impact: candidate.check.impact, execution };
    });
  }

  /**
   * A task's words after the task or its nodes were renamed (a task save, a task rename): moved in
   * `vocabulary.yaml` to the new ids, checked and made live like any vocabulary save. Words the
   * renamed nodes no longer fit (a placeholder the new text lacks) are not moved: they stay under
   * the old id, reported by the load as not spoken, and `refused` says why.
   */
  followRenames(rename: TaskRename, user?: string): Promise<WordsFollowed> {
    return this.#o.store.exclusive(async () => {
      const entry = this.#entries.get('vocabulary')!;
      const followed = followTaskRenames(dataOf(entry), rename);
      if (!followed) return { moved: [] };
      const text = textFor(entry, followed.data);
      const candidate = this.#candidate(entry, text);
      if (!candidate.check.ok || !candidate.kb) {
        const first = [
          ...candidate.check.issues,
          ...candidate.check.impact.tasks.flatMap((t) => t.issues.filter((i) => i.severity === 'error')),
        ][0];
        return { moved: [], refused: first?.message ?? 'the words do not fit the renamed nodes' };
      }
      await this.#write(entry, text, candidate.kb, user);
      return { moved: followed.moved };
    });
  }

  /** Writes a checked text of the file and makes it live. */
  async #write(entry: Entry, text: string, kb: KnowledgeBase, user?: string): Promise<KbSaved['execution']> {
    await writeFileAtomic(entry.path, text);
    const execution = this.#commit(entry, text, kb);
    this.#o.onEvent({
      type: 'kb_file_changed',
      kind: entry.kind,
      version: entry.version,
      by: 'editor',
      ...(user ? { user } : {}),
    });
    return execution;
  }

  /** Takes in a KB file changed on disk (the watcher calls this); a broken one is reported, the last good one kept. */
  fileChanged(name: string): Promise<void> {
    const kind = name.replace(/\.ya?ml$/, '');
    if (!isKbFileKind(kind) || !/\.yaml$/.test(name)) return Promise.resolve();
    return this.#o.store.exclusive(async () => {
      const entry = this.#entries.get(kind)!;
      const text = (await readText(entry.path)) ?? '';
      if (text === entry.text) {
        if (entry.refused !== undefined) {
          // Back to the version the server has: the problem is gone.
          delete entry.refused;
          this.#o.onEvent({ type: 'kb_file_changed', kind, version: entry.version, by: 'disk' });
        }
        return;
      }
      if (text === entry.refused) return;
      const candidate = this.#candidate(entry, text);
      if (!candidate.check.ok || !candidate.kb) {
        entry.refused = text;
        const issues = [
          ...candidate.check.issues,
          ...candidate.check.impact.tasks.flatMap((t) => t.issues.filter((i) => i.severity === 'error')),
        ];
        this.#o.onEvent({ type: 'kb_file_invalid', kind, file: entry.file, version: entry.version, issues });
        return;
      }
      this.#commit(entry, text, candidate.kb);
      this.#o.onEvent({ type: 'kb_file_changed', kind, version: entry.version, by: 'disk' });
    });
  }

  #entry(kind: string): Entry {
    if (!isKbFileKind(kind))
      throw new HttpError(404, 'unknown_kb_file', `no KB file kind '${kind.slice(0, 40)}' (${KB_FILES.join(', ')})`);
    return this.#entries.get(kind)!;
  }

  /** The scenario with `text` as the `entry` file: the KB loaded, the library checked against it. */
  #candidate(entry: Entry, text: string): Candidate {
    const sources: Partial<Record<KbFileKind, SourceFile>> = {};
    for (const e of this.#entries.values()) {
      const t = e === entry ? text : e.text;
      if (t !== '') sources[e.kind] = { path: e.file, text: t };
    }
    const loaded = loadKnowledgeBase(sources as KnowledgeBaseSources);
    if (!loaded.ok) return { check: { issues: loaded.issues.map((i) => wire(i)), impact: { tasks: [] }, ok: false } };
    const taskOfFile = new Map(this.#o.library.loaded().map((t) => [t.file, t.task.id as string]));
    const key = (i: CoreIssue) => JSON.stringify([i.code, i.file, (i as TaskIssue).node, i.message]);
    const before = new Set(validateLibrary(this.#o.library, this.#files).map(key));
    const after = validateLibrary(this.#o.library, loaded.value).filter((i) => !before.has(key(i)));
    const tasks = new Map<string, LibraryIssue[]>();
    for (const i of after) {
      const task = (i.file && taskOfFile.get(i.file)) ?? '';
      tasks.set(task, [...(tasks.get(task) ?? []), wire(i, task || undefined)]);
    }
    const impact = { tasks: [...tasks].map(([task, issues]) => ({ task, issues })) };
    // The task words the dialogue speaks (a node's text in German …) must fit the library, as the
    // loader checks at start: a save the server would refuse to start on is refused here. Only
    // problems the edit brings: one a task edit left behind does not block saving another file.
    const words = this.#taskWordIssues(loaded.value, entry.kind === 'vocabulary' ? text : undefined);
    const ok = !words.length && !after.some((i) => (i.severity ?? 'error') === 'error');
    return { kb: loaded.value, check: { issues: words.map((i) => wire(i)), impact, ok } };
  }

  /** Problems of the vocabulary's task words in `kb` that the files as they are do not have. */
  #taskWordIssues(kb: KnowledgeBase, vocabularyText: string | undefined): CoreIssue[] {
    const e = this.#entries.get('vocabulary')!;
    const lines = (text: string) => {
      const r = text === '' ? undefined : parseYaml({ path: e.file, text });
      return r?.ok ? (path: readonly (string | number)[]) => r.parsed.lineOf(path) : undefined;
    };
    const key = (i: CoreIssue) => JSON.stringify([i.code, i.path, i.message]);
    const before = new Set(taskWordIssues(this.#files.vocabulary, this.#o.library, e.file).map(key));
    return taskWordIssues(kb.vocabulary, this.#o.library, e.file, lines(vocabularyText ?? e.text))
      .filter((i) => !before.has(key(i)))
      .map((i) => ({ ...i, message: `${taskWordPlace(i.path ?? [])}: ${i.message}` }));
  }

  /**
   * Makes `text` the file's version and `files` the KB the files say, and swaps the live KB for
   * the reloaded one plus execution's changes. The execution store learns what the swap changed
   * beyond its own records (an edit that overrides a run's change), so a restart comes back to
   * the same KB.
   */
  #commit(entry: Entry, text: string, files: KnowledgeBase): KbSaved['execution'] {
    entry.text = text;
    entry.version = versionOf(text);
    delete entry.refused;
    const rebased = rebaseKnowledgeBase(this.#files, files, this.#o.live());
    this.#files = files;
    const log = this.#o.changeLog;
    if (log) {
      const restart = files.fork();
      replayChanges(restart, log.loadKbChanges());
      // Robots that joined at run time come back by their factsheet (admission), not from the log.
      for (const c of aboxChanges(restart, rebased.kb))
        if (!(c.type === 'instance_add' && rebased.kb.getRobot(c.instance.id))) log.appendKbChange(c);
    }
    this.#o.swap(rebased.kb);
    return { kept: rebased.kept.length, dropped: rebased.dropped.map(droppedView) };
  }
}

/**
 * The KB files service as the server runs it: the files opened, their folder watched for hand
 * edits, and the scenario's texts (`GET /api/scenario/sources`) always the ones the live KB was
 * loaded from (the planner file as read at start).
 */
export async function serveKnowledgeFiles(
  options: KbFilesOptions & { readonly files: KnowledgeBase; readonly log: (line: string) => void },
): Promise<{ files: KnowledgeFiles; sources: Record<ScenarioFileKind, SourceFile | null>; close(): void }> {
  const files = await KnowledgeFiles.open(options, options.files);
  const watcher = watchModelFolder(
    options.scenarioDir,
    (name) => void files.fileChanged(name).catch((e: Error) => options.log(`KB file ${name}: ${e.message}`)),
    { log: options.log },
  );
  const read = await readScenarioSources(options.scenarioDir, options.displayPath);
  const sources = { planner: read.planner } as Record<ScenarioFileKind, SourceFile | null>;
  for (const kind of KB_FILES)
    Object.defineProperty(sources, kind, { enumerable: true, get: () => files.source(kind) });
  return { files, sources, close: () => watcher.close() };
}

/** Where in the task words an issue is, as a planner finds it: `task 'x', node 'y', de`. */
function taskWordPlace(path: readonly (string | number)[]): string {
  const [, task, which, a, b] = path;
  const place = [`task '${task}'`];
  if (which === 'say' && a !== undefined) place.push(`node '${a}'`, ...(b !== undefined ? [String(b)] : []));
  else if (which !== undefined) place.push(`${which}${a !== undefined ? ` (${a})` : ''}`);
  return place.join(', ');
}

function droppedView(d: DroppedChange): { instance: string; why: string } {
  return { instance: d.change.type === 'property_set' ? d.change.instance : d.change.instance.id, why: d.why };
}

/** The text a save of `data` writes: the file's text changed only where the data differs. */
function textFor(entry: Entry, data: unknown): string {
  if (data === null || typeof data !== 'object' || Array.isArray(data))
    throw new HttpError(400, 'bad_request', `'data' must be the ${entry.kind} file's content as an object`);
  return entry.text === '' ? dumpYaml(data) : updateYamlText(entry.text, data);
}

function dataOf(entry: Entry): unknown {
  if (entry.text === '') return {};
  const r = parseYaml({ path: entry.file, text: entry.text });
  return r.ok ? (r.parsed.data ?? {}) : {};
}

function checkVersion(entry: Entry, ifMatch: string | undefined): void {
  if (ifMatch === undefined) {
    throw new HttpError(
      409,
      'version_mismatch',
      `saving ${entry.file} needs the version it was opened at (If-Match: "<version>" from the ETag of GET /api/kb/files/${entry.kind}); the current version is ${entry.version}`,
      { version: entry.version },
    );
  }
  if (ifMatch !== entry.version) {
    throw new HttpError(
      409,
      'version_mismatch',
      `${entry.file} was changed since it was opened (version ${ifMatch}; now ${entry.version}), in another editor or on disk; reload it and apply your changes again`,
      { version: entry.version },
    );
  }
}

function refused(entry: Entry, check: KbCheck): HttpError {
  const errors = [...check.issues, ...check.impact.tasks.flatMap((t) => t.issues)].filter(
    (i) => i.severity === 'error',
  );
  return new HttpError(
    422,
    'invalid_kb',
    `${entry.file} was not saved: ${errors.length} problem${errors.length === 1 ? '' : 's'}${errors[0] ? ` (first: ${errors[0].message})` : ''}`,
    { issues: check.issues, impact: check.impact },
  );
}

/** An issue as the API sends it (the task library's shape). */
function wire(i: CoreIssue, task?: string): LibraryIssue {
  const t = i as TaskIssue;
  return {
    code: i.code,
    message: i.message,
    severity: i.severity ?? 'error',
    ...(task !== undefined ? { task } : {}),
    ...(t.node !== undefined ? { node: t.node } : {}),
    ...(t.edge !== undefined ? { edge: t.edge } : {}),
    ...(i.path?.length ? { path: i.path } : {}),
    ...(i.line !== undefined ? { line: i.line } : {}),
    ...(i.file !== undefined ? { file: i.file } : {}),
  };
}

async function readText(path: string): Promise<string | undefined> {
  try {
    return await readFile(path, 'utf8');
  } catch (e) {
    if ((e as NodeJS.ErrnoException).code === 'ENOENT') return undefined;
    throw e;
  }
}
