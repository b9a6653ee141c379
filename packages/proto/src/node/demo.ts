// `frc-proto demo` (and `npm start` until the server lands): one exchange, encoded and decoded.
import { decodeDsToRio, encodeDsToRio } from '../channels/ds-to-rio.js';
import { decodeRioToDs, encodeRioToDs } from '../channels/rio-to-ds.js';
import { decodeRioToDsFrame, encodeRioToDsFrame } from '../channels/rio-to-ds-tcp.js';
import type { DsToRio, RioToDs } from '../types.js';
import { toHex } from '../wire/hex.js';

const spaced = (bytes: Uint8Array): string => toHex(bytes).replace(/(..)(?!$)/g, '$1 ');

export function runDemo(out: (line: string) => void): void {
  const control: DsToRio = {
    sequence: 1,
    commVersion: 1,
    control: { estop: false, fmsConnected: false, enabled: true, mode: 'teleop' },
    request: {
      dsPresent: true,
      rebootRoborio: false,
      restartCode: false,
      versionInfo: false,
      raw: 0x10,
    },
    alliance: { color: 'red', position: 1 },
    tags: [
      { type: 'joystick', axes: [0, -64, 127], buttons: [true, false, false, true], povs: [-1] },
    ],
  };
  const reply: RioToDs = {
    sequence: 1,
    commVersion: 1,
    status: {
      estop: false,
      brownout: false,
      codeInitializing: false,
      enabled: true,
      mode: 'teleop',
    },
    trace: {
      robotCode: true,
      isRoborio: true,
      test: false,
      autonomous: false,
      teleop: true,
      disabled: false,
    },
    battery: 12.5,
    requestDate: false,
    tags: [{ type: 'can', utilization: 0.25, busOff: 0, txFull: 0, rxErrors: 0, txErrors: 0 }],
  };
  const stdout = {
    type: 'stdout' as const,
    timestamp: 1.5,
    sequence: 1,
    message: 'Hello from the robot\n',
  };

  out('frc-proto demo: one DS -> roboRIO -> DS exchange, through the codec\n');
  const controlBytes = encodeDsToRio(control);
  out(`DS -> roboRIO (UDP 1110): ${spaced(controlBytes)}`);
  out(JSON.stringify(decodeDsToRio(controlBytes), null, 2));
  const replyBytes = encodeRioToDs(reply);
  out(`\nroboRIO -> DS (UDP 1150): ${spaced(replyBytes)}`);
  out(JSON.stringify(decodeRioToDs(replyBytes), null, 2));
  const frame = encodeRioToDsFrame(stdout);
  out(`\nroboRIO -> DS (TCP 1740): ${spaced(frame)}`);
  out(JSON.stringify(decodeRioToDsFrame(frame)));
  out('\nTry: frc-proto decode ds-to-rio "0c 8c 01 04 10 04"   (frc-proto --help for more)');
}
