// npm run bench [filter]: runs every benchmark whose name contains the filter; prints figures.
// Each bench's module is loaded when it runs, not all at start: a figure is taken in a process
// holding what its own bench needs (with ws and DuckDB loaded too, the codec's loops measured
// about a quarter slower, though they call neither).
const benches: Record<string, () => Promise<void>> = {
  codec: async () => (await import('./codec.js')).runCodecBench(),
  dslog: async () => (await import('./dslog.js')).runDslogBench(),
  wpilog: async () => (await import('./wpilog.js')).runWpilogBench(),
  fpga: async () => (await import('./fpga.js')).runFpgaBench(),
  'rio-sim': async () => (await import('./rio-sim.js')).runRioSimBench(),
  'ds-sim': async () => (await import('./ds-sim.js')).runDsSimBench(),
  server: async () => (await import('./server.js')).runServerBench(),
  dashboard: async () => (await import('./dashboard.js')).runDashboardBench(),
  attack: async () => (await import('./attack.js')).runAttackBench(),
  season: async () => (await import('./season.js')).runSeasonBench(),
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
