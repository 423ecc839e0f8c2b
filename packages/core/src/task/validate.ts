import {
  childrenOf,
  freeVariables,
  inferType,
  parse,
  parseTemplate,
  referencedConcepts,
  referencedFunctions,
  type Expr,
  type ExprType,
} from '../expr/index.ts';
import { guardFactsOf, narrowingByNode, type Narrowing } from './conceptFlow.ts';
import { checkAgainstFleet } from './fleetCheck.ts';
import { TASK_FUNCTION_NAMES, TASK_FUNCTION_TYPES } from './functions.ts';
import type { CoreIssue } from '../issues.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { suggest } from '../model/loadKnowledgeBase.ts';
import { parameterExprType } from './kinds/entry.ts';
import { readNodeField } from './kinds/fields.ts';
import { calledTasks, entriesOf, entryOf, isEntry, kindOf, transitionsOf } from './kinds/index.ts';
import type { FieldPath, NodeValidationContext } from './kinds/types.ts';
import type { TaskLibrary } from './library.ts';
import type { NodeId, TaskDefinition, TaskNode } from './model.ts';
import type { TaskIssue } from './taskIssue.ts';

export { parameterExprType };

/** The tasks a graph may call, by id: a `TaskLibrary`, or anything that looks tasks up like one. */
export interface TaskLookup {
  get(id: string): TaskDefinition | undefined;
  ids(): readonly string[];
  /** Whether the task's file exists but could not be read (its own errors say why). */
  unreadable?(id: string): boolean;
}

/** Where a task's nodes are written, so that issues get a file and line. A `LoadedTask` is one. */
export interface TaskLocator {
  readonly file: string;
  lineOf(node: string, ...field: (string | number)[]): number | undefined;
}

/** What `validateTaskGraph` checks a task against. */
export interface TaskGraphContext {
  /** The other tasks (calls are checked against them); the validated task overrides its own id. */
  readonly library: TaskLookup;
  readonly kb: KnowledgeBase;
  /** Gives issues a file and line. */
  readonly locate?: TaskLocator;
  /** Also report a recursive call cycle through this task that has no way out (default true). */
  readonly recursion?: boolean;
}

/**
 * Checks every task of the library against the KB and the other tasks (thesis §4.5), reporting
 * every problem at once, each with file, line and node id: dangling transitions, unreachable nodes,
 * ends that cannot be reached, unknown skills/concepts/tasks, type mismatches, transitions between
 * selector or parallel branches, and recursive calls without a terminating branch.
 */
export function validateLibrary(library: TaskLibrary, kb: KnowledgeBase): CoreIssue[] {
  const issues: CoreIssue[] = [];
  for (const id of library.ids()) issues.push(...validateTask(id, library, kb));
  issues.push(...checkRecursion(library, library.ids(), (id) => library.getLoaded(id)?.file));
  return issues;
}

/** Checks one task of the library (as `validateTaskGraph`, with its file's lines). */
export function validateTask(id: string, library: TaskLibrary, kb: KnowledgeBase): TaskIssue[] {
  const loaded = library.getLoaded(id)!;
  return validateTaskGraph(loaded.task, { library, kb, locate: loaded, recursion: false });
}

/**
 * Checks a task graph that need not be in the library (the editor's unsaved graph, a body of
 * `POST /api/validate`) against the KB and the library, and returns every problem as data: code,
 * message, node, transition (`edge`), field path, severity, and file and line when `locate` is
 * given. A graph still being drawn is fine: unconnected transitions and empty fields are issues.
 */
