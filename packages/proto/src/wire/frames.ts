// One TCP frame `[length u16][id u8][payload]`; length 0 is a keepalive (WIRE-NOTES "Framing").
import type { KeepaliveFrame, UnknownTag } from '../types.js';
import { ByteReader } from './byte-reader.js';
import type { ByteWriter } from './byte-writer.js';
import { withWriter } from './byte-writer.js';
import { decodeTagBody, encodeTagBody, type TagTable, tagId } from './tags.js';

/** Decodes exactly one whole frame (its length prefix included). */
export function decodeFrame<T extends { type: string }>(
  bytes: Uint8Array,
  table: TagTable<T>,
  channel: string,
): T | UnknownTag | KeepaliveFrame {
  const r = new ByteReader(bytes, channel);
  const length = r.u16();
  if (length !== r.remaining) r.fail(`frame length ${length}, ${r.remaining} bytes follow`, 0);
  if (length === 0) return { type: 'keepalive' };
  const id = r.u8();
  return decodeTagBody(r, table, id, r.end);
}

export function writeFrame<T extends { type: string }>(
  w: ByteWriter,
  table: TagTable<T>,
  frame: T | UnknownTag | KeepaliveFrame,
): void {
  const at = w.length;
  w.u16(0);
  if (frame.type === 'keepalive') return;
  w.u8(tagId(table, frame as T | UnknownTag));
  encodeTagBody(w, table, frame as T | UnknownTag);
  w.patchU16(at, w.length - at - 2, `${frame.type} frame length`);
}

export function encodeFrame<T extends { type: string }>(
  table: TagTable<T>,
  frame: T | UnknownTag | KeepaliveFrame,
): Uint8Array {
  return withWriter((w) => writeFrame(w, table, frame));
}
