// Picks the view; nothing else. Hidden views are not mounted, so they cost nothing.
import { useEffect, useState } from 'react';
import { useStore, useStoreObject } from './react/use-store.js';
import { Console } from './views/console/Console.js';
import { Field } from './views/field/Field.js';
import { Header, ReplayBar } from './views/header/Header.js';
import { Logs } from './views/logs/Logs.js';
import { Overview } from './views/overview/Overview.js';
import { jumps } from './views/overview/WindowBar.js';
import { Packets } from './views/packets/Packets.js';
import { Power } from './views/power/Power.js';
import { Robot } from './views/robot/Robot.js';

export const views = ['overview', 'power', 'console', 'robot', 'logs', 'field', 'packets'] as const;
type View = (typeof views)[number];

/**
 * How many px of this window the FIRST DS covers when it docks at the bottom of the screen
 * (its dashboard line's dockedHeight, in CSS px): the window's bottom edge below the DS's top.
 */
function useDockedOverlap(): number {
  const docked = useStore((st) => st.dsStatus?.dockedHeight ?? 0);
  const [overlap, setOverlap] = useState(0);
  useEffect(() => {
    const measure = () => {
      const dsTop = window.screen.height - docked;
      const bottom = window.screenY + window.outerHeight;
      setOverlap(docked > 0 ? Math.max(0, Math.min(window.innerHeight / 2, bottom - dsTop)) : 0);
    };
    measure();
    window.addEventListener('resize', measure);
    return () => window.removeEventListener('resize', measure);
  }, [docked]);
  return overlap;
}

export function App() {
  const store = useStoreObject();
  const overlap = useDockedOverlap();
  const [view, setView] = useState<View>('overview');
  const [dark, setDark] = useState(
    () => window.matchMedia?.('(prefers-color-scheme: dark)').matches ?? false,
  );
  const [help, setHelp] = useState(false);
  useEffect(() => {
    document.body.className = dark ? 'dark' : 'light';
  }, [dark]);
  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      if (e.target instanceof HTMLInputElement) return;
      const n = Number(e.key);
      if (n >= 1 && n <= views.length) setView(views[n - 1]);
      else if (e.key === 't') setDark((d) => !d);
      else if (e.key === '?') setHelp((h) => !h);
      else if (e.key === 'Escape') store.setCursor(null);
      else {
        const jump = jumps.find(([, , key]) => key === e.key.toLowerCase());
        if (jump) store.jumpToNext(jump[0], e.shiftKey ? -1 : 1);
      }
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [store]);
  return (
    <div
      className="app"
      data-docked-overlap={overlap}
      // Above a docked FIRST DS: the page ends where the DS begins.
      style={overlap > 0 ? { height: `calc(100vh - ${overlap}px)` } : undefined}
    >
      <Header />
      <ReplayBar />
      <nav>
        {views.map((v, i) => (
          <button
            key={v}
            type="button"
            className={v === view ? 'active' : ''}
            onClick={() => setView(v)}
            title={`key ${i + 1}`}
          >
            {v}
          </button>
        ))}
        <button type="button" onClick={() => setDark(!dark)}>
          {dark ? 'light' : 'dark'}
        </button>
        <button type="button" onClick={() => setHelp(!help)}>
          ?
        </button>
      </nav>
      {help && (
        <div className="help" role="dialog">
          Keys: 1-{views.length} views ({views.join(', ')}), m / b / e the next match, brownout,
          error (with shift the previous), Esc clears the cursor, t theme, ? this help.
        </div>
      )}
      <main>
        {view === 'overview' && <Overview />}
        {view === 'power' && <Power />}
        {view === 'console' && <Console />}
        {view === 'robot' && <Robot />}
        {view === 'logs' && <Logs onOpened={() => setView('overview')} />}
        {view === 'field' && <Field />}
        {view === 'packets' && <Packets />}
      </main>
    </div>
  );
}
