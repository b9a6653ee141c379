// Binding helpers: a taken port rejects with EADDRINUSE (and closes the socket), a free one binds.
import { createServer } from 'node:net';
import { describe, expect, it } from 'vitest';
import { bindUdp, isAddressInUse, listen } from './sockets.js';

describe('sockets', () => {
  it('binds UDP on a free port, and a taken one rejects as address-in-use', async () => {
    const first = await bindUdp(0, '127.0.0.1');
    const port = first.address().port;
    expect(port).toBeGreaterThan(0);
    const error = await bindUdp(port, '127.0.0.1').catch((e) => e);
    expect(isAddressInUse(error)).toBe(true);
    first.close();
  });

  it('listens TCP, and a taken port rejects as address-in-use', async () => {
    const a = createServer();
    await listen(a, 0, '127.0.0.1');
    const port = (a.address() as { port: number }).port;
    const error = await listen(createServer(), port, '127.0.0.1').catch((e) => e);
    expect(isAddressInUse(error)).toBe(true);
    expect(isAddressInUse(new Error('other'))).toBe(false);
    a.close();
  });
});
