// The HAL side of the system watchdog: the six feeding steps of frcture 2.2.1.
import { watchdogCommands, watchdogResponse } from './challenge.js';
import { createRandom } from './random.js';
import type { RegisterFile } from './register-file.js';

export interface FeederOptions {
  /**
   * The obfuscation byte mixed into each response: a fixed byte, 'random' (1-255, as a careful
   * HAL does), or 'random-with-zero' (0-255, as the 2019 HAL did: 1 in 65,536 responses is 0).
   */
  mask?: number | 'random' | 'random-with-zero';
  seed?: number;
}

export class WatchdogFeeder {
  private readonly random: () => number;
  private started = false;

  constructor(
    private readonly registers: RegisterFile,
    private readonly options: FeederOptions = {},
  ) {
    this.random = createRandom(options.seed ?? 1);
  }

  /** Step 1: write 0xb007 for the first challenge. */
  start(): void {
    this.registers.write('SysWatchdog.Command', watchdogCommands.challenge, 'hal');
    this.started = true;
  }

  /** Steps 2-6: read the challenge, answer it, write 0xfeed. Returns the FPGA's SystemActive. */
  feed(): boolean {
    if (!this.started) this.start();
    const challenge = this.registers.readWord('SysWatchdog.Challenge');
    this.registers.write(
      'SysWatchdog.Command',
      watchdogResponse(challenge, this.nextMask()),
      'hal',
    );
    this.registers.write('SysWatchdog.Command', watchdogCommands.feed, 'hal');
    const active = (this.registers.read('SysWatchdog.Status') as { SystemActive: boolean })
      .SystemActive;
    // After a kill the FPGA waits for a new 0xb007.
    if (!active) this.started = false;
    return active;
  }

  /** Stops feeding on purpose: 0xdead. */
  stop(): void {
    this.registers.write('SysWatchdog.Command', watchdogCommands.kill, 'hal');
    this.started = false;
  }

  private nextMask(): number {
    const mask = this.options.mask ?? 'random';
    if (typeof mask === 'number') return mask;
    const byte = this.random() & 0xff;
    return mask === 'random' ? 1 + (byte % 255) : byte;
  }
}
