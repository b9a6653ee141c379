// A restarted server reads its newest recording back (issue 22): the history and the story as
// they were (a brownout's moment and alarm), only the part within the history; an old or a
// damaged recording is skipped with a line, never a crash.
import { mkdtempSync, rmSync, utimesSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import {
  type DslogEntry,
  dslogStatusByte,
  encodeDslogEntry,
  encodeDslogHeader,
  unixMsToLabview,
} from '@frc-sim/proto';
import { afterEach, describe, expect, it } from 'vitest';
import { Hub } from '../hub/hub.js';
import { pickUpLastRecording } from './last-recording.js';

const folders: string[] = [];
afterEach(() => {
  for (const f of folders.splice(0)) rmSync(f, { recursive: true, force: true });
});
const folder = () => {
  const f = mkdtempSync(join(tmpdir(), 'frc-last-recording-'));
  folders.push(f);
  return f;
};

/** A recording of `seconds` from `startMs`, enabled teleop, a brownout at `brownoutS`. */
function recording(startMs: number, seconds: number, brownoutS: number): Uint8Array {
  const entry = (brownout: boolean): DslogEntry =>
    ({
      tripMs: 2,
      lostRaw: 0,
      battery: brownout ? 6.2 : 12.3,
      cpuPercent: 40,
      status: dslogStatusByte({ robotTeleop: true, dsTeleop: true, brownout }),
      canPercent: 30,
      wifiDb: 40,
      bandwidthMbps: 1,
      pd: { type: 'none' },
    }) as DslogEntry;
  const good = encodeDslogEntry(entry(false));
  const bad = encodeDslogEntry(entry(true));
  const count = seconds * 50;
  const out = new Uint8Array(20 + count * good.length);
  out.set(encodeDslogHeader(unixMsToLabview(startMs)));
  for (let i = 0; i < count; i++) {
    const s = i / 50;
    out.set(s >= brownoutS && s < brownoutS + 0.3 ? bad : good, 20 + i * good.length);
  }
  return out;
}
const now = Date.UTC(2026, 11, 20, 18, 0, 0);
const write = (dir: string, name: string, bytes: Uint8Array, mtimeMs: number) => {
  const path = join(dir, name);
  writeFileSync(path, bytes);
  utimesSync(path, mtimeMs / 1000, mtimeMs / 1000);
};

describe('the last recording, read back', () => {
  it('puts the newest one within the history into the hub: samples, the brownout, its alarm', () => {
    const dir = folder();
    // An older session, and the one that was going when the server stopped 30 s ago.
    write(dir, 'old.dslog', recording(now - 3_600_000, 60, 10), now - 3_540_000);
    write(dir, 'last.dslog', recording(now - 150_000, 120, 100), now - 30_000);
    const hub = new Hub({ historySeconds: 600 });
    const picked = pickUpLastRecording(hub, dir, { historyMs: 600_000, maxBytes: 1 << 26, now });
    expect(picked).toMatchObject({ file: 'last.dslog', from: now - 150_000, to: now - 30_000 });
    expect(hub.historyLength).toBe(6000);
    const story = hub.snapshot().story;
    const brownouts = story.timeline.moments.filter((m) => m.kind === 'brownout');
    expect(brownouts.map((m) => [m.t, m.endT])).toEqual([[now - 50_000, now - 49_700]]);
    expect(story.alarms.latched.find((a) => a.kind === 'brownout')).toMatchObject({
      count: 1,
      firstT: now - 50_000,
    });
    expect(story.since).toBe(now - 150_000);
    expect(hub.snapshot().latest.sample?.source).toBe('recording');
  });

  it('only the part within the history', () => {
    const dir = folder();
    write(dir, 'long.dslog', recording(now - 1_000_000, 990, 5), now - 10_000);
    const hub = new Hub({ historySeconds: 600 });
    const picked = pickUpLastRecording(hub, dir, { historyMs: 600_000, maxBytes: 1 << 26, now });
    expect(picked?.from).toBe(now - 10_000 - 600_000);
    expect(hub.historyLength).toBe(30_000);
    // The brownout 5 s in is older than the history: not in this story.
    expect(hub.snapshot().story.timeline.moments.some((m) => m.kind === 'brownout')).toBe(false);
  });

  it('skips one that ended before the history, one too big, and a damaged one (with a line)', () => {
    const dir = folder();
    write(dir, 'stale.dslog', recording(now - 2_000_000, 60, 10), now - 1_900_000);
    const hub = new Hub();
    const said: string[] = [];
    const options = {
      historyMs: 600_000,
      maxBytes: 1 << 26,
      now,
      warn: (l: string) => said.push(l),
    };
    expect(pickUpLastRecording(hub, dir, options)).toBeNull();
    write(dir, 'big.dslog', recording(now - 60_000, 50, 10), now - 5000);
    expect(pickUpLastRecording(hub, dir, { ...options, maxBytes: 1000 })).toBeNull();
    write(dir, 'damaged.dslog', new Uint8Array(300).fill(0xee), now - 1000);
    expect(pickUpLastRecording(hub, dir, options)).toBeNull();
    expect(pickUpLastRecording(hub, join(dir, 'not-there'), options)).toBeNull();
    expect(hub.historyLength).toBe(0);
    expect(said).toHaveLength(2);
    expect(said[0]).toMatch(/big\.dslog is over --max-log-bytes/);
    expect(said[1]).toMatch(/damaged\.dslog could not be read back \(.+\); starting without it/);
  });
});
