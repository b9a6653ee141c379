// The system watchdog of frcture 2.2: the FPGA keeps every output off unless the HAL answers its
// challenge and feeds it in time. Commands arrive as writes to SysWatchdog.Command.
import { isCorrectResponse, watchdogCommands } from './challenge.js';
import { createRandom } from './random.js';
import type { RegisterFile } from './register-file.js';

export interface WatchdogOptions {
  /**
   * Milliseconds without a feed before the watchdog expires. frcture gives no figure; 100 ms is
   * the DS-silence window after which a robot disables (WIRE-NOTES "Simulation side channel").
   */
  timeoutMs?: number;
  /** The 2019 fault: a response word whose low two bytes are 0 kills the watchdog (frcture 2.2.1). */
  zeroResponseFault?: boolean;
  /** Seed for the FPGA's challenges. */
  seed?: number;
  /** Milliseconds, monotonic; tests pass a manual clock. */
  clock?: () => number;
}

export type WatchdogState = 'idle' | 'challenged' | 'answered';
export type WatchdogEvent = 'fed' | 'expired' | 'killed' | 'fault';

const DEFAULT_TIMEOUT_MS = 100;
const COUNT_MASK = 0x7fff; // the disable counts and ForcedKills are 15-bit

export class SystemWatchdog {
  readonly timeoutMs: number;
  readonly zeroResponseFault: boolean;
  state: WatchdogState = 'idle';
  /** The last 1,000 events in order, for tests and the CLI. */
  readonly history: { event: WatchdogEvent; atMs: number }[] = [];
  /** How many of each event since the start. */
  readonly counts: Record<WatchdogEvent, number> = { fed: 0, expired: 0, killed: 0, fault: 0 };
  private readonly clock: () => number;
  private readonly random: () => number;
  private lastFeedMs = 0;
  private systemActive = false;
  private powerAlive = true;
  private sysDisableCount = 0;
  private powerDisableCount = 0;
  private forcedKills = 0;

  constructor(
    private readonly registers: RegisterFile,
    options: WatchdogOptions = {},
  ) {
    this.timeoutMs = options.timeoutMs ?? DEFAULT_TIMEOUT_MS;
    this.zeroResponseFault = options.zeroResponseFault ?? false;
    this.clock = options.clock ?? (() => performance.now());
    this.random = createRandom(options.seed ?? 2019);
    registers.onWrite('SysWatchdog.Command', (value) => this.command(Number(value)));
    this.publish();
  }

  /** True while outputs may move: fed in time and power alive. */
  get outputsEnabled(): boolean {
    this.tick();
    return this.systemActive && this.powerAlive;
  }

  /** Applies expiry and updates Timer; call it whenever time matters (output reads do). */
  tick(): void {
    const now = this.clock();
    if (this.systemActive && now - this.lastFeedMs > this.timeoutMs) {
      this.deactivate('expired', now);
    }
    const sinceFeedUs = this.systemActive
      ? Math.min(0xffffffff, Math.round((now - this.lastFeedMs) * 1000))
      : 0;
    this.registers.writeRaw('SysWatchdog.Timer', sinceFeedUs, 'fpga');
  }

  /** The power rail monitor (a brownout drops it): outputs are off while it is false. */
  setPowerAlive(alive: boolean): void {
    if (this.powerAlive && !alive)
      this.powerDisableCount = (this.powerDisableCount + 1) & COUNT_MASK;
    this.powerAlive = alive;
    this.publish();
  }

  // By state, so that a response that happens to equal a command word is still a response:
  // idle (only 0xb007 starts) -> challenged (the next write is the response) -> answered
  // (0xfeed feeds and issues the next challenge; anything else kills).
  private command(value: number): void {
    const now = this.clock();
    this.tick();
    if (this.state === 'idle') {
      if (value === watchdogCommands.challenge) this.newChallenge();
    } else if (this.state === 'challenged') {
      const challenge = this.registers.readWord('SysWatchdog.Challenge');
      if (this.zeroResponseFault && (value & 0xffff) === 0) {
        this.record('fault', now);
        this.kill(now);
      } else if (isCorrectResponse(challenge, value)) {
        this.state = 'answered';
      } else {
        this.kill(now);
      }
    } else if (value === watchdogCommands.feed) {
      this.lastFeedMs = now;
      this.systemActive = true;
      this.record('fed', now);
      this.newChallenge();
    } else {
      this.kill(now); // 0xdead, or anything but a feed after the answer
    }
    this.publish();
  }

  private newChallenge(): void {
    this.registers.writeRaw('SysWatchdog.Challenge', this.random(), 'fpga');
    this.state = 'challenged';
  }

  private kill(now: number): void {
    this.forcedKills = (this.forcedKills + 1) & COUNT_MASK;
    this.state = 'idle';
    this.deactivate('killed', now);
  }

  private deactivate(event: WatchdogEvent, now: number): void {
    if (this.systemActive) this.sysDisableCount = (this.sysDisableCount + 1) & COUNT_MASK;
    this.systemActive = false;
    this.record(event, now);
    this.publish();
  }

  private record(event: WatchdogEvent, atMs: number): void {
    this.counts[event]++;
    this.history.push({ event, atMs });
    if (this.history.length > 1000) this.history.shift();
  }

  private publish(): void {
    this.registers.write(
      'SysWatchdog.Status',
      {
        SystemActive: this.systemActive,
        PowerAlive: this.powerAlive,
        SysDisableCount: this.sysDisableCount,
        PowerDisableCount: this.powerDisableCount,
      },
      'fpga',
    );
    this.registers.write('SysWatchdog.ForcedKills', this.forcedKills, 'fpga');
  }
}
