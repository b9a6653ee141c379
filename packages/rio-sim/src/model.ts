// The robot model behind the FPGA: motor commands (as the pins see them) -> currents on the PDP
// -> battery sag through the internal resistance -> brownout below 6.8 V. Deterministic for a
// seed and the same inputs and time steps.
import type { CanTag, CpuUsage } from '@frc-sim/proto';
import type { Scenario } from './scenarios.js';

export const DRIVE_CHANNELS = [0, 1, 14, 15] as const;
const NOMINAL_VOLTS = 12.6;
export const BROWNOUT_VOLTS = 6.8;
/** The roboRIO comes back from a brownout above this (hysteresis, so it does not chatter). */
const RECOVER_VOLTS = 7.5;
const MOTOR_TAU_MS = 80;

export class RobotModel {
  /** PDP channel currents, amps (multiples of 1/8, as the PDP reports them). */
  readonly currents = new Array<number>(16).fill(0);
  /** Volts, in the 1/256 V steps the DS packet carries. */
  battery = Math.round(NOMINAL_VOLTS * 256) / 256;
  brownout = false;
  brownouts = 0;
  /** Seconds the code loop has been loaded (motors near full), for loop-overrun warnings. */
  loadedSeconds = 0;
  private readonly motorAmps = [0, 0, 0, 0];
  private readonly resistance: number;
  private readonly stall: number;
  private canBusOff = 0;
  private canTxFull = 0;

  constructor(
    private readonly scenario: Scenario,
    private readonly random: () => number,
  ) {
    this.resistance = scenario.internalResistance ?? 0.018;
    this.stall = scenario.stallCurrent ?? 40;
  }

  /** Advances dtMs with these motor commands (-1..1, what the PWM pins carry). */
  step(dtMs: number, commands: readonly number[]): void {
    const alpha = 1 - Math.exp(-dtMs / MOTOR_TAU_MS);
    let total = 0;
    for (let m = 0; m < 4; m++) {
      const cmd = Math.abs(commands[m] ?? 0);
      const target = cmd === 0 ? 0 : 1.5 + this.stall * cmd * (0.85 + 0.15 * this.noise());
      this.motorAmps[m] += (target - this.motorAmps[m]) * alpha;
      total += this.motorAmps[m];
    }
    for (let ch = 0; ch < 16; ch++) {
      const m = DRIVE_CHANNELS.indexOf(ch as (typeof DRIVE_CHANNELS)[number]);
      const amps = m >= 0 ? this.motorAmps[m] : 0.25 + 0.25 * this.noise(); // idle loads: radio, RIO, VRM
      this.currents[ch] = Math.min(127.875, Math.round(amps * 8) / 8);
      if (m < 0) total += amps;
    }
    const volts = NOMINAL_VOLTS - this.resistance * total + 0.02 * (this.noise() - 0.5);
    this.battery = Math.max(0, Math.round(volts * 256) / 256);
    if (!this.brownout && this.battery < BROWNOUT_VOLTS) {
      this.brownout = true;
      this.brownouts++;
    } else if (this.brownout && this.battery > RECOVER_VOLTS) {
      this.brownout = false;
    }
    const loaded = commands.some((c) => Math.abs(c) > 0.8);
    this.loadedSeconds = loaded ? this.loadedSeconds + dtMs / 1000 : 0;
    if (this.scenario.canFaults) {
      if (this.noise() < 0.02) this.canBusOff++;
      if (this.noise() < 0.1) this.canTxFull++;
    }
  }

  cpus(): CpuUsage[] {
    const busy = this.loadedSeconds > 0 ? 20 : 0;
    return [0, 1].map(() => ({
      timeCritical: round2(30 + busy + 10 * this.noise()),
      aboveNormal: 0,
      normal: round2(5 * this.noise()),
      low: round2(8 + 4 * this.noise()),
    }));
  }

  can(): Omit<CanTag, 'type'> {
    if (this.scenario.canFaults) {
      return {
        utilization: round2(0.9 + 0.1 * this.noise()),
        busOff: this.canBusOff,
        txFull: this.canTxFull,
        rxErrors: 128 + Math.floor(100 * this.noise()),
        txErrors: 255,
      };
    }
    return {
      utilization: round2(0.3 + 0.2 * this.noise()),
      busOff: 0,
      txFull: 0,
      rxErrors: 0,
      txErrors: 0,
    };
  }

  /** Free RAM in bytes: about 60 MB of the roboRIO's 256 MB, wandering a little. */
  ramFreeBytes(): number {
    return 60_000_000 + Math.floor(2_000_000 * this.noise());
  }

  private noise(): number {
    return this.random() / 0x100000000;
  }
}

const round2 = (v: number): number => Math.fround(Math.round(v * 100) / 100);
