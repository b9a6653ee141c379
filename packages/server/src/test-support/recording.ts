// A recording as frc-dashboard --record leaves it, for the tests that read one back: enabled
// teleop with a 0.3 s brownout (6.2 V), 50 entries a second.
import {
  type DslogEntry,
  dslogStatusByte,
  encodeDslogEntry,
  encodeDslogHeader,
  unixMsToLabview,
} from '@frc-sim/proto';

/** A recording of `seconds` from `startMs`, enabled teleop, a brownout at `brownoutS`. */
export function recording(startMs: number, seconds: number, brownoutS: number): Uint8Array {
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
