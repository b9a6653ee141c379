// npm run bench [filter]: runs every benchmark whose name contains the filter; prints figures.
import { runCodecBench } from './codec.js';
import { runDashboardBench } from './dashboard.js';
import { runDsSimBench } from './ds-sim.js';
import { runDslogBench } from './dslog.js';
import { runFpgaBench } from './fpga.js';
import { runRioSimBench } from './rio-sim.js';
import { runServerBench } from './server.js';

const benches: Record<string, () => void | Promise<void>> = {
  codec: runCodecBench,
  dslog: runDslogBench,
  fpga: runFpgaBench,
  'rio-sim': runRioSimBench,
  'ds-sim': runDsSimBench,
  server: runServerBench,
  dashboard: runDashboardBench,
};

const filter = process.argv[2] ?? '';
console.log(`# frc-sim benchmarks (node ${process.version}, ${process.platform}/${process.arch})`);
for (const [name, run] of Object.entries(benches)) {
  if (!name.includes(filter)) continue;
  console.log(`\n# ${name}`);
  await run();
}
