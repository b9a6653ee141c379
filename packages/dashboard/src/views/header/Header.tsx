// Always visible: DS / comms / code / FMS lights, mode and enable, e-stop, brownout, the battery
// large (red under 7 V), match and time left, and the WebSocket's state.
import { useStore, useStoreObject } from '../../react/use-store.js';
import type { Alarm } from '../../store/alarms.js';
import { clockMs } from '../../store/format.js';

/** The time as every view says it, to the second. */
const clock = (t: number) => clockMs(t).slice(0, 8);

/** One latched alarm: what, how often, when last; click to see it, the tick to acknowledge. */
function AlarmBadge({ alarm }: { alarm: Alarm }) {
  const store = useStoreObject();
  return (
    <span
      className={`alarm-badge ${alarm.severity}`}
      data-alarm={alarm.kind}
      data-first-t={alarm.firstT}
      data-last-t={alarm.lastT}
    >
      <button type="button" title="show when it happened" onClick={() => store.jumpTo(alarm.lastT)}>
        {alarm.label}
        {alarm.count > 1 ? ` x${alarm.count}` : ''} {clock(alarm.lastT)}
      </button>
      <button
        type="button"
        aria-label={`acknowledge ${alarm.label}`}
        onClick={() => store.acknowledgeAlarm(alarm.kind)}
      >
        ✓
      </button>
    </span>
  );
}

const Light = ({ on, label }: { on: boolean; label: string }) => (
  <span className={`light ${on ? 'on' : 'off'}`} title={label}>
    ● {label}
  </span>
);

export function Header() {
  const s = useStore((st) => ({
    sample: st.sample,
    connection: st.connection,
    match: st.match,
    field: st.field,
    dsStatus: st.dsStatus,
    alarms: st.alarms,
  }));
  const sample = s.sample;
  // Which Driver Station this is: its status line says, else the source of its samples.
  const ds =
    s.dsStatus?.driverStation ??
    (sample?.source === 'first-ds' ? 'first' : sample?.source === 'ds-ports' ? 'ni' : null);
  const battery = sample?.comms ? sample.battery : null;
  // Time left only while the field runs a match (not "0 s" before one starts).
  const running = s.field && s.field.phase !== 'pre' && s.field.phase !== 'post';
  const remaining = running ? s.field?.remainingSeconds : undefined;
  return (
    <header className="header">
      <Light
        on={s.connection === 'open' || s.connection === 'replay'}
        label={s.connection === 'replay' ? 'replay' : 'server'}
      />
      {ds && (
        <span className="driver-station" data-testid="driver-station">
          {ds === 'first' ? 'FIRST DS' : 'NI DS'}
          {s.dsStatus?.station ? ` ${s.dsStatus.station}` : ''}
        </span>
      )}
      <Light on={Boolean(sample?.comms)} label="comms" />
      <Light on={Boolean(sample?.robotCode)} label="robot code" />
      {/* FMS: the DS says so, or this server's field has a DS on it (not the field alone). */}
      <Light
        on={Boolean(s.dsStatus?.fmsConnected || s.field?.stations.some((st) => st.dsConnected))}
        label="FMS"
      />
      <span className="mode" data-testid="mode">
        {sample ? `${sample.mode} ${sample.enabled ? 'enabled' : 'disabled'}` : 'no robot'}
      </span>
      {sample?.estop && <span className="alarm">E-STOP</span>}
      {sample?.brownout && <span className="alarm">BROWNOUT</span>}
      <span
        className={`battery ${battery !== null && battery < 7 ? 'low' : ''}`}
        data-testid="battery"
      >
        {battery === null ? '--.-- V' : `${battery.toFixed(2)} V`}
      </span>
      {s.match && s.match.matchType !== 'none' && (
        <span className="match">
          {s.match.competition} {s.match.matchType} {s.match.matchNumber ?? ''}
        </span>
      )}
      {remaining !== undefined && <span className="remaining">{remaining} s</span>}
      {s.alarms.length > 0 && (
        <span className="alarms" data-testid="alarms">
          {s.alarms.map((a) => (
            <AlarmBadge key={a.kind} alarm={a} />
          ))}
        </span>
      )}
      <span className={`connection ${s.connection}`}>{s.connection}</span>
      {s.connection === 'replay' && (
        <button type="button" onClick={() => location.reload()}>
          back to live
        </button>
      )}
    </header>
  );
}

/** In a replay: what was opened (entries, start, problems) and which moment the views show. */
export function ReplayBar() {
  const { summary, cursor, replaying } = useStore((st) => ({
    summary: st.replaySummary,
    cursor: st.cursor,
    replaying: st.connection === 'replay',
  }));
  if (!replaying) return null;
  const at = cursor === null ? 'the end of the log' : clockMs(cursor);
  return (
    <div className="replay-bar" data-testid="replay-summary" title={summary ?? ''}>
      Replay, showing {at}
      {summary ? ` | ${summary}` : ''}
    </div>
  );
}
