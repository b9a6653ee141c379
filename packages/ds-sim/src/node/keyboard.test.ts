// The keyboard joystick's keys, without a terminal: each character of a chunk counts.
import { describe, expect, it } from 'vitest';
import { keyHandler } from './keyboard.js';

function fakeDs(why: string | null = null) {
  const calls: string[] = [];
  return {
    calls,
    state: { enabled: false, mode: 'teleop' as const },
    setJoystick: (_slot: number, j: { axes: number[] }) => {
      calls.push(`axes ${j.axes.join(',')}`);
    },
    estop: () => calls.push('estop'),
    disable: () => calls.push('disable'),
    enable: (mode?: string) => {
      calls.push(`enable ${mode}`);
      return true;
    },
    whyNotEnable: () => why,
  };
}

describe('keyboard joystick', () => {
  it('a held key (www in one chunk) moves three times; unknown keys print the list once', () => {
    const ds = fakeDs();
    const lines: string[] = [];
    let t = 0;
    const keys = keyHandler(
      ds as never,
      () => lines.push('quit'),
      (l) => lines.push(l),
      () => t,
    );
    ds.calls.length = 0;
    keys.onChunk('www');
    expect(ds.calls).toEqual(['axes 0,-127,0,0,0,0', 'axes 0,-127,0,0,0,0', 'axes 0,-127,0,0,0,0']);
    keys.onChunk('\u001b[A'); // an arrow key
    expect(lines.filter((l) => l.startsWith('frc-ds: keys:'))).toHaveLength(1);
    t = 300;
    keys.release();
    expect(ds.calls.at(-1)).toBe('axes 0,0,0,0,0,0');
    keys.onChunk('u q');
    expect(ds.calls.slice(-2)).toEqual(['enable autonomous', 'estop']);
    expect(lines.at(-1)).toBe('quit');
  });

  it('says why it cannot enable', () => {
    const ds = fakeDs('e-stopped: reboot the robot or restart frc-ds to clear it');
    const lines: string[] = [];
    keyHandler(
      ds as never,
      () => {},
      (l) => lines.push(l),
    ).onChunk('e');
    expect(lines).toEqual([
      'frc-ds: cannot enable: e-stopped: reboot the robot or restart frc-ds to clear it',
    ]);
    expect(ds.calls.some((c) => c.startsWith('enable'))).toBe(false);
  });
});
