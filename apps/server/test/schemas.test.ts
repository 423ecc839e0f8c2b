import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { MODEL_FILE_SCHEMAS, modelJsonSchema } from '@skillflow/core';
import { REPO } from './helpers.ts';

describe('published JSON Schemas of the model files', () => {
  for (const kind of Object.keys(MODEL_FILE_SCHEMAS) as (keyof typeof MODEL_FILE_SCHEMAS)[]) {
    it(`models/schema/${kind}.schema.json is up to date (run npm run schemas)`, () => {
      const published = JSON.parse(readFileSync(join(REPO, `models/schema/${kind}.schema.json`), 'utf8'));
      const { $id: _id, title: _title, ...rest } = published;
      expect(rest).toEqual(modelJsonSchema(kind));
    });
  }
});
