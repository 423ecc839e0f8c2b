import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { CoreIssue, Result } from '@skillflow/core';
import { createApp } from './http/app.ts';
import { loadScenarioDir } from './scenario.ts';
import { buildCorpora } from '@skillflow/nlu-export';
import { EmbeddedNluEngine } from './nlu/embedded/index.ts';

export interface ServerOptions {
  readonly modelsDir: string;
  readonly host: string;
  /** 0 picks a free port (tests). */
  readonly port: number;
}

export interface RunningServer {
  readonly url: string;
  readonly port: number;
  close(): Promise<void>;
}

/** Loads the scenario and starts HTTP; refuses to start on a scenario with errors. */
export async function startServer(options: ServerOptions): Promise<Result<RunningServer>> {
  const scenario = loadScenarioDir(options.modelsDir);
  if (!scenario.ok) return scenario;
  // The embedded NLU engine learns the scenario's corpus before the server answers (well under a
  // second for the bundled scenarios).
  const nlu = new EmbeddedNluEngine();
  await nlu.train(buildCorpora(scenario.value.kb, scenario.value.library));
  const app = createApp({ scenarioDir: options.modelsDir, kb: scenario.value.kb, library: scenario.value.library, planner: scenario.value.planner, nlu });
  const http: Server = createServer(app);
  const listening = await new Promise<CoreIssue | null>((done) => {
    http.once('error', (e: NodeJS.ErrnoException) =>
      done({ code: 'listen_failed', message: `cannot listen on ${options.host}:${options.port}: ${e.code === 'EADDRINUSE' ? 'port already in use' : e.message}` }),
    );
    http.listen(options.port, options.host, () => done(null));
  });
  if (listening) return { ok: false, issues: [listening] };
  const { port } = http.address() as AddressInfo;
  const host = options.host.includes(':') ? `[${options.host}]` : options.host;
  return {
    ok: true,
    value: {
      url: `http://${host}:${port}`,
      port,
      close: () =>
        new Promise<void>((done) => {
          http.closeAllConnections();
          http.close(() => done());
        }),
    },
  };
}
