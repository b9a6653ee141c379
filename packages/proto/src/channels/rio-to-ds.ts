// roboRIO -> DS reply, UDP 1150, one per DS packet (frcture 1.2.1, WIRE-NOTES "roboRIO -> DS").
import type { CpuUsage, PdpTag, RioToDs, RioToDsTag } from '../types.js';
import { ByteReader } from '../wire/byte-reader.js';
import { type ByteWriter, withWriter } from '../wire/byte-writer.js';
import {
  CTRE_CURRENT_BYTES,
  pdpTemperature,
  pdpVoltage,
  readCtreCurrents,
  writeCtreCurrents,
} from '../wire/pdp-packing.js';
import { decodeUdpTags, defineTags, encodeUdpTags } from '../wire/tags.js';
import { decodeVolts, defineFlags, defineModeFlags, encodeVolts } from './fields.js';

export const channel = 'rio-to-ds';

/** Status: 0x80 e-stop, 0x10 brownout, 0x08 code initializing, 0x04 enabled, 0x03 mode. */
const status = defineModeFlags({
  estop: 0x80,
  brownout: 0x10,
  codeInitializing: 0x08,
  enabled: 0x04,
});
/** Trace: 0x20 robot code, 0x10 is roboRIO, 0x08 test, 0x04 auto, 0x02 teleop, 0x01 disabled. */
const trace = defineFlags({
  robotCode: 0x20,
  isRoborio: 0x10,
  test: 0x08,
  autonomous: 0x04,
  teleop: 0x02,
  disabled: 0x01,
});

// CPU 0x05: count is a u8 (2 on a roboRIO), then 4 x f32 per CPU (WIRE-NOTES; frcture: a float).
function decodeCpus(r: ByteReader): { cpus: CpuUsage[] } {
  const count = r.u8();
  r.need(16 * count);
  const cpus: CpuUsage[] = new Array(count);
  for (let i = 0; i < count; i++) {
    cpus[i] = { timeCritical: r.f32(), aboveNormal: r.f32(), normal: r.f32(), low: r.f32() };
  }
  return { cpus };
}

// PDP 0x08: CAN id, 21 bytes of MSB-first 10-bit currents, resistance, voltage, temperature
// (WIRE-NOTES; frcture's struct is misleading).
function decodePdp(r: ByteReader): Omit<PdpTag, 'type'> {
  const canId = r.u8();
  r.need(CTRE_CURRENT_BYTES);
  const currents: number[] = new Array(16);
  const padding = readCtreCurrents(r.bytes, r.offset, currents);
  r.offset += CTRE_CURRENT_BYTES;
  const fields: Omit<PdpTag, 'type'> = {
    canId,
    currents,
    resistance: r.u8(),
    voltage: pdpVoltage.fromRaw(r.u8()),
    temperature: pdpTemperature.fromRaw(r.u8()),
  };
  if (padding !== 0) fields.padding = padding;
  return fields;
}
function encodePdp(w: ByteWriter, t: PdpTag): void {
  w.u8(t.canId, 'canId');
  const packed = new Uint8Array(CTRE_CURRENT_BYTES);
  writeCtreCurrents(packed, 0, t.currents, t.padding ?? 0);
  w.bytes(packed);
  w.u8(t.resistance, 'resistance');
  w.u8(pdpVoltage.toRaw(t.voltage), 'voltage');
  w.u8(pdpTemperature.toRaw(t.temperature), 'temperature');
}

/** roboRIO -> DS tags. Ids: frcture 1.2.1 "Tags"; 0x09 stays unknown (9 bytes, meaning unknown). */
export const rioToDsTags = defineTags<RioToDsTag>({
  1: {
    type: 'joystickOutput',
    // An idle slot is size 1: the id alone (frcture 1.2.1).
    decode: (r) =>
      r.remaining === 0
        ? { outputs: 0, leftRumble: 0, rightRumble: 0, idle: true }
        : { outputs: r.u32(), leftRumble: r.u16(), rightRumble: r.u16() },
    encode: (w, t) => {
      if (t.idle) return;
      w.u32(t.outputs, 'outputs');
      w.u16(t.leftRumble, 'leftRumble');
      w.u16(t.rightRumble, 'rightRumble');
    },
  },
  4: {
    type: 'disk',
    // 8 bytes: u32 always 0, u32 free (WIRE-NOTES; frcture 1.2.1 shows 4).
    decode: (r) => {
      r.reserved(4);
      return { freeBytes: r.u32() };
    },
    encode: (w, t) => {
      w.reserved(t.reserved, 4);
      w.u32(t.freeBytes, 'freeBytes');
    },
  },
  5: {
    type: 'cpu',
    decode: decodeCpus,
    encode: (w, t) => {
      w.u8(t.cpus.length, 'cpus.length');
      for (const c of t.cpus) {
        w.f32(c.timeCritical, 'timeCritical');
        w.f32(c.aboveNormal, 'aboveNormal');
        w.f32(c.normal, 'normal');
        w.f32(c.low, 'low');
      }
    },
  },
  6: {
    type: 'ram',
    decode: (r) => ({ block: r.u32(), freeBytes: r.u32() }),
    encode: (w, t) => {
      w.u32(t.block, 'block');
      w.u32(t.freeBytes, 'freeBytes');
    },
  },
  8: { type: 'pdp', decode: decodePdp, encode: encodePdp },
  14: {
    type: 'can',
    decode: (r) => ({
      utilization: r.f32(),
      busOff: r.u32(),
      txFull: r.u32(),
      rxErrors: r.u8(),
      txErrors: r.u8(),
    }),
    encode: (w, t) => {
      w.f32(t.utilization, 'utilization');
      w.u32(t.busOff, 'busOff');
      w.u32(t.txFull, 'txFull');
      w.u8(t.rxErrors, 'rxErrors');
      w.u8(t.txErrors, 'txErrors');
    },
  },
});

export function decodeRioToDs(bytes: Uint8Array): RioToDs {
  const r = new ByteReader(bytes, channel);
  return {
    sequence: r.u16(),
    commVersion: r.u8(),
    status: status.decode(r),
    trace: trace.decode(r),
    battery: decodeVolts(r),
    requestDate: r.bool(),
    tags: decodeUdpTags(r, rioToDsTags),
  };
}

export function encodeRioToDs(packet: RioToDs): Uint8Array {
  return withWriter((w) => {
    w.u16(packet.sequence, 'sequence');
    w.u8(packet.commVersion, 'commVersion');
    status.encode(w, packet.status, 'status');
    trace.encode(w, packet.trace, 'trace');
    encodeVolts(w, packet.battery, 'battery');
    w.bool(packet.requestDate, 'requestDate');
    encodeUdpTags(w, rioToDsTags, packet.tags);
  });
}
