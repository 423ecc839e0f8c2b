import { describe, expect, it } from 'vitest';
import { createNode, type TaskDefinition } from '@skillflow/core';
import { fleetProblems } from './fleetCheck.ts';
import { translator } from '../i18n/useT.ts';
import { mrk40, task } from '../../test/scenario.ts';

const { robots, locations } = mrk40();
const t = translator('en');
const withNode = (base: TaskDefinition, skill: string, location: string): TaskDefinition => ({
  ...base,
  nodes: [...base.nodes, { ...createNode('robot', 'probe', { skill }), location }],
});

describe('the fleet check of robot nodes (thesis Table 4)', () => {
  it('accepts the bundled tasks as they are', () => {
    for (const id of [
      'inspect_object',
      'move_object',
      'ship_object',
      'glue_objects',
      'bring_object',
      'bring_matching_screws',
    ])
      expect(fleetProblems(task(id), robots, locations, t, (s) => s)).toEqual([]);
  });

  it('names where the skill is offered when no robot offers it at the node’s location', () => {
    const p = fleetProblems(withNode(task('inspect_object'), 'inspect', 'Storage'), robots, locations, t, (s) => s);
    expect(p).toHaveLength(1);
    expect(p[0]).toMatchObject({ node: 'probe', code: 'fleet_cannot', path: ['nodes', 'probe', 'location'] });
    expect(p[0]!.message).toBe('No robot offers “inspect” at Storage; it is offered at YuMi cell, Kuka cell.');
  });

  it('lets an open location variable take any station, and flags a skill nobody has', () => {
    expect(
      fleetProblems(withNode(task('inspect_object'), 'inspect', '$location_C'), robots, locations, t, (s) => s),
    ).toEqual([]);
    const p = fleetProblems(withNode(task('inspect_object'), 'place', '$location_C'), robots, locations, t, (s) => s);
    expect(p.map((x) => [x.node, x.message])).toEqual([['probe', 'No robot of the fleet offers “place”.']]);
  });
});
