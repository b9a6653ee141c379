// Following a log that is still being written: push bytes in any chunks, get the whole items that
// completed; a half-written last item waits for more bytes (WIRE-NOTES ".dslog / .dsevents").
import { DecodeError } from '../decode-error.js';
import type { LogProblem } from './dslog.js';
import { HEADER_BYTES, type LogHeader, readLogHeader } from './log-header.js';

export interface Taken<T> {
  items: T;
  /** Offset in the buffer after the last whole item. */
  end: number;
  problem?: LogProblem;
}

export abstract class LogFollower<T> {
  header: LogHeader | null = null;
  /** The damage that stopped following, with its file offset; push() throws it from then on. */
  problem: LogProblem | null = null;
  private buffer = new Uint8Array(0);
  /** File offset of buffer[0]. */
  private bufferOffset = 0;

  constructor(
    private readonly kind: string,
    private readonly versions: readonly number[],
  ) {}

  /** What push() returns before the header is complete. */
  protected abstract none(): T;
  /** Whole items from bytes[at..]; `base` is the file offset of bytes[0], for problems. */
  protected abstract take(bytes: Uint8Array, at: number, header: LogHeader, base: number): Taken<T>;

  /** Adds bytes; returns the items they completed. */
  push(chunk: Uint8Array): T {
    if (this.problem) throw new DecodeError(this.kind, this.problem.offset, this.problem.reason);
    const joined = new Uint8Array(this.buffer.length + chunk.length);
    joined.set(this.buffer);
    joined.set(chunk, this.buffer.length);
    this.buffer = joined;
    let at = 0;
    if (this.header === null) {
      if (this.buffer.length < HEADER_BYTES) return this.none();
      this.header = readLogHeader(this.buffer, this.kind, this.versions);
      at = HEADER_BYTES;
    }
    const taken = this.take(this.buffer, at, this.header, this.bufferOffset);
    if (taken.problem) this.problem = taken.problem;
    this.bufferOffset += taken.end;
    this.buffer = this.buffer.slice(taken.end);
    return taken.items;
  }

  /** Bytes waiting for the rest of an item. */
  get pendingBytes(): number {
    return this.buffer.length;
  }
}
