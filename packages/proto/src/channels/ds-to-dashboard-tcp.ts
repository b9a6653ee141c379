// DS -> dashboard TCP 1741 frames (frcture 1.5.3).
import type { DsToDashboardFrame } from '../types.js';
import { decodeFrame, encodeFrame } from '../wire/frames.js';
import { defineTags } from '../wire/tags.js';
import { defineFlags } from './fields.js';
import { disableFaultsPayload, matchInfoPayload, railFaultsPayload } from './shared-frames.js';

export const channel = 'ds-to-dashboard-tcp';

/** DB mode: 0x04 docked, 0x01 simulated (frcture 1.5.3 "DB Mode"). */
const dbMode = defineFlags({ docked: 0x04, simulated: 0x01 });

/** Ids: frcture 1.5.3. */
export const dsToDashboardFrames = defineTags<Exclude<DsToDashboardFrame, { type: 'keepalive' }>>({
  0: {
    type: 'errorMessage',
    decode: (r) => ({ message: r.textRest() }),
    encode: (w, t) => {
      w.text(t.message, 'message');
    },
  },
  4: { type: 'disableCounts', ...disableFaultsPayload },
  5: { type: 'railFaults', ...railFaultsPayload },
  7: { type: 'matchInfo', ...matchInfoPayload },
  8: {
    type: 'robotIp',
    decode: (r) => ({ robotIp: `${r.u8()}.${r.u8()}.${r.u8()}.${r.u8()}` }),
    encode: (w, t) => {
      const octets = t.robotIp.split('.').map(Number);
      if (octets.length !== 4) throw new RangeError(`robotIp: '${t.robotIp}' is not a dotted quad`);
      for (const o of octets) w.u8(o, 'robotIp');
    },
  },
  9: {
    type: 'dbMode',
    decode: (r) => dbMode.decode(r),
    encode: (w, t) => dbMode.encode(w, t, 'dbMode'),
  },
});

export function decodeDsToDashboardFrame(frame: Uint8Array): DsToDashboardFrame {
  return decodeFrame(frame, dsToDashboardFrames, channel);
}
export function encodeDsToDashboardFrame(frame: DsToDashboardFrame): Uint8Array {
  return encodeFrame(dsToDashboardFrames, frame);
}
