// The user's SQL over the season tables, the named reports, the Parquet export, and the three
// ways a result is printed (a table to read, CSV, one JSON object per line).
import { mkdirSync } from 'node:fs';
import { DuckDBTypeId } from '@duckdb/node-api';
import type { SeasonDb } from './database.js';

/** Integer types DuckDB's JSON gives as strings (they may pass 2^53): numbers when exact. */
const wideIntegers = new Set([
  DuckDBTypeId.BIGINT,
  DuckDBTypeId.UBIGINT,
  DuckDBTypeId.HUGEINT,
  DuckDBTypeId.UHUGEINT,
]);

export interface Result {
  columns: string[];
  rows: unknown[][];
}

/** Values as JSON: timestamps as text in UTC, big integers as numbers when exact. */
export async function runQuery(
  db: SeasonDb,
  sql: string,
  values: (string | number | null)[] = [],
): Promise<Result> {
  const reader = await db.connection.runAndReadAll(sql, values);
  const objects = reader.getRowObjectsJson();
  const columns = reader.columnNames();
  const wide = reader.columnTypes().map((t) => wideIntegers.has(t.typeId));
  const value = (v: unknown, i: number) => {
    if (!wide[i] || typeof v !== 'string') return v ?? null;
    const n = Number(v);
    return Number.isSafeInteger(n) ? n : v;
  };
  return { columns, rows: objects.map((o) => columns.map((c, i) => value(o[c], i))) };
}

/** The common questions, by name: `frc-season report NAME`. */
export const reports: Record<string, { about: string; sql: string }> = {
  brownouts: {
    about: 'every log with a brownout: when, which match, how many sags, how long, how low',
    sql: `SELECT strftime(start_utc, '%Y-%m-%d %H:%M') AS start_utc, event, match_type, match_number,
        brownouts, round(brownout_s, 2) AS brownout_s, round(min_battery_v, 2) AS min_battery_v,
        battery, path
      FROM logs WHERE brownouts > 0 ORDER BY start_utc`,
  },
  batteries: {
    about: 'each labelled battery across the season: logs, its lowest and typical sag, amp-hours',
    sql: `SELECT battery, count(*) AS logs, round(min(min_battery_v), 2) AS lowest_v,
        round(median(min_battery_v), 2) AS median_lowest_v, round(sum(amp_hours), 2) AS amp_hours,
        sum(brownouts) AS brownouts
      FROM logs WHERE battery IS NOT NULL GROUP BY battery ORDER BY lowest_v`,
  },
  events: {
    about: 'each event: logs, matches, brownouts, lost packets, errors',
    sql: `SELECT coalesce(event, '(no event)') AS event, count(*) AS logs,
        count(match_number) AS matches, sum(brownouts) AS brownouts,
        round(avg(lost_packets_pct), 2) AS lost_packets_pct, sum(errors) AS errors,
        strftime(min(start_utc), '%Y-%m-%d') AS first, strftime(max(start_utc), '%Y-%m-%d') AS last
      FROM logs GROUP BY 1 ORDER BY first`,
  },
  errors: {
    about: 'the errors that came back: each message, how often, in how many logs, first and last',
    sql: `SELECT message, count(*) AS times, count(DISTINCT path) AS logs,
        strftime(min(time_utc), '%Y-%m-%d %H:%M') AS first, strftime(max(time_utc), '%Y-%m-%d %H:%M') AS last
      FROM console WHERE level = 'error' GROUP BY message ORDER BY times DESC, message LIMIT 50`,
  },
};

const quote = (path: string) => `'${path.replaceAll("'", "''")}'`;

/** `<dir>/logs/` and `<dir>/console/` as Parquet, hive-partitioned by event (NULL: its own). */
export async function exportParquet(db: SeasonDb, dir: string): Promise<void> {
  mkdirSync(dir, { recursive: true });
  const c = db.connection;
  await c.run(
    `COPY (SELECT * FROM logs) TO ${quote(`${dir}/logs`)} (FORMAT parquet, PARTITION_BY (event), OVERWRITE_OR_IGNORE)`,
  );
  await c.run(
    `COPY (SELECT c.*, l.event FROM console c JOIN logs l USING (path)) TO ${quote(`${dir}/console`)} (FORMAT parquet, PARTITION_BY (event), OVERWRITE_OR_IGNORE)`,
  );
}

const cell = (v: unknown) =>
  v === null || v === undefined ? '' : typeof v === 'object' ? JSON.stringify(v) : String(v);

export function formatTable({ columns, rows }: Result): string {
  // One line per row: a message's newlines and runs of spaces read as one space.
  const text = rows.map((r) => r.map((v) => cell(v).replace(/\s+/g, ' ')));
  const widths = columns.map((c, i) =>
    Math.max(c.length, ...text.map((r) => Math.min(60, r[i].length))),
  );
  const line = (cells: string[]) =>
    cells
      .map((v, i) => (v.length > 60 ? `${v.slice(0, 57)}...` : v).padEnd(widths[i]))
      .join('  ')
      .trimEnd();
  return [line(columns), line(widths.map((w) => '-'.repeat(w))), ...text.map(line)].join('\n');
}

/** RFC 4180: a field with a comma, quote or newline is quoted, its quotes doubled. */
export function formatCsv({ columns, rows }: Result): string {
  const field = (v: unknown) => {
    const s = cell(v);
    return /[",\n\r]/.test(s) ? `"${s.replaceAll('"', '""')}"` : s;
  };
  return [columns.map(field).join(','), ...rows.map((r) => r.map(field).join(','))].join('\n');
}

export function formatJsonLines(result: Result): string {
  return rowObjects(result)
    .map((r) => JSON.stringify(r))
    .join('\n');
}

/** A result as one object per row. */
export const rowObjects = ({ columns, rows }: Result): Record<string, unknown>[] =>
  rows.map((r) => Object.fromEntries(columns.map((c, i) => [c, r[i]])));
