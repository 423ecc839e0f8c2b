/**
 * The safe expression language of computation nodes, if nodes and message templates. Model text
 * is parsed into data and interpreted; it is never executed and never indexes host objects.
 */
export { ISSUE_CODES, issueMessage } from './messages.ts';
export type { ExprIssue, IssueCode, IssueParams } from './messages.ts';

export { MAX_EXPRESSION_LENGTH, isKeyword, tokenize } from './lexer.ts';
export type { Keyword, LexOptions, LexResult, Punct, Token } from './lexer.ts';

export { MAX_EXPRESSION_DEPTH, parse, printExpression, printString } from './parser.ts';
export type {
  BinaryExpr,
  BinaryOperator,
  CallExpr,
  Expr,
  IsExpr,
  ListExpr,
  LiteralExpr,
  MemberExpr,
  ParseOptions,
  ParseResult,
  Span,
  UnaryExpr,
  UnaryOperator,
  VariableExpr,
} from './parser.ts';

export {
  createMapEnv,
  evaluate,
  evaluateCondition,
  evaluateSource,
  exprFailure,
  instanceRef,
  isRef,
  isValue,
  locationRef,
  typeOfValue,
  valueEquals,
} from './evaluate.ts';
export type {
  EvalResult,
  EvaluateOptions,
  ExprEnv,
  ExprFailure,
  ExprFunction,
  InstanceRef,
  LocationRef,
  MapEnvData,
  Value,
  ValueType,
} from './evaluate.ts';

export { childrenOf, freeVariables, inferType, referencedConcepts, referencedFunctions } from './check.ts';
export type { ExprType, InferOptions, InferResult, VariableTypes } from './check.ts';

export { formatValue, parseTemplate, printTemplate, renderTemplate } from './template.ts';
export type {
  ExpressionSegment,
  RenderResult,
  Template,
  TemplateParseResult,
  TemplateSegment,
  TextSegment,
  ValueFormatter,
} from './template.ts';
