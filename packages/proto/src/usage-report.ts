// Usage reports: the `V1` + entries string the robot sends (frcture 1.7, "Format" and "Entries").
import { DecodeError } from './decode-error.js';
import type { UsageEntry } from './types.js';

export const languages = {
  1: 'LabVIEW',
  2: 'CPlusPlus',
  3: 'Java',
  4: 'Python',
  5: 'DotNet',
} as const;
export const frameworks = { 1: 'Iterative', 2: 'Simple', 3: 'CommandControl' } as const;
export const driveTypes = {
  1: 'ArcadeStandard',
  2: 'ArcadeButtonSpin',
  3: 'ArcadeRatioCurve',
  4: 'Tank',
  5: 'MecanumPolar',
  6: 'MecanumCartesian',
} as const;
export const counterModes = {
  0: 'TwoPulse',
  1: 'Semiperiod',
  2: 'PulseLength',
  3: 'ExternalDirection',
} as const;
export const triggerTypes = {
  0: 'InWindow',
  1: 'State',
  2: 'RisingPulse',
  3: 'FallingPulse',
} as const;
export const spiPorts = {
  0: 'OnboardCS0',
  1: 'OnboardCS1',
  2: 'OnboardCS2',
  3: 'OnboardCS3',
  4: 'MXP',
} as const;
export const encodingTypes = { 0: '1X', 1: '2X', 2: '4X' } as const;
export const adxl345Buses = { 1: 'SPI', 2: 'I2C' } as const;

type EnumTable = Readonly<Record<number, string>>;

/** One row of the resource table: what instance and context mean, and their enums if any. */
export interface UsageResource {
  resource: string;
  instance?: string;
  context?: string;
  instanceEnum?: EnumTable;
  contextEnum?: EnumTable;
}

/** The resource table of frcture 1.7.2, by code (`>` + letter for the extended table). */
export const usageResources: Readonly<Record<string, UsageResource>> = {
  A: { resource: 'Controller' },
  B: { resource: 'Module' },
  C: { resource: 'Language', instance: 'Language type', instanceEnum: languages },
  D: { resource: 'CANPlugin' },
  E: { resource: 'Accelerometer', instance: 'Channel' },
  F: { resource: 'ADXL345', instance: 'Bus', instanceEnum: adxl345Buses },
  G: { resource: 'AnalogChannel', instance: 'Channel' },
  H: { resource: 'AnalogTrigger', instance: 'Channel' },
  I: {
    resource: 'AnalogTriggerOutput',
    instance: 'Trigger index',
    context: 'Trigger type',
    contextEnum: triggerTypes,
  },
  J: { resource: 'CANJaguar' },
  K: { resource: 'Compressor', instance: 'PCM ID' },
  L: { resource: 'Counter', instance: 'Index', context: 'Counter mode', contextEnum: counterModes },
  M: { resource: 'Dashboard' },
  N: { resource: 'DigitalInput', instance: 'Channel' },
  O: { resource: 'DigitalOutput', instance: 'Channel' },
  P: { resource: 'DriverStationCIO' },
  Q: { resource: 'DriverStationEIO' },
  R: { resource: 'DriverStationLCD' },
  S: {
    resource: 'Encoder',
    instance: 'FPGA index',
    context: 'Encoding',
    contextEnum: encodingTypes,
  },
  T: { resource: 'GearTooth', instance: 'Channel' },
  U: { resource: 'Gyro', instance: 'Channel' },
  V: { resource: 'I2C', instance: 'Device address' },
  W: { resource: 'Framework', instance: 'Framework type', instanceEnum: frameworks },
  X: { resource: 'Jaguar', instance: 'Channel' },
  Y: { resource: 'Joystick', instance: 'Port' },
  Z: { resource: 'Kinect' },
  a: { resource: 'KinectStick' },
  b: { resource: 'PIDController', instance: 'Instance (from 1)' },
  c: { resource: 'Preferences' },
  d: { resource: 'PWM', instance: 'Channel' },
  e: { resource: 'Relay', instance: 'Channel (+128 if reversible)' },
  f: {
    resource: 'RobotDrive',
    instance: 'Motor count',
    context: 'Drive type',
    contextEnum: driveTypes,
  },
  g: { resource: 'SerialPort' },
  h: { resource: 'Servo', instance: 'Channel' },
  i: { resource: 'Solenoid', instance: 'Channel' },
  j: { resource: 'SPI', instance: 'Instance (from 1)' },
  k: { resource: 'Task' },
  l: { resource: 'Ultrasonic', instance: 'Channel' },
  m: { resource: 'Victor', instance: 'Channel' },
  n: { resource: 'Button' },
  o: { resource: 'Command', instance: '1 = CommandScheduler' },
  p: { resource: 'AxisCamera', instance: 'Handle' },
  q: { resource: 'PCVideoServer', instance: 'Handle' },
  r: { resource: 'SmartDashboard' },
  s: { resource: 'Talon', instance: 'Channel' },
  t: { resource: 'HiTechnicColorSensor' },
  u: { resource: 'HiTechnicAccel' },
  v: { resource: 'HiTechnicCompass' },
  w: { resource: 'SRF08' },
  x: { resource: 'AnalogOutput', instance: 'Channel' },
  y: { resource: 'VictorSP', instance: 'Channel' },
  z: { resource: 'PWMTalonSRX', instance: 'Channel' },
  '>A': { resource: 'CANTalonSRX', instance: 'Device ID + 1' },
  '>B': { resource: 'ADXL362', instance: 'SPI port', instanceEnum: spiPorts },
  '>C': { resource: 'ADXRS450', instance: 'SPI port', instanceEnum: spiPorts },
  '>D': { resource: 'RevSPARK', instance: 'Channel' },
  '>E': { resource: 'MindsensorsSD540', instance: 'Channel' },
  '>F': { resource: 'DigitalFilter', instance: 'Channel' },
  '>G': { resource: 'ADIS16448' },
  '>H': { resource: 'PDP' },
  '>I': { resource: 'PCM' },
  '>J': { resource: 'PigeonIMU', instance: 'Device ID + 1' },
  '>K': { resource: 'NidecBrushless', instance: 'Channel' },
  '>L': { resource: 'CANifier', instance: 'Device ID + 1' },
  '>M': { resource: 'CTRE_future0', instance: 'Talon device ID + 1 (Pigeon IMU via Talon SRX)' },
  '>N': { resource: 'CTRE_future1', instance: 'Device ID + 1 (Victor SPX)' },
  '>O': { resource: 'CTRE_future2', instance: 'Device ID + 1 (WPI_TalonSRX)' },
  '>P': { resource: 'CTRE_future3', instance: 'Device ID + 1 (WPI_VictorSPX)' },
  '>Q': { resource: 'CTRE_future4' },
  '>R': { resource: 'CTRE_future5' },
  '>S': { resource: 'CTRE_future6' },
};

