// The 6 stations when the server runs --field.
import { useStore } from '../../react/use-store.js';

export function Field() {
  const field = useStore((s) => s.field);
  if (!field)
    return <section className="field">No field: start frc-dashboard with --field.</section>;
  return (
    <section className="field">
      <h2>
        Match {field.matchNumber}: {field.phase} {field.remainingSeconds} s
      </h2>
      <table>
        <thead>
          <tr>
            <th>station</th>
            <th>team</th>
            <th>DS</th>
            <th>robot</th>
            <th>radio</th>
            <th>mode</th>
            <th>battery</th>
            <th>trip ms</th>
            <th>lost</th>
          </tr>
        </thead>
        <tbody>
          {field.stations.map((s) => (
            <tr key={s.station}>
              <td>{s.station}</td>
              <td>{s.teamNumber ?? '-'}</td>
              <td>{s.dsConnected ? 'yes' : 'no'}</td>
              <td>{s.robotComms ? 'yes' : 'no'}</td>
              <td>{s.radioPing ? 'yes' : 'no'}</td>
              <td>{s.estop ? 'E-STOP' : `${s.mode} ${s.enabled ? 'on' : 'off'}`}</td>
              <td>{s.battery === null ? '--' : s.battery.toFixed(2)}</td>
              <td>{s.tripMs}</td>
              <td>{s.lostPackets}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </section>
  );
}
