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

/** A Unix ms time as the laptop's local date and time, YYYY-MM-DD HH:MM:SS (the log list, the
 * replay bar: the same clock the charts use, never UTC ISO beside local axes). */
export function localDateTime(t: number): string {
  if (!Number.isFinite(t)) return '----------  --:--:--';
  const d = new Date(t);
  return `${d.getFullYear()}-${pad(d.getMonth() + 1)}-${pad(d.getDate())} ${pad(d.getHours())}:${pad(d.getMinutes())}:${pad(d.getSeconds())}`;
}

/** Seconds as m:ss (h:mm:ss from an hour), or -- when unknown. */
export function duration(seconds: number | null | undefined): string {
  if (seconds === null || seconds === undefined || !Number.isFinite(seconds) || seconds < 0)
    return '--';
  const s = Math.round(seconds);
  const h = Math.floor(s / 3600);
  const m = Math.floor((s % 3600) / 60);
  return h > 0 ? `${h}:${pad(m)}:${pad(s % 60)}` : `${m}:${pad(s % 60)}`;
}
