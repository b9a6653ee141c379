// DS -> FMS status, UDP 1160 (frcture 1.3.1, WIRE-NOTES "FMS <-> DS").
import type { DsToFms, DsToFmsTag } from '../types.js';
import { ByteReader } from '../wire/byte-reader.js';
import { withWriter } from '../wire/byte-writer.js';
import { decodeUdpTags, defineTags, encodeUdpTags } from '../wire/tags.js';
import { decodeVolts, defineModeFlags, encodeVolts } from './fields.js';

export const channel = 'ds-to-fms';

/** Status: 0x80 e-stop, 0x20 robot comms, 0x10 radio ping, 0x08 RIO ping, 0x04 enabled, mode. */
const status = defineModeFlags({
  estop: 0x80,
  robotComms: 0x20,
  radioPing: 0x10,
  rioPing: 0x08,
  enabled: 0x04,
});

/** Ids: frcture 1.3.1 "Tags". */
export const dsToFmsTags = defineTags<DsToFmsTag>({
  0: {
    type: 'fieldRadioMetrics',
    decode: (r) => ({ signalStrength: r.u8(), bandwidthUtilization: r.u16() }),
    encode: (w, t) => {
      w.u8(t.signalStrength, 'signalStrength');
      w.u16(t.bandwidthUtilization, 'bandwidthUtilization');
    },
  },
  // Comms 0x01 is size 6: lost u16, sent u16, average trip u8 (WIRE-NOTES).
  1: {
    type: 'commsMetrics',
    decode: (r) => ({ lostPackets: r.u16(), sentPackets: r.u16(), averageTripTime: r.u8() }),
    encode: (w, t) => {
      w.u16(t.lostPackets, 'lostPackets');
      w.u16(t.sentPackets, 'sentPackets');
      w.u8(t.averageTripTime, 'averageTripTime');
    },
  },
  2: {
    type: 'laptopMetrics',
    decode: (r) => ({ batteryPercent: r.u8(), cpuPercent: r.u8() }),
    encode: (w, t) => {
      w.u8(t.batteryPercent, 'batteryPercent');
      w.u8(t.cpuPercent, 'cpuPercent');
    },
  },
  3: {
    type: 'robotRadioMetrics',
    decode: (r) => ({ signalStrength: r.u8(), bandwidthUtilization: r.u16() }),
    encode: (w, t) => {
      w.u8(t.signalStrength, 'signalStrength');
      w.u16(t.bandwidthUtilization, 'bandwidthUtilization');
    },
  },
  // PD info: empty so far (frcture 1.3.1); any payload is kept as `extra`.
  4: { type: 'pdInfo', decode: () => ({}), encode: () => {} },
});

export function decodeDsToFms(bytes: Uint8Array): DsToFms {
  const r = new ByteReader(bytes, channel);
  return {
    sequence: r.u16(),
    commVersion: r.u8(),
    status: status.decode(r),
    teamNumber: r.u16(),
    battery: decodeVolts(r),
    tags: decodeUdpTags(r, dsToFmsTags),
  };
}

export function encodeDsToFms(packet: DsToFms): Uint8Array {
  return withWriter((w) => {
    w.u16(packet.sequence, 'sequence');
    w.u8(packet.commVersion, 'commVersion');
    status.encode(w, packet.status, 'status');
    w.u16(packet.teamNumber, 'teamNumber');
    encodeVolts(w, packet.battery, 'battery');
    encodeUdpTags(w, dsToFmsTags, packet.tags);
  });
}
