// The field-name contract of DESIGN.md "proto: the codec contract": every decoded value's shape.
// Plain JSON-safe objects, camelCase, a string `type` on every tag, raw bytes as lowercase hex.

export type Mode = 'teleop' | 'test' | 'autonomous';
export type AllianceColor = 'red' | 'blue';
export interface Alliance {
  color: AllianceColor;
  position: 1 | 2 | 3;
}

/** Kept by the shared tag loop so re-encoding is exact (DESIGN: nothing is lost). */
export interface TagExtras {
  /** Bytes after the known payload, hex. */
  extra?: string;
  /** Bytes the layout reserves (e.g. the disk tag's zero word), hex; absent when all zero. */
  reserved?: string;
  /**
   * The whole payload, hex, when a value could not be kept exactly (text that is not UTF-8, a
   * NaN with payload bits); encoding writes it as is.
   */
  raw?: string;
}
/**
 * A zero-size UDP tag (the single byte `00`: no id, no payload). FMS and DS peers skip it rather
 * than reject the packet; it is kept so re-encoding is exact, and counted as an anomaly.
 */
export interface EmptyTag {
  type: 'empty';
}
/** Any tag id without a table entry, kept and re-encoded unchanged. */
export interface UnknownTag extends TagExtras {
  type: 'unknown';
  id: number;
  data: string;
}
/** Set bits of a flag byte that have no name; absent when zero. */
export interface ReservedBits {
  reservedBits?: number;
}

// ---- DS -> roboRIO UDP (frcture 1.1.1, WIRE-NOTES "DS -> roboRIO, UDP 1110") ----
export interface DsControl extends ReservedBits {
  estop: boolean;
  fmsConnected: boolean;
  enabled: boolean;
  mode: Mode;
}
export interface DsRequest {
  dsPresent: boolean;
  rebootRoborio: boolean;
  restartCode: boolean;
  versionInfo: boolean;
  /** The whole byte; encoding takes the named bits from the booleans and the rest from here. */
  raw: number;
}
export interface CountdownTag extends TagExtras {
  type: 'countdown';
  seconds: number;
}
export interface JoystickTag extends TagExtras {
  type: 'joystick';
  axes: number[];
  buttons: boolean[];
  povs: number[];
  /**
   * An empty slot sent as a tag of size 1 (`01 0c`, no counts at all): WPILib's roboRIO parser
   * accepts it on purpose. Kept so re-encoding is exact; an anomaly, not an error.
   */
  empty?: true;
}
/** A date: UTC with month 0-11 from the DS; FMS local time with month 1-12 (WIRE-NOTES). */
export interface DateFields {
  microseconds: number;
  second: number;
  minute: number;
  hour: number;
  day: number;
  month: number;
  year: number;
}
export interface DateTag extends TagExtras, DateFields {
  type: 'date';
}
export interface TimezoneTag extends TagExtras {
  type: 'timezone';
  timezone: string;
}
export type DsToRioTag = CountdownTag | JoystickTag | DateTag | TimezoneTag | EmptyTag | UnknownTag;
export interface DsToRio {
  sequence: number;
  commVersion: number;
  control: DsControl;
  request: DsRequest;
  alliance: Alliance;
  tags: DsToRioTag[];
}

// ---- roboRIO -> DS UDP (frcture 1.2.1, WIRE-NOTES "roboRIO -> DS, UDP") ----
export interface RioStatus extends ReservedBits {
  estop: boolean;
  brownout: boolean;
  codeInitializing: boolean;
  enabled: boolean;
  mode: Mode;
}
export interface RioTrace extends ReservedBits {
  robotCode: boolean;
  isRoborio: boolean;
  test: boolean;
  autonomous: boolean;
  teleop: boolean;
  disabled: boolean;
}
export interface JoystickOutputTag extends TagExtras {
  type: 'joystickOutput';
  outputs: number;
  leftRumble: number;
  rightRumble: number;
  /** A slot with nothing to output: size byte 1, no payload (frcture 1.2.1). */
  idle?: boolean;
}
export interface DiskTag extends TagExtras {
  type: 'disk';
  freeBytes: number;
}
export interface CpuUsage {
  timeCritical: number;
  aboveNormal: number;
  normal: number;
  low: number;
}
export interface CpuTag extends TagExtras {
  type: 'cpu';
  cpus: CpuUsage[];
}
export interface RamTag extends TagExtras {
  type: 'ram';
  block: number;
  freeBytes: number;
}
/** CTRE PDP statistics: the `.dslog` CTRE block's layout (WIRE-NOTES). */
export interface CtrePdpFields {
  canId: number;
  /** 16 channels, amps (10-bit raw / 8). */
  currents: number[];
  /** The 4 padding bits after channels 5 and 11, normally 0. */
  padding?: number;
  /** Raw resistance byte; 255 = not measured. */
  resistance: number;
  /** Bus voltage, volts (0.05 x raw + 4). */
  voltage: number;
  /** Temperature, degrees C (1.0325 x raw - 67.856). */
  temperature: number;
}
export interface PdpTag extends TagExtras, CtrePdpFields {
  type: 'pdp';
}
export interface CanTag extends TagExtras {
  type: 'can';
  utilization: number;
  busOff: number;
  txFull: number;
  rxErrors: number;
  txErrors: number;
}
export type RioToDsTag =
  | JoystickOutputTag
  | DiskTag
  | CpuTag
  | RamTag
  | PdpTag
  | CanTag
  | EmptyTag
  | UnknownTag;
