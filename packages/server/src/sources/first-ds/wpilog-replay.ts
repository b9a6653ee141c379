// Replay of a FIRST DS .wpilog: the DS logs its NT values under `DS:` (FIRST DS docs,
// LoggingKeys.md), so its `DS:/Dscomm/...` topics go through the same FirstDsMap as the live
// source, in time order, decoded with the schemas the log carries. Times: the log's `systemTime`
// entry (WPILib's convention: Unix µs at a log time) places it; without one, the caller's start.
// Runs in the browser too.
import type { Wpilog, WpilogTopic } from '@frc-sim/proto';
import type { EventBody, HubEvent } from '../../wire/schema.js';
import { DSCOMM, FirstDsMap } from './first-ds-map.js';
import { ProtoSchemas } from './proto-schemas.js';

/** `DS:/Dscomm/x`, `NT:/Dscomm/x` and `/Dscomm/x` are all `/Dscomm/x`. */
const dsTopicName = (name: string): string | null => {
  const at = name.indexOf(DSCOMM);
  return at === 0 || (at > 0 && name[at - 1] === ':' && !name.slice(0, at - 1).includes('/'))
    ? name.slice(at)
    : null;
};

const isSchema = (t: WpilogTopic): boolean =>
  ProtoSchemas.isSchemaTopic(t.name.slice(Math.max(0, t.name.indexOf('/.schema/'))), t.type);

export interface WpilogReplayInfo {
  /** Unix ms of log time 0, and where it came from. */
  zeroUnixMs: number;
  clock: 'systemTime' | 'given';
  /** Unix ms of the first and last DS value. */
  startUnixMs: number;
  endUnixMs: number;
  /** Protobuf types the log has values of but no schema for (those values are skipped). */
  missingSchemas: string[];
}

/** Where log time 0 is in Unix ms: from `systemTime`, else `fallbackEndUnixMs` at the first record. */
function clockOf(
  log: Wpilog,
  fallbackEndUnixMs: number,
): Pick<WpilogReplayInfo, 'zeroUnixMs' | 'clock'> {
  const sys = log.topics.find((t) => t.name === 'systemTime' && t.type === 'int64' && t.count > 0);
  if (sys)
    return { zeroUnixMs: (Number(sys.valueAt(0)) - sys.timestamps[0]) / 1000, clock: 'systemTime' };
  return { zeroUnixMs: fallbackEndUnixMs - log.lastUs / 1000, clock: 'given' };
}

/** The log's DS topics, its schemas and its clock. */
export function wpilogReplayInfo(
  log: Wpilog,
  fallbackEndUnixMs = 0,
): WpilogReplayInfo & { topics: WpilogTopic[]; schemas: ProtoSchemas } {
  const schemas = new ProtoSchemas();
  for (const t of log.topics.filter(isSchema))
    for (let i = 0; i < t.count; i++) schemas.add(t.valueAt(i) as Uint8Array);
  const topics = log.topics.filter((t) => t.count > 0 && dsTopicName(t.name) !== null);
  const missingSchemas = [
    ...new Set(
      topics
        .filter((t) => t.type.startsWith('proto:') && !schemas.knows(t.type))
        .map((t) => t.type),
    ),
  ];
  const clock = clockOf(log, fallbackEndUnixMs);
  let first = Number.POSITIVE_INFINITY;
  let last = Number.NEGATIVE_INFINITY;
  for (const t of topics) {
    first = Math.min(first, t.timestamps[0]);
    last = Math.max(last, t.timestamps[t.count - 1]);
  }
  const toMs = (us: number) => clock.zeroUnixMs + us / 1000;
  return {
    ...clock,
    startUnixMs: topics.length ? toMs(first) : clock.zeroUnixMs,
    endUnixMs: topics.length ? toMs(last) : clock.zeroUnixMs,
    missingSchemas,
    topics,
    schemas,
  };
}

/** Value indexes of a topic in time order (the spec allows records out of order). */
function timeOrder(t: WpilogTopic): Uint32Array {
  const order = new Uint32Array(t.count);
  let sorted = true;
  for (let i = 0; i < t.count; i++) {
    order[i] = i;
    if (i > 0 && t.timestamps[i] < t.timestamps[i - 1]) sorted = false;
  }
  return sorted ? order : order.sort((a, b) => t.timestamps[a] - t.timestamps[b] || a - b);
}

/** Whether value a of topic x comes before value b of topic y: by time, then file order. */
function before(x: WpilogTopic, a: number, y: WpilogTopic, b: number): boolean {
  return (
    x.timestamps[a] < y.timestamps[b] ||
    (x.timestamps[a] === y.timestamps[b] && x.records[a] < y.records[b])
  );
}

/**
 * The hub events of a FIRST DS log, one at a time in time order (a merge over its topics, so a
 * 2-hour log is never sorted or held whole), numbered from 1 and stamped with Unix ms.
 */
export function* replayWpilogEvents(log: Wpilog, fallbackEndUnixMs = 0): Generator<HubEvent> {
  const info = wpilogReplayInfo(log, fallbackEndUnixMs);
  const map = new FirstDsMap();
  const topics = info.topics.map((t) => ({
    t,
    name: dsTopicName(t.name) as string,
    order: timeOrder(t),
    next: 0,
  }));
  let n = 0;
  for (;;) {
    // The topic whose next value is earliest (ties: the one written first).
    let best = -1;
    for (let k = 0; k < topics.length; k++) {
      const c = topics[k];
      if (c.next >= c.t.count) continue;
      const b = topics[best];
      if (best < 0 || before(c.t, c.order[c.next], b.t, b.order[b.next])) best = k;
    }
    if (best < 0) return;
    const c = topics[best];
    const i = c.order[c.next++];
    const bestUs = c.t.timestamps[i];
    let value: unknown = c.t.valueAt(i);
    if (c.t.type.startsWith('proto:')) {
      value = info.schemas.decode(c.t.type, value as Uint8Array);
      if (!value) continue; // no schema (listed in missingSchemas) or a damaged payload
    }
    const t = info.zeroUnixMs + bestUs / 1000;
    for (const body of map.apply(c.name, value))
      yield { ...(body as EventBody), n: ++n, t } as HubEvent;
  }
}

/** What a log list shows of a FIRST DS log: its span, whether a robot answered, its match. */
export function wpilogSummary(log: Wpilog, fallbackEndUnixMs = 0) {
  const info = wpilogReplayInfo(log, fallbackEndUnixMs);
  const byName = new Map(info.topics.map((t) => [dsTopicName(t.name), t]));
  const link = byName.get('/Dscomm/Status/Connection/UdpConnAddr');
  const robot = link
    ? Array.from({ length: link.count }, (_, i) => link.valueAt(i)).some((v) => v !== 0n)
    : false;
  const matchTopic = byName.get('/Dscomm/Control/Robot/MatchInfo');
  let match: { matchType: string; matchNumber: number } | null = null;
  if (matchTopic) {
    const events = new FirstDsMap().apply(
      '/Dscomm/Control/Robot/MatchInfo',
      info.schemas.decode(matchTopic.type, matchTopic.valueAt(matchTopic.count - 1) as Uint8Array),
    );
    const m = events.find((e) => e.kind === 'match');
    if (m && m.kind === 'match' && m.matchType !== 'none')
      match = { matchType: m.matchType, matchNumber: m.matchNumber ?? 0 };
  }
  return {
    start: new Date(info.startUnixMs).toISOString(),
    seconds: +((info.endUnixMs - info.startUnixMs) / 1000).toFixed(2),
    robot,
    match,
    missingSchemas: info.missingSchemas,
  };
}
