// Usage learned from finished actions, on top of planner.yaml's seed, kept across restarts.
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { DEFAULT_PLANNER_CONFIG } from '@skillflow/core';
import { ExecutionStore } from './store.ts';
import { UsageLedger } from './usage.ts';

describe('UsageLedger', () => {
  it('adds finished actions to the seed, per skill', () => {
    const seed = { ...DEFAULT_PLANNER_CONFIG, usage: { grab: 10, glue: 2 } };
    const ledger = new UsageLedger();
    expect(ledger.config(seed).usage).toEqual({ grab: 10, glue: 2 });
    ledger.record('grab');
    ledger.record('grab');
    ledger.record('inspect');
    expect(ledger.config(seed).usage).toEqual({ grab: 12, glue: 2, inspect: 1 });
    // The seed itself is never changed.
    expect(seed.usage).toEqual({ grab: 10, glue: 2 });
  });

  it('keeps what it learned in the store: a restarted server knows it', () => {
    const path = join(mkdtempSync(join(tmpdir(), 'usage-')), 'run.db');
    const store = new ExecutionStore(path);
    const ledger = new UsageLedger(store);
    for (let i = 0; i < 3; i++) ledger.record('store');
    ledger.record('move');
    store.close();
    const again = new ExecutionStore(path);
    expect(new UsageLedger(again).counts()).toEqual({ store: 3, move: 1 });
    again.close();
  });
});