export function validateTaskGraph(task: TaskDefinition, context: TaskGraphContext): TaskIssue[] {
  const { kb, library, locate } = context;
  const issues: TaskIssue[] = [];
  const report = (
    node: string | undefined,
    code: string,
    message: string,
    field: FieldPath = [],
    severity: 'error' | 'warning' = 'error',
    edge?: { source: string; handle: string },
  ) => {
    const line =
      locate === undefined
        ? undefined
        : node === undefined
          ? 1
          : (locate.lineOf(node, ...field) ?? locate.lineOf(node));
    issues.push({
      code,
      message: node === undefined ? message : `node '${node}': ${message}`,
      ...(locate ? { file: locate.file } : {}),
      ...(line !== undefined ? { line } : {}),
      path: node === undefined ? [] : ['nodes', node, ...field],
      severity,
      ...(node !== undefined ? { node } : {}),
      ...(edge ? { edge } : {}),
    });
  };
  const byId = new Map(task.nodes.map((n) => [n.id as string, n]));
  const entries = entriesOf(task);
  if (entries.length === 0) report(undefined, 'missing_entry', `task '${task.id}' has no entry node`);
  for (const extra of entries.slice(1))
    report(extra.id, 'multiple_entries', `task '${task.id}' has more than one entry node (first: '${entries[0]!.id}')`);
  if (!task.nodes.some((n) => kindOf(n).terminates === 'end'))
    report(undefined, 'missing_end', `task '${task.id}' has no end node`);

  // Transitions, and the ones a graph being drawn has not connected yet.
  for (const n of task.nodes) {
    for (const h of kindOf(n).handles(n)) {
      const edge = { source: n.id as string, handle: h.id };
      if (h.target === undefined) {
        if (h.required && !h.adds)
          report(n.id, 'unconnected_transition', `transition '${h.name}' is not connected`, h.path, 'error', edge);
      } else if (!byId.has(h.target))
        report(
          n.id,
          'dangling_transition',
          `transition '${h.name}' goes to unknown node '${h.target}'${suggest(h.target, byId.keys())}`,
          h.path,
          'error',
          edge,
        );
      else if (isEntry(byId.get(h.target)!))
        report(
          n.id,
          'transition_to_entry',
          `transition '${h.name}' goes back to the entry node`,
          h.path,
          'error',
          edge,
        );
    }
  }

  // Reachability from the entry, and whether an end can be reached from each node.
  const entry = entryOf(task);
  if (entry) {
    const reachable = reach([entry.id], byId);
    for (const n of task.nodes)
      if (!reachable.has(n.id)) report(n.id, 'unreachable_node', 'cannot be reached from the entry node');
    const canEnd = nodesThatCanTerminate(task, byId);
    if (!canEnd.has(entry.id))
      report(entry.id, 'no_reachable_end', `no end node can be reached from the entry of '${task.id}'`);
    else
      for (const n of task.nodes)
        if (reachable.has(n.id) && !canEnd.has(n.id))
          report(n.id, 'no_way_to_end', 'no end or exception can be reached from here (endless loop)');
  }

  // Selector and parallel branches are separate regions (§4.5.5: no transitions between paths).
  for (const n of task.nodes) {
    const block = kindOf(n).block?.(n);
    if (!block) continue;
    const regions = block.branches.map((b) => (byId.has(b) ? reach([b], byId, block.join) : new Set<NodeId>()));
    regions.forEach((region, i) => {
      if (region.has(n.id))
        report(
          n.id,
          'branch_loops_back',
          `branch ${i + 1} ('${block.branches[i]}') leads back to the ${n.type} itself`,
          ['branches', i],
        );
      for (let j = i + 1; j < regions.length; j++) {
        const shared = [...region].find((x) => regions[j]!.has(x));
        if (shared)
          report(
            n.id,
            'cross_branch_transition',
            `branches ${i + 1} and ${j + 1} both reach node '${shared}'; ${n.type} branches must not be connected`,
            ['branches', j],
          );
      }
      // Entering a branch from outside the selector is a transition between paths as well.
      for (const inner of region) {
        for (const other of task.nodes) {
          if (other.id === n.id || region.has(other.id)) continue;
          if (transitionsOf(other).some((t) => t.target === inner)) {
            report(
              other.id,
              'cross_branch_transition',
              `transitions into branch ${i + 1} of ${n.type} '${n.id}' (node '${inner}') from outside it`,
            );
          }
        }
      }
    });
  }

  // Variables and their static types, flow-insensitively.
  const params = entry?.parameters ?? [];
  const varTypes = new Map<string, ExprType>(params.map((p) => [p.name, parameterExprType(p.type)]));
  const assigned = new Set<string>(params.map((p) => p.name));
  const declarations = task.nodes.flatMap((n) => kindOf(n).declares?.(n) ?? []);
  for (const d of declarations) {
    assigned.add(d.name);
    if (d.type) varTypes.set(d.name, d.type);
  }
  for (const d of declarations) {
    if (d.inferFrom !== undefined && !varTypes.has(d.name)) {
      const ast = parse(d.inferFrom);
      if (ast.ok) varTypes.set(d.name, inferType(ast.ast, varTypes, { functionTypes: TASK_FUNCTION_TYPES }).type);
    }
  }

  // What each variable is known to be: a parameter's or a find's concepts (undefined: nothing known).
  const variableConcepts = new Map<string, readonly string[] | undefined>();
  const learn = (name: string, concepts: readonly string[] | undefined) =>
    variableConcepts.set(name, variableConcepts.has(name) ? undefined : concepts);
  for (const p of params)
    learn(p.name, p.type === 'object' ? p.concepts : p.type === 'location' ? ['Location'] : undefined);
  for (const d of declarations) learn(d.name, d.concepts);
  const narrowing = entry ? narrowingByNode(task, byId, entry.id) : new Map<NodeId, Narrowing>();

  const lookup = (id: string) => (id === task.id ? task : library.get(id));
  const taskIds = () => (library.ids().includes(task.id) ? library.ids() : [...library.ids(), task.id]);
  for (const n of task.nodes) {
    const at = (code: string, message: string, field: FieldPath = [], severity: 'error' | 'warning' = 'error') =>
      report(n.id, code, message, field, severity);
    const narrowed = narrowing.get(n.id);
    /** What the value of `e` is known to be at this node. */
    const known = (
      e: Expr,
      inside: Narrowing = new Map(),
    ): { concepts: readonly string[]; instance?: string } | undefined => {
      if (e.kind === 'variable') {
        const base = variableConcepts.get(e.name);
        if (base === undefined) return undefined;
        return { concepts: [...new Set([...base, ...(narrowed?.get(e.name) ?? []), ...(inside.get(e.name) ?? [])])] };
      }
      const id =
        e.kind === 'literal'
          ? e.value
          : e.kind === 'call' && e.callee === 'instance' && e.args.length === 1 && e.args[0]!.kind === 'literal'
            ? e.args[0]!.value
            : undefined;
      if (typeof id !== 'string') return undefined;
      const inst = kb.getInstance(id);
      return inst ? { concepts: inst.concepts, instance: id } : undefined;
    };
    const expression = (source: string, field: FieldPath, expected?: ExprType): void => {
      // An empty field of a graph being drawn is reported once, as a missing value.
      if (source === '') return;
      const r = parse(source);
      if (!r.ok) {
        for (const i of r.issues) at('invalid_expression', `${i.message} (column ${i.column} of '${source}')`, field);
        return;
      }
      for (const v of freeVariables(r.ast)) {
        if (!assigned.has(v))
          at(
            'unknown_variable',
            `'${source}' uses variable '${v}', which is neither a parameter nor assigned anywhere${suggest(v, assigned)}`,
            field,
          );
      }
      for (const c of referencedConcepts(r.ast)) {
        if (kb.tbox.resolve(c) === undefined)
          at(
            'unknown_concept',
            `'${source}' refers to unknown concept '${c}'${suggest(
              c,
              [...kb.tbox.getConcepts()].map((x) => x.id),
            )}`,
            field,
          );
      }
      for (const fn of referencedFunctions(r.ast)) {
        if (!(TASK_FUNCTION_NAMES as readonly string[]).includes(fn))
          at(
            'unknown_function',
            `'${source}' calls unknown function '${fn}' (available: ${TASK_FUNCTION_NAMES.join(', ')})`,
            field,
          );
      }
      const said = new Set<string>();
      const once = (code: string, message: string, severity: 'error' | 'warning' = 'error') => {
        if (!said.has(message)) at(code, message, field, severity);
        said.add(message);
      };
      for (const [e, inside] of walk(r.ast)) {
        if (e.kind === 'call') checkFixedReference(kb, e, source, (code, message) => once(code, message));
        if (e.kind === 'member') {
          const problem = propertyProblem(
            kb,
            e.object.kind === 'variable' ? known(e.object, inside) : undefined,
            e.object.kind === 'variable',
            e.property,
          );
          if (problem) once(problem.code, `'${source}': ${problem.message}`, problem.severity);
        }
      }
      const inferred = inferType(r.ast, varTypes, { functionTypes: TASK_FUNCTION_TYPES });
      for (const i of inferred.issues) at('type_mismatch', `${i.message} in '${source}'`, field);
      // An object input may name a fixed instance by its id, as a string literal.
      if ((expected === 'instance' || expected === 'location') && inferred.type === 'string') {
        if (r.ast.kind === 'literal' && typeof r.ast.value === 'string' && !kb.getInstance(r.ast.value)) {
          at(
            'unknown_instance',
            `'${source}' names no instance of the knowledge base${suggest(
              r.ast.value,
              [...kb.getInstances()].map((i) => i.id),
            )}`,
            field,
          );
        }
        return;
      }
      if (
        expected &&
        inferred.type !== 'unknown' &&
        inferred.type !== expected &&
        !(expected === 'instance' && inferred.type === 'location')
      ) {
        at('type_mismatch', `'${source}' is a ${inferred.type}, expected a ${expected}`, field);
      }
    };
    const ctx: NodeValidationContext = {
      kb,
      parameters: params,
      task: lookup,
      taskIds,
      taskUnreadable: (id) => id !== task.id && (library.unreadable?.(id) ?? false),
      report: at,
      expression,
      template(source, field) {
        const r = parseTemplate(source);
        if (!r.ok) {
          for (const i of r.issues) at('invalid_template', `${i.message} (column ${i.column})`, field);
          return;
        }
        for (const seg of r.template.segments) if (seg.kind === 'expression') expression(seg.source, field);
      },
      locationTerm(term, field) {
        if (term === '' || term.startsWith('$')) return; // a variable: bound by a computation, a parameter, or left open for the planner
        if (!kb.getLocation(term)) {
          const hint = assigned.has(term)
            ? ` (write $${term} for the variable '${term}')`
            : suggest(
                term,
                [...kb.getLocations()].map((l) => l.id),
              );
          at('unknown_location', `unknown location '${term}'${hint}`, field);
        }
      },
      conceptsOf(source) {
        const r = parse(source);
        return r.ok ? known(r.ast) : undefined;
      },
      suggest,
    };
    const kind = kindOf(n);
    for (const f of kind.fields(n)) {
      if (!f.required || !MUST_NOT_BE_EMPTY.has(f.type)) continue;
      const value = readNodeField(n, f.path);
      if (value === undefined || value === '')
        at('missing_value', `${f.label.en.toLowerCase()} is missing`, f.filePath);
      else if (Array.isArray(value) && value.length === 0)
        at('missing_value', `no ${f.label.en.toLowerCase()} yet`, f.filePath);
    }
    kind.validate(n, ctx);
  }
  checkAgainstFleet(task, kb, lookup, (node, code, message, field = [], severity = 'error') =>
    report(node, code, message, field, severity),
  );
  if (context.recursion !== false) {
    const withDraft: TaskLookup = { get: lookup, ids: taskIds };
    issues.push(...checkRecursion(withDraft, [task.id], () => locate?.file));
  }
  return issues;
}

