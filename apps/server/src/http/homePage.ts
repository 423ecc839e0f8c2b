import type { AppContext } from './context.ts';
import type { Principal } from './auth.ts';

/** The start page's style sheet, served from /home.css (the CSP allows no inline styles). */
export const HOME_CSS = `body{font:15px/1.45 system-ui,sans-serif;margin:2rem auto;max-width:70rem;color:#1d2330;padding:0 1rem}
h1{font-size:1.6rem;margin:0 0 .2rem} .sub{color:#5a6478;margin:0 0 1.5rem}
table{border-collapse:collapse;margin:1rem 0} th,td{border:1px solid #d5dae3;padding:.35rem .7rem;text-align:left}
thead th{background:#eef1f6} tbody th{background:#f7f8fb;font-weight:600}
.cards{display:flex;gap:1rem;flex-wrap:wrap} .card{border:1px solid #d5dae3;border-radius:8px;padding:.8rem 1.1rem;min-width:9rem}
.card b{display:block;font-size:1.5rem} code{background:#f1f3f7;padding:.1rem .3rem;border-radius:4px}
`;

const esc = (s: unknown): string =>
  String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]!);

/**
 * The server's start page until the editor lands: what scenario is loaded, the fleet with its
 * skillsets (the thesis's Table 4, read back from the live KB) and links to the API.
 */
export function renderHomePage(ctx: AppContext, who: Principal | null): string {
  if (!who) return signInPage();
  const kb = ctx.kb;
  const robots = [...kb.getRobots()];
  const capabilities = [...new Set(robots.flatMap((r) => [...r.skillset.keys()]))];
  const locName = (id: string) => kb.getLocation(id)?.number ?? kb.getLocation(id)?.name ?? id;
  const userConcepts = [...kb.tbox.getConcepts()].filter((c) => !c.builtin);
  const rows = capabilities
    .map(
      (cap) =>
        `<tr><th>${esc(cap)}</th>${robots
          .map((r) => {
            const s = r.skillset.get(cap);
            return `<td>${s ? `{${[...s.locations].map(locName).map(esc).join(', ')}}` : ''}</td>`;
          })
          .join('')}</tr>`,
    )
    .join('');
  return `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Skillflow — ${esc(ctx.scenarioDir)}</title>
<link rel="stylesheet" href="/home.css"></head><body>
<h1>Skillflow</h1>
<p class="sub">Scenario <code>${esc(ctx.scenarioDir)}</code> loaded. The task editor is not part of this build yet; the API below is live.</p>
<div class="cards">
<div class="card"><b data-testid="count.concepts">${userConcepts.length}</b>concepts</div>
<div class="card"><b data-testid="count.instances">${kb.getInstanceCount()}</b>instances</div>
<div class="card"><b data-testid="count.robots">${robots.length}</b>robots</div>
<div class="card"><b>${[...kb.getLocations()].length}</b>locations</div>
</div>
<h2>Fleet skills</h2>
<table data-testid="fleet.skills"><thead><tr><th>Skill</th>${robots.map((r) => `<th>${esc(kb.getInstance(r.id)?.name ?? r.id)}</th>`).join('')}</tr></thead><tbody>${rows}</tbody></table>
<h2>API</h2>
<ul>
<li><a href="/api/robots">/api/robots</a> — the fleet with skillsets and current locations</li>
<li><a href="/api/locations">/api/locations</a></li>
<li><a href="/api/kb/concepts">/api/kb/concepts</a>, <a href="/api/kb/instances">/api/kb/instances</a>, <code>/api/kb/instances/:id</code> — resolved properties with their origins</li>
<li><a href="/api/library">/api/library</a> — tasks with parameters and NLU sentences</li>
<li><code>POST /api/plan {task, args}</code> — plan a task call (robot per step, costs, runners-up)</li>
<li><code>POST /api/nlu/parse {text, lang}</code> — intent and entities from the embedded NLU engine</li>
<li><a href="/api/export/rasa">/api/export/rasa</a>, <a href="/api/export/mix">/api/export/mix</a> — training data for Rasa and Cerence Mix</li>
</ul>
<p>Robot services connect over MQTT (VDA 5050) to <code>${esc(ctx.brokerUrl ?? 'the configured broker')}</code>; try <code>npx skillflow sim-robots --models ${esc(ctx.scenarioDir)}</code>.</p>
</body></html>`;
}

/** With sign-in on and no session the start page shows nothing of the factory. */
function signInPage(): string {
  return `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Skillflow — sign in</title>
<link rel="stylesheet" href="/home.css">
</head><body>
<h1>Skillflow</h1>
<p class="sub">This server asks for sign-in. The editor signs you in; tools send <code>POST /api/login {user, password}</code> or a bearer token (see SECURITY.md).</p>
</body></html>`;
}
