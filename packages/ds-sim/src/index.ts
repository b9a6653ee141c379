// @frc-sim/ds-sim: a Driver Station client (frc-ds), its dashboard mirror and its FMS side.

export { DashboardMirror, type MirrorOptions } from './dashboard-mirror.js';
export {
  connect,
  DriverStation,
  type DsEvents,
  type DsOptions,
  type DsState,
  type JoystickState,
} from './driver-station.js';
export { FmsLink, type FmsLinkOptions, type FmsState } from './fms-link.js';
export { LinkMetrics } from './link-metrics.js';
export { ReconnectingTcpClient } from './tcp-client.js';
