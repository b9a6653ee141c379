const url = process.argv[2];
const lat = [];
const until = Date.now() + 7000;
while (Date.now() < until) {
  const t = performance.now();
  await (await fetch(url)).text();
  lat.push(performance.now() - t);
  await new Promise((r) => setTimeout(r, 20));
}
lat.sort((a, b) => a - b);
console.log(
  'n',
  lat.length,
  'p50',
  lat[lat.length >> 1].toFixed(1),
  'p99',
  lat[Math.floor(lat.length * 0.99)].toFixed(1),
  'max',
  lat.at(-1).toFixed(1),
);
