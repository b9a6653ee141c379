// Joining byte arrays: files are written as parts, and streamed input arrives in chunks.

/** The parts one after another in a new array (`total` when the caller knows the length). */
export function concatBytes(
  parts: readonly Uint8Array[],
  total = parts.reduce((n, p) => n + p.length, 0),
): Uint8Array {
  const out = new Uint8Array(total);
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}
