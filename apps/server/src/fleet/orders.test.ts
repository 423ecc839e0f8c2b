import { describe, expect, it } from 'vitest';
import { checkOrderCapabilities, checkOrderShape } from './orders.ts';
import { robotProfile } from './profile.ts';
import { action, loadMrk40, oneNodeOrder, pathOrder, type OrderBody } from './testHelpers.ts';

const kb = loadMrk40();
const header = {
  headerId: 0,
  timestamp: '2025-01-01T00:00:00.000Z',
  version: '2.1.0',
  manufacturer: 'DFKI',
  serialNumber: 'MobiPick',
};
const order = (body: OrderBody) => ({ ...header, ...body });
const descriptions = (errors: { errorDescription?: string }[]) => errors.map((e) => e.errorDescription);

describe('checkOrderShape', () => {
  it('accepts a path with a horizon and a single node', () => {
    expect(checkOrderShape(order(pathOrder(['A', 'B', 'C'], [], { releasedUpTo: 1 })))).toBeUndefined();
    expect(checkOrderShape(order(oneNodeOrder('A', [])))).toBeUndefined();
  });

  it('finds what the schema cannot', () => {
    const p = pathOrder(['A', 'B', 'C'], [], { orderId: 'o' });
    const cases: Array<[OrderBody, string]> = [
      [{ ...p, edges: p.edges.slice(1) }, '3 nodes need 2 edges, got 1'],
      [{ ...p, edges: [{ ...p.edges[0]!, endNodeId: 'C' }, p.edges[1]!] }, 'edge A->B must lead from A to B'],
      [{ ...p, nodes: [{ ...p.nodes[0]!, released: false }, ...p.nodes.slice(1)] }, 'the first node must be released'],
      [
        { ...p, nodes: [p.nodes[0]!, { ...p.nodes[1]!, released: false }, p.nodes[2]!] },
        'edge A->B is released but a node it touches is not',
      ],
      [
        { ...p, nodes: [p.nodes[0]!, { ...p.nodes[1]!, sequenceId: 1 }, p.nodes[2]!] },
        'sequenceId of node B must be greater than 1',
      ],
      [
        {
          ...p,
          nodes: [
            { ...p.nodes[0]!, actions: [action('grab', {}, 'x')] },
            { ...p.nodes[1]!, actions: [action('grab', {}, 'x')] },
            p.nodes[2]!,
          ],
        },
        'actionId x occurs twice',
      ],
      [{ ...p, nodes: [], edges: [] }, 'an order needs at least one node'],
    ];
    for (const [body, why] of cases) {
      expect(checkOrderShape(order(body))).toEqual({
        errorType: 'validationError',
        errorLevel: 'WARNING',
        errorDescription: why,
        errorReferences: [{ referenceKey: 'orderId', referenceValue: 'o' }],
      });
    }
    const released = pathOrder(['A', 'B', 'C'], [], { orderId: 'o', releasedUpTo: 0 });
    released.nodes[2]!.released = true;
    expect(checkOrderShape(order(released))?.errorDescription).toBe(
      'node C (sequenceId 4) is released after the horizon began',
    );
  });
});

describe('checkOrderCapabilities', () => {
  const mobipick = robotProfile(kb, 'MobiPick');
  const yumi = robotProfile(kb, 'YuMi');
  const mavic = robotProfile(kb, 'Mavic2');

  it('accepts what the robot can do, including its own path to the first node', () => {
    expect(
      checkOrderCapabilities(
        mobipick,
        order(oneNodeOrder('Workplace', [action('grab', { object: 'Watch 0815' })])),
        0,
        'Storage',
      ),
    ).toEqual([]);
    expect(
      checkOrderCapabilities(
        yumi,
        order(oneNodeOrder('YuMiCell', [action('glue', { object: 'Crystalclear 45mm', to: 'EdelGold B-' })])),
        0,
        'YuMiCell',
      ),
    ).toEqual([]);
  });

  it('names each problem with references', () => {
    const grab = action('grab', { object: 'EdelGold B-' }, 'g1');
    expect(
      descriptions(
        checkOrderCapabilities(mavic, order(pathOrder(['Storage', 'Shipping'], [[], [grab]])), 0, 'Storage'),
      ),
    ).toEqual([
      'Mavic2 cannot go to Shipping; it moves within Storage, YuMiCell, KukaCell, Workplace',
      'Mavic2 cannot grab at Shipping; only at Storage, YuMiCell, KukaCell, Workplace',
    ]);
    expect(
      descriptions(
        checkOrderCapabilities(
          yumi,
          order(oneNodeOrder('YuMiCell', [{ ...action('glue', { object: 'x', speed: 3 }), blockingType: 'NONE' }])),
          0,
          'YuMiCell',
        ),
      ),
    ).toEqual(['blockingType NONE is not allowed for glue (allowed: HARD, SOFT)']);
    const errors = checkOrderCapabilities(
      yumi,
      order(oneNodeOrder('YuMiCell', [action('glue', { speed: 3 }, 'a1'), action('paint', {}, 'a2')])),
      0,
      'YuMiCell',
    );
    expect(descriptions(errors)).toEqual([
      'parameter "speed" is not declared',
      'parameter "object" is required',
      "YuMi has no action 'paint' (see its factsheet)",
    ]);
    expect(errors[0]!.errorReferences).toEqual([
      { referenceKey: 'orderId', referenceValue: errors[0]!.errorReferences![0]!.referenceValue },
      { referenceKey: 'actionId', referenceValue: 'a1' },
      { referenceKey: 'nodeId', referenceValue: 'YuMiCell' },
      { referenceKey: 'actionParameter', referenceValue: 'speed' },
    ]);
    expect(descriptions(checkOrderCapabilities(yumi, order(oneNodeOrder('KukaCell', [])), 0, 'YuMiCell'))).toEqual([
      'YuMi does not move; it is at YuMiCell',
    ]);
  });
});