/**
 * Every node of an expression in source order, with what `is` tests make sure there: the right
 * side of `a and b` runs only when `a` holds, of `a or b` only when it does not (short-circuit),
 * so `x is not C or x.p > 0` reads `p` of a C. Iterative: even very deep trees cannot overflow.
 */
function* walk(ast: Expr): Generator<[Expr, Narrowing]> {
  const stack: [Expr, Narrowing][] = [[ast, new Map()]];
  for (let top = stack.pop(); top !== undefined; top = stack.pop()) {
    const [e, facts] = top;
    yield top;
    if (e.kind === 'binary' && (e.operator === 'and' || e.operator === 'or')) {
      const right = new Map([...facts].map(([k, v]) => [k, new Set(v)]));
      for (const [v, c] of guardFactsOf(e.left, e.operator === 'and'))
        right.set(v, new Set([...(right.get(v) ?? []), c]));
      stack.push([e.right, right], [e.left, facts]);
    } else stack.push(...[...childrenOf(e)].reverse().map((c): [Expr, Narrowing] => [c, facts]));
  }
}

/** `location("Shipping")` / `instance("EdelGold B-")` with a literal: the id must exist. */
function checkFixedReference(
  kb: KnowledgeBase,
  e: Extract<Expr, { kind: 'call' }>,
  source: string,
  at: (code: string, message: string) => void,
): void {
  const arg = e.args[0];
  if (e.args.length !== 1 || arg?.kind !== 'literal' || typeof arg.value !== 'string') return;
  const id = arg.value;
  if (e.callee === 'location' && !kb.getLocation(id)) {
    const locations = [...kb.getLocations()];
    const byName = locations.find((l) => l.name === id || l.synonyms.includes(id));
    const hint = byName
      ? ` ('${id}' is what ${byName.id} is called; location() takes the id: location("${byName.id}"))`
      : suggest(
          id,
          locations.map((l) => l.id),
        );
    at('unknown_location', `'${source}' names no location '${id}'${hint}`);
  } else if (e.callee === 'instance' && (!kb.getInstance(id) || kb.getLocation(id))) {
    const instances = [...kb.getInstances()].filter((i) => !kb.getLocation(i.id));
    const byName = instances.find((i) => i.name === id || i.synonyms.includes(id));
    const hint = byName
      ? ` ('${id}' is what ${byName.id} is called; instance() takes the id: instance("${byName.id}"))`
      : suggest(
          id,
          instances.map((i) => i.id),
        );
    at('unknown_instance', `'${source}' names no instance '${id}'${hint}`);
  }
}

