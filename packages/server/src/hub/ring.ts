// Fixed-size typed-array rings for sample history: memory set at start, never grown.

export class NumberRing {
  private readonly values: Float64Array;
  private start = 0;
  length = 0;

  constructor(readonly capacity: number) {
    this.values = new Float64Array(capacity);
  }

  push(value: number): void {
    const at = (this.start + this.length) % this.capacity;
    this.values[at] = value;
    if (this.length < this.capacity) this.length++;
    else this.start = (this.start + 1) % this.capacity;
  }

  /** The value i places from the oldest kept. */
  at(i: number): number {
    return this.values[(this.start + i) % this.capacity];
  }

  /** The newest `count` values, oldest first. */
  tail(count: number): number[] {
    const n = Math.min(count, this.length);
    const out = new Array<number>(n);
    for (let i = 0; i < n; i++) out[i] = this.at(this.length - n + i);
    return out;
  }
}

/** A ring of objects (console lines) with a fixed capacity. */
export class ObjectRing<T> {
  private readonly items: (T | undefined)[];
  private start = 0;
  length = 0;

  constructor(readonly capacity: number) {
    this.items = new Array(capacity);
  }

  /** Adds an item; returns the oldest one it pushed out when full. */
  push(item: T): T | undefined {
    const at = (this.start + this.length) % this.capacity;
    const evicted = this.length === this.capacity ? this.items[at] : undefined;
    this.items[at] = item;
    if (this.length < this.capacity) this.length++;
    else this.start = (this.start + 1) % this.capacity;
    return evicted;
  }

  /** Removes and returns the oldest item. */
  shift(): T | undefined {
    if (this.length === 0) return undefined;
    const item = this.items[this.start];
    this.items[this.start] = undefined;
    this.start = (this.start + 1) % this.capacity;
    this.length--;
    return item;
  }

  /** The item i places back from the newest (0 = newest). */
  fromEnd(i: number): T | undefined {
    return i < this.length
      ? this.items[(this.start + this.length - 1 - i) % this.capacity]
      : undefined;
  }

  tail(count: number): T[] {
    const n = Math.min(count, this.length);
    const out: T[] = [];
    for (let i = this.length - n; i < this.length; i++)
      out.push(this.items[(this.start + i) % this.capacity] as T);
    return out;
  }
}
