// The generated parts of docs/modelling.md: what the code's registries say (skills, node kinds,
// built-in concepts, expression functions) and the worked example (the paint-cell test fixture,
// which a test runs end to end), so the documentation cannot drift from either.
// `npm run docs` rewrites them; a test fails when the committed file is out of date.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  BUILTIN_ALIASES,
  BUILTIN_CONCEPTS,
  CAPABILITIES,
  NODE_KIND_LIST,
  TASK_FUNCTION_NAMES,
  robotActionSpec,
  skillCatalogue,
  type ActionLimit,
} from '@skillflow/core';

/** The worked example, relative to the repository. */
export const EXAMPLE_DIR = 'apps/server/test/fixtures/paint-cell';

const LIMIT_TEXT: Readonly<Record<ActionLimit, string>> = {
  payload: '`payload_kg` ≥ object `weight_kg`',
  gripper: 'object `required_gripper` = robot `gripper`',
};

const cell = (s: string) => s.replace(/\|/g, '\\|').replace(/\n/g, ' ');

function skillsTable(): string {
  const rows = skillCatalogue().map((s) => {
    const spec = robotActionSpec(s.skill)!;
    const inputs = s.inputs.length
      ? s.inputs.map((i) => `\`${i.name}\` (${i.type}${i.required ? '' : ', optional'})`).join(', ')
      : '—';
    const outcomes = s.outcomes.map((o) => `\`${o.id}\``).join(', ');
    const limits = spec.limits.length ? spec.limits.map((l) => LIMIT_TEXT[l]).join('; ') : '—';
    return `| \`${s.skill}\` | \`${s.skillConcept}\` | ${s.objectConcept ? `\`${s.objectConcept}\`` : '— (acts on the robot)'} | ${inputs} | ${outcomes} | ${limits} | ${cell(spec.effectText)} |`;
  });
  return [
    '| skill | a robot has it through | an object needs | inputs besides `location` | outcomes (first = success) | limits checked before planning | when it succeeds, the KB says |',
    '|---|---|---|---|---|---|---|',
    ...rows,
  ].join('\n');
}

function nodeKindsTable(): string {
  const rows = NODE_KIND_LIST.map((k) => {
    const fields = k
      .fields(k.create('n' as never))
      .filter((f) => f.filePath[0] !== 'label' && f.filePath[0] !== 'description');
    const names = fields.map((f) => `\`${String(f.filePath[0])}\`${f.required ? '' : '?'}`).join(', ');
    const node = k.create('n' as never);
    const transitions = [
      ...new Set(
        k
          .handles(node)
          .filter((h) => h.path[0] !== 'branches')
          .map((h) => `\`${String(h.path[0])}\`${h.required ? '' : '?'}`),
      ),
    ].join(', ');
    return `| \`${k.type}\` | ${k.palette.label.en} | ${cell(k.palette.help.en)} | ${names || '—'} | ${transitions || '—'} |`;
  });
  return [
    '| `type` | in the editor | what it does | fields (`?` = optional) | transitions |',
    '|---|---|---|---|---|',
    ...rows,
  ].join('\n');
}

function builtinsList(): string {
  const capability = new Set<string>(
    CAPABILITIES.flatMap((c) => [c.skillConcept, ...(c.entityConcept ? [c.entityConcept] : [])]),
  );
  const general = BUILTIN_CONCEPTS.filter((c) => !capability.has(c.id));
  const aliases = [...BUILTIN_ALIASES].map(([alias, id]) => `\`${alias}\` is another name for \`${id}\`.`).join(' ');
  const props = (p: Record<string, unknown>) =>
    Object.keys(p).length
      ? ` (declares ${Object.keys(p)
          .map((k) => `\`${k}\``)
          .join(', ')})`
      : '';
  return [
    ...general.map(
      (c) =>
        `- \`${c.id}\`${c.parents.length ? ` ← ${c.parents.map((p) => `\`${p}\``).join(', ')}` : ''}${props(c.properties)}: ${c.description ?? ''}`,
    ),
    `- one skill concept per skill, parent \`RobotSkill\`: ${CAPABILITIES.map((c) => `\`${c.skillConcept}\``).join(', ')}`,
    `- one capability concept per skill that acts on an object: ${CAPABILITIES.filter((c) => c.entityConcept)
      .map((c) => `\`${c.entityConcept}\`${props(c.entityProperties)}`)
      .join(', ')}`,
    '',
    aliases,
  ].join('\n');
}

function functionsList(): string {
  const what: Readonly<Record<(typeof TASK_FUNCTION_NAMES)[number], string>> = {
    location: '`location("Id")`: the location with that id (validation checks the id)',
    instance: '`instance("Id")`: the instance with that id (validation checks the id)',
    count: '`count("Concept")`: how many instances of the concept the KB has now',
  };
  return TASK_FUNCTION_NAMES.map((f) => `- ${what[f]}`).join('\n');
}

/** The example's files, as the reader writes them into `models/paint-cell/`. */
function exampleFiles(repo: string): string {
  const dir = join(repo, EXAMPLE_DIR);
  const files = [
    ...['concepts', 'locations', 'instances', 'robots'].map((f) => `${f}.yaml`),
    ...readdirSync(join(dir, 'tasks'))
      .filter((f) => f.endsWith('.yaml'))
      .sort()
      .map((f) => `tasks/${f}`),
  ];
  return files
    .map((f) => `\`models/paint-cell/${f}\`:\n\n\`\`\`yaml\n${readFileSync(join(dir, f), 'utf8').trimEnd()}\n\`\`\``)
    .join('\n\n');
}

/** Every generated section by its marker name. */
export function generatedSections(repo: string): Record<string, string> {
  return {
    skills: skillsTable(),
    'node-kinds': nodeKindsTable(),
    builtins: builtinsList(),
    functions: functionsList(),
    example: exampleFiles(repo),
  };
}

/**
 * The document with each `<!-- generated:NAME -->` … `<!-- /generated:NAME -->` block replaced by
 * its section; a marker without a section, or a section without markers, is an error.
 */
export function renderDoc(text: string, sections: Readonly<Record<string, string>>): string {
  const used = new Set<string>();
  const out = text.replace(/<!-- generated:([a-z-]+) -->\n[\s\S]*?<!-- \/generated:\1 -->/g, (_all, name: string) => {
    const body = sections[name];
    if (body === undefined) throw new Error(`docs: no generated section '${name}'`);
    used.add(name);
    return `<!-- generated:${name} -->\n${body}\n<!-- /generated:${name} -->`;
  });
  const missing = Object.keys(sections).filter((n) => !used.has(n));
  if (missing.length) throw new Error(`docs: no markers for ${missing.map((n) => `'${n}'`).join(', ')}`);
  return out;
}
