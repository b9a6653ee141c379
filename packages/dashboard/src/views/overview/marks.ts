// What the charts draw behind their lines: mode bands, and the moments of the groups switched on,
// only those inside the shared window (a 2-hour log's thousands of errors cost a binary search).
import type { Store } from '../../store/store.js';
import { firstAfter, groupColors, type MomentGroup, momentKinds } from '../../store/timeline.js';

const bandColors: Record<string, string> = {
  autonomous: 'rgba(255, 170, 0, 0.12)',
  teleop: 'rgba(0, 150, 255, 0.10)',
  test: 'rgba(150, 0, 255, 0.10)',
};

/** Enabled stretches as coloured bands (Unix s); disabled is the background. */
export function modeBands(store: Store): { from: number; to: number; color: string }[] {
  const b = store.state.modeBands;
  const end = store.link.lastTime;
  const out: { from: number; to: number; color: string }[] = [];
  b.forEach(([t, mode], i) => {
    const color = bandColors[mode];
    if (color) out.push({ from: t / 1000, to: (b[i + 1]?.[0] ?? end) / 1000, color });
  });
  return out;
}

/** Moments in the window, in their group's colour (Unix s): the groups switched on, or these. */
export function chartMarkers(store: Store, only?: MomentGroup[]): { t: number; color: string }[] {
  const [from, to] = store.range();
  const moments = store.timeline.moments;
  const on = store.state.markerGroups;
  const groups = only ? Object.fromEntries(only.map((g) => [g, on[g]])) : on;
  const out: { t: number; color: string }[] = [];
  for (let i = firstAfter(moments, from - 1); i < moments.length && moments[i].t <= to; i++) {
    const group = momentKinds[moments[i].kind].group;
    if (groups[group]) out.push({ t: moments[i].t / 1000, color: groupColors[group] });
  }
  return out;
}