/**
 * Whether a property can be read from a value of the given type. Known: a property the type's
 * concepts or their ancestors declare, and the built-in `location` of every object. A property no
 * concept declares counts when every instance of the type in the KB has it (declared by one of its
 * own concepts or set on the instance); when only some have it, that is a warning, and when none
 * does, an error. Without concept constraints, any property declared or set anywhere counts.
 */
function propertyProblem(
  kb: KnowledgeBase,
  type: { concepts: readonly string[]; instance?: string } | undefined,
  isVariable: boolean,
  property: string,
): { code: string; message: string; severity: 'error' | 'warning' } | undefined {
  if (!isVariable || type === undefined) return undefined;
  if (type.instance !== undefined) return undefined;
  const concepts = type.concepts.map((c) => kb.tbox.resolve(c));
  if (concepts.some((c) => c === undefined)) return undefined; // reported as an unknown concept
  const ids = concepts as NonNullable<(typeof concepts)[number]>[];
  const isLocation = ids.some((c) => kb.tbox.isSubconceptOf(c, 'Location'));
  const declared = new Set<string>(isLocation ? [] : ['location']);
  const everywhere = new Set<string>(declared);
  for (const { concept } of kb.tbox.linearize(ids))
    for (const p of Object.keys(kb.tbox.getConcept(concept)?.properties ?? {})) declared.add(p);
  if (declared.has(property)) return undefined;
  if (ids.length === 0) {
    for (const c of kb.tbox.getConcepts()) for (const p of Object.keys(c.properties)) everywhere.add(p);
  }
  const instances = kb.findInstances({ concepts: ids }).filter((i) => isLocation || !kb.getLocation(i.id));
  const having = instances.filter((i) => kb.getPropertyNames(i.id).includes(property));
  for (const i of instances) for (const p of kb.getPropertyNames(i.id)) everywhere.add(p);
  const what = ids.length ? ids.join(' and ') : 'object';
  if (ids.length === 0 && everywhere.has(property)) return undefined;
  if (instances.length > 0 && having.length === instances.length) return undefined;
  if (having.length > 0) {
    const missing = instances.filter((i) => !having.includes(i)).map((i) => `'${i.id}'`);
    return {
      code: 'undeclared_property',
      message: `not every ${what} has '${property}' (no concept of theirs declares it; ${missing.slice(0, 3).join(', ')}${missing.length > 3 ? ', …' : ''} ${missing.length === 1 ? 'has' : 'have'} none, so reading it fails for ${missing.length === 1 ? 'it' : 'them'}); declare it in a concept`,
      severity: 'warning',
    };
  }
  const candidates = ids.length
    ? [...declared, ...instances.flatMap((i) => kb.getPropertyNames(i.id))]
    : [...everywhere];
  return {
    code: 'unknown_property',
    message:
      `${ids.length ? `a ${what}` : 'no object'} has no property '${property}'${suggest(property, candidates)}`.replace(
        /^no object has no/,
        'no object has a',
      ),
    severity: 'error',
  };
}