/** Builds an entry from its code and numbers, filling `resource` and `label` from the table. */
export function usageEntry(
  code: string,
  instance: number,
  context?: number,
  feature?: string,
): UsageEntry {
  const row = usageResources[code];
  const entry: UsageEntry = { code, resource: row?.resource ?? 'Unknown', instance };
  if (context !== undefined) entry.context = context;
  if (feature !== undefined) entry.feature = feature;
  const label =
    row?.instanceEnum?.[instance] ??
    (context !== undefined ? row?.contextEnum?.[context] : undefined);
  if (label !== undefined) entry.label = label;
  return entry;
}

const isDigit = (c: number): boolean => c >= 0x30 && c <= 0x39;
const isLetter = (c: number): boolean => (c >= 0x41 && c <= 0x5a) || (c >= 0x61 && c <= 0x7a);

/**
 * Parses `V1K0N0Y0...` into entries (frcture 1.7.1 BNF). `channel` and `base` place errors in the
 * enclosing message. Only the canonical form is accepted (no leading zeros), so formatting the
 * result gives back the same string.
 */
export function parseUsageReport(text: string, channel = 'usage-report', base = 0): UsageEntry[] {
  const fail = (i: number, reason: string): never => {
    throw new DecodeError(channel, base + i, reason);
  };
  if (!text.startsWith('V1')) fail(0, 'usage report does not start with V1');
  const entries: UsageEntry[] = [];
  let i = 2;
  const number = (): number => {
    const start = i;
    while (i < text.length && isDigit(text.charCodeAt(i))) i++;
    if (i === start) fail(i, 'expected a number');
    if (i - start > 9) fail(start, 'number over 9 digits');
    if (text.charCodeAt(start) === 0x30 && i - start > 1) fail(start, 'number with a leading zero');
    return Number(text.slice(start, i));
  };
  while (i < text.length) {
    const start = i;
    const extended = text[i] === '>';
    if (extended) i++;
    if (i >= text.length || !isLetter(text.charCodeAt(i))) fail(i, 'expected a resource letter');
    const code = extended ? `>${text[i]}` : text[i];
    i++;
    const instance = number();
    let context: number | undefined;
    let feature: string | undefined;
    if (text[i] === ':') {
      i++;
      context = number();
    }
    if (text[i] === '(') {
      const close = text.indexOf(')', i + 1);
      if (close < 0) fail(i, 'feature without a closing parenthesis');
      feature = text.slice(i + 1, close);
      i = close + 1;
    }
    if (i === start) fail(i, 'no progress');
    entries.push(usageEntry(code, instance, context, feature));
  }
  return entries;
}

/** The `V1...` string of entries. */
export function formatUsageReport(entries: readonly UsageEntry[]): string {
  let out = 'V1';
  for (const e of entries) {
    if (!/^>?[A-Za-z]$/.test(e.code))
      throw new RangeError(`code: '${e.code}' is not a letter or > + letter`);
    const digits = (v: number, field: string): string => {
      if (!Number.isInteger(v) || v < 0 || v > 999_999_999)
        throw new RangeError(`${field}: ${v} is not 0-999999999`);
      return String(v);
    };
    out += e.code + digits(e.instance, 'instance');
    if (e.context !== undefined) out += `:${digits(e.context, 'context')}`;
    if (e.feature !== undefined) {
      if (e.feature.includes(')')) throw new RangeError('feature: may not contain )');
      out += `(${e.feature})`;
    }
  }
  return out;
}