export interface RioToDs {
  sequence: number;
  commVersion: number;
  status: RioStatus;
  trace: RioTrace;
  /** Volts: high byte + low byte / 256. */
  battery: number;
  requestDate: boolean;
  tags: RioToDsTag[];
}

// ---- TCP frames, all channels: [length u16][id u8][payload] (WIRE-NOTES "Framing") ----
export interface KeepaliveFrame {
  type: 'keepalive';
}

// DS -> roboRIO TCP 1740 (frcture 1.1.2)
export interface JoystickDescriptorFrame extends TagExtras {
  type: 'joystickDescriptor';
  index: number;
  isXbox: boolean;
  /** -1 unknown, 1 XInput gamepad, 20 HID joystick, ... (frcture 1.1.2 "Joystick Type"). */
  joystickType: number;
  name: string;
  /** One per axis: 0 X, 1 Y, 2 Z, 3 twist, 4 throttle. */
  axisTypes: number[];
  buttonCount: number;
  povCount: number;
}
export type MatchType = 'none' | 'practice' | 'qualification' | 'elimination';
export interface MatchInfoFrame extends TagExtras {
  type: 'matchInfo';
  competition: string;
  matchType: MatchType;
  /** Absent in the short form (frcture's DS->RIO table); the real DS sends the long form. */
  matchNumber?: number;
  replay?: number;
}
export interface GameDataFrame extends TagExtras {
  type: 'gameData';
  gameData: string;
}
export type DsToRioFrame =
  | JoystickDescriptorFrame
  | MatchInfoFrame
  | GameDataFrame
  | KeepaliveFrame
  | UnknownTag;

// roboRIO -> DS TCP 1740 (frcture 1.2.2, WIRE-NOTES "roboRIO -> DS, TCP 1740")
export interface MessageFrame extends TagExtras {
  type: 'message';
  message: string;
}
export interface UsageReportFrame extends TagExtras {
  type: 'usageReport';
  teamNumber: number;
  entries: UsageEntry[];
}
export interface DisableFaultsFrame extends TagExtras {
  type: 'disableFaults';
  comms: number;
  twelveVolt: number;
}
export interface RailFaultsFrame extends TagExtras {
  type: 'railFaults';
  sixVolt: number;
  fiveVolt: number;
  threeThreeVolt: number;
}
export interface VersionInfoFrame extends TagExtras {
  type: 'versionInfo';
  /** 0 software, 2 CAN Talon, 8 PDP, 9 PCM (frcture 1.2.2). */
  deviceType: number;
  id: number;
  name: string;
  version: string;
}
export interface ErrorFrame extends TagExtras {
  type: 'error';
  /** Seconds since the robot program started; can be negative (WIRE-NOTES). */
  timestamp: number;
  sequence: number;
  occurrences: number;
  code: number;
  isError: boolean;
  isLVCode: boolean;
  reservedBits?: number;
  details: string;
  location: string;
  callStack: string;
}
/**
 * 0x0d: five bytes (`00 00 04 04 04` in both real captures) whose meaning is not known; named so
 * it is listed and kept, its bytes as hex.
 */
export interface Tag0dFrame extends TagExtras {
  type: 'tag0d';
  data: string;
}
export interface StdoutFrame extends TagExtras {
  type: 'stdout';
  timestamp: number;
  sequence: number;
  message: string;
}
export type RioToDsFrame =
  | MessageFrame
  | UsageReportFrame
  | DisableFaultsFrame
  | RailFaultsFrame
  | VersionInfoFrame
  | ErrorFrame
  | StdoutFrame
  | Tag0dFrame
  | KeepaliveFrame
  | UnknownTag;

