// Columnar time series in fixed-size typed arrays (uPlot's [time, ...series] data format),
// filled outside React and read once per frame.

/** Rows further apart than this are a gap in the data (50 Hz rows are 0.02 s apart). */
export const GAP_SECONDS = 0.25;

export class Series {
  readonly names: readonly string[];
  private readonly time: Float64Array;
  private readonly columns: Float64Array[];
  private start = 0;
  length = 0;

  constructor(
    readonly capacity: number,
    names: readonly string[],
  ) {
    this.names = names;
    this.time = new Float64Array(capacity);
    this.columns = names.map(() => new Float64Array(capacity));
  }

  /** Appends one row: time in Unix ms, then one value per column (NaN for a gap). */
  push(t: number, values: ArrayLike<number>): void {
    const at = (this.start + this.length) % this.capacity;
    this.time[at] = t / 1000; // uPlot wants seconds
    for (let c = 0; c < this.columns.length; c++) this.columns[c][at] = values[c] ?? Number.NaN;
    if (this.length < this.capacity) this.length++;
    else this.start = (this.start + 1) % this.capacity;
  }

  /** Drops the rows at or after `tMs` (Unix ms): what a snapshot's history replaces. */
  dropFrom(tMs: number): void {
    this.length = this.firstAfter(tMs / 1000, true);
  }

  clear(): void {
    this.start = 0;
    this.length = 0;
  }

  /** The oldest row's time, Unix ms (NaN when empty). */
  get firstTime(): number {
    return this.length === 0 ? Number.NaN : this.time[this.start] * 1000;
  }

  get lastTime(): number {
    return this.length === 0
      ? Number.NaN
      : this.time[(this.start + this.length - 1) % this.capacity] * 1000;
  }

  /** Rows within `seconds` of the newest (all rows for Infinity), as uPlot data. */
  window(seconds: number, maxPoints = Number.POSITIVE_INFINITY): [Float64Array, ...Float64Array[]] {
    return this.between(this.lastTime - seconds * 1000, this.lastTime, maxPoints);
  }

  /**
   * Rows from `fromMs` to `toMs` (Unix ms, both included), as uPlot data. A gap in time (no rows
   * for more than GAP_SECONDS: an outage, a server that was down) is a NaN row, so no line is
   * drawn across it (issue 22). With `maxPoints`, long ranges are decimated to min/max pairs per
   * bucket of time, so a spike survives and a bucket with no rows is a gap too. `gaps` false:
   * the rows alone (an export).
   */
  between(
    fromMs: number,
    toMs: number,
    maxPoints = Number.POSITIVE_INFINITY,
    gaps = true,
  ): [Float64Array, ...Float64Array[]] {
    const first = this.firstAfter(fromMs / 1000, true);
    const count = Math.max(0, this.firstAfter(toMs / 1000, false) - first);
    const at = (i: number) => (this.start + first + i) % this.capacity;
    if (count <= maxPoints) {
      const isGap = (i: number) =>
        gaps && i > 0 && this.time[at(i)] - this.time[at(i - 1)] > GAP_SECONDS;
      let holes = 0;
      for (let i = 1; i < count; i++) if (isGap(i)) holes++;
      const time = new Float64Array(count + holes);
      const cols = this.columns.map(() => new Float64Array(count + holes));
      for (let i = 0, o = 0; i < count; i++, o++) {
        const k = at(i);
        if (isGap(i)) {
          time[o] = (this.time[k] + this.time[at(i - 1)]) / 2;
          for (const c of cols) c[o] = Number.NaN;
          o++;
        }
        time[o] = this.time[k];
        for (let c = 0; c < cols.length; c++) cols[c][o] = this.columns[c][k];
      }
      return [time, ...cols];
    }
    // Min/max decimation by time: two points per bucket, each column keeps its own extremes.
    const buckets = Math.max(1, Math.floor(maxPoints / 2));
    const t0 = this.time[at(0)];
    const width = Math.max((this.time[at(count - 1)] - t0) / buckets, Number.MIN_VALUE);
    const time = new Float64Array(buckets * 2);
    const cols = this.columns.map(() => new Float64Array(buckets * 2).fill(Number.NaN));
    const mins = this.columns.map(() => new Float64Array(buckets).fill(Number.POSITIVE_INFINITY));
    const maxs = this.columns.map(() => new Float64Array(buckets).fill(Number.NEGATIVE_INFINITY));
    const firstT = new Float64Array(buckets).fill(Number.NaN);
    const lastT = new Float64Array(buckets).fill(Number.NaN);
    for (let i = 0; i < count; i++) {
      const k = at(i);
      const b = Math.min(buckets - 1, Math.floor((this.time[k] - t0) / width));
      if (Number.isNaN(firstT[b])) firstT[b] = this.time[k];
      lastT[b] = this.time[k];
      for (let c = 0; c < cols.length; c++) {
        const v = this.columns[c][k];
        if (v < mins[c][b]) mins[c][b] = v;
        if (v > maxs[c][b]) maxs[c][b] = v;
      }
    }
    for (let b = 0; b < buckets; b++) {
      // A bucket with no rows: its two points are NaN at its span, a gap in the line.
      const empty = Number.isNaN(firstT[b]);
      time[2 * b] = empty ? t0 + b * width : firstT[b];
      time[2 * b + 1] = empty ? t0 + (b + 0.5) * width : lastT[b];
      if (empty) continue;
      for (let c = 0; c < cols.length; c++) {
        cols[c][2 * b] = Number.isFinite(mins[c][b]) ? mins[c][b] : Number.NaN;
        cols[c][2 * b + 1] = Number.isFinite(maxs[c][b]) ? maxs[c][b] : Number.NaN;
      }
    }
    return [time, ...cols];
  }

  /** The index (from the oldest) of the first row at or after (`inclusive`) or after t seconds. */
  private firstAfter(t: number, inclusive: boolean): number {
    if (Number.isNaN(t)) return inclusive ? 0 : this.length;
    let lo = 0;
    let hi = this.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      const v = this.time[(this.start + mid) % this.capacity];
      if (inclusive ? v < t : v <= t) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }

  /** The last row at or before t (Unix ms): its time and values; null before the first. */
  rowAt(tMs: number): { t: number; values: Float64Array } | null {
    const i = this.firstAfter(tMs / 1000, false) - 1;
    if (i < 0) return null;
    const k = (this.start + i) % this.capacity;
    return { t: this.time[k] * 1000, values: Float64Array.from(this.columns, (c) => c[k]) };
  }
}
