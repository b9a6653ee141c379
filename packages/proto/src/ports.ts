// Every port number of the FRC protocols, once (frcture 1.1-1.5, WIRE-NOTES "Dashboard ports").

export const ports = {
  /** roboRIO listens for DS control packets (frcture 1.1.1). */
  robotUdp: 1110,
  /** roboRIO control port while the DS is on an FMS (frcture 1.1.1). */
  robotUdpFms: 1115,
  /** DS listens for roboRIO replies (frcture 1.2.1). */
  dsUdp: 1150,
  /** roboRIO TCP: descriptors, match info, stdout, errors (frcture 1.1.2, 1.2.2). */
  robotTcp: 1740,
  /** DS copies every control packet here (frcture 1.5.1). */
  dashboardControlUdp: 1164,
  /** DS copies every robot reply here (frcture 1.5.2). */
  dashboardStatusUdp: 1166,
  /** Dashboards listen here; the DS connects (frcture 1.5.3). Elastic also listens on it. */
  dashboardTcp: 1741,
  /** DS listens here and sends the JSON status line (frcture 1.5.4). */
  dsStatusTcp: 1742,
  /** FMS listens for DS status (frcture 1.3.1). */
  fmsUdp: 1160,
  /** DS sends FMS status from this port (frcture 1.3.1). */
  dsFmsSourceUdp: 1145,
  /** DS listens for FMS control packets (frcture 1.4.1). */
  dsFmsUdp: 1121,
  /** DS listens for the offseason FMS, which prompts before taking control (frcture 1.4.1). */
  dsFmsOffseasonUdp: 1120,
  /** FMS TCP (frcture 1.3.2, 1.4.2). */
  fmsTcp: 1750,
  /** WPILib's simulated robot announces itself here (WIRE-NOTES "Simulation side channel"). */
  simAnnounceUdp: 1135,
  /** The FIRST Driver Station's NetworkTables 4 server, with every DS value under /Dscomm/. */
  firstDsNt: 6767,
  /** The FIRST DS's web page and its /ip JSON (FIRST DS docs, DashboardInterface.md). */
  firstDsHttp: 6768,
  /** The FIRST DS sends dashboards a JSON line here on every change: robot IP, FMS, docked height. */
  firstDsDashboardTcp: 6770,
  /** frc-dashboard HTTP + WebSocket. */
  dashboardHttp: 5800,
} as const;

export type PortName = keyof typeof ports;
