// How numbers and times read on the page: one place, so every view says them the same way and
// none shows NaN.

const pad = (n: number, width = 2) => String(n).padStart(width, '0');

/** A Unix ms time as local HH:MM:SS.mmm (console lines and moments are ms apart). */
export function clockMs(t: number): string {
  if (!Number.isFinite(t)) return '--:--:--.---';
  const d = new Date(t);
  return `${pad(d.getHours())}:${pad(d.getMinutes())}:${pad(d.getSeconds())}.${pad(d.getMilliseconds(), 3)}`;
}

/** A value with its unit, or -- when there is none (null, missing, NaN). */
export function withUnit(v: number | null | undefined, unit: string, digits: number): string {
  return v === null || v === undefined || !Number.isFinite(v)
    ? '--'
    : `${v.toFixed(digits)} ${unit}`;
}

/** Bytes as MiB or GiB, or -- when there is none. */
export function bytes(v: number | null | undefined): string {
  if (v === null || v === undefined || !Number.isFinite(v)) return '--';
  return v >= 2 ** 30 ? `${(v / 2 ** 30).toFixed(2)} GiB` : `${(v / 2 ** 20).toFixed(1)} MiB`;
}