// ---- Usage reports (frcture 1.7) ----
export interface UsageEntry {
  /** The resource code: one letter, or `>` and a letter for the extended table. */
  code: string;
  /** Resource name from the table (WPILib 2026.2.2's), e.g. 'Language', 'TalonFX'; 'Resource N' if not listed. */
  resource: string;
  instance: number;
  context?: number;
  feature?: string;
  /** Enum name of the instance or context where the table has one ('CPlusPlus', '4X'). */
  label?: string;
}

// ---- FMS -> DS UDP 1121 (frcture 1.4.1, WIRE-NOTES "FMS <-> DS") ----
export interface FmsControl extends ReservedBits {
  estop: boolean;
  /** 0x40, not in frcture (WIRE-NOTES). */
  astop: boolean;
  enabled: boolean;
  mode: Mode;
}
export type TournamentLevel = 'test' | 'practice' | 'qualification' | 'playoff';
export interface FmsToDs {
  sequence: number;
  commVersion: number;
  control: FmsControl;
  /** Request byte, unused by the FMS (always 0). */
  request: number;
  alliance: Alliance;
  tournamentLevel: TournamentLevel;
  matchNumber: number;
  playNumber: number;
  /** The FMS's local time, month 1-12 (WIRE-NOTES). */
  date: DateFields;
  remainingSeconds: number;
  tags: FmsToDsTag[];
}
/** 0x20 (the newer FMS handshake): the match's game data in every control packet. */
export interface FmsGameDataTag extends TagExtras {
  type: 'gameData';
  gameData: string;
}
export type FmsToDsTag = FmsGameDataTag | EmptyTag | UnknownTag;

// ---- DS -> FMS UDP 1160 (frcture 1.3.1) ----
export interface DsFmsStatus extends ReservedBits {
  estop: boolean;
  robotComms: boolean;
  radioPing: boolean;
  rioPing: boolean;
  enabled: boolean;
  mode: Mode;
}
export interface FieldRadioMetricsTag extends TagExtras {
  type: 'fieldRadioMetrics';
  signalStrength: number;
  bandwidthUtilization: number;
}
export interface CommsMetricsTag extends TagExtras {
  type: 'commsMetrics';
  lostPackets: number;
  sentPackets: number;
  averageTripTime: number;
}
export interface LaptopMetricsTag extends TagExtras {
  type: 'laptopMetrics';
  batteryPercent: number;
  cpuPercent: number;
}
export interface RobotRadioMetricsTag extends TagExtras {
  type: 'robotRadioMetrics';
  signalStrength: number;
  bandwidthUtilization: number;
}
export interface PdInfoTag extends TagExtras {
  type: 'pdInfo';
}
export type DsToFmsTag =
  | FieldRadioMetricsTag
  | CommsMetricsTag
  | LaptopMetricsTag
  | RobotRadioMetricsTag
  | PdInfoTag
  | EmptyTag
  | UnknownTag;
export interface DsToFms {
  sequence: number;
  commVersion: number;
  status: DsFmsStatus;
  teamNumber: number;
  battery: number;
  tags: DsToFmsTag[];
}

// ---- DS <-> FMS TCP 1750 (frcture 1.3.2, 1.4.2) ----
export type VersionFrameType =
  | 'wpilibVersion'
  | 'rioVersion'
  | 'dsVersion'
  | 'pdpVersion'
  | 'pcmVersion'
  | 'canJagVersion'
  | 'canTalonVersion'
  | 'thirdPartyDeviceVersion';
