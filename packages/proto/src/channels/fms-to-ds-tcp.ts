// FMS -> DS TCP 1750 frames (frcture 1.4.2, WIRE-NOTES "FMS <-> DS").
import type { FmsToDsFrame, StationStatus } from '../types.js';
import { decodeFrame, encodeFrame } from '../wire/frames.js';
import { defineTags } from '../wire/tags.js';
import { decodeAlliance, decodeEnum, encodeAlliance, encodeEnum } from './fields.js';
import { versionFrameSpecs } from './shared-frames.js';

export const channel = 'fms-to-ds-tcp';

/** Station status byte: 0 good, 1 bad (wrong station), 2 waiting (frcture 1.4.2). */
export const stationStatuses: readonly StationStatus[] = ['good', 'bad', 'waiting'];

/** Ids: frcture 1.4.2 "Tags"; 0x1f is the newer FMS handshake's station assignment (issue 14). */
export const fmsToDsFrames = defineTags<Exclude<FmsToDsFrame, { type: 'keepalive' }>>({
  ...versionFrameSpecs,
  20: {
    type: 'eventCode',
    decode: (r) => ({ eventCode: r.text8() }),
    encode: (w, t) => w.text8(t.eventCode, 'eventCode'),
  },
  25: {
    type: 'stationInfo',
    decode: (r) => ({
      alliance: decodeAlliance(r),
      stationStatus: decodeEnum(r, stationStatuses, 'station status'),
    }),
    encode: (w, t) => {
      encodeAlliance(w, t.alliance);
      encodeEnum(w, stationStatuses, t.stationStatus, 'stationStatus');
    },
  },
  26: {
    type: 'challengeQuestion',
    decode: (r) => ({ question: r.text8(), randomValue: r.u16() }),
    encode: (w, t) => {
      w.text8(t.question, 'question');
      w.u16(t.randomValue, 'randomValue');
    },
  },
  28: {
    type: 'gameData',
    decode: (r) => ({ gameData: r.text8() }),
    encode: (w, t) => w.text8(t.gameData, 'gameData'),
  },
  // 0x1f: station, status (as 0x19), a byte seen as 1, the team (u16) the FMS placed there:
  // `00 06 1f 04 00 01 05 df` is blue2, good, team 1503.
  31: {
    type: 'stationAssignment',
    decode: (r) => ({
      alliance: decodeAlliance(r),
      stationStatus: decodeEnum(r, stationStatuses, 'station status'),
      flags: r.u8(),
      teamNumber: r.u16(),
    }),
    encode: (w, t) => {
      encodeAlliance(w, t.alliance);
      encodeEnum(w, stationStatuses, t.stationStatus, 'stationStatus');
      w.u8(t.flags, 'flags');
      w.u16(t.teamNumber, 'teamNumber');
    },
  },
});

export function decodeFmsToDsFrame(frame: Uint8Array): FmsToDsFrame {
  return decodeFrame(frame, fmsToDsFrames, channel);
}
export function encodeFmsToDsFrame(frame: FmsToDsFrame): Uint8Array {
  return encodeFrame(fmsToDsFrames, frame);
}
