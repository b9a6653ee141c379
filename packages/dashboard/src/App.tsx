// Picks the view; nothing else. Hidden views are not mounted, so they cost nothing.
import { useEffect, useState } from 'react';
import { Console } from './views/console/Console.js';
import { Field } from './views/field/Field.js';
import { Header } from './views/header/Header.js';
import { Logs } from './views/logs/Logs.js';
import { Overview } from './views/overview/Overview.js';
import { Packets } from './views/packets/Packets.js';
import { Power } from './views/power/Power.js';
import { Robot } from './views/robot/Robot.js';

export const views = ['overview', 'power', 'console', 'robot', 'logs', 'field', 'packets'] as const;
type View = (typeof views)[number];

export function App() {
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
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, []);
  return (
    <div className="app">
      <Header />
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
          Keys: 1-{views.length} views ({views.join(', ')}), t theme, ? this help.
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
