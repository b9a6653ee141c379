// The .dslog decoder as it was before the compact columns (commit ec3d30c), frozen here only so
// bench/dslog can print before and after in one run. Not used by anything else.
import {
  CTRE_BLOCK_BYTES,
  DSLOG,
  DSLOG_VERSIONS,
  type DslogColumns,
  type DslogStatusFlag,
  dslogStatusBits,
  PdType,
  REV_BLOCK_BYTES,
  scanDslogEntries,
} from '../../packages/proto/src/logs/dslog.js';
import { readLogHeader } from '../../packages/proto/src/logs/log-header.js';
import {
  CTRE_CURRENT_BYTES,
  REV_CHANNELS,
  readCtreCurrents,
  readRevCurrents,
} from '../../packages/proto/src/wire/pdp-packing.js';

const FIXED_BYTES = 10;
const ENTRY_SECONDS = 0.02;
const HEADER_BYTES = 20;
const statusFlags = Object.keys(dslogStatusBits) as DslogStatusFlag[];

function allocate(count: number, firstIndex: number): DslogColumns {
  const f32 = () => new Float32Array(count);
  const flags = {} as Record<DslogStatusFlag, Uint8Array>;
  for (const k of statusFlags) flags[k] = new Uint8Array(count);
  const time = new Float64Array(count);
  for (let i = 0; i < count; i++) time[i] = (firstIndex + i) * ENTRY_SECONDS;
  return {
    count,
    firstIndex,
    time,
    tripMs: f32(),
    lostRaw: new Int8Array(count),
    lostPercent: f32(),
    battery: f32(),
    cpuPercent: f32(),
    canPercent: f32(),
    wifiDb: f32(),
    bandwidthMbps: f32(),
    status: new Uint8Array(count),
    flags,
    pdType: new Uint8Array(count),
    pdCanId: new Uint8Array(count),
    currents: Array.from({ length: REV_CHANNELS }, () => new Float32Array(count).fill(Number.NaN)),
    pdVoltage: f32().fill(Number.NaN),
    pdTemperature: f32().fill(Number.NaN),
    pdResistance: new Uint8Array(count),
    pdFlags: new Uint32Array(count),
    unknownBlocks: new Map(),
  };
}

const scratch = new Float64Array(REV_CHANNELS);

/** Decodes `count` entries starting at `at` (already scanned) into fresh columns. */
function decodeDslogEntries(
  bytes: Uint8Array,
  at: number,
  count: number,
  version: number,
  firstIndex: number,
): DslogColumns {
  const c = allocate(count, firstIndex);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const {
    tripMs,
    lostRaw,
    lostPercent,
    battery,
    cpuPercent,
    canPercent,
    wifiDb,
    bandwidthMbps,
    status,
    pdType,
    pdCanId,
    currents,
  } = c;
  const {
    brownout,
    watchdog,
    dsTeleop,
    dsAuto,
    dsDisabled,
    robotTeleop,
    robotAuto,
    robotDisabled,
  } = c.flags;
  for (let i = 0; i < count; i++) {
    tripMs[i] = bytes[at] * 0.5;
    const lost = (bytes[at + 1] << 24) >> 24;
    lostRaw[i] = lost;
    lostPercent[i] = lost < 0 ? 0 : lost > 25 ? 100 : lost * 4;
    const volts = view.getUint16(at + 2);
    battery[i] = volts === 0xffff ? Number.NaN : volts / 256;
    cpuPercent[i] = bytes[at + 4] * 0.5;
    const s = bytes[at + 5];
    status[i] = s;
    // Active-low: a 0 bit is true (WIRE-NOTES). Spelled out: this loop is the hot path.
    const n = ~s;
    brownout[i] = (n >> 7) & 1;
    watchdog[i] = (n >> 6) & 1;
    dsTeleop[i] = (n >> 5) & 1;
    dsAuto[i] = (n >> 4) & 1;
    dsDisabled[i] = (n >> 3) & 1;
    robotTeleop[i] = (n >> 2) & 1;
    robotAuto[i] = (n >> 1) & 1;
    robotDisabled[i] = n & 1;
    canPercent[i] = bytes[at + 6] * 0.5;
    wifiDb[i] = bytes[at + 7] * 0.5;
    bandwidthMbps[i] = view.getUint16(at + 8) / 256;
    let block = at + FIXED_BYTES;
    let length = CTRE_BLOCK_BYTES;
    if (version !== 3) {
      length = view.getInt32(block);
      block += 4;
    }
    if (length === CTRE_BLOCK_BYTES) {
      pdType[i] = PdType.ctre;
      pdCanId[i] = bytes[block];
      c.pdFlags[i] = readCtreCurrents(bytes, block + 1, scratch);
      for (let ch = 0; ch < 16; ch++) currents[ch][i] = scratch[ch];
      const tail = block + 1 + CTRE_CURRENT_BYTES;
      c.pdResistance[i] = bytes[tail];
      c.pdVoltage[i] = 0.05 * bytes[tail + 1] + 4;
      c.pdTemperature[i] = 1.0325 * bytes[tail + 2] - 67.856;
    } else if (length === REV_BLOCK_BYTES) {
      pdType[i] = PdType.rev;
      pdCanId[i] = bytes[block];
      c.pdFlags[i] = readRevCurrents(bytes, block + 1, scratch) | (bytes[block + 32] << 16);
      for (let ch = 0; ch < REV_CHANNELS; ch++) currents[ch][i] = scratch[ch];
    } else if (length !== 0) {
      pdType[i] = PdType.unknown;
      c.unknownBlocks.set(firstIndex + i, bytes.slice(block, block + length));
    }
    at = block + length;
  }
  return c;
}

/** readDslog as it was: every column allocated and filled eagerly. */
export function readDslogBefore(bytes: Uint8Array): DslogColumns {
  const header = readLogHeader(bytes, DSLOG, DSLOG_VERSIONS);
  const scan = scanDslogEntries(bytes, HEADER_BYTES, header.version);
  return decodeDslogEntries(bytes, HEADER_BYTES, scan.count, header.version, 0);
}
