// Rewrites the generated sections of docs/modelling.md (skill catalogue, node kinds, built-in
// concepts, expression functions, the worked example) from the code and the example fixture.
// `npm run docs`; a test fails when the committed file is out of date.
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { generatedSections, renderDoc } from '../apps/server/src/docs/modellingDoc.ts';

const repo = fileURLToPath(new URL('../', import.meta.url));
const path = new URL('../docs/modelling.md', import.meta.url);
const text = readFileSync(path, 'utf8');
const next = renderDoc(text, generatedSections(repo));
if (next !== text) writeFileSync(path, next);
console.log(`docs/modelling.md${next === text ? ' (unchanged)' : ''}`);
