// The 20-byte header both log files share: i32 version, i64 LabVIEW seconds, u64 fraction
// (WIRE-NOTES ".dslog / .dsevents"; frcture 1.6.1's "unknown" words are the i64/u64 halves).
import { DecodeError } from '../decode-error.js';
import type { LabviewTime } from '../types.js';
import { ByteReader } from '../wire/byte-reader.js';
import type { ByteWriter } from '../wire/byte-writer.js';
import {
  LABVIEW_EPOCH_OFFSET_SECONDS,
  labviewToIso,
  labviewToUnixMs,
} from '../wire/labview-time.js';

export const HEADER_BYTES = 20;

export interface LogHeader {
  version: number;
  /** The header time exactly as written. */
  start: LabviewTime;
  /** The same time as ISO 8601 UTC with microseconds. */
  startIso: string;
  startUnixMs: number;
}

export function readLogHeader(
  bytes: Uint8Array,
  kind: string,
  versions: readonly number[],
): LogHeader {
  if (bytes.length < HEADER_BYTES) {
    throw new DecodeError(
      kind,
      bytes.length,
      `file is ${bytes.length} bytes, the header needs ${HEADER_BYTES}`,
    );
  }
  const r = new ByteReader(bytes, kind);
  const version = r.i32();
  if (!versions.includes(version))
    r.fail(`version ${version} (this reader knows ${versions.join(' and ')})`, 0);
  const start = { seconds: r.i64(), fraction: r.u64().toString() };
  if (!inDateRange(start.seconds)) r.fail(`header time ${start.seconds} s is out of range`, 4);
  return { version, start, startIso: labviewToIso(start), startUnixMs: labviewToUnixMs(start) };
}

/** Whether LabVIEW seconds fit a JavaScript Date (+-8.64e15 ms around 1970), with a day spare. */
export function inDateRange(seconds: number): boolean {
  const unixMs = (seconds - LABVIEW_EPOCH_OFFSET_SECONDS) * 1000;
  return Number.isSafeInteger(seconds) && Math.abs(unixMs) <= 8.64e15 - 86_400_000;
}

/**
 * The header of a .dslog or .dsevents (its first 20 bytes), or a DecodeError: what a reader checks
 * before reading the rest of a file, so a file of another kind is refused at once.
 */
export function checkLogHeader(head: Uint8Array, kind: 'dslog' | 'dsevents'): LogHeader {
  return readLogHeader(head.subarray(0, HEADER_BYTES), kind, [3, 4]);
}

/** The check a file reader runs on a log's first bytes before reading the rest. */
export function logHeadCheck(kind: 'dslog' | 'dsevents'): {
  bytes: number;
  check(head: Uint8Array): void;
} {
  return { bytes: HEADER_BYTES, check: (head) => void checkLogHeader(head, kind) };
}

export function writeLogHeader(w: ByteWriter, version: number, start: LabviewTime): void {
  w.i32(version, 'version');
  w.i64(start.seconds, 'start.seconds');
  w.u64(BigInt(start.fraction), 'start.fraction');
}
