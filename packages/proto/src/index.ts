// @frc-sim/proto: the public API. Types come from here only. No Node built-ins (runs in browsers).

export type * from './types.js';
export { DecodeError, isDecodeError } from './decode-error.js';
export { ports, type PortName } from './ports.js';

export { channels, channelNames, isChannelName, type ChannelCodec, type ChannelName } from './channels/index.js';
export { decodeDsToRio, encodeDsToRio, encodeRequest, dsToRioTags } from './channels/ds-to-rio.js';
export { decodeRioToDs, encodeRioToDs, rioToDsTags } from './channels/rio-to-ds.js';
export { decodeDsToRioFrame, encodeDsToRioFrame, dsToRioFrames } from './channels/ds-to-rio-tcp.js';
export { decodeRioToDsFrame, encodeRioToDsFrame, rioToDsFrames } from './channels/rio-to-ds-tcp.js';
export { decodeFmsToDs, encodeFmsToDs, tournamentLevels } from './channels/fms-to-ds.js';
export { decodeDsToFms, encodeDsToFms, dsToFmsTags } from './channels/ds-to-fms.js';
export { decodeDsToFmsFrame, encodeDsToFmsFrame, dsToFmsFrames } from './channels/ds-to-fms-tcp.js';
export { decodeFmsToDsFrame, encodeFmsToDsFrame, fmsToDsFrames, stationStatuses } from './channels/fms-to-ds-tcp.js';
export {
  decodeDsToDashboardFrame,
  encodeDsToDashboardFrame,
  dsToDashboardFrames,
} from './channels/ds-to-dashboard-tcp.js';
export { matchTypes, versionFrameTypes } from './channels/shared-frames.js';
export { parseDsStatus, formatDsStatus, dsStatusWireSchema, ipToU32, u32ToIp } from './ds-status.js';

export {
  parseUsageReport,
  formatUsageReport,
  usageEntry,
  usageResources,
  languages,
  frameworks,
  driveTypes,
  counterModes,
  triggerTypes,
  spiPorts,
  encodingTypes,
  type UsageResource,
} from './usage-report.js';
export { challengeResponse, challengeResponses, type ChallengeResponseName } from './challenge.js';

export { ByteReader } from './wire/byte-reader.js';
export { ByteWriter } from './wire/byte-writer.js';
export { FrameSplitter, MAX_FRAME_BYTES } from './wire/frame-splitter.js';
export { toHex, fromHex } from './wire/hex.js';
export {
  readCtreCurrents,
  writeCtreCurrents,
  readRevCurrents,
  writeRevCurrents,
  pdpVoltage,
  pdpTemperature,
  CTRE_CHANNELS,
  REV_CHANNELS,
} from './wire/pdp-packing.js';
export {
  LABVIEW_EPOCH_OFFSET_SECONDS,
  labviewToIso,
  labviewToUnixMs,
  unixMsToLabview,
} from './wire/labview-time.js';
export { teamToRobotAddress } from './team-address.js';

export {
  readDslog,
  scanDslogEntries,
  decodeDslogEntries,
  DslogFollower,
  dslogFlag,
  dslogStatusBits,
  PdType,
  pdTypeNames,
  ENTRY_SECONDS,
  type Dslog,
  type DslogColumns,
  type DslogStatusFlag,
  type LogProblem,
  type PdTypeName,
} from './logs/dslog.js';
export {
  writeDslog,
  writeDslogEntry,
  encodeDslogEntry,
  encodeDslogHeader,
  dslogEntryAt,
  dslogStatusByte,
  type DslogEntry,
  type DslogPd,
} from './logs/dslog-writer.js';
export {
  readDsevents,
  DseventsFollower,
  parseRecordText,
  formatRecordText,
  findMatch,
  encodeDseventsRecord,
  encodeDseventsHeader,
  writeDsevents,
  type Dsevents,
  type DseventsRecord,
  type DseventsMessage,
  type DseventsKind,
  type DseventsMatch,
} from './logs/dsevents.js';
export type { LogHeader } from './logs/log-header.js';
