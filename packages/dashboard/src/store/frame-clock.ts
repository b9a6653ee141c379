// One requestAnimationFrame tick for the whole page, at most ~30 Hz, whatever the packet rate.

const MIN_FRAME_MS = 1000 / 30;

export class FrameClock {
  private readonly listeners = new Set<() => void>();
  private last = 0;
  private running = false;

  constructor(
    private readonly raf: (cb: (t: number) => void) => unknown = (cb) => requestAnimationFrame(cb),
  ) {}

  /** Runs fn once per frame while subscribed. */
  subscribe(fn: () => void): () => void {
    this.listeners.add(fn);
    if (!this.running) {
      this.running = true;
      this.raf((t) => this.frame(t));
    }
    return () => this.listeners.delete(fn);
  }

  private frame(t: number): void {
    if (this.listeners.size === 0) {
      this.running = false;
      return;
    }
    if (t - this.last >= MIN_FRAME_MS) {
      this.last = t;
      for (const fn of this.listeners) fn();
    }
    this.raf((next) => this.frame(next));
  }
}
