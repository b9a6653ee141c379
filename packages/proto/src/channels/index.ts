// Channel name -> codec. The name is the file, the CLI argument, the test and the metrics label.
import { decodeDsToDashboardFrame, encodeDsToDashboardFrame } from './ds-to-dashboard-tcp.js';
import { decodeDsToFms, encodeDsToFms } from './ds-to-fms.js';
import { decodeDsToFmsFrame, encodeDsToFmsFrame } from './ds-to-fms-tcp.js';
import { decodeDsToRio, encodeDsToRio } from './ds-to-rio.js';
import { decodeDsToRioFrame, encodeDsToRioFrame } from './ds-to-rio-tcp.js';
import { decodeFmsToDs, encodeFmsToDs } from './fms-to-ds.js';
import { decodeFmsToDsFrame, encodeFmsToDsFrame } from './fms-to-ds-tcp.js';
import { decodeRioToDs, encodeRioToDs } from './rio-to-ds.js';
import { decodeRioToDsFrame, encodeRioToDsFrame } from './rio-to-ds-tcp.js';

/** A UDP channel's codec works on whole datagrams; a TCP channel's on whole frames. */
export interface ChannelCodec<T = unknown> {
  readonly name: ChannelName;
  readonly transport: 'udp' | 'tcp';
  decode(bytes: Uint8Array): T;
  encode(value: T): Uint8Array;
}

function codec<T>(
  name: ChannelName,
  transport: 'udp' | 'tcp',
  decode: (bytes: Uint8Array) => T,
  encode: (value: T) => Uint8Array,
): ChannelCodec<T> {
  return { name, transport, decode, encode } as ChannelCodec<T>;
}

export const channelNames = [
  'ds-to-rio',
  'rio-to-ds',
  'ds-to-rio-tcp',
  'rio-to-ds-tcp',
  'fms-to-ds',
  'ds-to-fms',
  'ds-to-fms-tcp',
  'fms-to-ds-tcp',
  'ds-to-dashboard-tcp',
] as const;
export type ChannelName = (typeof channelNames)[number];

export const channels = {
  'ds-to-rio': codec('ds-to-rio', 'udp', decodeDsToRio, encodeDsToRio),
  'rio-to-ds': codec('rio-to-ds', 'udp', decodeRioToDs, encodeRioToDs),
  'ds-to-rio-tcp': codec('ds-to-rio-tcp', 'tcp', decodeDsToRioFrame, encodeDsToRioFrame),
  'rio-to-ds-tcp': codec('rio-to-ds-tcp', 'tcp', decodeRioToDsFrame, encodeRioToDsFrame),
  'fms-to-ds': codec('fms-to-ds', 'udp', decodeFmsToDs, encodeFmsToDs),
  'ds-to-fms': codec('ds-to-fms', 'udp', decodeDsToFms, encodeDsToFms),
  'ds-to-fms-tcp': codec('ds-to-fms-tcp', 'tcp', decodeDsToFmsFrame, encodeDsToFmsFrame),
  'fms-to-ds-tcp': codec('fms-to-ds-tcp', 'tcp', decodeFmsToDsFrame, encodeFmsToDsFrame),
  'ds-to-dashboard-tcp': codec(
    'ds-to-dashboard-tcp',
    'tcp',
    decodeDsToDashboardFrame,
    encodeDsToDashboardFrame,
  ),
} as const;

export function isChannelName(name: string): name is ChannelName {
  return (channelNames as readonly string[]).includes(name);
}
