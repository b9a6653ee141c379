// The one zoom window every view shares (issue 12): how many seconds it spans and where it ends,
// or that it follows the newest data. Absolute times, so the link, PDP and console, which arrive
// at their own rates, line up; panning stops at the oldest and newest data held.

export interface TimeWindow {
  /** Width in seconds; Infinity shows everything held. */
  seconds: number;
  /** Unix ms it ends at; null follows the newest data (live), or the log's end. */
  end: number | null;
}

export const spans = { '12 s': 12, '1 min': 60, '5 min': 300, all: Number.POSITIVE_INFINITY };
export type SpanName = keyof typeof spans;
/** A jump in the "all" window narrows to this many seconds around the moment. */
export const JUMP_SECONDS = 60;

/** [from, to] in Unix ms, given the data held from `first` to `last` (NaN when there is none). */
export function windowRange(w: TimeWindow, first: number, last: number): [number, number] {
  const to = w.end ?? last;
  return [Number.isFinite(w.seconds) ? to - w.seconds * 1000 : first, to];
}

/** An end kept inside the data: no earlier than one span after the oldest, null at the newest. */
export function clampEnd(end: number, seconds: number, first: number, last: number): number | null {
  if (!Number.isFinite(first) || !Number.isFinite(seconds) || end >= last) return null;
  return Math.max(Math.min(last, first + seconds * 1000), end);
}

/**
 * The window centred on t (a jump), in the same span or JUMP_SECONDS when it shows all. It stops
 * following live: a moment looked at must not slide out of view as new data comes.
 */
export function centredOn(w: TimeWindow, t: number, first: number, last: number): TimeWindow {
  const seconds = Number.isFinite(w.seconds) ? w.seconds : JUMP_SECONDS;
  const end = clampEnd(t + seconds * 500, seconds, first, last);
  return { seconds, end: end ?? (Number.isFinite(last) ? last : null) };
}

/** The window moved by half its span, back (-1) or forward (1). */
export function panned(w: TimeWindow, direction: -1 | 1, first: number, last: number): TimeWindow {
  if (!Number.isFinite(w.seconds)) return w;
  const end = (w.end ?? last) + direction * w.seconds * 500;
  return { ...w, end: clampEnd(end, w.seconds, first, last) };
}

/** Another span about the same centre (a panned window stays where it was looked at). */
export function respanned(w: TimeWindow, seconds: number, first: number, last: number): TimeWindow {
  if (w.end === null || !Number.isFinite(w.seconds)) return { seconds, end: null };
  const centre = w.end - w.seconds * 500;
  return Number.isFinite(seconds)
    ? { seconds, end: clampEnd(centre + seconds * 500, seconds, first, last) }
    : { seconds, end: null };
}

/** The window a drag selected on a chart (at least 1 s wide). */
export function zoomed(fromMs: number, toMs: number, first: number, last: number): TimeWindow {
  const seconds = Math.max(1, (toMs - fromMs) / 1000);
  return { seconds, end: clampEnd(fromMs + seconds * 1000, seconds, first, last) };
}
