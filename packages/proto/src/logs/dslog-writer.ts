// .dslog writer, v4 (length-prefixed blocks) or v3 (a CTRE block in every entry); the exact
// inverse of dslog.ts, so write(read(file)) gives the file back byte for byte.
import type { LabviewTime } from '../types.js';
import { ByteWriter } from '../wire/byte-writer.js';
import {
  CTRE_CURRENT_BYTES,
  pdpTemperature,
  pdpVoltage,
  REV_CURRENT_BYTES,
  writeCtreCurrents,
  writeRevCurrents,
} from '../wire/pdp-packing.js';
import {
  CTRE_BLOCK_BYTES,
  type DslogColumns,
  type DslogStatusFlag,
  dslogStatusBits,
  PdType,
  REV_BLOCK_BYTES,
} from './dslog.js';
import { writeLogHeader } from './log-header.js';

export type DslogPd =
  | { type: 'none' }
  | {
      type: 'ctre';
      canId: number;
      currents: ArrayLike<number>;
      padding?: number;
      resistance: number;
      voltage: number;
      temperature: number;
    }
  | { type: 'rev'; canId: number; currents: ArrayLike<number>; flags?: number }
  | { type: 'unknown'; block: Uint8Array };

/** One entry as the recorder produces it. */
export interface DslogEntry {
  tripMs: number;
  /** Lost packets as the DS writes them (int8, x 4 = percent). */
  lostRaw: number;
  /** Volts; NaN = no data. */
  battery: number;
  cpuPercent: number;
  /** Raw status byte (active-low); build it with dslogStatusByte(). */
  status: number;
  canPercent: number;
  wifiDb: number;
  bandwidthMbps: number;
  pd: DslogPd;
}

/** The active-low status byte for a set of true flags. */
export function dslogStatusByte(flags: Partial<Record<DslogStatusFlag, boolean>>): number {
  let byte = 0xff;
  for (const [k, on] of Object.entries(flags) as [DslogStatusFlag, boolean][])
    if (on) byte &= ~dslogStatusBits[k];
  return byte;
}

function scaledU8(value: number, scale: number, field: string): number {
  const raw = Math.round(value * scale);
  if (!(raw >= 0 && raw <= 0xff))
    throw new RangeError(`${field}: ${value} does not fit the log's byte`);
  return raw;
}

/** Appends one entry (10 fixed bytes, then the block as the version lays it out). */
export function writeDslogEntry(w: ByteWriter, e: DslogEntry, version: 3 | 4): void {
  w.u8(scaledU8(e.tripMs, 2, 'tripMs'), 'tripMs');
  w.i8(e.lostRaw, 'lostRaw');
  w.u16(Number.isNaN(e.battery) ? 0xffff : Math.round(e.battery * 256), 'battery');
  w.u8(scaledU8(e.cpuPercent, 2, 'cpuPercent'), 'cpuPercent');
  w.u8(e.status, 'status');
  w.u8(scaledU8(e.canPercent, 2, 'canPercent'), 'canPercent');
  w.u8(scaledU8(e.wifiDb, 2, 'wifiDb'), 'wifiDb');
  w.u16(Math.round(e.bandwidthMbps * 256), 'bandwidthMbps');
  const pd = e.pd;
  if (version === 3) {
    // v3 has no "none": every entry carries a CTRE block, zeros when there is no PDP.
    writeCtreBlock(
      w,
      pd.type === 'ctre'
        ? pd
        : {
            type: 'ctre',
            canId: 0,
            currents: new Array(16).fill(0),
            resistance: 0,
            voltage: 4,
            temperature: pdpTemperature.fromRaw(0),
          },
    );
    return;
  }
  if (pd.type === 'none') {
    w.i32(0);
  } else if (pd.type === 'ctre') {
    w.i32(CTRE_BLOCK_BYTES);
    writeCtreBlock(w, pd);
  } else if (pd.type === 'rev') {
    w.i32(REV_BLOCK_BYTES);
    const block = new Uint8Array(REV_BLOCK_BYTES);
    block[0] = pd.canId;
    writeRevCurrents(block, 1, pd.currents, (pd.flags ?? 0) & 0xffff);
    block[1 + REV_CURRENT_BYTES + 4] = ((pd.flags ?? 0) >>> 16) & 0xff;
    w.bytes(block);
  } else {
    w.i32(pd.block.length);
    w.bytes(pd.block);
  }
}

function writeCtreBlock(w: ByteWriter, pd: Extract<DslogPd, { type: 'ctre' }>): void {
  const block = new Uint8Array(CTRE_BLOCK_BYTES);
  block[0] = pd.canId;
  writeCtreCurrents(block, 1, pd.currents, pd.padding ?? 0);
  block[1 + CTRE_CURRENT_BYTES] = pd.resistance;
  block[2 + CTRE_CURRENT_BYTES] = pdpVoltage.toRaw(pd.voltage);
  block[3 + CTRE_CURRENT_BYTES] = pdpTemperature.toRaw(pd.temperature);
  w.bytes(block);
}

/** Entry i of decoded columns as a DslogEntry (i counts from the columns' first entry). */
export function dslogEntryAt(c: DslogColumns, i: number): DslogEntry {
  const type = c.pdType[i];
  let pd: DslogPd = { type: 'none' };
  if (type === PdType.ctre) {
    pd = {
      type: 'ctre',
      canId: c.pdCanId[i],
      currents: c.currents.slice(0, 16).map((ch) => ch[i]),
      padding: c.pdFlags[i],
      resistance: c.pdResistance[i],
      voltage: c.pdVoltage[i],
      temperature: c.pdTemperature[i],
    };
  } else if (type === PdType.rev) {
    pd = {
      type: 'rev',
      canId: c.pdCanId[i],
      currents: c.currents.map((ch) => ch[i]),
      flags: c.pdFlags[i],
    };
  } else if (type === PdType.unknown) {
    pd = { type: 'unknown', block: c.unknownBlocks.get(c.firstIndex + i) ?? new Uint8Array(0) };
  }
  return {
    tripMs: c.tripMs[i],
    lostRaw: c.lostRaw[i],
    battery: c.battery[i],
    cpuPercent: c.cpuPercent[i],
    status: c.status[i],
    canPercent: c.canPercent[i],
    wifiDb: c.wifiDb[i],
    bandwidthMbps: c.bandwidthMbps[i],
    pd,
  };
}

/** The header bytes of a new .dslog (the recorder writes these, then entries as they come). */
export function encodeDslogHeader(start: LabviewTime, version: 3 | 4 = 4): Uint8Array {
  const w = new ByteWriter(20);
  writeLogHeader(w, version, start);
  return w.finish();
}

/** One entry's bytes, for appending to a file being recorded. */
export function encodeDslogEntry(entry: DslogEntry, version: 3 | 4 = 4): Uint8Array {
  const w = new ByteWriter(64);
  writeDslogEntry(w, entry, version);
  return w.finish();
}

/** A whole .dslog from decoded (or built) columns. */
export function writeDslog(
  log: DslogColumns & { start: LabviewTime },
  version: 3 | 4 = 4,
): Uint8Array {
  const w = new ByteWriter(20 + log.count * 47);
  writeLogHeader(w, version, log.start);
  for (let i = 0; i < log.count; i++) writeDslogEntry(w, dslogEntryAt(log, i), version);
  return w.finish();
}
