// roboRIO -> DS TCP 1740 frames (frcture 1.2.2, WIRE-NOTES "roboRIO -> DS, TCP 1740").
// Stdout and error frames share one sequence counter; timestamps can be negative.
import type { ErrorFrame, RioToDsFrame } from '../types.js';
import type { ByteReader } from '../wire/byte-reader.js';
import type { ByteWriter } from '../wire/byte-writer.js';
import { decodeFrame, encodeFrame } from '../wire/frames.js';
import { defineTags } from '../wire/tags.js';
import { disableFaultsPayload, railFaultsPayload, usageReportPayload } from './shared-frames.js';

export const channel = 'rio-to-ds-tcp';

/** Error flags: bit 0 error (else warning), bit 1 LabVIEW code. */
const ERROR_FLAG = 0x01;
const LV_CODE_FLAG = 0x02;

// 0x0b: f32 timestamp, u16 sequence, u16 occurrences (frcture: "unknown"), i32 code, u8 flags,
// then details, location, call stack as u16-length strings (WIRE-NOTES).
function decodeError(r: ByteReader): Omit<ErrorFrame, 'type'> {
  const timestamp = r.f32();
  const sequence = r.u16();
  const occurrences = r.u16();
  const code = r.i32();
  const flags = r.u8();
  const frame: Omit<ErrorFrame, 'type'> = {
    timestamp,
    sequence,
    occurrences,
    code,
    isError: (flags & ERROR_FLAG) !== 0,
    isLVCode: (flags & LV_CODE_FLAG) !== 0,
    details: r.text16(),
    location: r.text16(),
    callStack: r.text16(),
  };
  if ((flags & ~(ERROR_FLAG | LV_CODE_FLAG)) !== 0)
    frame.reservedBits = flags & ~(ERROR_FLAG | LV_CODE_FLAG);
  return frame;
}
function encodeError(w: ByteWriter, t: ErrorFrame): void {
  w.f32(t.timestamp, 'timestamp');
  w.u16(t.sequence, 'sequence');
  w.u16(t.occurrences, 'occurrences');
  w.i32(t.code, 'code');
  w.u8(
    (t.reservedBits ?? 0) | (t.isError ? ERROR_FLAG : 0) | (t.isLVCode ? LV_CODE_FLAG : 0),
    'flags',
  );
  w.text16(t.details, 'details');
  w.text16(t.location, 'location');
  w.text16(t.callStack, 'callStack');
}

/** Ids: frcture 1.2.2 "Tags"; 0x0d (`00 00 04 04 04`, meaning unknown) is kept as `tag0d`. */
export const rioToDsFrames = defineTags<Exclude<RioToDsFrame, { type: 'keepalive' }>>({
  0: {
    type: 'message',
    decode: (r) => ({ message: r.textRest() }),
    encode: (w, t) => {
      w.text(t.message, 'message');
    },
  },
  1: { type: 'usageReport', ...usageReportPayload },
  13: {
    type: 'tag0d',
    decode: (r) => ({ data: r.hex(r.remaining) }),
    encode: (w, t) => w.hex(t.data, 'data'),
  },
  4: { type: 'disableFaults', ...disableFaultsPayload },
  5: { type: 'railFaults', ...railFaultsPayload },
  // 0x0a: device type u8, 2 reserved bytes, id u8, name and version u8-length strings (WIRE-NOTES).
  10: {
    type: 'versionInfo',
    decode: (r) => {
      const deviceType = r.u8();
      r.reserved(2);
      return { deviceType, id: r.u8(), name: r.text8(), version: r.text8() };
    },
    encode: (w, t) => {
      w.u8(t.deviceType, 'deviceType');
      w.reserved(t.reserved, 2);
      w.u8(t.id, 'id');
      w.text8(t.name, 'name');
      w.text8(t.version, 'version');
    },
  },
  11: { type: 'error', decode: decodeError, encode: encodeError },
  12: {
    type: 'stdout',
    decode: (r) => ({ timestamp: r.f32(), sequence: r.u16(), message: r.textRest() }),
    encode: (w, t) => {
      w.f32(t.timestamp, 'timestamp');
      w.u16(t.sequence, 'sequence');
      w.text(t.message, 'message');
    },
  },
});

export function decodeRioToDsFrame(frame: Uint8Array): RioToDsFrame {
  return decodeFrame(frame, rioToDsFrames, channel);
}
export function encodeRioToDsFrame(frame: RioToDsFrame): Uint8Array {
  return encodeFrame(rioToDsFrames, frame);
}
