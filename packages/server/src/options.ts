// Every frc-dashboard flag with its env var and default, as one table.
import { ports } from '@frc-sim/proto';
import { type FlagSpec, withEnv } from '@frc-sim/proto/node';

export const serverFlags: FlagSpec[] = withEnv('FRC_DASHBOARD', [
  {
    name: 'host',
    kind: 'string',
    default: '127.0.0.1',
    help: 'address for HTTP and the DS ports; 0.0.0.0 exposes them',
  },
  {
    name: 'port',
    kind: 'port',
    default: ports.dashboardHttp,
    help: 'HTTP + WebSocket port',
  },
  {
    name: 'ds-host',
    kind: 'string',
    default: '127.0.0.1',
    help: "the Driver Station's address (for its TCP 1742)",
  },
  {
    name: 'robot',
    kind: 'string',
    help: 'run a DS here against this robot (no NI DS needed)',
  },
  {
    name: 'robot-reply-port',
    kind: 'port',
    default: ports.dsUdp,
    help: "with --robot: the UDP port for the robot's replies",
  },
  { name: 'demo', kind: 'boolean', help: 'a simulated robot and DS in-process: live data at once' },
  {
    name: 'field',
    kind: 'boolean',
    help: 'run the FMS side for up to 6 stations (a practice field)',
  },
  {
    name: 'allow-control',
    kind: 'boolean',
    help: 'let the API start, pause, stop and e-stop matches (with the token it prints)',
  },
  {
    name: 'allow-host',
    kind: 'string',
    help: 'more host names requests may use, comma-separated (loopback always works)',
  },
  { name: 'event-code', kind: 'string', default: 'PRACTICE', help: 'event code the field sends' },
  { name: 'fms-tcp-port', kind: 'port', default: ports.fmsTcp, help: 'FMS TCP port for DSes' },
  {
    name: 'fms-udp-port',
    kind: 'port',
    default: ports.fmsUdp,
    help: 'FMS UDP port for DS status',
  },
  {
    name: 'logs',
    kind: 'string',
    help: 'a folder of .dslog/.dsevents for /api/logs',
  },
  {
    name: 'record',
    kind: 'string',
    help: 'write every live session as .dslog/.dsevents here',
  },
  {
    name: 'record-max-bytes',
    kind: 'integer',
    min: 4096,
    default: 256 * 1024 * 1024,
    help: 'a recording file that reaches this size continues in a new pair',
  },
  {
    name: 'max-ds-clients',
    kind: 'integer',
    min: 1,
    default: 4,
    help: 'TCP connections at once on the DS dashboard port; more are refused',
  },
  {
    name: 'max-ws-clients',
    kind: 'integer',
    min: 1,
    default: 64,
    help: 'browsers (WebSocket clients) at once; more are turned away',
  },
  { name: 'history', kind: 'duration', default: 600_000, help: 'sample history kept' },
  { name: 'console-lines', kind: 'integer', min: 1, default: 100_000, help: 'console lines kept' },
  {
    name: 'console-bytes',
    kind: 'integer',
    min: 65536,
    default: 32 << 20,
    help: 'console text kept, bytes (the oldest lines go first)',
  },
  {
    name: 'console-line-bytes',
    kind: 'integer',
    min: 256,
    default: 8 << 10,
    help: "a console line's text is cut past this many bytes",
  },
  {
    name: 'control-port',
    kind: 'port',
    default: ports.dashboardControlUdp,
    help: "UDP port for the DS's control copies",
  },
  {
    name: 'status-port',
    kind: 'port',
    default: ports.dashboardStatusUdp,
    help: "UDP port for the DS's reply copies",
  },
  {
    name: 'dashboard-tcp-port',
    kind: 'port',
    default: ports.dashboardTcp,
    help: 'TCP port the DS connects to',
  },
  {
    name: 'ds-status-port',
    kind: 'remote-port',
    default: ports.dsStatusTcp,
    help: "the DS's JSON status port",
  },
]);
