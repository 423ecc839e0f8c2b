import { capabilitySpec } from '../capabilities.ts';
import { freeVariables, inferType, parse, parseTemplate, referencedConcepts, referencedFunctions, type Expr, type ExprType } from '../expr/index.ts';
import { TASK_FUNCTION_NAMES, TASK_FUNCTION_TYPES } from './functions.ts';
import type { CoreIssue } from '../issues.ts';
import type { KnowledgeBase } from '../kb/knowledgeBase.ts';
import { suggest } from '../model/loadKnowledgeBase.ts';
import type { TaskLibrary } from './library.ts';
import { entryOf, transitionsOf, type NodeId, type ParameterType, type TaskDefinition, type TaskNode } from './model.ts';
import { robotActionSpec, type ActionInputType } from './robotActions.ts';

/** Static type of a parameter inside expressions. */
export function parameterExprType(t: ParameterType): ExprType {
  switch (t) {
    case 'object':
      return 'instance';
    case 'location':
      return 'location';
    case 'number':
      return 'number';
    case 'enum':
    case 'string':
      return 'string';
  }
}

const INPUT_EXPR_TYPE: Record<ActionInputType, ExprType> = { object: 'instance', location: 'location', string: 'string', number: 'number', colour: 'string' };

/**
 * Checks every task of the library against the KB and the other tasks (thesis §4.5), reporting
 * every problem at once, each with file, line and node id: dangling transitions, unreachable nodes,
 * ends that cannot be reached, unknown skills/concepts/tasks, type mismatches, transitions between
 * selector or parallel branches, and recursive calls without a terminating branch.
 */
export function validateLibrary(library: TaskLibrary, kb: KnowledgeBase): CoreIssue[] {
  const issues: CoreIssue[] = [];
  for (const id of library.ids()) issues.push(...validateTask(id, library, kb));
  issues.push(...checkRecursion(library));
  return issues;
}

