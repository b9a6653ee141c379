// The last packets of each stream with hex and the decoded tree, pausable. It polls the server
// only while it is shown (a hidden view is not mounted, so it costs nothing).
import { useEffect, useState } from 'react';

interface Recent {
  t: number;
  hex: string;
  decoded: unknown;
}
type Streams = Record<string, { control: Recent[]; reply: Recent[] } | undefined>;

export function Packets() {
  const [streams, setStreams] = useState<Streams>({});
  const [paused, setPaused] = useState(false);
  const [open, setOpen] = useState<Recent | null>(null);
  useEffect(() => {
    if (paused) return;
    let live = true;
    const poll = () =>
      fetch('/api/packets')
        .then((r) => (r.ok ? r.json() : {}))
        .then((j) => live && setStreams(j))
        .catch(() => {});
    void poll();
    const t = setInterval(poll, 500);
    return () => {
      live = false;
      clearInterval(t);
    };
  }, [paused]);
  const spaced = (hex: string) => hex.replace(/(..)(?!$)/g, '$1 ');
  return (
    <section className="packets">
      <div className="toolbar">
        <button type="button" onClick={() => setPaused(!paused)}>
          {paused ? 'resume' : 'pause'}
        </button>
      </div>
      {Object.entries(streams).map(([source, s]) =>
        (['control', 'reply'] as const).map((stream) => (
          <div key={`${source}-${stream}`}>
            <h2>
              {source}: {stream === 'control' ? 'DS -> roboRIO' : 'roboRIO -> DS'} (last{' '}
              {s?.[stream].length ?? 0})
            </h2>
            <div className="lines" style={{ maxHeight: 200, overflowY: 'auto' }}>
              {(s?.[stream] ?? []).slice(-30).map((p) => (
                <button
                  type="button"
                  className="line"
                  key={`${p.t}-${p.hex}`}
                  onClick={() => setOpen(p)}
                >
                  {spaced(p.hex)}
                </button>
              ))}
            </div>
          </div>
        )),
      )}
      {open && (
        <div className="details" data-testid="packet-tree">
          <button type="button" onClick={() => setOpen(null)}>
            close
          </button>
          <pre>{JSON.stringify(open.decoded, null, 2)}</pre>
        </div>
      )}
    </section>
  );
}
