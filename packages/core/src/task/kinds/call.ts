import { z } from 'zod';
import type { Value } from '../../expr/index.ts';
import { isLocationVariable, taskId, type LocationVariable } from '../../ids.ts';
import { isRef, locationRef } from '../../expr/index.ts';
import { localized } from '../../localized.ts';
import type { CallNode, NodeId } from '../model.ts';
import { entryOf, parameterExprType } from './entry.ts';
import { asNodeId, common, COMMON_FIELDS, expression, handle, nextHandle, nodeRef, UNCONNECTED } from './shared.ts';
import type { NodeKind } from './types.ts';

const schema = z
  .object({
    type: z.literal('call'),
    ...common,
    task: z.string().min(1),
    args: z.record(z.string(), expression).optional(),
    next: nodeRef,
    on_error: nodeRef.optional().describe('Where to go when the subtask raises an exception'),
  })
  .strict();

/** Calls another task as a subtask (§4.5.7), unfolded where it is reached; `$var` passes an open location on. */
export const callKind: NodeKind<CallNode, typeof schema> = {
  type: 'call',
  schema,
  fromFile: (n, base) => ({
    ...base,
    type: 'call',
    task: taskId(n.task),
    args: n.args ?? {},
    next: asNodeId(n.next),
    ...(n.on_error ? { onError: asNodeId(n.on_error) } : {}),
  }),
  toFile: (n) => ({
    task: n.task,
    ...(Object.keys(n.args).length ? { args: { ...n.args } } : {}),
    next: n.next,
    ...(n.onError ? { on_error: n.onError } : {}),
  }),
  handles: (n) => [
    nextHandle(n.next),
    handle('error', localized('on error', 'bei Fehler'), 'error', ['on_error'], n.onError, false),
  ],
  connect(n, h, target) {
    if (h === 'next') return { ...n, next: target ?? UNCONNECTED };
    if (h !== 'error') return undefined;
    const { onError: _old, ...rest } = n;
    return target ? { ...rest, onError: target } : rest;
  },
  validate(n, ctx) {
    if (!n.task) return;
    const callee = ctx.task(n.task);
    if (!callee) {
      if (ctx.taskUnreadable(n.task)) return;
      ctx.report('unknown_task', `calls unknown task '${n.task}'${ctx.suggest(n.task, ctx.taskIds())}`, ['task']);
      return;
    }
    const calleeParams = entryOf(callee)?.parameters ?? [];
    for (const [name, source] of Object.entries(n.args)) {
      const p = calleeParams.find((x) => x.name === name);
      if (!p) {
        ctx.report(
          'unknown_argument',
          `task '${n.task}' has no parameter '${name}' (it has ${calleeParams.map((x) => x.name).join(', ') || 'none'})`,
          ['args', name],
        );
        continue;
      }
      if (source.startsWith('$')) {
        if (p.type !== 'location')
          ctx.report(
            'type_mismatch',
            `argument '${name}': an open location variable can only be passed to a location parameter, '${name}' is a ${p.type}`,
            ['args', name],
          );
        continue;
      }
      ctx.expression(source, ['args', name], parameterExprType(p.type));
    }
    for (const p of calleeParams) {
      if (!p.optional && !n.args[p.name])
        ctx.report('missing_argument', `task '${n.task}' needs argument '${p.name}'`, ['args']);
    }
  },
  step(n, ctx) {
    const callee = ctx.task(n.task);
    if (!callee) return ctx.abort('unknown_task', `calls unknown task '${n.task}'`);
    if (ctx.callDepth > ctx.maxCallDepth)
      ctx.abort('call_depth_exceeded', `subtask calls nested deeper than ${ctx.maxCallDepth} (recursion without end?)`);
    const args: Record<string, Value> = {};
    const aliases = new Map<string, LocationVariable>();
    for (const [name, source] of Object.entries(n.args)) {
      if (source.startsWith('$')) {
        const t = ctx.resolveLocation(source);
        if (isLocationVariable(t)) aliases.set(name, t);
        else args[name] = locationRef(t);
        continue;
      }
      const v = ctx.value(source, `argument ${name}`);
      if (isRef(v) && v.ref === 'location' && isLocationVariable(v.id)) {
        aliases.set(name, v.id);
        continue;
      }
      args[name] = v;
    }
    return ctx.enterTask(callee, args, aliases, n.next, n.onError);
  },
  calls: (n) => [n.task],
  subtask: (n) => ({ task: n.task, args: n.args }),
  palette: {
    label: localized('Subtask', 'Teilaufgabe'),
    help: localized(
      'Runs another task here, e.g. "move object". If it raises an exception, the error transition can handle it.',
      'Führt hier eine andere Aufgabe aus, z. B. „Objekt bewegen“. Löst sie eine Ausnahme aus, kann der Fehlerübergang sie behandeln.',
    ),
    category: 'structure',
    icon: 'subtask',
    colour: '#283593',
  },
  fields: () => [
    ...COMMON_FIELDS,
    {
      type: 'task-ref',
      path: ['task'],
      filePath: ['task'],
      label: localized('Task', 'Aufgabe'),
      help: localized('The task to run', 'Die Aufgabe, die ausgeführt wird'),
      required: true,
    },
    {
      type: 'call-arguments',
      path: ['args'],
      filePath: ['args'],
      label: localized('Arguments', 'Argumente'),
      help: localized(
        'A value per parameter of the called task; $variable passes an open location on',
        'Ein Wert je Parameter der aufgerufenen Aufgabe; $Variable gibt einen offenen Ort weiter',
      ),
      required: false,
    },
  ],
  create: (id: NodeId, options = {}) => ({
    id,
    type: 'call',
    task: taskId(options.task ?? ''),
    args: {},
    next: UNCONNECTED,
    ...(options.position ? { position: options.position } : {}),
  }),
};
