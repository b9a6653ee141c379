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

/** CTRE channel c's amps, from the 21 current bytes at `at`. */
export function ctreCurrent(bytes: Uint8Array, at: number, c: number): number {
  const i = at + ctreByte[c];
  return ((((bytes[i] << 8) | bytes[i + 1]) >> ctreShift[c]) & 0x3ff) * 0.125;
}

/**
 * For the .dslog reader's columns: entry i's 16 CTRE currents from `at` into columns[c][i]; returns
 * the padding bits. The hot path of reading a log, so it reads the MSB-first stream 8 bytes (six
 * channels) at a time instead of per channel; a property test holds it equal to ctreCurrent.
 */
export function ctreIntoColumns(
  bytes: Uint8Array,
  at: number,
  columns: Float32Array[],
  i: number,
): number {
  for (let g = 0; g < 3; g++) {
    const q = at + 8 * g;
    const hi = ((bytes[q] << 24) | (bytes[q + 1] << 16) | (bytes[q + 2] << 8) | bytes[q + 3]) >>> 0;
    // Group 2 holds channels 12-15 only (5 bytes); its last 3 bytes are past the stream.
    const lo =
      g < 2
        ? ((bytes[q + 4] << 24) | (bytes[q + 5] << 16) | (bytes[q + 6] << 8) | bytes[q + 7]) >>> 0
        : bytes[q + 4] << 24;
    const c = 6 * g;
    columns[c][i] = (hi >>> 22) * 0.125;
    columns[c + 1][i] = ((hi >>> 12) & 0x3ff) * 0.125;
    columns[c + 2][i] = ((hi >>> 2) & 0x3ff) * 0.125;
    columns[c + 3][i] = (((hi & 3) << 8) | (lo >>> 24)) * 0.125;
    if (g === 2) break;
    columns[c + 4][i] = ((lo >>> 14) & 0x3ff) * 0.125;
    columns[c + 5][i] = ((lo >>> 4) & 0x3ff) * 0.125;
  }
  return ctrePadding(bytes, at);
}

/** The 8 padding bits of the CTRE stream (normally 0). */
export function ctrePadding(bytes: Uint8Array, at: number): number {
  return ((bytes[at + 7] & 0x0f) << 4) | (bytes[at + 15] & 0x0f);
}

/** Reads 16 CTRE currents (amps) into out[outAt..]; returns the 8 padding bits (normally 0). */
export function readCtreCurrents(
  bytes: Uint8Array,
  at: number,
  out: { [i: number]: number },
  outAt = 0,
): number {
  for (let c = 0; c < CTRE_CHANNELS; c++) out[outAt + c] = ctreCurrent(bytes, at, c);
  return ctrePadding(bytes, at);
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
 * Where each REV channel lies from the current bytes' start: channels 0-19 are 10 bits at bit
 * 32 x group + 10 x k (three to a group, 18-19 in group 6), read as a little-endian pair of
 * bytes; 20-23 are one byte each after the 27-byte stream.
 */
const revBit = Array.from({ length: 20 }, (_, c) =>
  c < 18 ? 32 * Math.floor(c / 3) + 10 * (c % 3) : 32 * 6 + 10 * (c - 18),
);
const revByte = Int32Array.from({ length: REV_CHANNELS }, (_, c) =>
  c < 20 ? revBit[c] >> 3 : REV_CURRENT_BYTES + c - 20,
);
const revShift = Int32Array.from({ length: 20 }, (_, c) => revBit[c] & 7);

/** REV channel c's amps, from the current bytes at `at`. */
export function revCurrent(bytes: Uint8Array, at: number, c: number): number {
  const i = at + revByte[c];
  if (c >= 20) return bytes[i] * 0.0625;
  return (((bytes[i] | (bytes[i + 1] << 8)) >> revShift[c]) & 0x3ff) * 0.125;
}

/**
 * For the .dslog reader's columns: entry i's 24 REV currents from `at` into columns[c][i], a
 * 32-bit group at a time (the hot path of reading a log); returns the flags as revFlags does.
 * A property test holds it equal to readRevCurrents.
 */
export function revIntoColumns(
  bytes: Uint8Array,
  at: number,
  columns: Float32Array[],
  i: number,
): number {
  let flags = 0;
  for (let g = 0; g < 6; g++) {
    const q = at + 4 * g;
    const word = bytes[q] | (bytes[q + 1] << 8) | (bytes[q + 2] << 16) | (bytes[q + 3] << 24);
    columns[3 * g][i] = (word & 0x3ff) * 0.125;
    columns[3 * g + 1][i] = ((word >>> 10) & 0x3ff) * 0.125;
    columns[3 * g + 2][i] = ((word >>> 20) & 0x3ff) * 0.125;
    flags |= (word >>> 30) << (2 * g);
  }
  const last = bytes[at + 24] | (bytes[at + 25] << 8) | (bytes[at + 26] << 16);
  columns[18][i] = (last & 0x3ff) * 0.125;
  columns[19][i] = ((last >>> 10) & 0x3ff) * 0.125;
  for (let c = 20; c < REV_CHANNELS; c++)
    columns[c][i] = bytes[at + REV_CURRENT_BYTES + c - 20] * 0.0625;
  return flags | (((last >>> 20) & 0x0f) << 12);
}

/**
 * The flag bits that share the REV stream: bits 0-11 the top two bits of groups 0-5, bits 12-15
 * the last group's spare bits.
 */
export function revFlags(bytes: Uint8Array, at: number): number {
  let flags = 0;
  for (let g = 0; g < 6; g++) flags |= (bytes[at + 4 * g + 3] >> 6) << (2 * g);
  return flags | (((bytes[at + 26] >> 4) & 0x0f) << 12);
}

/** Reads 24 REV currents (amps) into out[outAt..]; returns the stream's flag bits (revFlags). */
export function readRevCurrents(
  bytes: Uint8Array,
  at: number,
  out: { [i: number]: number },
  outAt = 0,
): number {
  for (let c = 0; c < REV_CHANNELS; c++) out[outAt + c] = revCurrent(bytes, at, c);
  return revFlags(bytes, at);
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
