// frc-proto: decode and encode any channel, read .dslog/.dsevents files (DESIGN "CLI frc-proto").
// The one place in this package that may import node:* modules.
import { createInterface } from 'node:readline';
import { type ChannelCodec, channelNames, channels, isChannelName } from '../channels/index.js';
import { isDecodeError } from '../decode-error.js';
import { formatUsageReport, parseUsageReport } from '../usage-report.js';
import { FrameSplitter } from '../wire/frame-splitter.js';
import { fromHex, toHex } from '../wire/hex.js';
import { runDemo } from './demo.js';
import { logCommands, runLogCommand } from './log-commands.js';

const help = `frc-proto: the FRC Driver Station protocol codec on the command line

Usage:
  frc-proto decode <channel> [hex]    decode one message (UDP) or a byte stream (TCP) to JSON;
                                      without hex, read one hex message per line from stdin
  frc-proto encode <channel> <json>   encode JSON to hex (TCP: one frame or an array of frames)
  frc-proto dslog <file> [--csv]      print a .dslog as JSON lines (or a CSV table)
  frc-proto dsevents <file>           print a .dsevents as JSON lines, one per message
  frc-proto logs <folder>             list the logs in a folder: start, duration, match, robot
  frc-proto demo                      a short tour: packets encoded and decoded
  frc-proto --help

Channels: ${channelNames.join(', ')}, usage-report
  (usage-report takes the V1... text itself, not hex)

Exit codes: 0 ok, 1 bad input (DecodeError or bad JSON), 2 usage error.`;

type Out = (line: string) => void;

class UsageError extends Error {}

function errorText(error: unknown): string {
  if (isDecodeError(error)) return `${error.channel} at byte ${error.offset}: ${error.reason}`;
  return (error as Error).message;
}
function errorJson(error: unknown): string {
  if (isDecodeError(error)) {
    return JSON.stringify({ error: error.reason, channel: error.channel, offset: error.offset });
  }
  return JSON.stringify({ error: (error as Error).message });
}

/** A decoder for one channel that keeps TCP stream state across calls (stdin lines). */
function decoderFor(name: string): (input: string, out: Out) => void {
  if (name === 'usage-report') {
    return (input, out) => out(JSON.stringify(parseUsageReport(input.trim())));
  }
  if (!isChannelName(name))
    throw new UsageError(
      `unknown channel '${name}'; channels: ${channelNames.join(', ')}, usage-report`,
    );
  const codec = channels[name] as ChannelCodec;
  if (codec.transport === 'udp')
    return (input, out) => out(JSON.stringify(codec.decode(fromHexInput(input))));
  const splitter = new FrameSplitter(name);
  return (input, out) => {
    try {
      splitter.push(fromHexInput(input), (frame) => out(JSON.stringify(codec.decode(frame))));
    } catch (error) {
      splitter.reset();
      throw error;
    }
  };
}

function fromHexInput(input: string): Uint8Array {
  try {
    return fromHex(input);
  } catch {
    throw new RangeError('input is not hex');
  }
}

function encode(name: string, json: string): string {
  let value: unknown;
  try {
    value = JSON.parse(json);
  } catch (error) {
    throw new RangeError(`not JSON: ${(error as Error).message}`);
  }
  if (name === 'usage-report')
    return formatUsageReport(value as Parameters<typeof formatUsageReport>[0]);
  if (!isChannelName(name)) throw new UsageError(`unknown channel '${name}'`);
  const codec = channels[name] as ChannelCodec;
  const values = codec.transport === 'tcp' && Array.isArray(value) ? value : [value];
  return values.map((v) => toHex(codec.encode(v))).join('');
}

async function decodeStdin(decode: (input: string, out: Out) => void, out: Out): Promise<number> {
  const lines = createInterface({ input: process.stdin, crlfDelay: Number.POSITIVE_INFINITY });
  let failures = 0;
  for await (const line of lines) {
    if (line.trim() === '') continue;
    try {
      decode(line, out);
    } catch (error) {
      failures++;
      out(errorJson(error));
    }
  }
  return failures > 0 ? 1 : 0;
}

export async function main(
  argv: string[],
  out: Out = (l) => process.stdout.write(`${l}\n`),
): Promise<number> {
  const [command, ...rest] = argv;
  try {
    if (command === undefined || command === '--help' || command === '-h' || command === 'help') {
      out(help);
      return command === undefined ? 2 : 0;
    }
    if (command === 'decode') {
      const [name, hex] = rest;
      if (name === undefined) throw new UsageError('decode needs a channel');
      const decode = decoderFor(name);
      if (hex === undefined) return await decodeStdin(decode, out);
      decode(rest.slice(1).join(' '), out);
      return 0;
    }
    if (command === 'encode') {
      const [name, json] = rest;
      if (name === undefined || json === undefined)
        throw new UsageError('encode needs a channel and JSON');
      out(encode(name, json));
      return 0;
    }
    if (command === 'demo') {
      runDemo(out);
      return 0;
    }
    if ((logCommands as readonly string[]).includes(command)) {
      if (rest.length === 0)
        throw new UsageError(`${command} needs a ${command === 'logs' ? 'folder' : 'file'}`);
      return await runLogCommand(command, rest, out);
    }
    throw new UsageError(`unknown command '${command}'`);
  } catch (error) {
    if (error instanceof UsageError) {
      process.stderr.write(`frc-proto: ${error.message} (see frc-proto --help)\n`);
      return 2;
    }
    process.stderr.write(`frc-proto: ${errorText(error)}\n`);
    return 1;
  }
}
