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
    if (ascii)
      return [
        String.fromCharCode.apply(null, bytes.subarray(start, end) as unknown as number[]),
        false,
      ];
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

/**
 * Windows-1252 bytes 0x80-0x9f (the rest equals Latin-1). Written out because Node's
 * TextDecoder('windows-1252') decodes these as Latin-1 C1 controls; the five bytes 1252 leaves
 * undefined stay C1 controls, as WHATWG maps them, so every byte round-trips.
 */
const cp1252High = [
  0x20ac, 0x81, 0x201a, 0x0192, 0x201e, 0x2026, 0x2020, 0x2021, 0x02c6, 0x2030, 0x0160, 0x2039,
  0x0152, 0x8d, 0x017d, 0x8f, 0x90, 0x2018, 0x2019, 0x201c, 0x201d, 0x2022, 0x2013, 0x2014, 0x02dc,
  0x2122, 0x0161, 0x203a, 0x0153, 0x9d, 0x017e, 0x0178,
];
const cp1252Reverse = new Map(cp1252High.map((code, i) => [code, 0x80 + i]));

function decodeWindows1252(bytes: Uint8Array): string {
  let out = '';
  for (let i = 0; i < bytes.length; i++) {
    const b = bytes[i];
    out += String.fromCharCode(b >= 0x80 && b <= 0x9f ? cp1252High[b - 0x80] : b);
  }
  return out;
}

/** Text that is UTF-8 if valid, else Windows-1252 (WIRE-NOTES ".dslog / .dsevents"). */
export function decodeLogText(bytes: Uint8Array): { text: string; utf8: boolean } {
  try {
    return { text: strictUtf8.decode(bytes), utf8: true };
  } catch {
    return { text: decodeWindows1252(bytes), utf8: false };
  }
}

/** Windows-1252 bytes of text; a character outside the code page is a RangeError. */
export function encodeWindows1252(text: string): Uint8Array {
  const out = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) {
    const code = text.charCodeAt(i);
    const byte = code < 0x80 || (code >= 0xa0 && code <= 0xff) ? code : cp1252Reverse.get(code);
    if (byte === undefined) throw new RangeError(`text: '${text[i]}' has no Windows-1252 byte`);
    out[i] = byte;
  }
  return out;
}

const utf8Out = new TextDecoder();

/**
 * The first `max` characters of `text` as a string that owns them. V8's slice of a long string
 * keeps the whole original alive, so a line cut from 1 MiB would still cost 1 MiB; this costs
 * what it holds. A string already short enough is returned as it is.
 */
export function ownedPrefix(text: string, max: number): string {
  return text.length <= max ? text : utf8Out.decode(utf8Encoder.encode(text.slice(0, max)));
}
