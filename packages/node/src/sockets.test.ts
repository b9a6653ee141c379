// Binding helpers: a taken port rejects with EADDRINUSE (and closes the socket), a free one binds;
// the Windows wildcard check; the one wording of a port in use.
import { createServer } from 'node:net';
import { describe, expect, it } from 'vitest';
import { PortInUseError, portInUse } from './port-in-use.js';
import {
  bindUdp,
  isAddressInUse,
  listen,
  literalFirstLookup,
  withWildcardHeld,
} from './sockets.js';

describe('sockets', () => {
  it('binds UDP on a free port, and a taken one rejects as address-in-use', async () => {
    const first = await bindUdp(0, '127.0.0.1');
    const port = first.address().port;
    expect(port).toBeGreaterThan(0);
    const error = await bindUdp(port, '127.0.0.1').catch((e) => e);
    expect(isAddressInUse(error)).toBe(true);
    first.close();
  });

  it('answers an address literal at once and a name through dns (issue 25)', async () => {
    let answer = '';
    literalFirstLookup('127.0.0.1', { family: 4 }, (error, address) => {
      answer = error ? String(error) : String(address);
    });
    expect(answer).toBe('127.0.0.1'); // before the call returned: no tick in between
    const named = await new Promise((resolve) =>
      literalFirstLookup('localhost', { family: 4 }, (error, address) => resolve(error ?? address)),
    );
    expect(named).toBe('127.0.0.1');
  });

  it('sends to an address literal inside the call: a datagram sent just before close is not lost', async () => {
    // With Node's own lookup the send waits for the next tick, and a close before it drops it.
    const rx = await bindUdp(0, '127.0.0.1');
    const got: string[] = [];
    rx.on('message', (m) => got.push(String(m)));
    const ours = await bindUdp(0, '127.0.0.1');
    ours.send('last words', rx.address().port, '127.0.0.1');
    ours.close();
    const deadline = Date.now() + 5000;
    while (got.length === 0 && Date.now() < deadline) await new Promise((r) => setTimeout(r, 10));
    expect(got).toEqual(['last words']);
    rx.close();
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

  it('on Windows, a port held on the wildcard address is in use, though a loopback bind would work', async () => {
    const probed: string[] = [];
    /** A probe that records what it was asked and answers free (a hold) or held (null). */
    const answering = (label: string, free: boolean) => async (port: number, t: string) => {
      probed.push(label === '' ? `${t} ${port}` : label);
      return free ? { release: async () => void probed.push(`${label} released`) } : null;
    };
    const held = { platform: 'win32' as const, probe: answering('', false) };
    const udp = await bindUdp(1150, '127.0.0.1', held).catch((e) => e);
    expect(isAddressInUse(udp)).toBe(true);
    expect(udp.message).toBe('UDP port 1150 is held on all addresses by another program');
    const tcp = await listen(createServer(), 1742, '127.0.0.1', held).catch((e) => e);
    expect(isAddressInUse(tcp)).toBe(true);
    expect(probed).toEqual(['udp 1150', 'tcp 1742']);
    // Port 0 and the wildcard itself are never probed; nor off Windows.
    const socket = await bindUdp(0, '127.0.0.1', {
      platform: 'win32',
      probe: answering('0', true),
    });
    socket.close();
    const linux = { platform: 'linux' as const, probe: answering('linux', false) };
    const other = await bindUdp(0, '127.0.0.1', linux);
    other.close();
    expect(probed).toEqual(['udp 1150', 'tcp 1742']);
  });

  it('on Windows the wildcard port is held until our own bind is done, then let go (a failed bind too)', async () => {
    const steps: string[] = [];
    const plan = {
      platform: 'win32' as const,
      probe: async () => {
        steps.push('wildcard held');
        return { release: async () => void steps.push('wildcard let go') };
      },
    };
    const result = await withWildcardHeld(5800, '127.0.0.1', 'tcp', plan, async () => {
      steps.push('our bind');
      return 'bound';
    });
    expect(result).toBe('bound');
    expect(steps).toEqual(['wildcard held', 'our bind', 'wildcard let go']);
    steps.length = 0;
    const failed = await withWildcardHeld(5800, '127.0.0.1', 'tcp', plan, async () => {
      steps.push('our bind');
      throw Object.assign(new Error('taken'), { code: 'EADDRINUSE' });
    }).catch((e) => e);
    expect(isAddressInUse(failed)).toBe(true);
    expect(steps).toEqual(['wildcard held', 'our bind', 'wildcard let go']);
  });

  it('a port in use is one line with one wording: the port, its usual holders, and what to do', async () => {
    const first = await bindUdp(0, '127.0.0.1');
    const port = first.address().port;
    const error = await bindUdp(port, '127.0.0.1').catch((e) => e);
    first.close();
    const use = {
      transport: 'udp' as const,
      port,
      host: '127.0.0.1',
      purpose: "the robot's replies",
      holders: 'the NI Driver Station',
      flag: '--reply-port',
    };
    const busy = portInUse(error, use);
    expect(busy).toBeInstanceOf(PortInUseError);
    expect(busy?.message).toBe(
      `UDP port ${port} on 127.0.0.1 for the robot's replies is in use (the NI Driver Station may hold it); pick another with --reply-port`,
    );
    expect(busy?.off('the robot source')).toBe(
      `UDP port ${port} on 127.0.0.1 for the robot's replies is in use (the NI Driver Station may hold it); the robot source is off, see --reply-port`,
    );
    expect(portInUse(new Error('other'), use)).toBeUndefined();
  });

  it('the real wildcard probe sees a holder on 0.0.0.0 (run here as if on Windows)', async () => {
    const holder = await bindUdp(0, '0.0.0.0');
    const port = holder.address().port;
    const error = await bindUdp(port, '127.0.0.1', { platform: 'win32' }).catch((e) => e);
    holder.close();
    expect(error.message).toBe(`UDP port ${port} is held on all addresses by another program`);
    const tcpHolder = createServer();
    await listen(tcpHolder, 0, '0.0.0.0');
    const tcpPort = (tcpHolder.address() as { port: number }).port;
    const tcpError = await listen(createServer(), tcpPort, '127.0.0.1', {
      platform: 'win32',
    }).catch((e) => e);
    tcpHolder.close();
    expect(tcpError.message).toBe(
      `TCP port ${tcpPort} is held on all addresses by another program`,
    );
  });
});
