import type { InstanceId } from '../ids.ts';
import { valueEquals, type Instance, type KbChange, type KnowledgeBase, type Robot } from './knowledgeBase.ts';

/**
 * The changes that turn the ABox of `before` into that of `after`: instances added and removed,
 * and each own property whose value differs (`before`/`after` as the instances hold them). Cheap
 * for a fork and its origin: instances both share are the same object and are skipped unread.
 */
export function aboxChanges(before: KnowledgeBase, after: KnowledgeBase): KbChange[] {
  const out: KbChange[] = [];
  for (const a of after.getInstances()) {
    const b = before.getInstance(a.id);
    if (!b) {
      out.push({ type: 'instance_add', instance: a });
      continue;
    }
    if (a === b) continue;
    for (const p of new Set([...Object.keys(b.properties), ...Object.keys(a.properties)])) {
      const was = Object.hasOwn(b.properties, p) ? b.properties[p] : undefined;
      const is = Object.hasOwn(a.properties, p) ? a.properties[p] : undefined;
      if (!valueEquals(was, is))
        out.push({ type: 'property_set', instance: a.id, property: p, before: was, after: is });
    }
  }
  for (const b of before.getInstances())
    if (!after.getInstance(b.id)) out.push({ type: 'instance_remove', instance: b });
  return out;
}

/** Robots `after` has and `before` has not (joined at run time), with their instances. */
export function robotsAdded(
  before: KnowledgeBase,
  after: KnowledgeBase,
): { robot: Robot; instance: Instance | undefined }[] {
  return [...after.getRobots()]
    .filter((r) => !before.getRobot(r.id))
    .map((robot) => ({ robot, instance: after.getInstance(robot.id) }));
}

/** A change of the running system that a reloaded model did not take over, and why. */
export interface DroppedChange {
  readonly change: KbChange;
  readonly why: string;
}

export interface RebasedKnowledgeBase {
  /** The reloaded model with what the running system changed on top. */
  readonly kb: KnowledgeBase;
  /** Changes of the running system carried over (objects moved, painted, robots that joined). */
  readonly kept: readonly KbChange[];
  readonly dropped: readonly DroppedChange[];
}

/**
 * A live KB for edited model files that keeps what execution did (issue 16, "Knowledge base"):
 * `live` is `files` plus the changes of the running system (objects moved or painted by runs,
 * robots that joined); those changes are replayed onto `edited`, the KB loaded from the new files.
 * A property the edit itself changed takes the edit's value (the planner corrected it on purpose);
 * a change of an instance the edit removed, or a move to a place that no longer exists, is dropped.
 */
export function rebaseKnowledgeBase(
  files: KnowledgeBase,
  edited: KnowledgeBase,
  live: KnowledgeBase,
): RebasedKnowledgeBase {
  const touched = new Set<string>();
  const removedByEdit = new Set<string>();
  for (const c of aboxChanges(files, edited)) {
    if (c.type === 'property_set') touched.add(`${c.instance}\u0000${c.property}`);
    else if (c.type === 'instance_remove') removedByEdit.add(c.instance.id);
    else touched.add(`${c.instance.id}\u0000`);
  }
  const kb = edited.fork();
  const kept: KbChange[] = [];
  const dropped: DroppedChange[] = [];
  const keep = (change: KbChange) => {
    kb.applyChange(change);
    kept.push(change);
  };
  const joined = new Set(robotsAdded(files, live).map((r) => r.robot.id as string));
  for (const change of aboxChanges(files, live)) {
    switch (change.type) {
      case 'property_set': {
        const current = kb.getInstance(change.instance);
        if (!current) {
          dropped.push({
            change,
            why: removedByEdit.has(change.instance)
              ? `the model no longer has '${change.instance}'`
              : `'${change.instance}' is not in the model`,
          });
          break;
        }
        if (touched.has(`${change.instance}\u0000${change.property}`)) {
          dropped.push({ change, why: `the edit sets ${change.instance}.${change.property} itself` });
          break;
        }
        if (
          change.property === 'location' &&
          typeof change.after === 'string' &&
          !kb.getLocation(change.after) &&
          !kb.getInstance(change.after)
        ) {
          dropped.push({ change, why: `'${change.after}', where ${change.instance} is, is no longer in the model` });
          break;
        }
        keep({
          ...change,
          before: Object.hasOwn(current.properties, change.property) ? current.properties[change.property] : undefined,
        });
        break;
      }
      case 'instance_add':
        if (kb.getInstance(change.instance.id))
          dropped.push({ change, why: `the model defines '${change.instance.id}' now` });
        // A robot that joined is added with its skills below.
        else if (!joined.has(change.instance.id)) keep(change);
        break;
      case 'instance_remove':
        if (!kb.getInstance(change.instance.id)) break;
        if (
          touched.has(`${change.instance.id}\u0000`) ||
          [...touched].some((t) => t.startsWith(`${change.instance.id}\u0000`))
        )
          dropped.push({ change, why: `the edit changes '${change.instance.id}'` });
        else keep({ ...change, instance: kb.getInstance(change.instance.id)! });
        break;
    }
  }
  for (const { robot, instance } of robotsAdded(files, live)) {
    const missing = [...robot.skillset.values()].flatMap((s) => [...s.locations]).find((l) => !kb.getLocation(l));
    if (kb.getRobot(robot.id) || kb.getInstance(robot.id) || !instance) {
      if (instance)
        dropped.push({ change: { type: 'instance_add', instance }, why: `the model defines '${robot.id}' now` });
    } else if (missing)
      dropped.push({
        change: { type: 'instance_add', instance },
        why: `robot ${robot.id} works at '${missing}', which is no longer in the model`,
      });
    else {
      kb.addRobot(robot, instance);
      kept.push({ type: 'instance_add', instance });
    }
  }
  return { kb, kept, dropped };
}

/** A property change as people read it: which instance (by name), which property, from what to what. */
export interface ReadableChange {
  readonly instance: string;
  readonly name: string;
  readonly property: string;
  readonly from: unknown;
  readonly to: unknown;
}

/** `changes` for people: instances by display name; additions and removals as the whole instance going from/to null. */
export function readableChanges(changes: readonly KbChange[], name: (id: InstanceId) => string): ReadableChange[] {
  return changes.map((c): ReadableChange => {
    if (c.type === 'property_set')
      return {
        instance: c.instance,
        name: name(c.instance),
        property: c.property,
        from: c.before ?? null,
        to: c.after ?? null,
      };
    const added = c.type === 'instance_add';
    return {
      instance: c.instance.id,
      name: name(c.instance.id),
      property: '',
      from: added ? null : c.instance.concepts,
      to: added ? c.instance.concepts : null,
    };
  });
}

/**
 * Applies `changes` to `kb` in order, skipping each one the model no longer fits (a property of an
 * instance that is gone since: the KB files were edited after the change was recorded). Returns the
 * skipped ones.
 */
export function replayChanges(kb: KnowledgeBase, changes: Iterable<KbChange>): KbChange[] {
  const skipped: KbChange[] = [];
  for (const c of changes) {
    if (c.type === 'property_set' && !kb.getInstance(c.instance)) skipped.push(c);
    else kb.applyChange(c);
  }
  return skipped;
}
