// A replay as an HTTP answer: the same JSON as ever ({ start, problems, events }), written in
// pieces of 2,000 events with a turn of the event loop between them and the socket's
// backpressure respected, so a 2-hour log never holds its whole answer in memory and never
// stalls /api/health. At most MAX_ACTIVE replays are sent at once; more get 503.
import { Readable } from 'node:stream';
import type { HubEvent } from '../wire/schema.js';

const PIECE_EVENTS = 2000;
export const MAX_ACTIVE_REPLAYS = 2;
let active = 0;

/** Takes a slot, or null when MAX_ACTIVE_REPLAYS answers are being sent. */
export function replaySlot(): { release: () => void } | null {
  if (active >= MAX_ACTIVE_REPLAYS) return null;
  active++;
  let released = false;
  return {
    release: () => {
      if (!released) active--;
      released = true;
    },
  };
}

/** The answer: what the reader says of the log (start, problems, ...), then its events. */
export function replayStream(
  head: { start: string; problems: unknown[] } & Record<string, unknown>,
  events: Iterable<HubEvent>,
  release: () => void,
): Readable {
  async function* pieces() {
    try {
      yield `${JSON.stringify(head).slice(0, -1)},"events":[`;
      let piece: string[] = [];
      let first = true;
      for (const event of events) {
        piece.push(JSON.stringify(event));
        if (piece.length === PIECE_EVENTS) {
          yield (first ? '' : ',') + piece.join(',');
          first = false;
          piece = [];
          await new Promise((r) => setImmediate(r));
        }
      }
      if (piece.length > 0) yield (first ? '' : ',') + piece.join(',');
      yield ']}';
    } finally {
      release();
    }
  }
  const stream = Readable.from(pieces(), { objectMode: false });
  stream.once('close', release);
  return stream;
}
