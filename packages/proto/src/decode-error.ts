// The one error the codec throws for bad input (DESIGN "proto: the codec contract").

/** Bad bytes: which channel (or file kind), at which byte offset, and why. */
export class DecodeError extends Error {
  override readonly name = 'DecodeError' as const;
  readonly channel: string;
  readonly offset: number;
  readonly reason: string;

  constructor(channel: string, offset: number, reason: string) {
    super(`${channel} at byte ${offset}: ${reason}`);
    this.channel = channel;
    this.offset = offset;
    this.reason = reason;
  }
}

/** True for a DecodeError, even one thrown by another copy of this package. */
export function isDecodeError(error: unknown): error is DecodeError {
  return (
    error instanceof DecodeError ||
    (typeof error === 'object' &&
      error !== null &&
      (error as { name?: unknown }).name === 'DecodeError' &&
      typeof (error as { offset?: unknown }).offset === 'number' &&
      typeof (error as { channel?: unknown }).channel === 'string')
  );
}
