// @frc-sim/fpga-sim: the roboRIO FPGA register map and system watchdog (frcture chapter 2).

export {
  deobfuscateChallenge,
  isCorrectResponse,
  watchdogCommands,
  watchdogResponse,
  watchdogResponses,
} from './challenge.js';
export { type FeederOptions, WatchdogFeeder } from './feeder.js';
export {
  Fpga,
  type FpgaOptions,
  gatedOutputs,
  PWM_DISABLED,
  pwmFromSpeed,
  speedFromPwm,
} from './fpga.js';
export { pack, unpack } from './packing.js';
export { createRandom } from './random.js';
export { RegisterAccessError, RegisterFile, type Side } from './register-file.js';
export { parseRegisterTable, parseType, partsWidth, widthProblems } from './register-parser.js';
export { registerTable } from './register-table.js';
export { typeText } from './type-text.js';
export type * from './types.js';
export {
  SystemWatchdog,
  type WatchdogEvent,
  type WatchdogOptions,
  type WatchdogState,
} from './watchdog.js';
