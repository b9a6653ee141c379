// Round trip for every message type of every channel: random valid value -> encode -> decode ->
// equal, and the bytes re-encode identically, also from inside a bigger buffer (pooled Buffers).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { arbitraries } from '../test-support/arbitraries.js';
import { channelNames, channels } from './index.js';

describe.each(channelNames)('%s round trip', (name) => {
  const codec = channels[name] as {
    decode(b: Uint8Array): unknown;
    encode(v: unknown): Uint8Array;
  };
  it('decode(encode(value)) equals value, and re-encoding gives the same bytes', () => {
    fc.assert(
      fc.property(arbitraries[name], fc.integer({ min: 0, max: 7 }), (value, pad) => {
        const bytes = codec.encode(value);
        expect(codec.decode(bytes)).toEqual(value);
        // The same bytes inside a larger ArrayBuffer at a non-zero offset decode the same.
        const host = new Uint8Array(bytes.length + 2 * pad);
        host.set(bytes, pad);
        const view = host.subarray(pad, pad + bytes.length);
        expect(codec.decode(view)).toEqual(value);
        expect(codec.encode(codec.decode(view))).toEqual(bytes);
      }),
      { numRuns: 2000 },
    );
  });
});
