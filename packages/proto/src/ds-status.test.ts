// The DS status JSON line on TCP 1742 (frcture 1.5.4).
import { describe, expect, it } from 'vitest';
import { DecodeError } from './decode-error.js';
import { formatDsStatus, ipToU32, parseDsStatus, u32ToIp } from './ds-status.js';

describe('ds-status', () => {
  it("parses frcture's example line, with its dashboardiP spelling", () => {
    const line =
      '{"robotIP":0,"dashboardiP":3232235818,"FMS Connected":false,"Robot Connected":false,"RobotCode":false}';
    expect(parseDsStatus(line)).toEqual({
      robotIp: 0,
      dashboardIp: 3232235818,
      fmsConnected: false,
      robotConnected: false,
      robotCode: false,
    });
    expect(u32ToIp(3232235818)).toBe('192.168.1.42');
  });

  it('formats a line that parses back, robotIP high octet first', () => {
    const status = {
      robotIp: ipToU32('127.0.0.1'),
      dashboardIp: ipToU32('127.0.0.1'),
      fmsConnected: true,
      robotConnected: true,
      robotCode: true,
    };
    expect(status.robotIp).toBe(0x7f000001);
    expect(parseDsStatus(formatDsStatus(status))).toEqual(status);
  });

  it('rejects bad JSON and missing keys with a DecodeError', () => {
    expect(() => parseDsStatus('{')).toThrow(DecodeError);
    expect(() => parseDsStatus('{"robotIP":0}')).toThrow(DecodeError);
    expect(() =>
      parseDsStatus(
        '{"robotIP":-1,"dashboardIP":0,"FMS Connected":false,"Robot Connected":false,"RobotCode":false}',
      ),
    ).toThrow(DecodeError);
  });
});
