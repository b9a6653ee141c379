// Always visible: DS / comms / code / FMS lights, mode and enable, e-stop, brownout, the battery
// large (red under 7 V), match and time left, and the WebSocket's state.
import { useStore } from '../../react/use-store.js';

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
  }));
  const sample = s.sample;
  // Which Driver Station this is: its status line says, else the source of its samples.
  const ds =
    s.dsStatus?.driverStation ??
    (sample?.source === 'first-ds' ? 'first' : sample?.source === 'ds-ports' ? 'ni' : null);
  const battery = sample?.comms ? sample.battery : null;
  const remaining = s.field?.remainingSeconds;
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
      <Light on={Boolean(s.dsStatus?.fmsConnected || s.field)} label="FMS" />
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
      {s.match && (
        <span className="match">
          {s.match.competition} {s.match.matchType} {s.match.matchNumber ?? ''}
        </span>
      )}
      {remaining !== undefined && <span className="remaining">{remaining} s</span>}
      <span className={`connection ${s.connection}`}>{s.connection}</span>
      {s.connection === 'replay' && (
        <button type="button" onClick={() => location.reload()}>
          back to live
        </button>
      )}
    </header>
  );
}
