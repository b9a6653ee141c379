// DS -> FMS TCP 1750 frames (frcture 1.3.2, WIRE-NOTES "FMS <-> DS": the team number goes first).
import type { DsHelloFrame, DsToFmsFrame, ErrorAndEventMessage, LogDataFrame } from '../types.js';
import type { ByteReader } from '../wire/byte-reader.js';
import { decodeFrame, encodeFrame } from '../wire/frames.js';
import { defineTags } from '../wire/tags.js';
import { decodeVolts, encodeVolts } from './fields.js';
import { usageReportPayload, versionFrameSpecs } from './shared-frames.js';

export const channel = 'ds-to-fms-tcp';

// 0x17: u32 count, then per message i64 LabVIEW seconds, u64 fraction, u32 length + text
// (frcture's "unknown 8 bytes" after the seconds is the fraction, as in .dsevents records).
function decodeErrorAndEvents(r: ByteReader): { messages: ErrorAndEventMessage[] } {
  const count = r.u32();
  const messages: ErrorAndEventMessage[] = [];
  for (let i = 0; i < count; i++) {
    r.need(20); // each message takes at least 20 bytes, so `count` cannot drive allocation
    const seconds = r.i64();
    const fraction = r.u64().toString();
    messages.push({ time: { seconds, fraction }, message: r.text(r.u32()) });
  }
  return { messages };
}

/** 0x16: trip, lost, battery, status, then CAN, signal, bandwidth; an FMS peer's short form
 * (5 bytes) ends at the status byte. */
function decodeLogData(r: ByteReader): Omit<LogDataFrame, 'type'> {
  const head = {
    tripTime: r.u8(),
    lostPackets: r.u8(),
    battery: decodeVolts(r),
    robotStatus: r.u8(),
  };
  if (r.remaining === 0) return head;
  return { ...head, can: r.u8(), signalDb: r.u8(), bandwidth: r.u16() / 256 };
}

/** 0x1e: u16 UDP port, u8 flags, u8 length + the team number in ASCII (canonical: no leading 0). */
function decodeDsHello(r: ByteReader): Omit<DsHelloFrame, 'type'> {
  const udpPort = r.u16();
  const flags = r.u8();
  const text = r.text8();
  if (!/^[1-9]\d{0,4}$/.test(text))
    r.fail(`team number '${text}' is not a number in canonical form`);
  return { udpPort, flags, teamNumber: Number(text) };
}

/**
 * Ids: frcture 1.3.2 "Tags"; 0x1d is Cheesy Arena's DS keepalive (WIRE-NOTES); 0x1e the newer
 * handshake's hello (e.g. `00 08 1e 04 7e 00 03 32 35 34`: port 1150, flags 0, team 254).
 */
export const dsToFmsFrames = defineTags<Exclude<DsToFmsFrame, { type: 'keepalive' }>>({
  ...versionFrameSpecs,
  21: { type: 'usageReport', ...usageReportPayload },
  30: {
    type: 'dsHello',
    decode: decodeDsHello,
    encode: (w, t) => {
      w.u16(t.udpPort, 'udpPort');
      w.u8(t.flags, 'flags');
      w.text8(String(t.teamNumber), 'teamNumber');
    },
  },
  22: {
    type: 'logData',
    decode: decodeLogData,
    encode: (w, t) => {
      w.u8(t.tripTime, 'tripTime');
      w.u8(t.lostPackets, 'lostPackets');
      encodeVolts(w, t.battery, 'battery');
      w.u8(t.robotStatus, 'robotStatus');
      if (t.can === undefined && t.signalDb === undefined && t.bandwidth === undefined) return;
      w.u8(t.can ?? 0, 'can');
      w.u8(t.signalDb ?? 0, 'signalDb');
      w.u16((t.bandwidth ?? 0) * 256, 'bandwidth');
    },
  },
  23: {
    type: 'errorAndEventData',
    decode: decodeErrorAndEvents,
    encode: (w, t) => {
      w.u32(t.messages.length, 'messages.length');
      for (const m of t.messages) {
        w.i64(m.time.seconds, 'time.seconds');
        w.u64(BigInt(m.time.fraction), 'time.fraction');
        const at = w.length;
        w.u32(0);
        w.patchU32(at, w.text(m.message, 'message'), 'message length');
      }
    },
  },
  24: {
    type: 'teamNumber',
    decode: (r) => ({ teamNumber: r.u16() }),
    encode: (w, t) => w.u16(t.teamNumber, 'teamNumber'),
  },
  27: {
    type: 'challengeResponse',
    decode: (r) => ({ response: r.textRest() }),
    encode: (w, t) => {
      w.text(t.response, 'response');
    },
  },
  28: { type: 'dsPing', decode: () => ({}), encode: () => {} },
  29: { type: 'dsKeepalive', decode: () => ({}), encode: () => {} },
});

export function decodeDsToFmsFrame(frame: Uint8Array): DsToFmsFrame {
  return decodeFrame(frame, dsToFmsFrames, channel);
}
export function encodeDsToFmsFrame(frame: DsToFmsFrame): Uint8Array {
  return encodeFrame(dsToFmsFrames, frame);
}