export function validateTask(id: string, library: TaskLibrary, kb: KnowledgeBase): CoreIssue[] {
  const loaded = library.getLoaded(id)!;
  const task = loaded.task;
  const issues: CoreIssue[] = [];
  const report = (node: string | undefined, code: string, message: string, field: (string | number)[] = [], severity: 'error' | 'warning' = 'error') => {
    const line = node === undefined ? 1 : (loaded.lineOf(node, ...field) ?? loaded.lineOf(node));
    issues.push({ code, message: node === undefined ? message : `node '${node}': ${message}`, file: loaded.file, ...(line !== undefined ? { line } : {}), path: node === undefined ? [] : ['nodes', node, ...field], severity });
  };
  const byId = new Map(task.nodes.map((n) => [n.id as string, n]));
  const entries = task.nodes.filter((n) => n.type === 'entry');
  if (entries.length === 0) report(undefined, 'missing_entry', `task '${task.id}' has no entry node`);
  for (const extra of entries.slice(1)) report(extra.id, 'multiple_entries', `task '${task.id}' has more than one entry node (first: '${entries[0]!.id}')`);
  if (!task.nodes.some((n) => n.type === 'end')) report(undefined, 'missing_end', `task '${task.id}' has no end node`);

  // Transitions.
  for (const n of task.nodes) {
    for (const t of transitionsOf(n)) {
      if (!byId.has(t.target)) report(n.id, 'dangling_transition', `transition '${t.label}' goes to unknown node '${t.target}'${suggest(t.target, byId.keys())}`, fieldOfTransition(n, t.label));
      else if (byId.get(t.target)!.type === 'entry') report(n.id, 'transition_to_entry', `transition '${t.label}' goes back to the entry node`, fieldOfTransition(n, t.label));
    }
  }

  // Reachability from the entry, and whether an end can be reached from each node.
  const entry = entryOf(task);
  if (entry) {
    const reachable = reach([entry.id], byId);
    for (const n of task.nodes) if (!reachable.has(n.id)) report(n.id, 'unreachable_node', 'cannot be reached from the entry node');
    const canEnd = nodesThatCanTerminate(task, byId);
    if (!canEnd.has(entry.id)) report(entry.id, 'no_reachable_end', `no end node can be reached from the entry of '${task.id}'`);
    else for (const n of task.nodes) if (reachable.has(n.id) && !canEnd.has(n.id)) report(n.id, 'no_way_to_end', 'no end or exception can be reached from here (endless loop)');
  }

  // Selector and parallel branches are separate regions (§4.5.5: no transitions between paths).
  for (const n of task.nodes) {
    if (n.type !== 'selector' && n.type !== 'parallel') continue;
    const regions = n.branches.map((b) => (byId.has(b) ? reach([b], byId, n.next) : new Set<NodeId>()));
    regions.forEach((region, i) => {
      if (region.has(n.id)) report(n.id, 'branch_loops_back', `branch ${i + 1} ('${n.branches[i]}') leads back to the ${n.type} itself`, ['branches', i]);
      for (let j = i + 1; j < regions.length; j++) {
        const shared = [...region].find((x) => regions[j]!.has(x));
        if (shared) report(n.id, 'cross_branch_transition', `branches ${i + 1} and ${j + 1} both reach node '${shared}'; ${n.type} branches must not be connected`, ['branches', j]);
      }
      // Entering a branch from outside the selector is a transition between paths as well.
      for (const inner of region) {
        for (const other of task.nodes) {
          if (other.id === n.id || region.has(other.id)) continue;
          if (transitionsOf(other).some((t) => t.target === inner)) {
            report(other.id, 'cross_branch_transition', `transitions into branch ${i + 1} of ${n.type} '${n.id}' (node '${inner}') from outside it`);
          }
        }
      }
    });
  }

  // Variables and their static types, flow-insensitively.
  const params = entry?.parameters ?? [];
  const varTypes = new Map<string, ExprType>(params.map((p) => [p.name, parameterExprType(p.type)]));
  const assigned = new Set<string>(params.map((p) => p.name));
  for (const n of task.nodes) {
    if (n.type !== 'computation') continue;
    for (const s of n.steps) {
      if (s.op !== 'write') assigned.add(s.variable);
      if (s.op === 'find') varTypes.set(s.variable, 'instance');
      if (s.op === 'increment') varTypes.set(s.variable, 'number');
    }
  }
  for (const n of task.nodes) {
    if (n.type !== 'computation') continue;
    for (const s of n.steps) {
      if (s.op === 'set' && !varTypes.has(s.variable)) {
        const ast = parse(s.value);
        if (ast.ok) varTypes.set(s.variable, inferType(ast.ast, varTypes, { functionTypes: TASK_FUNCTION_TYPES }).type);
      }
    }
  }

  const checkExpr = (node: TaskNode, source: string, field: (string | number)[], expected?: ExprType): Expr | undefined => {
    const r = parse(source);
    if (!r.ok) {
      for (const i of r.issues) report(node.id, 'invalid_expression', `${i.message} (column ${i.column} of '${source}')`, field);
      return undefined;
    }
    for (const v of freeVariables(r.ast)) {
      if (!assigned.has(v)) report(node.id, 'unknown_variable', `'${source}' uses variable '${v}', which is neither a parameter nor assigned anywhere${suggest(v, assigned)}`, field);
    }
    for (const c of referencedConcepts(r.ast)) {
      if (kb.tbox.resolve(c) === undefined) report(node.id, 'unknown_concept', `'${source}' refers to unknown concept '${c}'${suggest(c, [...kb.tbox.getConcepts()].map((x) => x.id))}`, field);
    }
    for (const fn of referencedFunctions(r.ast)) {
      if (!(TASK_FUNCTION_NAMES as readonly string[]).includes(fn)) report(node.id, 'unknown_function', `'${source}' calls unknown function '${fn}' (available: ${TASK_FUNCTION_NAMES.join(', ')})`, field);
    }
    const inferred = inferType(r.ast, varTypes, { functionTypes: TASK_FUNCTION_TYPES });
    for (const i of inferred.issues) report(node.id, 'type_mismatch', `${i.message} in '${source}'`, field);
    // An object input may name a fixed instance by its id, as a string literal.
    if ((expected === 'instance' || expected === 'location') && inferred.type === 'string') {
      if (r.ast.kind === 'literal' && typeof r.ast.value === 'string' && !kb.getInstance(r.ast.value)) {
        report(node.id, 'unknown_instance', `'${source}' names no instance of the knowledge base${suggest(r.ast.value, [...kb.getInstances()].map((i) => i.id))}`, field);
      }
      return r.ast;
    }
    if (expected && inferred.type !== 'unknown' && inferred.type !== expected && !(expected === 'instance' && inferred.type === 'location')) {
      report(node.id, 'type_mismatch', `'${source}' is a ${inferred.type}, expected a ${expected}`, field);
    }
    return r.ast;
  };
  const checkTemplate = (node: TaskNode, source: string, field: string) => {
    const r = parseTemplate(source);
    if (!r.ok) {
      for (const i of r.issues) report(node.id, 'invalid_template', `${i.message} (column ${i.column})`, [field]);
      return;
    }
    for (const seg of r.template.segments) if (seg.kind === 'expression') checkExpr(node, seg.source, [field]);
  };
  const checkLocationTerm = (node: TaskNode, term: string, field: (string | number)[]) => {
    if (term.startsWith('$')) return; // a variable: bound by a computation, a parameter, or left open for the planner
    if (!kb.getLocation(term)) {
      const hint = assigned.has(term) ? ` (write $${term} for the variable '${term}')` : suggest(term, [...kb.getLocations()].map((l) => l.id));
      report(node.id, 'unknown_location', `unknown location '${term}'${hint}`, field);
    }
  };

  for (const n of task.nodes) {
    switch (n.type) {
      case 'entry':
        n.parameters.forEach((p) => {
          for (const c of p.concepts) if (kb.tbox.resolve(c) === undefined) report(n.id, 'unknown_concept', `parameter '${p.name}': unknown concept '${c}'`, ['parameters', p.name]);
          if (p.type === 'enum' && !p.values?.length) report(n.id, 'enum_without_values', `parameter '${p.name}' is an enum without values`, ['parameters', p.name]);
          if (p.concepts.length && p.type !== 'object') report(n.id, 'type_mismatch', `parameter '${p.name}' has concept constraints but is a ${p.type}`, ['parameters', p.name]);
        });
        for (const [lang, sentences] of Object.entries(n.sentences)) {
          sentences.forEach((s, i) => {
            for (const m of s.matchAll(/\{([^}]*)\}/g)) {
              if (!params.some((p) => p.name === m[1])) report(n.id, 'unknown_placeholder', `sentence '${s}' names '{${m[1]}}', which is not a parameter`, ['sentences', lang, i]);
            }
          });
        }
        if (n.callable && Object.values(n.sentences).every((s) => s.length === 0)) report(n.id, 'callable_without_sentences', 'a callable task needs sentences for the NLU', [], 'warning');
        break;
      case 'robot': {
        const spec = robotActionSpec(n.skill);
        if (!spec || !capabilitySpec(n.skill)) {
          report(n.id, 'unknown_skill', `unknown skill '${n.skill}'`, ['skill']);
          break;
        }
        checkLocationTerm(n, n.location, ['location']);
        for (const [name, source] of Object.entries(n.inputs)) {
          const input = spec.inputs[name];
          if (!input) report(n.id, 'unknown_input', `skill '${n.skill}' has no input '${name}' (it has ${Object.keys(spec.inputs).join(', ') || 'none besides location'})`, ['inputs', name]);
          else checkExpr(n, source, ['inputs', name], INPUT_EXPR_TYPE[input.type]);
        }
        for (const [name, input] of Object.entries(spec.inputs)) {
          if (input.required && !(name in n.inputs)) report(n.id, 'missing_input', `skill '${n.skill}' needs input '${name}' (${input.description})`, ['inputs']);
        }
        for (const outcome of Object.keys(n.on)) {
          if (!spec.outcomes.includes(outcome)) report(n.id, 'unknown_outcome', `skill '${n.skill}' has no outcome '${outcome}' (it has ${spec.outcomes.join(', ')})`, ['on', outcome]);
        }
        break;
      }
      case 'interaction':
        checkTemplate(n, n.say, 'say');
        break;
      case 'exception':
      case 'log':
        checkTemplate(n, n.message, 'message');
        break;
      case 'computation':
        n.steps.forEach((s, i) => {
          switch (s.op) {
            case 'set':
              checkExpr(n, s.value, ['steps', i, 'value']);
              break;
            case 'increment':
              checkExpr(n, s.by, ['steps', i, 'by'], 'number');
              if (varTypes.get(s.variable) && varTypes.get(s.variable) !== 'number') report(n.id, 'type_mismatch', `cannot increment '${s.variable}', it is a ${varTypes.get(s.variable)}`, ['steps', i]);
              break;
            case 'find':
              for (const c of s.concepts) if (kb.tbox.resolve(c) === undefined) report(n.id, 'unknown_concept', `find: unknown concept '${c}'`, ['steps', i, 'concepts']);
              for (const [p, e] of Object.entries(s.where)) checkExpr(n, e, ['steps', i, 'where', p]);
              if (s.nearestTo) checkExpr(n, s.nearestTo, ['steps', i, 'nearest_to']);
              break;
            case 'write':
              checkExpr(n, s.instance, ['steps', i, 'of'], 'instance');
              checkExpr(n, s.value, ['steps', i, 'value']);
              break;
          }
        });
        break;
      case 'if':
        checkExpr(n, n.condition, ['condition'], 'boolean');
        break;
      case 'call': {
        const callee = library.get(n.task);
        if (!callee) {
          report(n.id, 'unknown_task', `calls unknown task '${n.task}'${suggest(n.task, library.ids())}`, ['task']);
          break;
        }
        const calleeParams = entryOf(callee)?.parameters ?? [];
        for (const [name, source] of Object.entries(n.args)) {
          const p = calleeParams.find((x) => x.name === name);
          if (!p) {
            report(n.id, 'unknown_argument', `task '${n.task}' has no parameter '${name}' (it has ${calleeParams.map((x) => x.name).join(', ') || 'none'})`, ['args', name]);
            continue;
          }
          if (source.startsWith('$')) {
            if (p.type !== 'location') report(n.id, 'type_mismatch', `argument '${name}': an open location variable can only be passed to a location parameter, '${name}' is a ${p.type}`, ['args', name]);
            continue;
          }
          checkExpr(n, source, ['args', name], parameterExprType(p.type));
        }
        for (const p of calleeParams) {
          if (!p.optional && !(p.name in n.args)) report(n.id, 'missing_argument', `task '${n.task}' needs argument '${p.name}'`, ['args']);
        }
        break;
      }
      case 'selector':
      case 'parallel':
        if (n.branches.length < 2) report(n.id, 'single_branch', `a ${n.type} with one branch is just a sequence`, ['branches'], 'warning');
        break;
      case 'end':
      case 'turnover':
        break;
    }
  }
  return issues;
}

