// LabVIEW time: i64 seconds since 1904-01-01 UTC + u64 fraction / 2^64 (WIRE-NOTES ".dslog").
import type { LabviewTime } from '../types.js';

/** Seconds from 1904-01-01 to 1970-01-01. */
export const LABVIEW_EPOCH_OFFSET_SECONDS = 2_082_844_800;

/** Unix milliseconds (fractional) of a LabVIEW time. */
export function labviewToUnixMs(time: LabviewTime): number {
  const fraction = Number(BigInt(time.fraction)) / 2 ** 64;
  return (time.seconds - LABVIEW_EPOCH_OFFSET_SECONDS + fraction) * 1000;
}

/** ISO 8601 UTC with microseconds, e.g. 2022-02-26T02:25:39.855001Z. */
export function labviewToIso(time: LabviewTime): string {
  // Rounded to the nearest microsecond, carrying into the seconds.
  const micros = Number((BigInt(time.fraction) * 1_000_000n + (1n << 63n)) >> 64n);
  const seconds = time.seconds + Math.floor(micros / 1_000_000);
  const base = new Date((seconds - LABVIEW_EPOCH_OFFSET_SECONDS) * 1000).toISOString();
  return `${base.slice(0, 19)}.${String(micros % 1_000_000).padStart(6, '0')}Z`;
}

/** LabVIEW time of Unix milliseconds. */
export function unixMsToLabview(ms: number): LabviewTime {
  const seconds = Math.floor(ms / 1000);
  const high = Math.min(2 ** 32 - 1, Math.round(((ms - seconds * 1000) / 1000) * 2 ** 32));
  const fraction = BigInt(high) << 32n;
  return { seconds: seconds + LABVIEW_EPOCH_OFFSET_SECONDS, fraction: fraction.toString() };
}
