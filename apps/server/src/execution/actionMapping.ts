import { robotActionSpec, type PropertyValue } from '@skillflow/core';
import type { ActionParameter } from '../mqtt/vda5050.ts';

/**
 * A robot action of the task model as VDA 5050 action parameters (apps/server/protocol/asyncapi.yaml).
 * The model's input names follow the thesis (inspect "for"), the protocol's follow robot programs
 * (inspect "criteria": the skill registry's `protocolName`); storing and placing name the spot, which in our model is the node itself.
 */
export function protocolParameters(
  skill: string,
  location: string,
  inputs: Readonly<Record<string, PropertyValue>>,
): ActionParameter[] {
  const out: ActionParameter[] = [];
  for (const [key, value] of Object.entries(inputs)) {
    if (value === null || value === undefined) continue;
    const name = robotActionSpec(skill)?.inputs[key]?.protocolName ?? key;
    out.push({
      key: name,
      value: typeof value === 'object' ? JSON.stringify(value) : (value as string | number | boolean),
    });
  }
  if ((skill === 'store' || skill === 'place') && !('location' in inputs))
    out.push({ key: 'location', value: location });
  return out;
}
