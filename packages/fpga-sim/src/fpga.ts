// The simulated FPGA: the register file, the system watchdog, and the outputs as the pins see
// them (safe values while the watchdog is not active, frcture 2.2).
import { unpack } from './packing.js';
import { RegisterFile } from './register-file.js';
import type { RegisterValue } from './types.js';
import { SystemWatchdog, type WatchdogOptions } from './watchdog.js';

/** Outputs the watchdog gates, each forced to all-zero bits (no pulse, relay off, DIO low/input). */
export const gatedOutputs: readonly string[] = [
  ...Array.from({ length: 10 }, (_, i) => `PWM.Hdr${i}`),
  ...Array.from({ length: 10 }, (_, i) => `PWM.MXP${i}`),
  'Relay.Value',
  'DIO.OutputEnable',
  'DIO.DO',
  'DIO.Pulse',
  'DIO.PWMDutyCycleA',
  'DIO.PWMDutyCycleB',
];

export type FpgaOptions = WatchdogOptions;

export class Fpga {
  readonly registers = new RegisterFile();
  readonly watchdog: SystemWatchdog;
  private readonly clock: () => number;
  private readonly gated = new Set(gatedOutputs);

  constructor(options: FpgaOptions = {}) {
    this.clock = options.clock ?? (() => performance.now());
    this.watchdog = new SystemWatchdog(this.registers, { ...options, clock: this.clock });
    this.tick();
  }

  /** Advances FPGA time: LocalTime (microseconds), watchdog expiry and Timer. */
  tick(): void {
    const us = BigInt(Math.round(this.clock() * 1000));
    this.registers.writeRaw('LocalTime', us & 0xffffffffn, 'fpga');
    this.registers.writeRaw('LocalTimeUpper', (us >> 32n) & 0xffffffffn, 'fpga');
    this.watchdog.tick();
  }

  /** An output as the pins see it: the register while the watchdog is active, else its safe value. */
  output(name: string): RegisterValue {
    if (!this.gated.has(name)) return this.registers.read(name);
    const def = this.registers.def(name);
    return this.watchdog.outputsEnabled ? this.registers.read(name) : unpack(def.type, 0n);
  }

  setUserButton(pressed: boolean): void {
    this.registers.write('UserButton', pressed, 'fpga');
  }
}

// PWM pulse model: raw 0 is "no pulse" (disabled); 1000-2000 map linearly to -1..1 (1500 = stop).
export const PWM_DISABLED = 0;
/** The raw PWM value for a speed in -1..1 (clamped). */
export function pwmFromSpeed(speed: number): number {
  const s = Math.max(-1, Math.min(1, speed));
  return Math.round(1500 + 500 * s);
}
/** The speed a raw PWM value commands; 0 (disabled) is 0. */
export function speedFromPwm(raw: number): number {
  if (raw === PWM_DISABLED) return 0;
  return Math.max(-1, Math.min(1, (raw - 1500) / 500));
}
