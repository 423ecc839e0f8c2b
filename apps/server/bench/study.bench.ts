// The voice study of thesis ch. 8 (issue 17), played through the HTTP dialogue API on the simulated
// workshop fleet, as apps/server/test/workshop.test.ts does: the share of requests done as meant on
// the first try (a yes/no confirmation allowed), per language and per construction plan, and the
// share done without any question, for the test's participant and for a second one whose sentences
// were written after the dialogue was done. The thesis's participants reached 0.65 in free
// exploration and 0.90 after it (Fig. 98); the ratio is against that 0.90.
import { join } from 'node:path';
import type { BenchRow, BenchSuite } from '../../../scripts/benchKit.ts';
import { startSimFleet } from '../src/fleet/simFleet.ts';
import { startServer } from '../src/server.ts';
import {
  firstTryRate,
  playStudy,
  SECOND_PARTICIPANT,
  STUDY_PLANS,
  type Lang,
  type StudyPlan,
} from '../test/dialogue/study.ts';

const MODELS = join(new URL('../../../', import.meta.url).pathname, 'models/workshop');
const THESIS = { name: 'thesis ch. 8 after exploring (0.90)', value: 0.9 };

async function play(lang: Lang, plans: readonly StudyPlan[]) {
  const r = await startServer({ modelsDir: MODELS, host: '127.0.0.1', port: 0, mqtt: { port: 0 } });
  if (!r.ok) throw new Error(JSON.stringify(r.issues));
  const server = r.value;
  const fleet = await startSimFleet({
    scenarioDir: MODELS,
    brokerUrl: server.brokerUrl,
    credentials: server.mqttCredentials!,
    speed: 400,
  });
  try {
    for (;;) {
      const robots = (await (await fetch(`${server.url}/api/robots`)).json()) as { ready?: boolean; online: boolean }[];
      if (robots.filter((x) => x.ready ?? x.online).length === fleet.robots.size) break;
      await new Promise((done) => setTimeout(done, 25));
    }
    return await playStudy(server.url, lang, `bench-${lang}`, undefined, plans);
  } finally {
    await fleet.stop();
    await server.close();
  }
}

const suite: BenchSuite = {
  name: 'voice study (thesis ch. 8): requests done as meant on the first try',
  async run() {
    const rows: BenchRow[] = [];
    for (const [who, plans] of [
      ["participant 1 (the test's)", STUDY_PLANS],
      ['participant 2 (held out)', SECOND_PARTICIPANT],
    ] as const) {
      for (const lang of ['en', 'de'] as const) {
        const { results } = await play(lang, plans);
        const rate = firstTryRate(results);
        rows.push({
          name: `${who} ${lang} (n=${results.length}): first try`,
          value: rate,
          unit: 'ratio',
          reference: THESIS.name,
          ratio: rate / THESIS.value,
        });
        const unasked = results.filter((x) => x.firstTry && !x.confirmed).length / results.length;
        rows.push({ name: `${who} ${lang}: first try without a yes/no question`, value: unasked, unit: 'ratio' });
        for (const plan of plans) {
          const mine = results.filter((x) => x.plan === plan.name);
          rows.push({
            name: `${who} ${lang} plan ${plan.name} (n=${mine.length}): first try`,
            value: firstTryRate(mine),
            unit: 'ratio',
            reference: THESIS.name,
            ratio: firstTryRate(mine) / THESIS.value,
          });
        }
      }
    }
    return rows;
  },
};

export default suite;
