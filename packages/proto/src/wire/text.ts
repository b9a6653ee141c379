// Text fields: UTF-8 that never fails on invalid bytes (WIRE-NOTES "roboRIO -> DS, TCP 1740").

const strictUtf8 = new TextDecoder('utf-8', { fatal: true });
const lenientUtf8 = new TextDecoder('utf-8');
const utf8Encoder = new TextEncoder();

/** Decoded text and whether invalid bytes were replaced (then the caller keeps the raw bytes). */
export function decodeText(bytes: Uint8Array, start: number, end: number): [string, boolean] {
  // Short ASCII is most of the wire; String.fromCharCode beats TextDecoder on it.
  if (end - start <= 64) {
    let ascii = true;
    for (let i = start; i < end; i++) {
      if (bytes[i] > 0x7f) {
        ascii = false;
        break;
      }
    }
    if (ascii) return [String.fromCharCode.apply(null, bytes.subarray(start, end) as unknown as number[]), false];
  }
  const view = bytes.subarray(start, end);
  try {
    return [strictUtf8.decode(view), false];
  } catch {
    return [lenientUtf8.decode(view), true];
  }
}

/** Writes UTF-8 of text into out at offset; out must have text.length * 3 bytes free. */
export function encodeTextInto(text: string, out: Uint8Array, offset: number): number {
  return utf8Encoder.encodeInto(text, out.subarray(offset)).written;
}

/** Windows-1252 decoding for `.dsevents` text, which the DS writes in the laptop's code page. */
const windows1252 = new TextDecoder('windows-1252');

/** Text that is UTF-8 if valid, else Windows-1252 (WIRE-NOTES ".dslog / .dsevents"). */
export function decodeLogText(bytes: Uint8Array): { text: string; utf8: boolean } {
  try {
    return { text: strictUtf8.decode(bytes), utf8: true };
  } catch {
    return { text: windows1252.decode(bytes), utf8: false };
  }
}

/** Windows-1252 bytes of text (the inverse of the decoder above, built from it). */
let to1252: Map<number, number> | null = null;
export function encodeWindows1252(text: string): Uint8Array {
  if (to1252 === null) {
    to1252 = new Map();
    const all = windows1252.decode(Uint8Array.from({ length: 256 }, (_, i) => i));
    for (let i = 0; i < all.length; i++) to1252.set(all.charCodeAt(i), i);
  }
  const out = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) {
    const byte = to1252.get(text.charCodeAt(i));
    if (byte === undefined) throw new RangeError(`text: '${text[i]}' has no Windows-1252 byte`);
    out[i] = byte;
  }
  return out;
}