/** Field types whose value a complete node must have (the file schema refuses them empty). */
const MUST_NOT_BE_EMPTY: ReadonlySet<string> = new Set([
  'expression',
  'location-term',
  'task-ref',
  'skill',
  'computation-steps',
  'branches',
]);

/** Nodes reachable from `from` (inclusive), never entering `stop`. */
export function reach(from: readonly NodeId[], byId: ReadonlyMap<string, TaskNode>, stop?: NodeId): Set<NodeId> {
  const seen = new Set<NodeId>();
  const stack = from.filter((f) => f !== stop);
  while (stack.length) {
    const id = stack.pop()!;
    if (seen.has(id)) continue;
    const node = byId.get(id);
    if (!node) continue;
    seen.add(id);
    for (const t of transitionsOf(node)) if (t.target !== stop && !seen.has(t.target)) stack.push(t.target);
  }
  return seen;
}

/**
 * Nodes from which the task can finish (an end, or an exception which ends it in error). A
 * selector/parallel finishes when its branches reach the continuation and the continuation can.
 */
function nodesThatCanTerminate(task: TaskDefinition, byId: ReadonlyMap<string, TaskNode>): Set<NodeId> {
  const ok = new Set<NodeId>(task.nodes.filter((n) => kindOf(n).terminates !== undefined).map((n) => n.id));
  for (let changed = true; changed; ) {
    changed = false;
    for (const n of task.nodes) {
      if (ok.has(n.id)) continue;
      const block = kindOf(n).block?.(n);
      const can = block
        ? ok.has(block.join) && block.branches.some((b) => ok.has(b) || branchReaches(b, block.join, byId))
        : transitionsOf(n).some((t) => ok.has(t.target));
      if (can) {
        ok.add(n.id);
        changed = true;
      }
    }
  }
  return ok;
}

