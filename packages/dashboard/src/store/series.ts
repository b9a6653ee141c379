// Columnar time series in fixed-size typed arrays (uPlot's [time, ...series] data format),
// filled outside React and read once per frame.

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
   * Rows from `fromMs` to `toMs` (Unix ms, both included), as uPlot data. With `maxPoints`, long
   * ranges are decimated to min/max pairs per bucket, so a spike survives.
   */
  between(
    fromMs: number,
    toMs: number,
    maxPoints = Number.POSITIVE_INFINITY,
  ): [Float64Array, ...Float64Array[]] {
    const first = this.firstAfter(fromMs / 1000, true);
    const count = Math.max(0, this.firstAfter(toMs / 1000, false) - first);
    const at = (i: number) => (this.start + first + i) % this.capacity;
    if (count <= maxPoints) {
      const time = new Float64Array(count);
      const cols = this.columns.map(() => new Float64Array(count));
      for (let i = 0; i < count; i++) {
        const k = at(i);
        time[i] = this.time[k];
        for (let c = 0; c < cols.length; c++) cols[c][i] = this.columns[c][k];
      }
      return [time, ...cols];
    }
    // Min/max decimation: two points per bucket, each column keeps its own extremes.
    const buckets = Math.max(1, Math.floor(maxPoints / 2));
    const time = new Float64Array(buckets * 2);
    const cols = this.columns.map(() => new Float64Array(buckets * 2));
    for (let b = 0; b < buckets; b++) {
      const from = Math.floor((b * count) / buckets);
      const to = Math.max(from + 1, Math.floor(((b + 1) * count) / buckets));
      time[2 * b] = this.time[at(from)];
      time[2 * b + 1] = this.time[at(to - 1)];
      for (let c = 0; c < cols.length; c++) {
        let min = Number.POSITIVE_INFINITY;
        let max = Number.NEGATIVE_INFINITY;
        for (let i = from; i < to; i++) {
          const v = this.columns[c][at(i)];
          if (v < min) min = v;
          if (v > max) max = v;
        }
        cols[c][2 * b] = Number.isFinite(min) ? min : Number.NaN;
        cols[c][2 * b + 1] = Number.isFinite(max) ? max : Number.NaN;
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