export interface VersionFrame<T extends VersionFrameType = VersionFrameType> extends TagExtras {
  type: T;
  /** '<bad>', '<good>' or '<preferred>'. */
  status: string;
  version: string;
}
export interface FmsUsageReportFrame extends TagExtras {
  type: 'usageReport';
  teamNumber: number;
  entries: UsageEntry[];
}
/** DS log entry summary sent to the FMS (frcture 1.3.2 "Log Data"). */
export interface LogDataFrame extends TagExtras {
  type: 'logData';
  /** Round trip, raw byte (ms). */
  tripTime: number;
  lostPackets: number;
  battery: number;
  robotStatus: number;
  /** CAN utilization, raw (x 0.5 %). The three fields after the status are absent in the short
   * form (5 bytes, ending at the status byte) some FMS peers send. */
  can?: number;
  /** Wi-Fi signal, raw (x 0.5 dB). */
  signalDb?: number;
  /** Bandwidth, Mb/s (u16 / 256). */
  bandwidth?: number;
}
/** LabVIEW time: seconds since 1904-01-01 UTC, and a u64 fraction of a second as a decimal. */
export interface LabviewTime {
  seconds: number;
  fraction: string;
}
export interface ErrorAndEventMessage {
  time: LabviewTime;
  message: string;
}
export interface ErrorAndEventDataFrame extends TagExtras {
  type: 'errorAndEventData';
  messages: ErrorAndEventMessage[];
}
export interface TeamNumberFrame extends TagExtras {
  type: 'teamNumber';
  teamNumber: number;
}
export interface ChallengeResponseFrame extends TagExtras {
  type: 'challengeResponse';
  response: string;
}
/** DS heartbeat 0x1c (frcture 1.3.2). */
export interface DsPingFrame extends TagExtras {
  type: 'dsPing';
}
/** DS heartbeat 0x1d, the id Cheesy Arena expects (WIRE-NOTES "FMS <-> DS"). */
export interface DsKeepaliveFrame extends TagExtras {
  type: 'dsKeepalive';
}
/**
 * 0x1e, the newer FMS handshake's hello: the UDP port the DS takes control on (the FMS then
 * sends there, not to 1121), a flags byte, and the team number as length-prefixed ASCII.
 */
export interface DsHelloFrame extends TagExtras {
  type: 'dsHello';
  udpPort: number;
  flags: number;
  teamNumber: number;
}
export type DsToFmsFrame =
  | VersionFrame
  | FmsUsageReportFrame
  | LogDataFrame
  | ErrorAndEventDataFrame
  | TeamNumberFrame
  | ChallengeResponseFrame
  | DsPingFrame
  | DsKeepaliveFrame
  | DsHelloFrame
  | KeepaliveFrame
  | UnknownTag;

export interface EventCodeFrame extends TagExtras {
  type: 'eventCode';
  eventCode: string;
}
export type StationStatus = 'good' | 'bad' | 'waiting';
export interface StationInfoFrame extends TagExtras {
  type: 'stationInfo';
  alliance: Alliance;
  stationStatus: StationStatus;
}
export interface ChallengeQuestionFrame extends TagExtras {
  type: 'challengeQuestion';
  question: string;
  randomValue: number;
}
export interface FmsGameDataFrame extends TagExtras {
  type: 'gameData';
  gameData: string;
}
/** 0x1f, the newer FMS handshake: the station, its status and the team the FMS placed there. */
export interface StationAssignmentFrame extends TagExtras {
  type: 'stationAssignment';
  alliance: Alliance;
  stationStatus: StationStatus;
  /** The byte between status and team; 1 in every field capture seen, meaning not known. */
  flags: number;
  teamNumber: number;
}
export type FmsToDsFrame =
  | VersionFrame
  | EventCodeFrame
  | StationInfoFrame
  | ChallengeQuestionFrame
  | FmsGameDataFrame
  | StationAssignmentFrame
  | KeepaliveFrame
  | UnknownTag;

// ---- DS -> dashboard TCP 1741 (frcture 1.5.3) and the DS status JSON on 1742 (1.5.4) ----
export interface ErrorMessageFrame extends TagExtras {
  type: 'errorMessage';
  message: string;
}
export interface DisableCountsFrame extends TagExtras {
  type: 'disableCounts';
  comms: number;
  twelveVolt: number;
}
export interface RobotIpFrame extends TagExtras {
  type: 'robotIp';
  /** Dotted quad. */
  robotIp: string;
}
export interface DbModeFrame extends TagExtras, ReservedBits {
  type: 'dbMode';
  docked: boolean;
  simulated: boolean;
}
export interface DashboardMatchInfoFrame extends TagExtras {
  type: 'matchInfo';
  competition: string;
  matchType: MatchType;
  matchNumber?: number;
  replay?: number;
}
export type DsToDashboardFrame =
  | ErrorMessageFrame
  | DisableCountsFrame
  | RailFaultsFrame
  | DashboardMatchInfoFrame
  | RobotIpFrame
  | DbModeFrame
  | KeepaliveFrame
  | UnknownTag;

export interface DsStatus {
  /** u32, high octet first (WIRE-NOTES "Dashboard ports"). */
  robotIp: number;
  dashboardIp: number;
  fmsConnected: boolean;
  robotConnected: boolean;
  robotCode: boolean;
}
