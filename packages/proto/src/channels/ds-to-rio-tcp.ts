// DS -> roboRIO TCP 1740 frames (frcture 1.1.2, WIRE-NOTES "DS -> roboRIO, TCP 1740").
import type { DsToRioFrame, JoystickDescriptorFrame } from '../types.js';
import type { ByteReader } from '../wire/byte-reader.js';
import { decodeFrame, encodeFrame } from '../wire/frames.js';
import { defineTags } from '../wire/tags.js';
import { matchInfoPayload } from './shared-frames.js';

export const channel = 'ds-to-rio-tcp';

function decodeDescriptor(r: ByteReader): Omit<JoystickDescriptorFrame, 'type'> {
  const index = r.u8();
  const isXbox = r.bool();
  const joystickType = r.i8();
  const name = r.text8();
  const axisCount = r.u8();
  r.need(axisCount);
  const axisTypes: number[] = new Array(axisCount);
  for (let i = 0; i < axisCount; i++) axisTypes[i] = r.u8();
  return { index, isXbox, joystickType, name, axisTypes, buttonCount: r.u8(), povCount: r.u8() };
}

/** Ids: frcture 1.1.2 "Tags". */
export const dsToRioFrames = defineTags<Exclude<DsToRioFrame, { type: 'keepalive' }>>({
  2: {
    type: 'joystickDescriptor',
    decode: decodeDescriptor,
    encode: (w, t) => {
      w.u8(t.index, 'index');
      w.bool(t.isXbox, 'isXbox');
      w.i8(t.joystickType, 'joystickType');
      w.text8(t.name, 'name');
      w.u8(t.axisTypes.length, 'axisTypes.length');
      for (const a of t.axisTypes) w.u8(a, 'axisTypes');
      w.u8(t.buttonCount, 'buttonCount');
      w.u8(t.povCount, 'povCount');
    },
  },
  7: { type: 'matchInfo', ...matchInfoPayload },
  // Game data: raw text to the end of the frame (`00 01 0e` = empty; WIRE-NOTES).
  14: {
    type: 'gameData',
    decode: (r) => ({ gameData: r.textRest() }),
    encode: (w, t) => {
      w.text(t.gameData, 'gameData');
    },
  },
});

/** One whole frame, length prefix included. */
export function decodeDsToRioFrame(frame: Uint8Array): DsToRioFrame {
  return decodeFrame(frame, dsToRioFrames, channel);
}
export function encodeDsToRioFrame(frame: DsToRioFrame): Uint8Array {
  return encodeFrame(dsToRioFrames, frame);
}