function branchReaches(from: NodeId, target: NodeId, byId: ReadonlyMap<string, TaskNode>): boolean {
  const region = reach([from], byId, target);
  return [...region].some((id) => transitionsOf(byId.get(id)!).some((t) => t.target === target));
}

/**
 * A call cycle (a → b → a) must have a way out: some task on the cycle must be able to reach an end
 * without calling back into the cycle, or the unfolding never terminates. Checks the cycles
 * through each of `starts`.
 */
function checkRecursion(
  library: TaskLookup,
  starts: readonly string[],
  fileOf: (id: string) => string | undefined,
): TaskIssue[] {
  const issues: TaskIssue[] = [];
  const calls = new Map<string, Set<string>>();
  for (const id of library.ids()) calls.set(id, new Set(calledTasks(library.get(id)!).filter((x) => library.get(x))));
  const reported = new Set<string>();
  for (const start of starts) {
    const cycle = findCycleThrough(start, calls);
    if (!cycle) continue;
    const key = [...cycle].sort().join(',');
    if (reported.has(key)) continue;
    reported.add(key);
    const members = new Set(cycle);
    const hasExit = cycle.some((id) => canFinishAvoiding(library.get(id)!, members));
    if (!hasExit) {
      const file = fileOf(start);
      issues.push({
        code: 'recursion_without_exit',
        ...(file !== undefined ? { file, line: 1 } : {}),
        message: `recursive subtask cycle ${[...cycle, cycle[0]].join(' → ')} has no branch that ends without calling again`,
        severity: 'error',
      });
    }
  }
  return issues;
}

function findCycleThrough(start: string, calls: ReadonlyMap<string, Set<string>>): string[] | undefined {
  const path: string[] = [];
  const onPath = new Set<string>();
  const visit = (id: string): string[] | undefined => {
    path.push(id);
    onPath.add(id);
    for (const next of calls.get(id) ?? []) {
      if (next === start) return [...path];
      if (!onPath.has(next)) {
        const found = visit(next);
        if (found) return found;
      }
    }
    path.pop();
    onPath.delete(id);
    return undefined;
  };
  return visit(start);
}

function canFinishAvoiding(task: TaskDefinition, cycle: ReadonlySet<string>): boolean {
  const entry = entryOf(task);
  if (!entry) return false;
  const byId = new Map(task.nodes.map((n) => [n.id as string, n]));
  const seen = new Set<string>();
  const stack: string[] = [entry.id];
  while (stack.length) {
    const id = stack.pop()!;
    if (seen.has(id)) continue;
    seen.add(id);
    const n = byId.get(id);
    if (!n) continue;
    const kind = kindOf(n);
    if (kind.terminates === 'end') return true;
    if (kind.calls?.(n).some((c) => cycle.has(c))) continue;
    for (const t of transitionsOf(n)) stack.push(t.target);
  }
  return false;
}
