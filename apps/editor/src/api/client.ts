/**
 * The server's HTTP API as typed functions. Errors come back as data (`ApiError` with the
 * server's `{code, message}` and the HTTP status), so callers decide what a 409 or 422 means to
 * the planner; nothing here shows UI.
 */
import type { CoreIssue } from '@skillflow/core';

/** A task in its wire form: the task file's data (`models/schema/task.schema.json`) as JSON. */
export type TaskFileData = Readonly<Record<string, unknown>>;

/** What a save or rename did to the task's translations in vocabulary.yaml (moved to the new ids, or why not). */
export interface WordsFollowed {
  readonly moved: readonly { readonly from: string; readonly to: string }[];
  readonly refused?: string;
}

export interface LibraryEntry {
  readonly id: string;
  readonly description: string | null;
  readonly callable: boolean;
  readonly parameters: readonly { readonly name: string; readonly label: string; readonly type: string }[];
  readonly sentences: Readonly<Record<string, readonly string[]>>;
}

export interface TaskDocument {
  readonly id: string;
  readonly file: string;
  readonly version: string;
  readonly data: TaskFileData;
}

export interface RobotView {
  readonly id: string;
  readonly online: boolean;
  readonly location: unknown;
  readonly currentAction: { readonly task: string; readonly skill: string; readonly location: string } | null;
  /** Capability → location ids where the robot can use it. */
  readonly skills: Readonly<Record<string, readonly string[]>>;
}

export interface LocationView {
  readonly id: string;
  readonly name: string;
  readonly number?: number;
  readonly position?: readonly [number, number];
  readonly zones: readonly string[];
  readonly synonyms: readonly string[];
}

export interface ConceptView {
  readonly id: string;
  readonly parents: readonly string[];
  readonly builtin?: boolean;
  readonly description?: string;
}

export interface InstanceView {
  readonly id: string;
  readonly name: string;
  readonly concepts: readonly string[];
}

export interface Health {
  readonly status: string;
  readonly scenario: string;
}

export interface Session {
  readonly user: string | null;
  readonly role: string | null;
  readonly auth: boolean;
}

/** A model file's text, as the browser needs it to build the KB and library itself. */
export interface ScenarioSource {
  readonly path: string;
  readonly text: string;
}

export class ApiError extends Error {
  readonly status: number;
  readonly code: string;
  readonly body: Readonly<Record<string, unknown>>;
  constructor(status: number, code: string, message: string, body: Readonly<Record<string, unknown>>) {
    super(message);
    this.status = status;
    this.code = code;
    this.body = body;
  }
}

/** One JSON request to the server: errors as ApiError with the server's code and message. */
export async function request<T>(
  method: string,
  path: string,
  body?: unknown,
  headers: Record<string, string> = {},
): Promise<{ value: T; response: Response }> {
  let response: Response;
  try {
    response = await fetch(path, {
      method,
      credentials: 'same-origin',
      headers: {
        accept: 'application/json',
        ...(body !== undefined ? { 'content-type': 'application/json' } : {}),
        ...headers,
      },
      ...(body !== undefined ? { body: JSON.stringify(body) } : {}),
    });
  } catch (e) {
    throw new ApiError(0, 'network_error', `the server cannot be reached (${(e as Error).message})`, {});
  }
  const text = await response.text();
  let parsed: unknown;
  if (text) {
    try {
      parsed = JSON.parse(text);
    } catch {
      parsed = undefined;
    }
  }
  if (!response.ok) {
    const b = (parsed && typeof parsed === 'object' ? parsed : {}) as Record<string, unknown>;
    const code = typeof b['code'] === 'string' ? b['code'] : `http_${response.status}`;
    const message =
      typeof b['message'] === 'string'
        ? b['message']
        : `${method} ${path} answered ${response.status} ${response.statusText}`;
    throw new ApiError(response.status, code, message, b);
  }
  return { value: parsed as T, response };
}

export const enc = encodeURIComponent;
/** Versions travel as strong ETags. */
export const etag = (version: string) =>
  version.startsWith('"') || version.startsWith('W/') ? version : `"${version}"`;

export const api = {
  health: async () => (await request<Health>('GET', '/api/health')).value,
  session: async () => (await request<Session>('GET', '/api/session')).value,
  login: async (user: string, password: string) =>
    (await request<Session>('POST', '/api/login', { user, password })).value,
  library: async () => (await request<LibraryEntry[]>('GET', '/api/library')).value,
  task: async (id: string): Promise<TaskDocument> => {
    const { value, response } = await request<TaskDocument>('GET', `/api/library/${enc(id)}`);
    const tag = response.headers.get('etag');
    return { ...value, version: value.version ?? tag ?? '' };
  },
  /** `renames`: the saved nodes this save renamed, so that their translations move with them. */
  saveTask: async (
    id: string,
    version: string,
    data: TaskFileData,
    renames: readonly { from: string; to: string }[] = [],
  ) =>
    (
      await request<{ version: string; issues: CoreIssue[]; words?: WordsFollowed }>(
        'PUT',
        `/api/library/${enc(id)}`,
        renames.length ? { data, renames } : { data },
        { 'if-match': etag(version) },
      )
    ).value,
  createTask: async (id: string, copyOf?: string) =>
    (await request<TaskDocument>('POST', '/api/library', { id, ...(copyOf ? { copyOf } : {}) })).value,
  deleteTask: async (id: string, version: string) => {
    await request<unknown>('DELETE', `/api/library/${enc(id)}`, undefined, { 'if-match': etag(version) });
  },
  renameTask: async (id: string, version: string, to: string) =>
    (
      await request<{ id: string; version: string; callers: string[] }>(
        'POST',
        `/api/library/${enc(id)}/rename`,
        { to },
        { 'if-match': etag(version) },
      )
    ).value,
  validate: async (data: TaskFileData) =>
    (await request<{ issues: CoreIssue[] }>('POST', '/api/validate', { data })).value,
  scenarioSources: async () => (await request<unknown>('GET', '/api/scenario/sources')).value,
  catalogue: async () => (await request<Readonly<Record<string, unknown>>>('GET', '/api/catalogue')).value,
  robots: async () => (await request<RobotView[]>('GET', '/api/robots')).value,
  locations: async () => (await request<LocationView[]>('GET', '/api/locations')).value,
  concepts: async () => (await request<ConceptView[]>('GET', '/api/kb/concepts')).value,
  instances: async () => (await request<InstanceView[]>('GET', '/api/kb/instances')).value,
};
