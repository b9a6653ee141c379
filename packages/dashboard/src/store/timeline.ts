// The events a drive team or CSA looks for in a log (issue 12): matches (the field takes over and
// enables auto), mode changes, brownouts, errors and warnings, in time order, so "the next match"
// or "the next brownout" is one click in a 2-hour log.
import type { ConsoleEntry, StoreState } from './store.js';

export type TimelineKind = 'match' | 'mode' | 'brownout' | 'error' | 'warning';
export interface TimelineEvent {
  t: number;
  kind: TimelineKind;
  label: string;
}

/** Every event, oldest first. A match starts where autonomous follows a disabled stretch. */
export function timelineEvents(
  state: Pick<StoreState, 'modeBands' | 'brownouts'>,
  console: readonly ConsoleEntry[],
): TimelineEvent[] {
  const out: TimelineEvent[] = [];
  state.modeBands.forEach(([t, mode], i) => {
    const before = state.modeBands[i - 1]?.[1];
    if (mode === 'autonomous' && (before === undefined || before === 'disabled'))
      out.push({ t, kind: 'match', label: 'match start (autonomous)' });
    out.push({ t, kind: 'mode', label: mode });
  });
  for (const t of state.brownouts) out.push({ t, kind: 'brownout', label: 'brownout' });
  for (const c of console)
    if (c.level === 'error' || c.level === 'warning')
      out.push({ t: c.t, kind: c.level, label: c.message.slice(0, 80) });
  return out.sort((a, b) => a.t - b.t);
}

/** The first event of a kind after t (or before it, going back); null when there is none. */
export function nextEvent(
  events: readonly TimelineEvent[],
  kind: TimelineKind,
  t: number,
  direction: 1 | -1,
): TimelineEvent | null {
  if (direction === 1) return events.find((e) => e.kind === kind && e.t > t) ?? null;
  for (let i = events.length - 1; i >= 0; i--)
    if (events[i].kind === kind && events[i].t < t) return events[i];
  return null;
}
