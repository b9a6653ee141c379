// Power-distribution current packing (WIRE-NOTES ".dslog / .dsevents", "roboRIO -> DS" 0x08).
// CTRE PDP: 21 bytes, an MSB-first bit stream; channel c is 10 bits whose top bit is at
// 64 x floor(c/6) + 10 x (c mod 6), amps = raw / 8. (frcture's struct reads as LSB-first; wrong.)
// REV PDH: 27 bytes, an LSB-first stream of 32-bit groups of three 10-bit channels (0-19) with
// the group's top two bits as flags, then 4 bytes for channels 20-23 (amps = raw / 16).

export const CTRE_CHANNELS = 16;
export const CTRE_CURRENT_BYTES = 21;
export const REV_CHANNELS = 24;
export const REV_CURRENT_BYTES = 27;

/** Bit position of each CTRE channel's top bit: 64 x floor(c/6) + 10 x (c mod 6). */
const ctreBit = Array.from(
  { length: CTRE_CHANNELS },
  (_, c) => 64 * Math.floor(c / 6) + 10 * (c % 6),
);
const ctreByte = Int32Array.from(ctreBit, (bit) => bit >> 3);
// bit & 7 is 0, 2, 4 or 6, so each 10-bit value lies within two bytes.
const ctreShift = Int32Array.from(ctreBit, (bit) => 6 - (bit & 7));

/** Reads 16 CTRE currents (amps) into out[outAt..]; returns the 8 padding bits (normally 0). */
export function readCtreCurrents(
  bytes: Uint8Array,
  at: number,
  out: { [i: number]: number },
  outAt = 0,
): number {
  for (let c = 0; c < CTRE_CHANNELS; c++) {
    const i = at + ctreByte[c];
    out[outAt + c] = ((((bytes[i] << 8) | bytes[i + 1]) >> ctreShift[c]) & 0x3ff) * 0.125;
  }
  return ((bytes[at + 7] & 0x0f) << 4) | (bytes[at + 15] & 0x0f);
}

/** Writes 16 CTRE currents (amps, multiples of 1/8 up to 127.875) and the padding bits. */
export function writeCtreCurrents(
  bytes: Uint8Array,
  at: number,
  currents: ArrayLike<number>,
  padding = 0,
): void {
  if (currents.length !== CTRE_CHANNELS) {
    throw new RangeError(`currents: ${currents.length} channels, a CTRE PDP has ${CTRE_CHANNELS}`);
  }
  bytes.fill(0, at, at + CTRE_CURRENT_BYTES);
  for (let c = 0; c < CTRE_CHANNELS; c++) {
    const raw = toRaw(currents[c], 8, 0x3ff, c);
    const i = at + ctreByte[c];
    const pair = raw << ctreShift[c];
    bytes[i] |= pair >> 8;
    bytes[i + 1] |= pair & 0xff;
  }
  bytes[at + 7] |= (padding >> 4) & 0x0f;
  bytes[at + 15] |= padding & 0x0f;
}

/**
 * Reads 24 REV currents (amps) into out[outAt..]; returns the flag bits that share the stream:
 * bits 0-11 the top two bits of groups 0-5, bits 12-15 the last group's spare bits.
 */
export function readRevCurrents(
  bytes: Uint8Array,
  at: number,
  out: { [i: number]: number },
  outAt = 0,
): number {
  let flags = 0;
  for (let g = 0; g < 7; g++) {
    const i = at + 4 * g;
    // Group 6 has only 3 bytes (channels 18, 19 and 4 spare bits).
    const word =
      (bytes[i] | (bytes[i + 1] << 8) | (bytes[i + 2] << 16) | (g < 6 ? bytes[i + 3] << 24 : 0)) >>>
      0;
    const count = g < 6 ? 3 : 2;
    for (let k = 0; k < count; k++) out[outAt + 3 * g + k] = ((word >>> (10 * k)) & 0x3ff) * 0.125;
    flags |= g < 6 ? (word >>> 30) << (2 * g) : ((word >>> 20) & 0x0f) << 12;
  }
  for (let c = 20; c < 24; c++) out[outAt + c] = bytes[at + REV_CURRENT_BYTES + c - 20] * 0.0625;
  return flags;
}

/** Writes 24 REV currents and the stream's flag bits (readRevCurrents' return value). */
export function writeRevCurrents(
  bytes: Uint8Array,
  at: number,
  currents: ArrayLike<number>,
  flags = 0,
): void {
  if (currents.length !== REV_CHANNELS) {
    throw new RangeError(`currents: ${currents.length} channels, a REV PDH has ${REV_CHANNELS}`);
  }
  for (let g = 0; g < 7; g++) {
    const count = g < 6 ? 3 : 2;
    let word = g < 6 ? ((flags >>> (2 * g)) & 3) * 2 ** 30 : ((flags >>> 12) & 0x0f) << 20;
    for (let k = 0; k < count; k++)
      word += toRaw(currents[3 * g + k], 8, 0x3ff, 3 * g + k) << (10 * k);
    const i = at + 4 * g;
    bytes[i] = word & 0xff;
    bytes[i + 1] = (word >>> 8) & 0xff;
    bytes[i + 2] = (word >>> 16) & 0xff;
    if (g < 6) bytes[i + 3] = (word >>> 24) & 0xff;
  }
  for (let c = 20; c < 24; c++)
    bytes[at + REV_CURRENT_BYTES + c - 20] = toRaw(currents[c], 16, 0xff, c);
}

function toRaw(amps: number, scale: number, max: number, channel: number): number {
  const raw = amps * scale;
  if (!Number.isInteger(raw) || raw < 0 || raw > max) {
    throw new RangeError(
      `currents[${channel}]: ${amps} A is not a multiple of 1/${scale} in 0-${max / scale}`,
    );
  }
  return raw;
}

/** CTRE bus voltage byte: 0.05 x raw + 4 V. */
export const pdpVoltage = {
  fromRaw: (raw: number): number => 0.05 * raw + 4,
  toRaw: (volts: number): number => Math.round((volts - 4) / 0.05),
};
/** CTRE temperature byte: 1.0325 x raw - 67.856 degrees C. */
export const pdpTemperature = {
  fromRaw: (raw: number): number => 1.0325 * raw - 67.856,
  toRaw: (celsius: number): number => Math.round((celsius + 67.856) / 1.0325),
};
