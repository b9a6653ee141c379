// How deep JSON text and MessagePack bytes nest, found by one pass over the bytes with a counter
// (no recursion, no values built), so a peer's 1.9M-deep list is refused in milliseconds before
// any parser sees it (docs/security.md "Work the peer chooses").

/** The deepest nesting of [ and { in JSON text (outside strings); past `max`, max + 1. */
export function jsonDepth(text: string, max: number): number {
  let depth = 0;
  let deepest = 0;
  let inString = false;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (inString) {
      if (c === 0x5c)
        i++; // a backslash: the next character is escaped
      else if (c === 0x22) inString = false;
    } else if (c === 0x22) inString = true;
    else if (c === 0x5b || c === 0x7b) {
      depth++;
      if (depth > max) return max + 1;
      if (depth > deepest) deepest = depth;
    } else if (c === 0x5d || c === 0x7d) depth--;
  }
  return deepest;
}

/** Type bytes whose value is a length of 1, 2 or 4 bytes (str, bin, ext, array, map). */
const lengthBytes = new Map<number, number>([
  [0xc4, 1],
  [0xc5, 2],
  [0xc6, 4], // bin
  [0xc7, 1],
  [0xc8, 2],
  [0xc9, 4], // ext (then a type byte)
  [0xd9, 1],
  [0xda, 2],
  [0xdb, 4], // str
  [0xdc, 2],
  [0xdd, 4], // array
  [0xde, 2],
  [0xdf, 4], // map
]);
/** Type bytes of fixed size: how many bytes follow. */
const fixedBytes = new Map<number, number>([
  [0xc0, 0],
  [0xc2, 0],
  [0xc3, 0], // nil, false, true
  [0xca, 4],
  [0xcb, 8], // float 32/64
  [0xcc, 1],
  [0xcd, 2],
  [0xce, 4],
  [0xcf, 8], // uint
  [0xd0, 1],
  [0xd1, 2],
  [0xd2, 4],
  [0xd3, 8], // int
  [0xd4, 2],
  [0xd5, 3],
  [0xd6, 5],
  [0xd7, 9],
  [0xd8, 17], // fixext: type byte + data
]);

const beUint = (b: Uint8Array, at: number, n: number): number => {
  let v = 0;
  for (let i = 0; i < n; i++) v = v * 256 + b[at + i];
  return v;
};

/**
 * The deepest nesting of arrays and maps in a run of MessagePack values; past `max`, max + 1;
 * -1 when the bytes are not MessagePack (cut short, a container claiming more items than bytes
 * are left, or the unused type 0xc1).
 */
export function msgpackDepth(b: Uint8Array, max: number): number {
  const left: number[] = []; // items still to come in each open container
  let deepest = 0;
  let at = 0;
  while (at < b.length) {
    const t = b[at++];
    let items = 0;
    let container = false;
    if (t <= 0x7f || t >= 0xe0) {
      // a fixint
    } else if (t <= 0x9f) {
      container = true;
      items = t <= 0x8f ? 2 * (t & 0x0f) : t & 0x0f;
    } else if (t <= 0xbf) at += t & 0x1f;
    else if (fixedBytes.has(t)) at += fixedBytes.get(t) as number;
    else if (lengthBytes.has(t)) {
      const n = lengthBytes.get(t) as number;
      if (at + n > b.length) return -1;
      const len = beUint(b, at, n);
      at += n;
      if (t >= 0xdc) {
        container = true;
        items = t >= 0xde ? 2 * len : len;
      } else at += len + (t >= 0xc7 && t <= 0xc9 ? 1 : 0);
    } else return -1; // 0xc1
    if (at > b.length || items > b.length - at) return -1;
    if (left.length > 0) left[left.length - 1]--;
    if (container) {
      // An empty list or map is a level too (as in JSON), with nothing left to come in it.
      const level = left.length + 1;
      if (level > max) return max + 1;
      if (level > deepest) deepest = level;
      if (items > 0) left.push(items);
    }
    while (left.length > 0 && left[left.length - 1] === 0) left.pop();
  }
  return left.length === 0 ? deepest : -1;
}
