// Publishes the JSON Schema of every model file to models/schema/, from the zod schemas in core.
// `npm run schemas` rewrites them; a test fails when the committed files are out of date.
import { writeFileSync } from 'node:fs';
import { MODEL_FILE_SCHEMAS, modelJsonSchema } from '@skillflow/core';

const dir = new URL('../models/schema/', import.meta.url);
for (const kind of Object.keys(MODEL_FILE_SCHEMAS) as (keyof typeof MODEL_FILE_SCHEMAS)[]) {
  const schema = {
    $id: `https://skillflow.dev/schema/${kind}.schema.json`,
    title: `Skillflow ${kind}.yaml`,
    ...(modelJsonSchema(kind) as object),
  };
  writeFileSync(new URL(`${kind}.schema.json`, dir), `${JSON.stringify(schema, null, 2)}\n`);
  console.log(`models/schema/${kind}.schema.json`);
}
