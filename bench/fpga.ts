// bench/fpga: watchdog feeds per second and register reads/writes per second, 1x/10x/100x.
import { Fpga, WatchdogFeeder } from '@frc-sim/fpga-sim';
import { peakMemory, printTable, type Row, scaled } from './harness.js';

export function runFpgaBench(): void {
  let now = 0;
  const fpga = new Fpga({ clock: () => now });
  const feeder = new WatchdogFeeder(fpga.registers, { seed: 3 });
  const regs = fpga.registers;
  const leds = { Comm: 1, Mode: 2, RSL: true };
  const strip = (rows: Row[]) => rows.map(({ 'MB/s': _mb, ...r }) => r);
  const rows: Row[] = [
    ...strip(
      scaled('watchdog feed (steps 2-6)', 10_000, 0, () => {
        now += 20;
        feeder.feed();
      }),
    ),
    ...strip(scaled('read PWM.Hdr0 (uint 12) by name', 100_000, 0, () => regs.read('PWM.Hdr0'))),
    ...strip(
      scaled('write PWM.Hdr0 by name', 100_000, 0, (i) => regs.write('PWM.Hdr0', i & 0xfff, 'hal')),
    ),
    ...strip(scaled('read word by offset 0x180f2', 100_000, 0, () => regs.readWord(0x180f2))),
    ...strip(
      scaled('write LEDs cluster (3 fields)', 100_000, 0, () => regs.write('LEDs', leds, 'hal')),
    ),
    ...strip(scaled('read LEDs cluster', 100_000, 0, () => regs.read('LEDs'))),
    ...strip(
      scaled('gated output PWM.Hdr0 (watchdog check)', 100_000, 0, () => fpga.output('PWM.Hdr0')),
    ),
  ];
  printTable('fpga: watchdog and registers', rows);
  const mem = peakMemory();
  console.log(`\npeak RSS ${mem.rssMiB} MiB, peak heap ${mem.heapMiB} MiB`);
}
