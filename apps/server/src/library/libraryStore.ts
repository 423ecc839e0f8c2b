import { createHash } from 'node:crypto';
import { mkdir, readdir, readFile } from 'node:fs/promises';
import { extname, join } from 'node:path';
import {
  calledTasks,
  connectHandle,
  createNode,
  kindOf,
  loadTaskFile,
  parseYaml,
  readNodeField,
  saveTaskFile,
  taskFileSchema,
  taskFromFileData,
  TaskLibrary,
  taskToFileData,
  updateYamlDocument,
  updateYamlText,
  validateLibrary,
  type CoreIssue,
  type KnowledgeBase,
  type LoadedTask,
  type SourceFile,
  type TaskDefinition,
  type TaskIssue,
} from '@skillflow/core';
import { HttpError } from '../http/errors.ts';
import { removeFileDurably, writeFileAtomic } from './atomicWrite.ts';
import type { LiveTaskLibrary } from './liveLibrary.ts';
import { SerialQueue } from './serialQueue.ts';

/** A problem of a task graph as the editor gets it: where (task, node, field path, line) and what. */
export interface LibraryIssue {
  readonly code: string;
  readonly message: string;
  readonly severity: 'error' | 'warning';
  /** Task the problem is in (a caller's problem can come from the task being saved). */
  readonly task?: string;
  readonly node?: string;
  /** The transition: the node it leaves and its handle. */
  readonly edge?: { readonly source: string; readonly handle: string };
  readonly path?: readonly (string | number)[];
  readonly line?: number;
  readonly file?: string;
}

/** What the event stream carries about the task library. */
export type LibraryEvent =
  | {
      readonly type: 'library_changed';
      readonly task: string;
      readonly version: string;
      readonly by: 'editor' | 'disk';
      readonly deleted?: true;
    }
  /** A task file changed on disk into something the server refused; it keeps `version`, the last good one. */
  | {
      readonly type: 'library_invalid';
      readonly task: string;
      readonly file: string;
      readonly version: string | null;
      readonly issues: readonly LibraryIssue[];
    };

/** A task graph in the file's data shape (`TaskFile`), as the editor sends and receives it. */
export type TaskData = Record<string, unknown>;

export interface TaskSnapshot {
  readonly id: string;
  readonly file: string;
  readonly version: string;
  readonly data: TaskData;
}

interface Entry {
  readonly id: string;
  /** Absolute path of the file. */
  readonly path: string;
  /** The path as messages show it (relative to the working directory). */
  readonly file: string;
  /** Text of the version the live library holds. */
  text: string;
  version: string;
  /** A newer text on disk that the server refused, and its version (reported once). */
  refused?: { readonly text: string; readonly version: string };
}

export interface LibraryStoreOptions {
  /** The scenario's `tasks/` folder. */
  readonly tasksDir: string;
  readonly kb: KnowledgeBase;
  /** The live library every part of the server uses; the store keeps it up to date. */
  readonly library: LiveTaskLibrary;
  /** How a path appears in messages (the scenario loader's convention). */
  readonly displayPath: (path: string) => string;
  readonly onEvent: (event: LibraryEvent) => void;
}

/** A version is a hash of the file's text: the same text is the same version, whoever wrote it. */
export function versionOf(text: string): string {
  return createHash('sha256').update(text, 'utf8').digest('base64url').slice(0, 22);
}

const ID_RULE = taskFileSchema.shape.id;
const TASK_FILE = /^[^.].*\.ya?ml$/;

/**
 * The task library as files with versions: reads, saves, creates, deletes and renames task files
 * for the editor, and takes in what others changed on disk. Every change is validated against the
 * whole library and the KB before it is written, written atomically, and then put into the live
 * library, all inside one queue (see `SerialQueue`). Saves keep comments and formatting
 * (`updateYamlText`). Errors are `HttpError`s with the codes of the HTTP API.
 */
export class LibraryStore {
  readonly #queue = new SerialQueue();
  readonly #entries = new Map<string, Entry>();
  readonly #options: LibraryStoreOptions;
  /** What tasks are validated against: the live KB, replaced when the KB files change. */
  #kb: KnowledgeBase;

