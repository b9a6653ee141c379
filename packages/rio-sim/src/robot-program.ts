// The simulated robot program: what it commands the four drive motors to do in each mode.
// Arcade drive from joystick 0 in teleop (left stick Y forward, right stick X turn), a slow
// drive forward in autonomous, nothing in test; a scenario may force a drive cycle.
import type { JoystickTag, Mode } from '@frc-sim/proto';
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
