// Watchdog lifecycle on a manual clock: outputs follow the registers only while fed in time.
import { describe, expect, it } from 'vitest';
import { watchdogCommands, watchdogResponse } from './challenge.js';
import { WatchdogFeeder } from './feeder.js';
import { Fpga, pwmFromSpeed } from './fpga.js';
import { RegisterAccessError } from './register-file.js';

function rig(options: { timeoutMs?: number; zeroResponseFault?: boolean; seed?: number } = {}) {
  let now = 1000;
  const fpga = new Fpga({ ...options, clock: () => now });
  const feeder = new WatchdogFeeder(fpga.registers, { seed: 7 });
  return { fpga, feeder, advance: (ms: number) => (now += ms) };
}
const status = (f: Fpga) =>
  f.registers.read('SysWatchdog.Status') as {
    SystemActive: boolean;
    PowerAlive: boolean;
    SysDisableCount: number;
    PowerDisableCount: number;
  };

describe('system watchdog', () => {
  it('not fed: outputs stay at their safe values whatever the HAL writes', () => {
    const { fpga } = rig();
    fpga.registers.write('PWM.Hdr0', pwmFromSpeed(1), 'hal');
    fpga.registers.write('Relay.Value', { Forward: 0b1010, Reverse: 0 }, 'hal');
    expect(fpga.registers.read('PWM.Hdr0')).toBe(2000);
    expect(fpga.output('PWM.Hdr0')).toBe(0);
    expect(fpga.output('Relay.Value')).toEqual({ Forward: 0, Reverse: 0 });
    expect(status(fpga).SystemActive).toBe(false);
  });

  it('fed: outputs follow the registers; a missed feed expires within the timeout', () => {
    const { fpga, feeder, advance } = rig({ timeoutMs: 100 });
    fpga.registers.write('PWM.Hdr3', 1750, 'hal');
    expect(feeder.feed()).toBe(true);
    expect(fpga.output('PWM.Hdr3')).toBe(1750);
    for (let i = 0; i < 50; i++) {
      advance(20);
      expect(feeder.feed()).toBe(true);
      expect(fpga.output('PWM.Hdr3')).toBe(1750);
    }
    advance(60);
    fpga.tick();
    expect(fpga.registers.read('SysWatchdog.Timer')).toBe(60_000); // microseconds since the feed
    expect(fpga.output('PWM.Hdr3')).toBe(1750);
    advance(41); // 101 ms since the last feed
    expect(fpga.output('PWM.Hdr3')).toBe(0);
    expect(status(fpga)).toMatchObject({ SystemActive: false, SysDisableCount: 1 });
    expect(fpga.watchdog.history.at(-1)?.event).toBe('expired');
  });

  it('0xdead kills it at once and counts a forced kill; a new challenge revives it', () => {
    const { fpga, feeder } = rig();
    feeder.feed();
    fpga.registers.write(
      'DIO.DO',
      { Headers: 0x3ff, Reserved: 0, MXP: 0xffff, SPIPort: 0x1f },
      'hal',
    );
    expect((fpga.output('DIO.DO') as { Headers: number }).Headers).toBe(0x3ff);
    feeder.stop();
    expect((fpga.output('DIO.DO') as { Headers: number }).Headers).toBe(0);
    expect(fpga.registers.read('SysWatchdog.ForcedKills')).toBe(1);
    expect(feeder.feed()).toBe(true);
  });

  it('a wrong response kills it; the write after a challenge is always the response', () => {
    const { fpga, feeder } = rig();
    const regs = fpga.registers;
    feeder.feed();
    const challenge = regs.readWord('SysWatchdog.Challenge');
    regs.write('SysWatchdog.Command', watchdogResponse(challenge, 0x11) ^ 0x0100, 'hal');
    expect(fpga.watchdog.state).toBe('idle');
    expect(status(fpga).SystemActive).toBe(false);
    expect(regs.read('SysWatchdog.ForcedKills')).toBe(1);
    // 0xfeed written where a response belongs is a (wrong) response, not a feed.
    regs.write('SysWatchdog.Command', watchdogCommands.challenge, 'hal');
    regs.write('SysWatchdog.Command', watchdogCommands.feed, 'hal');
    expect(regs.read('SysWatchdog.ForcedKills')).toBe(2);
    // While idle, nothing but 0xb007 does anything.
    regs.write('SysWatchdog.Command', watchdogCommands.feed, 'hal');
    expect(regs.read('SysWatchdog.ForcedKills')).toBe(2);
  });

  it('a power brownout turns outputs off and counts; power back restores them', () => {
    const { fpga, feeder } = rig();
    fpga.registers.write('PWM.MXP0', 1200, 'hal');
    feeder.feed();
    fpga.watchdog.setPowerAlive(false);
    expect(fpga.output('PWM.MXP0')).toBe(0);
    expect(status(fpga)).toMatchObject({ PowerAlive: false, PowerDisableCount: 1 });
    fpga.watchdog.setPowerAlive(true);
    feeder.feed();
    expect(fpga.output('PWM.MXP0')).toBe(1200);
  });

  it('indicators are written only by the FPGA side and controls only by the HAL side', () => {
    const { fpga } = rig();
    expect(() =>
      fpga.registers.write(
        'SysWatchdog.Status',
        { SystemActive: true, PowerAlive: true, SysDisableCount: 0, PowerDisableCount: 0 },
        'hal',
      ),
    ).toThrow(RegisterAccessError);
    expect(() => fpga.registers.write('PWM.Hdr0', 1500, 'fpga')).toThrow(RegisterAccessError);
    expect(() => fpga.registers.write('PWM.Hdr0', 5000, 'hal')).toThrow(RangeError); // uint (12)
    fpga.setUserButton(true);
    expect(fpga.registers.read('UserButton')).toBe(true);
  });

  it('the seeded 2019 fault kills at the rate of a zero mask times a zero answer (1 in 65,536)', () => {
    const feeds = 1 << 19;
    const run = (fault: boolean, mask: 'random' | 'random-with-zero') => {
      let now = 0;
      const fpga = new Fpga({ zeroResponseFault: fault, seed: 42, clock: () => now });
      const feeder = new WatchdogFeeder(fpga.registers, { mask, seed: 9 });
      let kills = 0;
      for (let i = 0; i < feeds; i++) {
        now += 20;
        if (!feeder.feed()) kills++;
      }
      return { kills, faults: fpga.watchdog.counts.fault };
    };
    const faulty = run(true, 'random-with-zero');
    expect(faulty.kills).toBe(faulty.faults); // every kill is the fault
    // Expected 2^19 / 2^16 = 8; a Poisson(8) count lies in 2-20 with probability > 0.996.
    expect(faulty.kills).toBeGreaterThanOrEqual(2);
    expect(faulty.kills).toBeLessThanOrEqual(20);
    console.log(`2019 fault: ${faulty.kills} kills in ${feeds} feeds (expected ${feeds / 65536})`);
    // Same HAL on a fixed FPGA, or a HAL that never uses a zero mask: no kills at all.
    expect(run(false, 'random-with-zero').kills).toBe(0);
    expect(run(true, 'random').kills).toBe(0);
  });
});