  private constructor(options: LibraryStoreOptions) {
    this.#options = options;
    this.#kb = options.kb;
  }

  /**
   * Runs `job` in the store's queue, so that it is validated and written one after the other with
   * every task save: a KB file save checks the whole library, which must not change meanwhile.
   */
  exclusive<T>(job: () => Promise<T> | T): Promise<T> {
    return this.#queue.run(job);
  }

  /** Tasks are validated against `kb` from now on (the KB files were edited). */
  useKnowledgeBase(kb: KnowledgeBase): void {
    this.#kb = kb;
  }

  /** Reads the version of every task file of the live library. */
  static async open(options: LibraryStoreOptions): Promise<LibraryStore> {
    const store = new LibraryStore(options);
    for (const name of await listTaskFiles(options.tasksDir)) {
      const id = idOfFile(name);
      if (!options.library.getLoaded(id)) continue;
      const path = join(options.tasksDir, name);
      const text = await readFile(path, 'utf8');
      store.#entries.set(id, { id, path, file: options.displayPath(path), text, version: versionOf(text) });
    }
    return store;
  }

  get(id: string): TaskSnapshot {
    const entry = this.#entry(id);
    return { id, file: entry.file, version: entry.version, data: fileData(this.#options.library.get(id)!) };
  }

  /** The text of every task file the live library holds, for the browser to load the same library. */
  sources(): SourceFile[] {
    return [...this.#entries.values()]
      .sort((a, b) => a.file.localeCompare(b.file))
      .map((e) => ({ path: e.file, text: e.text }));
  }

  /** Saves an edited graph over version `ifMatch`; warnings come back, errors refuse the save. */
  save(id: string, ifMatch: string | undefined, data: unknown): Promise<{ version: string; issues: LibraryIssue[] }> {
    return this.#queue.run(async () => {
      await this.#takeInDisk(id);
      const entry = this.#entry(id);
      if (!isObject(data) || data['id'] !== id)
        throw new HttpError(
          400,
          'id_mismatch',
          `the graph's id (${JSON.stringify(isObject(data) ? data['id'] : undefined)}) must be the task's id '${id}'; use rename to change it`,
        );
      this.#checkVersion(entry, ifMatch);
      const draft = this.#draft(data, entry);
      if (!draft.ok) throw invalid(id, draft.issues);
      const issues = this.#check([draft.loaded], []);
      if (issues.some(isError)) throw invalid(id, issues);
      // A file the server refused on disk is replaced even by an unchanged graph: that is the fix.
      if (draft.text !== entry.text || entry.refused) {
        await writeFileAtomic(entry.path, draft.text);
        this.#commit(entry, draft.text, draft.loaded);
        this.#options.onEvent({ type: 'library_changed', task: id, version: entry.version, by: 'editor' });
      }
      return { version: entry.version, issues };
    });
  }

  /** Creates a task: blank (an entry connected to an end) or a copy of `copyOf` under the new id. */
  create(id: string, copyOf: string | undefined): Promise<TaskSnapshot> {
    return this.#queue.run(async () => {
      checkId(id);
      const path = join(this.#options.tasksDir, `${id}.yaml`);
      await mkdir(this.#options.tasksDir, { recursive: true });
      if (
        this.#options.library.getLoaded(id) ||
        (await listTaskFiles(this.#options.tasksDir)).some((n) => idOfFile(n) === id)
      ) {
        throw new HttpError(409, 'task_exists', `a task '${id}' exists already`);
      }
      let text: string;
      if (copyOf !== undefined) {
        await this.#takeInDisk(copyOf);
        const source = this.#entry(copyOf);
        // The copy keeps the original's comments; only its id line differs.
        text = updateYamlText(source.text, { ...rawData(source.text), id });
      } else {
        text = saveTaskFile(blankTask(id));
      }
      const file = this.#options.displayPath(path);
      const loaded = loadTaskFile({ path: file, text });
      if (!loaded.ok) throw invalid(id, this.#wire(loaded.issues, [id]));
      const issues = this.#check([loaded.value], []);
      if (issues.some(isError)) throw invalid(id, issues);
      try {
        await writeFileAtomic(path, text, { exclusive: true });
      } catch (e) {
        if ((e as NodeJS.ErrnoException).code === 'EEXIST')
          throw new HttpError(409, 'task_exists', `a task '${id}' exists already`);
        throw e;
      }
      const entry: Entry = { id, path, file, text, version: versionOf(text) };
      this.#entries.set(id, entry);
      this.#options.library.replace(loaded.value);
      this.#options.onEvent({ type: 'library_changed', task: id, version: entry.version, by: 'editor' });
      return { id, file, version: entry.version, data: fileData(loaded.value.task) };
    });
  }

  /** Deletes a task that no other task calls. */
  remove(id: string, ifMatch: string | undefined): Promise<void> {
    return this.#queue.run(async () => {
      await this.#takeInDisk(id);
      const entry = this.#entry(id);
      this.#checkVersion(entry, ifMatch);
      const callers = this.#callersOf(id);
      if (callers.length)
        throw new HttpError(
          409,
          'task_in_use',
          `'${id}' is called by ${callers.map((c) => `'${c}'`).join(', ')}; remove those calls first`,
          { callers },
        );
      await removeFileDurably(entry.path);
      this.#entries.delete(id);
      this.#options.library.remove(id);
      this.#options.onEvent({ type: 'library_changed', task: id, version: entry.version, by: 'editor', deleted: true });
    });
  }

  /** Renames a task (file and id) and points every call of it in other tasks at the new id. */
  rename(
    id: string,
    ifMatch: string | undefined,
    to: string,
  ): Promise<{ id: string; version: string; callers: string[] }> {
    return this.#queue.run(async () => {
      await this.#takeInDisk(id);
      const entry = this.#entry(id);
      checkId(to);
      if (to === id) throw new HttpError(400, 'bad_request', `'${id}' is already called '${to}'`);
      this.#checkVersion(entry, ifMatch);
      if (
        this.#options.library.getLoaded(to) ||
        (await listTaskFiles(this.#options.tasksDir)).some((n) => idOfFile(n) === to)
      ) {
        throw new HttpError(409, 'task_exists', `a task '${to}' exists already`);
      }
      for (const c of this.#callersOf(id)) await this.#takeInDisk(c);
      const callers = this.#callersOf(id);
      const path = join(this.#options.tasksDir, `${to}${extname(entry.path)}`);
      const file = this.#options.displayPath(path);
      // Only the id line and the `task:` lines of the calls change (a recursive task's own calls
      // too); everything else stays as written.
      const renamed = {
        path,
        file,
        text: updateYamlText(
          entry.text,
          retargetCalls({ ...rawData(entry.text), id: to }, this.#options.library.get(id)!, id, to),
        ),
      };
      const updated = callers.map((c) => {
        const e = this.#entries.get(c)!;
        return {
          entry: e,
          text: updateYamlText(e.text, retargetCalls(rawData(e.text), this.#options.library.get(c)!, id, to)),
        };
      });
      const loadedRenamed = loadTaskFile({ path: file, text: renamed.text });
      const loadedCallers = updated.map((u) => loadTaskFile({ path: u.entry.file, text: u.text }));
      const shapeProblems = [loadedRenamed, ...loadedCallers].flatMap((l) => (l.ok ? [] : l.issues));
      if (shapeProblems.length || !loadedRenamed.ok) throw invalid(to, this.#wire(shapeProblems, [to]));
      const callersLoaded = loadedCallers
        .map((l) => (l.ok ? l.value : undefined))
        .filter((l): l is LoadedTask => l !== undefined);
      const issues = this.#check([loadedRenamed.value, ...callersLoaded], [id]);
      if (issues.some(isError)) throw invalid(to, issues);
      // New file first, callers next, the old file last: whatever happens in between, no call
      // points at a task that is not on disk.
      await writeFileAtomic(path, renamed.text, { exclusive: true });
      for (const u of updated) await writeFileAtomic(u.entry.path, u.text);
      await removeFileDurably(entry.path);
      this.#entries.delete(id);
      this.#options.library.remove(id);
      const fresh: Entry = { id: to, path, file, text: renamed.text, version: versionOf(renamed.text) };
      this.#entries.set(to, fresh);
      this.#options.library.replace(loadedRenamed.value);
      updated.forEach((u, i) => {
        this.#commit(u.entry, u.text, callersLoaded[i]!);
      });
      this.#options.onEvent({ type: 'library_changed', task: id, version: entry.version, by: 'editor', deleted: true });
      this.#options.onEvent({ type: 'library_changed', task: to, version: fresh.version, by: 'editor' });
      for (const u of updated)
        this.#options.onEvent({ type: 'library_changed', task: u.entry.id, version: u.entry.version, by: 'editor' });
      return { id: to, version: fresh.version, callers };
    });
  }

  /**
   * Problems of an unsaved graph, with the whole-library checks as if it were saved (callers of
   * it, recursion), line numbers as in the file the save would write.
   */
  validate(data: unknown): LibraryIssue[] {
    if (!isObject(data)) throw new HttpError(400, 'bad_request', "'data' must be a task graph object");
    const id = typeof data['id'] === 'string' ? data['id'] : '';
    const entry = this.#entries.get(id);
    const path = join(this.#options.tasksDir, `${id || 'draft'}.yaml`);
    const draft = this.#draft(
      data,
      entry ?? { id, path, file: this.#options.displayPath(path), text: '', version: '' },
    );
    if (!draft.ok) return draft.issues;
    return this.#check([draft.loaded], []);
  }

  /**
   * Takes in what changed on disk for one task file name (the watcher calls this): a valid change
   * goes into the live library, a broken one is reported and the last good version kept.
   */
  fileChanged(name: string): Promise<void> {
    if (!TASK_FILE.test(name)) return Promise.resolve();
    return this.#queue.run(() => this.#takeInDisk(idOfFile(name), name));
  }

  /** Resolves when every change queued so far is done. */
  idle(): Promise<void> {
    return this.#queue.idle();
  }

  /** Must run inside the queue. Reads the task's file and takes in a change nobody has seen yet. */
  async #takeInDisk(id: string, name?: string): Promise<void> {
    const entry = this.#entries.get(id);
    // An id from a URL becomes a file name only when it is a valid task id (no `../`); names from
    // the watcher are names of files in the folder.
    if (!entry && name === undefined && !ID_RULE.safeParse(id).success) return;
    const path = entry?.path ?? join(this.#options.tasksDir, name ?? `${id}.yaml`);
    let text: string | undefined;
    try {
      text = await readFile(path, 'utf8');
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code !== 'ENOENT') throw e;
    }
    if (text === undefined) {
      if (!entry) return;
      const callers = this.#callersOf(id);
      if (callers.length) {
        // Tasks still call it: keep the last version in the live library (and write it back on
        // the next save) rather than break the callers.
        if (entry.refused?.version === 'removed') return;
        entry.refused = { text: entry.text, version: 'removed' };
        this.#options.onEvent({
          type: 'library_invalid',
          task: id,
          file: entry.file,
          version: entry.version,
          issues: [
            {
              code: 'task_in_use',
              message: `the file was removed on disk, but ${callers.map((c) => `'${c}'`).join(', ')} call it; the server keeps its last version`,
              severity: 'error',
              task: id,
              file: entry.file,
            },
          ],
        });
        return;
      }
      this.#entries.delete(id);
      this.#options.library.remove(id);
      this.#options.onEvent({ type: 'library_changed', task: id, version: entry.version, by: 'disk', deleted: true });
      return;
    }
    const version = versionOf(text);
    if (entry && version === entry.version) {
      // Back to the version the server has (an edit on disk undone): the problem is gone.
      if (entry.refused) {
        delete entry.refused;
        this.#options.onEvent({ type: 'library_changed', task: id, version, by: 'disk' });
      }
      return;
    }
    if (entry && version === entry.refused?.version) return;
    const file = entry?.file ?? this.#options.displayPath(path);
    const refuse = (issues: LibraryIssue[]) => {
      if (entry) entry.refused = { text, version };
      this.#options.onEvent({ type: 'library_invalid', task: id, file, version: entry?.version ?? null, issues });
    };
    const loaded = loadTaskFile({ path: file, text });
    if (!loaded.ok) return refuse(this.#wire(loaded.issues, []));
    if (loaded.value.task.id !== id) {
      return refuse([
        {
          code: 'task_id_mismatch',
          message: `task id '${loaded.value.task.id}' differs from its file name '${id}'`,
          severity: 'error',
          task: id,
          file,
          line: 1,
        },
      ]);
    }
    const issues = this.#check([loaded.value], []);
    if (issues.some(isError)) return refuse(issues);
    if (entry) this.#commit(entry, text, loaded.value);
    else {
      this.#entries.set(id, { id, path, file, text, version });
      this.#options.library.replace(loaded.value);
    }
    this.#options.onEvent({ type: 'library_changed', task: id, version, by: 'disk' });
  }

  #entry(id: string): Entry {
    const entry = this.#entries.get(id);
    if (!entry) throw new HttpError(404, 'unknown_task', `no task '${id}'`);
    return entry;
  }

  #checkVersion(entry: Entry, ifMatch: string | undefined): void {
    if (ifMatch === undefined) {
      throw new HttpError(
        409,
        'version_mismatch',
        `saving '${entry.id}' needs the version it was opened at (If-Match: "<version>" from the ETag of GET /api/library/${entry.id}); the current version is ${entry.version}`,
        { version: entry.version },
      );
    }
    if (ifMatch !== entry.version) {
      throw new HttpError(
        409,
        'version_mismatch',
        `'${entry.id}' was changed since it was opened (version ${ifMatch}; now ${entry.version}), by another editor or on disk; reload it and apply your changes again`,
        { version: entry.version },
      );
    }
  }

  #commit(entry: Entry, text: string, loaded: LoadedTask): void {
    entry.text = text;
    entry.version = versionOf(text);
    delete entry.refused;
    this.#options.library.replace(loaded);
  }

  /**
   * The file text a save of `data` over `entry` writes, and the task loaded from it. The data is
   * first brought to the canonical file shape (defaults left out), then applied to the file's
   * text; shape problems carry the lines of that text.
   */
  #draft(
    data: TaskData,
    entry: Entry,
  ): { ok: true; text: string; loaded: LoadedTask } | { ok: false; issues: LibraryIssue[] } {
    // A file on disk that the server refused may still hold comments someone just wrote.
    const base = entry.refused && entry.refused.version !== 'removed' ? entry.refused.text : entry.text;
    const apply = (d: unknown) => {
      if (base === '') return null;
      const r = updateYamlDocument(base, d);
      return r.preserved || base === entry.text ? r.text : updateYamlText(entry.text, d);
    };
    const task = taskFromFileData(data);
    if (!task.ok) {
      // Located in the text the save would have written, so the lines mean something.
      const located = loadTaskFile({ path: entry.file, text: apply(data) ?? updateYamlText('', data) });
      return { ok: false, issues: this.#wire(located.ok ? task.issues : located.issues, [entry.id]) };
    }
    const text = apply(fileData(task.value)) ?? saveTaskFile(task.value);
    const loaded = loadTaskFile({ path: entry.file, text });
    if (!loaded.ok) return { ok: false, issues: this.#wire(loaded.issues, [entry.id]) };
    return { ok: true, text, loaded: loaded.value };
  }

  /** Whole-library validation of the live library with `upsert` put in and `removed` taken out. */
  #check(upsert: readonly LoadedTask[], removed: readonly string[]): LibraryIssue[] {
    const tasks = new Map(this.#options.library.loaded().map((t) => [t.task.id as string, t]));
    for (const id of removed) tasks.delete(id);
    for (const t of upsert) tasks.set(t.task.id, t);
    const candidate = new TaskLibrary(tasks.values());
    return this.#wire(
      validateLibrary(candidate, this.#kb),
      upsert.map((t) => t.task.id),
      candidate,
    );
  }

  /**
   * Issues as the API sends them. The live library has no errors (nothing with errors gets in), so
   * every error is caused by the change; warnings of tasks the change did not touch are left out.
   */
  #wire(issues: readonly (CoreIssue | TaskIssue)[], touched: readonly string[], library?: TaskLibrary): LibraryIssue[] {
    const taskOfFile = new Map((library?.ids() ?? []).map((id) => [library!.getLoaded(id)!.file, id as string]));
    return issues
      .map((i: TaskIssue): LibraryIssue => {
        const task = i.file ? taskOfFile.get(i.file) : undefined;
        const node = i.node ?? (i.path?.[0] === 'nodes' && typeof i.path[1] === 'string' ? i.path[1] : undefined);
        return {
          code: i.code,
          message: i.message,
          severity: i.severity ?? 'error',
          ...(task !== undefined ? { task } : touched.length === 1 ? { task: touched[0]! } : {}),
          ...(node !== undefined ? { node } : {}),
          ...(i.edge !== undefined ? { edge: i.edge } : {}),
          ...(i.path?.length ? { path: i.path } : {}),
          ...(i.line !== undefined ? { line: i.line } : {}),
          ...(i.file !== undefined ? { file: i.file } : {}),
        };
      })
      .filter((i) => i.severity === 'error' || i.task === undefined || touched.includes(i.task));
  }

  /** Tasks other than `id` that call `id`. */
  #callersOf(id: string): string[] {
    return this.#options.library
      .tasks()
      .filter((t) => t.id !== id && calledTasks(t).some((c) => c === id))
      .map((t) => t.id as string)
      .sort();
  }
}

function invalid(id: string, issues: readonly LibraryIssue[]): HttpError {
  const errors = issues.filter(isError);
  const first = errors[0] ?? issues[0];
  return new HttpError(
    422,
    'invalid_task',
    `'${id}' was not saved: ${errors.length} problem${errors.length === 1 ? '' : 's'}${first ? ` (first: ${first.message})` : ''}`,
    { issues },
  );
}

function isError(i: LibraryIssue): boolean {
  return i.severity === 'error';
}

function isObject(v: unknown): v is Record<string, unknown> {
  return v !== null && typeof v === 'object' && !Array.isArray(v);
}

function checkId(id: string): void {
  const r = ID_RULE.safeParse(id);
  if (!r.success)
    throw new HttpError(
      400,
      'invalid_id',
      `'${id}' is not a valid task id: ${r.error.issues[0]?.message ?? 'invalid'}`,
    );
}

function idOfFile(name: string): string {
  return name.replace(/\.ya?ml$/, '');
}

async function listTaskFiles(dir: string): Promise<string[]> {
  try {
    return (await readdir(dir)).filter((n) => TASK_FILE.test(n)).sort();
  } catch (e) {
    if ((e as NodeJS.ErrnoException).code === 'ENOENT') return [];
    throw e;
  }
}

/** The task in the file's data shape, canonical (what `saveTaskFile` writes, as data). */
function fileData(task: TaskDefinition): TaskData {
  return taskToFileData(task) as unknown as TaskData;
}

/** The data of a file as written (not canonical), for edits that must touch nothing else. */
function rawData(text: string): TaskData {
  const r = parseYaml({ path: 'task.yaml', text });
  if (!r.ok || !isObject(r.parsed.data)) throw new Error('a task file of the live library does not parse');
  return r.parsed.data;
}

/** A new task: an entry connected to an end, one below the other; not callable. */
function blankTask(id: string): TaskDefinition {
  const end = createNode('end', 'end', { position: { x: 0, y: 160 } });
  const start = connectHandle(createNode('entry', 'start', { position: { x: 0, y: 0 } }), 'next', end.id)!;
  return { id: id as TaskDefinition['id'], nodes: [start, end] };
}

/**
 * The file data with every reference to task `from` (the fields the node kinds declare as task
 * references, e.g. a call node's `task:`) pointing at `to`; nothing else changed.
 */
function retargetCalls(data: TaskData, task: TaskDefinition, from: string, to: string): TaskData {
  const out = structuredClone(data);
  for (const node of task.nodes) {
    for (const field of kindOf(node).fields(node)) {
      if (field.type !== 'task-ref' || readNodeField(node, field.path) !== from) continue;
      let at: unknown = (out['nodes'] as Record<string, unknown>)[node.id];
      for (const key of field.filePath.slice(0, -1)) at = (at as Record<string | number, unknown>)[key];
      (at as Record<string | number, unknown>)[field.filePath.at(-1)!] = to;
    }
  }
  return out;
}
