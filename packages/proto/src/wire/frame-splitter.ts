// TCP byte stream -> whole frames, for any chunking (WIRE-NOTES "Framing": frames are packed
// several to a segment and split across segments). A small state machine: the 2-byte length is
// read first, then exactly that many bytes; the size limit is checked before anything is buffered,
// and a partial frame's buffer grows with the bytes that arrived (a 2-byte `ff ff` holds 256
// bytes, not 64 KiB), so many idle connections cost little.
import { DecodeError } from '../decode-error.js';

/** Largest frame a u16 length allows, prefix included. */
export const MAX_FRAME_BYTES = 0xffff + 2;
/** A partial frame's first buffer; it grows with what arrives. */
const INITIAL_BYTES = 256;

export class FrameSplitter {
  readonly channel: string;
  readonly maxFrameBytes: number;
  /** Stream bytes consumed so far (for error offsets). */
  private consumed = 0;
  /** The partial frame's bytes so far; its capacity grows toward `pendingTotal`. */
  private pending: Uint8Array | null = null;
  private pendingLength = 0;
  private pendingTotal = 0;
  private header = new Uint8Array(2);
  private headerLength = 0;
  private failed: DecodeError | null = null;

  constructor(channel: string, options: { maxFrameBytes?: number } = {}) {
    this.channel = channel;
    this.maxFrameBytes = options.maxFrameBytes ?? MAX_FRAME_BYTES;
  }

  /** Bytes held for an incomplete frame. */
  get buffered(): number {
    return this.headerLength + this.pendingLength;
  }

  /** Bytes of memory held for the partial frame (its buffer's capacity). */
  get heldBytes(): number {
    return this.header.length + (this.pending?.length ?? 0);
  }

  /**
   * Feeds a chunk; calls onFrame with each whole frame (length prefix included). A frame that
   * lies inside the chunk is a view into it, so copy it if you keep it past the call. A frame
   * over the limit throws a DecodeError and the splitter stays failed (the stream cannot resync).
   */
  push(chunk: Uint8Array, onFrame: (frame: Uint8Array) => void): void {
    if (this.failed) throw this.failed;
    let i = 0;
    while (i < chunk.length) {
      if (this.pending === null) {
        // Whole frame inside the chunk: hand out a view, no copy.
        if (this.headerLength === 0 && chunk.length - i >= 2) {
          const total = ((chunk[i] << 8) | chunk[i + 1]) + 2;
          this.check(total);
          if (chunk.length - i >= total) {
            this.consumed += total;
            onFrame(chunk.subarray(i, i + total));
            i += total;
            continue;
          }
          this.start(total);
          continue;
        }
        this.header[this.headerLength++] = chunk[i++];
        if (this.headerLength === 2) {
          const total = ((this.header[0] << 8) | this.header[1]) + 2;
          this.headerLength = 0;
          this.check(total);
          const pending = this.start(total);
          pending[0] = this.header[0];
          pending[1] = this.header[1];
          this.pendingLength = 2;
          if (total === 2) this.flush(onFrame);
        }
        continue;
      }
      const want = this.pendingTotal - this.pendingLength;
      const take = Math.min(want, chunk.length - i);
      this.reserve(this.pendingLength + take);
      (this.pending as Uint8Array).set(chunk.subarray(i, i + take), this.pendingLength);
      this.pendingLength += take;
      i += take;
      if (this.pendingLength === this.pendingTotal) this.flush(onFrame);
    }
  }

  /** Forgets any partial frame and a failure, for a new connection. */
  reset(): void {
    this.pending = null;
    this.pendingLength = 0;
    this.pendingTotal = 0;
    this.headerLength = 0;
    this.failed = null;
    this.consumed = 0;
  }

  private start(total: number): Uint8Array {
    this.pending = new Uint8Array(Math.min(total, INITIAL_BYTES));
    this.pendingLength = 0;
    this.pendingTotal = total;
    return this.pending;
  }

  /** Room for `bytes` in the partial frame: doubling, never past the frame's own length. */
  private reserve(bytes: number): void {
    const pending = this.pending as Uint8Array;
    if (bytes <= pending.length) return;
    const grown = new Uint8Array(Math.min(this.pendingTotal, Math.max(bytes, pending.length * 2)));
    grown.set(pending.subarray(0, this.pendingLength));
    this.pending = grown;
  }

  private flush(onFrame: (frame: Uint8Array) => void): void {
    const frame = this.pending as Uint8Array;
    this.pending = null;
    this.pendingLength = 0;
    this.pendingTotal = 0;
    this.consumed += frame.length;
    onFrame(frame);
  }

  private check(total: number): void {
    if (total > this.maxFrameBytes) {
      this.failed = new DecodeError(
        this.channel,
        this.consumed,
        `frame of ${total} bytes is over the ${this.maxFrameBytes}-byte limit`,
      );
      throw this.failed;
    }
  }
}
