/**
 * Why an argument was refused, in a form the dialogue can speak: which parameter, what it
 * expected, what it got (thesis §6.2.1: the message is used to ask the worker again).
 */
export interface ArgumentIssue {
  readonly code:
    | 'unknown_task'
    | 'not_callable'
    | 'missing_argument'
    | 'unknown_argument'
    | 'wrong_type'
    | 'unknown_instance'
    | 'constraint_violated'
    | 'not_allowed_value';
  readonly message: string;
  readonly parameter?: string;
  /** The parameter's enquiry name ("finished watch"). */
  readonly label?: string;
  readonly expected?: string;
  readonly given?: string;
}