function fieldOfTransition(n: TaskNode, label: string): (string | number)[] {
  if (n.type === 'robot') return label === 'success' ? ['next'] : ['on', label];
  if (n.type === 'if') return [label];
  if (n.type === 'selector' || n.type === 'parallel') {
    const m = /^branch (\d+)$/.exec(label);
    return m ? ['branches', Number(m[1]) - 1] : ['next'];
  }
  if (n.type === 'call' && label === 'error') return ['on_error'];
  if (n.type === 'computation' && label === 'not_found') return ['not_found'];
  return ['next'];
}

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
  const ok = new Set<NodeId>(task.nodes.filter((n) => n.type === 'end' || n.type === 'exception').map((n) => n.id));
  for (let changed = true; changed; ) {
    changed = false;
    for (const n of task.nodes) {
      if (ok.has(n.id)) continue;
      const ts = transitionsOf(n);
      const can =
        n.type === 'selector' || n.type === 'parallel'
          ? ok.has(n.next) && n.branches.some((b) => ok.has(b) || branchReaches(b, n.next, byId))
          : ts.some((t) => ok.has(t.target));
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
 * without calling back into the cycle, or the unfolding never terminates.
 */
function checkRecursion(library: TaskLibrary): CoreIssue[] {
  const issues: CoreIssue[] = [];
  const calls = new Map<string, Set<string>>();
  for (const t of library.tasks()) calls.set(t.id, new Set(t.nodes.filter((n) => n.type === 'call').map((n) => (n as { task: string }).task).filter((x) => library.get(x))));
  const reported = new Set<string>();
  for (const start of library.ids()) {
    const cycle = findCycleThrough(start, calls);
    if (!cycle) continue;
    const key = [...cycle].sort().join(',');
    if (reported.has(key)) continue;
    reported.add(key);
    const members = new Set(cycle);
    const hasExit = cycle.some((id) => canFinishAvoiding(library.get(id)!, members));
    if (!hasExit) {
      const loaded = library.getLoaded(start)!;
      issues.push({
        code: 'recursion_without_exit',
        file: loaded.file,
        line: 1,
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
    if (n.type === 'end') return true;
    if (n.type === 'call' && cycle.has(n.task)) continue;
    for (const t of transitionsOf(n)) stack.push(t.target);
  }
  return false;
}
