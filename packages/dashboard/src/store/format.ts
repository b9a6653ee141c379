// How numbers and times read on the page: one place, so every view says them the same way and
// none shows NaN.

const pad = (n: number, width = 2) => String(n).padStart(width, '0');

/** Times read in the laptop's local time, or in UTC (the page's toggle, issue 22): one clock for
 * every view, the charts' axes, the log list and the replay bar alike. */
let utc = false;
export function setClockUtc(on: boolean): void {
  utc = on;
}
export const clockIsUtc = (): boolean => utc;

/** The parts of a Unix ms time on the page's clock. */
function parts(t: number) {
  const d = new Date(t);
  return utc
    ? [
        d.getUTCFullYear(),
        d.getUTCMonth(),
        d.getUTCDate(),
        d.getUTCHours(),
        d.getUTCMinutes(),
        d.getUTCSeconds(),
        d.getUTCMilliseconds(),
      ]
    : [
        d.getFullYear(),
        d.getMonth(),
        d.getDate(),
        d.getHours(),
        d.getMinutes(),
        d.getSeconds(),
        d.getMilliseconds(),
      ];
}

/** A Unix ms time as HH:MM:SS.mmm (console lines and moments are ms apart). */
export function clockMs(t: number): string {
  if (!Number.isFinite(t)) return '--:--:--.---';
  const [, , , h, m, s, ms] = parts(t);
  return `${pad(h)}:${pad(m)}:${pad(s)}.${pad(ms, 3)}`;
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

/** A Unix ms time as YYYY-MM-DD HH:MM:SS on the page's clock (the log list, the replay bar: the
 * same clock the charts use, never UTC ISO beside local axes), " UTC" after it in UTC. */
export function localDateTime(t: number): string {
  if (!Number.isFinite(t)) return '----------  --:--:--';
  const [y, mo, d, h, m, s] = parts(t);
  return `${y}-${pad(mo + 1)}-${pad(d)} ${pad(h)}:${pad(m)}:${pad(s)}${utc ? ' UTC' : ''}`;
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
