// Open a log pair by drag-and-drop or from the server's --logs folder; the same views play it.
import { useEffect, useState } from 'react';
import { downloadText } from '../../download.js';
import { useStore, useStoreObject } from '../../react/use-store.js';
import { duration, localDateTime } from '../../store/format.js';
import { linkColumns } from '../../store/store.js';
import { importLogFiles, toCsv } from './import-logs.js';

interface ListedLog {
  name: string;
  kind?: 'wpilog';
  start?: string;
  seconds?: number;
  robot?: boolean;
  match?: { matchType: string; matchNumber: number } | null;
  error?: string;
  /** A FIRST DS session of rotated files: each file, in time order. */
  files?: string[];
}

/** 'Qualification 12', 'Practice 3': a match as a drive team says it; '-' for none. */
const matchName = (m: ListedLog['match']) =>
  m ? `${m.matchType.charAt(0).toUpperCase()}${m.matchType.slice(1)} ${m.matchNumber}` : '-';

/** A listed log's start as local time ('' when the server could not read it). */
const startOf = (l: ListedLog) => (l.start ? localDateTime(Date.parse(l.start)) : '');

/** Newest first; the logs the server could not read last. */
const newestFirst = (a: ListedLog, b: ListedLog) =>
  (b.start ? Date.parse(b.start) : Number.NEGATIVE_INFINITY) -
    (a.start ? Date.parse(a.start) : Number.NEGATIVE_INFINITY) || a.name.localeCompare(b.name);

export function Logs({ onOpened }: { onOpened: () => void }) {
  const store = useStoreObject();
  const utc = useStore((s) => s.utc);
  const [listed, setListed] = useState<ListedLog[] | null>(null);
  const [status, setStatus] = useState('');
  useEffect(() => {
    fetch('/api/logs')
      .then((r) => (r.ok ? r.json() : { logs: [] }))
      .then((j) => setListed([...(j.logs as ListedLog[])].sort(newestFirst)))
      .catch(() => setListed([]));
  }, []);
  // The summary stays above the views for the whole replay (the header's replay line).
  const open = (events: Parameters<typeof store.loadReplay>[0], label: string) => {
    store.loadReplay(events, label);
    setStatus(label);
    onOpened();
  };
  const openFiles = async (list: FileList | null) => {
    try {
      const files = await Promise.all(
        [...(list ?? [])].map(async (f) => ({
          name: f.name,
          bytes: new Uint8Array(await f.arrayBuffer()),
          lastModified: f.lastModified,
        })),
      );
      const log = importLogFiles(files);
      open(
        log.events,
        `${log.name}: ${log.entries} ${log.name.endsWith('.wpilog') ? 'values' : 'entries'} from ${localDateTime(Date.parse(log.start))}${log.problems.length ? `; ${log.problems.join('; ')}` : ''}`,
      );
    } catch (error) {
      setStatus((error as Error).message);
    }
  };
  // A log of the server's folder: its events, or the server's words when it could not send them
  // all (a refusal, or a replay that stopped part way: what came is still shown).
  const openListed = async (l: ListedLog) => {
    try {
      const answer = await (await fetch(`/api/replay/${encodeURIComponent(l.name)}`)).json();
      const label = `${l.name}: ${duration(l.seconds)} from ${startOf(l) || '?'}${l.match ? `, ${matchName(l.match)}` : ''}`;
      if (!Array.isArray(answer.events))
        return setStatus(`${l.name}: ${answer.error ?? 'not sent'}`);
      const skipped = answer.skippedCount ? `; ${answer.skippedCount} values skipped` : '';
      open(answer.events, `${label}${skipped}${answer.error ? `; ${answer.error}` : ''}`);
    } catch (error) {
      setStatus(`${l.name}: ${(error as Error).message}`);
    }
  };
  // The range the shared window shows, as CSV.
  const exportCsv = () => {
    const rows = store.link.between(...store.range(), Number.POSITIVE_INFINITY, false);
    downloadText(toCsv(rows, linkColumns), 'dslog.csv', 'text/csv');
  };
  return (
    <section className="logs">
      <label
        className="dropzone"
        data-testid="dropzone"
        onDragOver={(e) => e.preventDefault()}
        onDrop={(e) => {
          e.preventDefault();
          void openFiles(e.dataTransfer.files);
        }}
      >
        Drop a .dslog and its .dsevents (NI DS) or a .wpilog (FIRST DS) here, or pick them:{' '}
        <input
          type="file"
          multiple
          accept=".dslog,.dsevents,.wpilog"
          data-testid="log-files"
          onChange={(e) => void openFiles(e.target.files)}
        />
      </label>
      <p data-testid="log-status">{status}</p>
      <button type="button" onClick={exportCsv}>
        export CSV
      </button>
      <h2>Server log folder</h2>
      {listed === null ? (
        <p>loading...</p>
      ) : listed.length === 0 ? (
        <p>No folder (start frc-dashboard with --logs DIR).</p>
      ) : (
        <div className="log-list-box">
          <table className="log-list" data-testid="log-list">
            <thead>
              <tr>
                <th>start ({utc ? 'UTC' : 'local time'})</th>
                <th>length</th>
                <th>match</th>
                <th>robot</th>
                <th>Driver Station</th>
                <th />
              </tr>
            </thead>
            <tbody>
              {listed.map((l) =>
                l.error ? (
                  // A log the server could not read: its name and why, styled as an error.
                  <tr key={l.name} className="log-error">
                    <td colSpan={6}>
                      {l.name}: {l.error}
                    </td>
                  </tr>
                ) : (
                  <tr key={l.name}>
                    <td>{startOf(l)}</td>
                    <td>{duration(l.seconds)}</td>
                    <td>{matchName(l.match)}</td>
                    <td>{l.robot ? 'robot' : 'no robot'}</td>
                    <td>
                      {l.kind === 'wpilog'
                        ? `FIRST DS${l.files ? ` (${l.files.length} files: one session)` : ''}`
                        : 'NI DS'}
                    </td>
                    <td>
                      <button type="button" onClick={() => void openListed(l)}>
                        open {l.name}
                      </button>
                    </td>
                  </tr>
                ),
              )}
            </tbody>
          </table>
        </div>
      )}
    </section>
  );
}
