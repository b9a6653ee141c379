// Bytes <-> lowercase hex, the codec's JSON form for raw bytes (DESIGN "proto: the codec contract").

const byteToHex: string[] = [];
for (let i = 0; i < 256; i++) byteToHex.push(i.toString(16).padStart(2, '0'));

/** Lowercase hex of bytes[start, end), no separators. */
export function toHex(bytes: Uint8Array, start = 0, end = bytes.length): string {
  let out = '';
  for (let i = start; i < end; i++) out += byteToHex[bytes[i]];
  return out;
}

/** Bytes of a hex string; whitespace is ignored so golden vectors can be spelled `0c 8c 01`. */
export function fromHex(text: string): Uint8Array {
  const clean = text.replace(/\s+/g, '');
  if (clean.length % 2 !== 0 || !/^[0-9a-fA-F]*$/.test(clean)) {
    throw new RangeError(
      `not a hex string: ${text.length > 40 ? `${text.slice(0, 40)}...` : text}`,
    );
  }
  const out = new Uint8Array(clean.length / 2);
  for (let i = 0; i < out.length; i++) out[i] = Number.parseInt(clean.substr(i * 2, 2), 16);
  return out;
}
