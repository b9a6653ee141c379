// A bounded list of what is wrong in a file: the first ones kept in full, the rest only counted,
// so a file of a million bad records costs one counter, not a million strings.
import type { LogProblem } from './dslog.js';

/** Problems kept in full by default; past this they are only counted. */
export const MAX_PROBLEMS_KEPT = 100;

export class ProblemList {
  readonly kept: LogProblem[] = [];
  /** Every problem, the kept ones and those past them. */
  count = 0;

  constructor(readonly max = MAX_PROBLEMS_KEPT) {}

  add(offset: number, reason: string): void {
    if (this.count++ < this.max) this.kept.push({ offset, reason });
  }

  /** Problems not kept. */
  get more(): number {
    return this.count - this.kept.length;
  }
}
