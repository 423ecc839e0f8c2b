/**
 * The real server with its simulated fleet, for the voice and floor tests: `skillflow serve` on a
 * copy of a scenario with a data folder of its own (harness.ts) and `skillflow sim-robots`
 * joining over its broker (fleet.ts), fast. Resolves once every robot of the scenario is ready
 * (online with its factsheet), so the planner gives them work.
 */
import { startScenarioServer } from '../harness.ts';
import { startSimRobots } from '../fleet.ts';

export interface FleetServer {
  readonly url: string;
  readonly dir: string;
  readonly dataDir: string;
  /** GET a JSON route of the server. */
  get<T>(path: string): Promise<T>;
  stop(): Promise<void>;
}

/** `scenario`: a bundled scenario's name (`mrk40`), or a folder relative to the repository (a test fixture). */
export async function startFleetServer(
  scenario: string,
  options: { readonly speed?: number } = {},
): Promise<FleetServer> {
  const server = await startScenarioServer(scenario, undefined, { data: true });
  const get = async <T>(path: string): Promise<T> => (await (await fetch(`${server.url}${path}`)).json()) as T;
  try {
    const robots = await get<unknown[]>('/api/robots');
    const fleet = await startSimRobots(server, robots.length, ['--speed', String(options.speed ?? 50)]);
    return {
      url: server.url,
      dir: server.dir,
      dataDir: server.dataDir!,
      get,
      stop: async () => {
        await fleet.stop();
        await server.stop();
      },
    };
  } catch (e) {
    await server.stop();
    throw e;
  }
}
