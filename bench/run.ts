// npm run bench [filter]: runs every benchmark whose name contains the filter; prints figures.
import { runAttackBench } from './attack.js';
import { runCodecBench } from './codec.js';
import { runDashboardBench } from './dashboard.js';
import { runDsSimBench } from './ds-sim.js';
import { runDslogBench } from './dslog.js';
import { runFpgaBench } from './fpga.js';
import { runRioSimBench } from './rio-sim.js';
import { runSeasonBench } from './season.js';
import { runServerBench } from './server.js';
import { runWpilogBench } from './wpilog.js';

const benches: Record<string, () => void | Promise<void>> = {
  codec: runCodecBench,
  dslog: runDslogBench,
  wpilog: runWpilogBench,
  fpga: runFpgaBench,
  'rio-sim': runRioSimBench,
  'ds-sim': runDsSimBench,
  server: runServerBench,
  dashboard: runDashboardBench,
  attack: runAttackBench,
  season: runSeasonBench,
};

const filter = process.argv[2] ?? '';
const chosen = Object.entries(benches).filter(([name]) => name.includes(filter));
if (chosen.length === 0) {
  console.error(`no benchmark matches '${filter}'; they are: ${Object.keys(benches).join(', ')}`);
  process.exit(2);
}
console.log(`# frc-sim benchmarks (node ${process.version}, ${process.platform}/${process.arch})`);
console.log(
  `# ${chosen.length} of them; all together take several minutes (npm run bench <name> runs one)`,
);
const started = performance.now();
for (const [i, [name, run]] of chosen.entries()) {
  const t = ((performance.now() - started) / 1000).toFixed(0);
  console.log(`\n# [${i + 1}/${chosen.length}] ${name} (at ${t} s)`);
  await run();
}
console.log(`\n# done in ${((performance.now() - started) / 1000).toFixed(0)} s`);
