// FMS -> DS control, UDP 1121 every 500 ms (frcture 1.4.1, WIRE-NOTES "FMS <-> DS").
import type { FmsGameDataTag, FmsToDs, FmsToDsTag, TournamentLevel } from '../types.js';
import { ByteReader } from '../wire/byte-reader.js';
import { withWriter } from '../wire/byte-writer.js';
import { decodeUdpTags, defineTags, encodeUdpTags } from '../wire/tags.js';
import {
  decodeAlliance,
  decodeDate,
  decodeEnum,
  defineModeFlags,
  encodeAlliance,
  encodeDate,
  encodeEnum,
} from './fields.js';

export const channel = 'fms-to-ds';

/** Control: 0x80 e-stop, 0x40 A-stop (WIRE-NOTES, not in frcture), 0x04 enabled, 0x03 mode. */
const control = defineModeFlags({ estop: 0x80, astop: 0x40, enabled: 0x04 });

/** Tournament level byte (frcture 1.4.1). */
export const tournamentLevels: readonly TournamentLevel[] = [
  'test',
  'practice',
  'qualification',
  'playoff',
];

/** No tags are defined; newer FMSes send 0x20 (game data), kept as unknown (WIRE-NOTES). */
/** Ids: 0x20 game data (the newer FMS handshake; `... 02 20 52` is game data R). */
export const fmsToDsTags = defineTags<FmsGameDataTag>({
  32: {
    type: 'gameData',
    decode: (r) => ({ gameData: r.textRest() }),
    encode: (w, t) => w.text(t.gameData, 'gameData'),
  },
});

export function decodeFmsToDs(bytes: Uint8Array): FmsToDs {
  const r = new ByteReader(bytes, channel);
  return {
    sequence: r.u16(),
    commVersion: r.u8(),
    control: control.decode(r),
    request: r.u8(),
    alliance: decodeAlliance(r),
    tournamentLevel: decodeEnum(r, tournamentLevels, 'tournament level'),
    matchNumber: r.u16(),
    playNumber: r.u8(),
    date: decodeDate(r),
    remainingSeconds: r.u16(),
    tags: decodeUdpTags(r, fmsToDsTags) as FmsToDsTag[],
  };
}

export function encodeFmsToDs(packet: FmsToDs): Uint8Array {
  return withWriter((w) => {
    w.u16(packet.sequence, 'sequence');
    w.u8(packet.commVersion, 'commVersion');
    control.encode(w, packet.control, 'control');
    w.u8(packet.request, 'request');
    encodeAlliance(w, packet.alliance);
    encodeEnum(w, tournamentLevels, packet.tournamentLevel, 'tournamentLevel');
    w.u16(packet.matchNumber, 'matchNumber');
    w.u8(packet.playNumber, 'playNumber');
    encodeDate(w, packet.date);
    w.u16(packet.remainingSeconds, 'remainingSeconds');
    encodeUdpTags(w, fmsToDsTags, packet.tags);
  });
}
