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

  push(item: T): void {
    const at = (this.start + this.length) % this.capacity;
    this.items[at] = item;
    if (this.length < this.capacity) this.length++;
    else this.start = (this.start + 1) % this.capacity;
  }

  tail(count: number): T[] {
    const n = Math.min(count, this.length);
    const out: T[] = [];
    for (let i = this.length - n; i < this.length; i++)
      out.push(this.items[(this.start + i) % this.capacity] as T);
    return out;
  }
}
