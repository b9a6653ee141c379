// The simulated robot program: what it commands the four drive motors to do in each mode.
// Arcade drive from joystick 0 in teleop (left stick Y forward, right stick X turn), a slow
// drive forward in autonomous, nothing in test; a scenario may force a drive cycle.
import {
  type JoystickTag,
  type Mode,
  type RioToDsFrame,
  type UsageEntry,
  usageEntry,
} from '@frc-sim/proto';
import type { Scenario } from './scenarios.js';

/** Left front, left rear, right front, right rear: PWM 0-3 (and PDP channels 0, 1, 14, 15). */
export function motorCommands(
  mode: Mode,
  joysticks: readonly JoystickTag[],
  scenario: Scenario,
  secondsEnabled: number,
): number[] {
  const forced = scenario.forcedDrive;
  if (forced) {
    const cycle = forced.onSeconds + forced.offSeconds;
    if (secondsEnabled % cycle < forced.onSeconds)
      return [forced.speed, forced.speed, forced.speed, forced.speed];
  }
  if (mode === 'autonomous') return secondsEnabled < 15 ? [0.3, 0.3, 0.3, 0.3] : [0, 0, 0, 0];
  if (mode !== 'teleop') return [0, 0, 0, 0];
  const axes = joysticks[0]?.axes ?? [];
  const axis = (i: number) => (axes[i] ?? 0) / (axes[i] !== undefined && axes[i] < 0 ? 128 : 127);
  const deadband = (v: number) => (Math.abs(v) < 0.05 ? 0 : v);
  const forward = deadband(-axis(1));
  const turn = deadband(axis(4));
  const clamp = (v: number) => Math.max(-1, Math.min(1, v));
  const left = clamp(forward + turn);
  const right = clamp(forward - turn);
  return [left, left, right, right];
}

/** Version list the robot reports (frcture 1.2.2 0x0a), ended by the empty entry (WIRE-NOTES). */
export const robotVersions: readonly RioToDsFrame[] = [
  {
    type: 'versionInfo',
    deviceType: 0,
    id: 0,
    name: 'roboRIO Image',
    version: 'FRC_roboRIO_2026_v2.0 (frc-sim)',
  },
  {
    type: 'versionInfo',
    deviceType: 0,
    id: 0,
    name: 'FRC_Lib_Version',
    version: 'Java 2026.2.2 (frc-sim)',
  },
  { type: 'versionInfo', deviceType: 8, id: 0, name: 'PDP', version: '1.40' },
  { type: 'versionInfo', deviceType: 0, id: 0, name: '', version: '' },
];

/** What this robot program uses, as its usage report says (frcture 1.7). */
export function robotUsage(): UsageEntry[] {
  return [
    usageEntry('C', 3), // Java
    usageEntry('W', 1), // iterative framework
    usageEntry('Y', 0),
    usageEntry('Y', 1),
    ...[0, 1, 2, 3].map((ch) => usageEntry('d', ch)), // PWM motors
    usageEntry('f', 4, 1), // RobotDrive: 4 motors, arcade
    usageEntry('>H', 0), // PDP
  ];
}
