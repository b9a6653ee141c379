// A synthetic .dslog of any length (for the benchmarks and the attack tests): a REV PDH log with
// values varying like a match, built fast from 1,000 distinct entries.
import { type DslogEntry, encodeDslogEntry, encodeDslogHeader } from '../index.js';

/** A 2-hour REV PDH log: 360,000 entries of 47 bytes, values varying like a match. */
export function syntheticDslog(entries: number): Uint8Array {
  const start = { seconds: 3730553756, fraction: '0' };
  const entry = (i: number): DslogEntry => ({
    tripMs: (i % 40) * 0.5,
    lostRaw: i % 7,
    battery: 12 + (i % 256) / 256,
    cpuPercent: (i % 180) * 0.5,
    status: 0xdb,
    canPercent: 60,
    wifiDb: 40,
    bandwidthMbps: 1.5,
    pd: {
      type: 'rev',
      canId: 1,
      currents: Array.from({ length: 24 }, (_, c) => ((i + c) % 200) / (c < 20 ? 8 : 16)),
      flags: 0,
    },
  });
  const one = encodeDslogEntry(entry(0));
  const out = new Uint8Array(20 + entries * one.length);
  out.set(encodeDslogHeader(start));
  // 1,000 distinct entries repeated keeps building fast; decoding cost is the same per entry.
  const distinct = Array.from({ length: 1000 }, (_, i) => encodeDslogEntry(entry(i)));
  for (let i = 0; i < entries; i++) out.set(distinct[i % 1000], 20 + i * one.length);
  return out;
}
