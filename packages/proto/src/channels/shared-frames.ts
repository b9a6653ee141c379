// Frame payloads that appear on more than one TCP channel, written once.
import type {
  DisableFaultsFrame,
  MatchInfoFrame,
  MatchType,
  RailFaultsFrame,
  UsageReportFrame,
  VersionFrame,
  VersionFrameType,
} from '../types.js';
import { formatUsageReport, parseUsageReport } from '../usage-report.js';
import type { ByteReader } from '../wire/byte-reader.js';
import type { ByteWriter } from '../wire/byte-writer.js';
import type { TagSpec } from '../wire/tags.js';
import { decodeEnum, encodeEnum } from './fields.js';

/** Match type byte (frcture 1.1.2 "Match Info"). */
export const matchTypes: readonly MatchType[] = [
  'none',
  'practice',
  'qualification',
  'elimination',
];

// Match info: nameLen u8, name, matchType u8, then (long form) matchNumber u16, replay u8
// (WIRE-NOTES "DS -> roboRIO, TCP 1740"; frcture's DS->RIO table omits the last two).
export const matchInfoPayload = {
  decode(r: ByteReader): Omit<MatchInfoFrame, 'type'> {
    const competition = r.text8();
    const matchType = decodeEnum(r, matchTypes, 'match type');
    if (r.remaining === 0) return { competition, matchType };
    return { competition, matchType, matchNumber: r.u16(), replay: r.u8() };
  },
  encode(w: ByteWriter, t: Omit<MatchInfoFrame, 'type'>): void {
    w.text8(t.competition, 'competition');
    encodeEnum(w, matchTypes, t.matchType, 'matchType');
    if (t.matchNumber === undefined && t.replay === undefined) return;
    w.u16(t.matchNumber ?? 0, 'matchNumber');
    w.u8(t.replay ?? 0, 'replay');
  },
};

/** Disable counts: u16 comms, u16 12 V (frcture 1.2.2 0x04, 1.5.3 0x04). */
export const disableFaultsPayload = {
  decode: (r: ByteReader): Omit<DisableFaultsFrame, 'type'> => ({
    comms: r.u16(),
    twelveVolt: r.u16(),
  }),
  encode(w: ByteWriter, t: Omit<DisableFaultsFrame, 'type'>): void {
    w.u16(t.comms, 'comms');
    w.u16(t.twelveVolt, 'twelveVolt');
  },
};

/** Rail faults: u16 6 V, 5 V, 3.3 V (frcture 1.2.2 0x05, 1.5.3 0x05). */
export const railFaultsPayload = {
  decode: (r: ByteReader): Omit<RailFaultsFrame, 'type'> => ({
    sixVolt: r.u16(),
    fiveVolt: r.u16(),
    threeThreeVolt: r.u16(),
  }),
  encode(w: ByteWriter, t: Omit<RailFaultsFrame, 'type'>): void {
    w.u16(t.sixVolt, 'sixVolt');
    w.u16(t.fiveVolt, 'fiveVolt');
    w.u16(t.threeThreeVolt, 'threeThreeVolt');
  },
};

/** Usage report: u16 team, one reserved byte, then the `V1...` entry string (frcture 1.2.2, 1.7). */
export const usageReportPayload = {
  decode(r: ByteReader): Omit<UsageReportFrame, 'type'> {
    const teamNumber = r.u16();
    r.reserved(1);
    const at = r.position;
    return { teamNumber, entries: parseUsageReport(r.textRest(), r.channel, at) };
  },
  encode(w: ByteWriter, t: Omit<UsageReportFrame, 'type'> & { reserved?: string }): void {
    w.u16(t.teamNumber, 'teamNumber');
    w.reserved(t.reserved, 1);
    w.text(formatUsageReport(t.entries), 'entries');
  },
};

/** FMS version tags 0x00-0x07: status and version, each a u8-length string (frcture 1.3.2). */
export const versionFrameTypes: readonly VersionFrameType[] = [
  'wpilibVersion',
  'rioVersion',
  'dsVersion',
  'pdpVersion',
  'pcmVersion',
  'canJagVersion',
  'canTalonVersion',
  'thirdPartyDeviceVersion',
];
const versionPayload = {
  decode: (r: ByteReader) => ({ status: r.text8(), version: r.text8() }),
  encode: (w: ByteWriter, t: VersionFrame) => {
    w.text8(t.status, 'status');
    w.text8(t.version, 'version');
  },
};
/** Table entries 0x00-0x07, one per device, for both FMS TCP directions. */
export const versionFrameSpecs: Record<number, TagSpec<VersionFrame>> = Object.fromEntries(
  versionFrameTypes.map((type, id) => [id, { type, ...versionPayload }]),
);
