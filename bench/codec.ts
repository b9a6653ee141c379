// bench/codec: decode and encode throughput per message kind, 1x/10x/100x, peak memory.
import {
  type DsToRio,
  DsToRioView,
  decodeDsToRio,
  decodeRioToDs,
  decodeRioToDsFrame,
  encodeDsToRio,
  encodeDsToRioInto,
  encodeRioToDs,
  encodeRioToDsFrame,
  encodeRioToDsInto,
  FrameSplitter,
  JoystickValues,
  makeDsToRio,
  makeRioToDs,
  type RioToDs,
  RioToDsView,
  toHex,
} from '@frc-sim/proto';
import { fmt, peakMemory, printTable, type Row, scaled, time } from './harness.js';
import { dsCratePeer, dscommPacketPeer } from './peers.js';

export function runCodecBench(): void {
  // Inputs built before any timed loop.
  const smallDs = Uint8Array.from([0x0c, 0x8c, 0x01, 0x04, 0x10, 0x04]);
  const smallRio = Uint8Array.from([0x0b, 0x51, 0x01, 0x00, 0x31, 0x0c, 0x38, 0x00]);
  const joystick = {
    type: 'joystick' as const,
    axes: [-9, 3, 0, 27, -9, 3],
    buttons: new Array(16).fill(false),
    povs: [-1],
  };
  const sixJoysticks = makeDsToRio({
    sequence: 1,
    enabled: true,
    alliance: { color: 'blue', position: 2 },
    tags: new Array(6).fill(joystick),
  });
  const cpuCan = makeRioToDs({
    sequence: 1,
    enabled: true,
    tags: [
      {
        type: 'cpu',
        cpus: [
          { timeCritical: 45.5, aboveNormal: 0, normal: 0, low: 8.8 },
          { timeCritical: 28.7, aboveNormal: 0, normal: 0, low: 9.8 },
        ],
      },
      { type: 'can', utilization: 0.4, busOff: 0, txFull: 1, rxErrors: 0, txErrors: 128 },
    ],
  });
  const dsBytes = encodeDsToRio(sixJoysticks);
  const rioBytes = encodeRioToDs(cpuCan);

  const rows: Row[] = [
    ...scaled('decode ds-to-rio header only (6 B)', 100_000, smallDs.length, () =>
      decodeDsToRio(smallDs),
    ),
    ...scaled('decode rio-to-ds header only (8 B)', 100_000, smallRio.length, () =>
      decodeRioToDs(smallRio),
    ),
    ...scaled(`decode ds-to-rio 6 joysticks (${dsBytes.length} B)`, 50_000, dsBytes.length, () =>
      decodeDsToRio(dsBytes),
    ),
    ...scaled(`encode ds-to-rio 6 joysticks (${dsBytes.length} B)`, 50_000, dsBytes.length, () =>
      encodeDsToRio(sixJoysticks),
    ),
    ...scaled(`decode rio-to-ds CPU+CAN (${rioBytes.length} B)`, 50_000, rioBytes.length, () =>
      decodeRioToDs(rioBytes),
    ),
    ...scaled(`encode rio-to-ds CPU+CAN (${rioBytes.length} B)`, 50_000, rioBytes.length, () =>
      encodeRioToDs(cpuCan),
    ),
  ];
  printTable('codec: whole messages', rows);

  // The in-place path (issue 25): a view over the bytes, every field read; encoders into one
  // reused buffer. Each loop reads every value so nothing is left unread for the comparison.
  const dsView = new DsToRioView();
  const rioView = new RioToDsView();
  const out = new Uint8Array(1500);
  // An integer sink (a float one would box a number per read and time the boxing).
  let sink = 0;
  const sixOutputs = makeRioToDs({
    sequence: 1,
    enabled: true,
    tags: Array.from({ length: 6 }, (_, i) => ({
      type: 'joystickOutput' as const,
      outputs: i,
      leftRumble: 1000 * i,
      rightRumble: 0,
    })),
  });
  const inPlace: Row[] = [
    ...scaled('view rio-to-ds header (8 B)', 100_000, smallRio.length, () => {
      const v = rioView.wrap(smallRio);
      sink = (sink + v.sequence + v.statusByte + v.traceByte + v.battery * 256) | 0;
    }),
    ...scaled(
      `view ds-to-rio 6 joysticks, every value (${dsBytes.length} B)`,
      50_000,
      dsBytes.length,
      () => {
        const v = dsView.wrap(dsBytes);
        sink = (sink + v.sequence + v.controlByte + v.requestByte + v.station) | 0;
        for (let i = 0; i < v.tagCount; i++) {
          if (!v.isJoystick(i)) continue;
          for (let k = v.axisCount(i) - 1; k >= 0; k--) sink = (sink + v.axis(i, k)) | 0;
          for (let k = v.buttonCount(i) - 1; k >= 0; k--) if (v.button(i, k)) sink = (sink + 1) | 0;
          for (let k = v.povCount(i) - 1; k >= 0; k--) sink = (sink + v.pov(i, k)) | 0;
        }
      },
    ),
    ...scaled(
      `encode ds-to-rio 6 joysticks into a buffer (${dsBytes.length} B)`,
      50_000,
      dsBytes.length,
      () => {
        sink = (sink + encodeDsToRioInto(out, 0, sixJoysticks)) | 0;
      },
    ),
    ...scaled(
      `encode rio-to-ds CPU+CAN into a buffer (${rioBytes.length} B)`,
      50_000,
      rioBytes.length,
      () => {
        sink = (sink + encodeRioToDsInto(out, 0, cpuCan)) | 0;
      },
    ),
    ...scaled('encode rio-to-ds 6 joystick outputs, object API', 50_000, 0, () => {
      sink = (sink + encodeRioToDs(sixOutputs).length) | 0;
    }),
    ...scaled('encode rio-to-ds 6 joystick outputs into a buffer', 50_000, 0, () => {
      sink = (sink + encodeRioToDsInto(out, 0, sixOutputs)) | 0;
    }),
  ];
  printTable('codec: in place (views, encoders into a buffer)', inPlace);

  // Beside WPILib's own C++ (halsim::DSCommPacket, the simulated robot's DS code): the same
  // 6-joystick control packet decoded, the same reply (6 joystick output tags) encoded; the
  // reply's bytes checked equal to ours before a figure is printed.
  const peer = dscommPacketPeer();
  if (peer) {
    const calls = PEER_CALLS;
    const theirs = peer(toHex(dsBytes), calls, 1);
    // The reply DSCommPacket makes of that packet on a fresh simulated HAL: enabled teleop,
    // nothing else set, 12 V, six joystick output tags of zeros.
    const reply: RioToDs = {
      sequence: Number.parseInt(theirs.reply.slice(0, 4), 16),
      commVersion: 1,
      status: {
        estop: false,
        brownout: false,
        codeInitializing: false,
        enabled: true,
        mode: 'teleop',
      },
      trace: {
        robotCode: false,
        isRoborio: false,
        test: false,
        autonomous: false,
        teleop: false,
        disabled: false,
      },
      battery: 12,
      requestDate: false,
      tags: Array.from({ length: 6 }, () => ({
        type: 'joystickOutput' as const,
        outputs: 0,
        leftRumble: 0,
        rightRumble: 0,
      })),
    };
    const ours = toHex(out.subarray(0, encodeRioToDsInto(out, 0, reply)));
    if (ours !== theirs.reply)
      throw new Error(`the replies differ: ours ${ours}, DSCommPacket's ${theirs.reply}`);
    // Timed as the C++ harness times its own: a plain loop, a new sequence each call, the best
    // of PEER_ROUNDS short rounds (no closure per call on either side), in turns with the peer's.
    const values = new JoystickValues();
    const [decodeNs, encodeNs, theirDecodeNs, theirEncodeNs] = inTurns(() => {
      const them = peer(toHex(dsBytes), calls, PEER_ROUNDS);
      return [
        bestRound(calls, () => decodeLoop(dsView, dsBytes.slice(), values, calls)),
        bestRound(calls, () => encodeLoop(out, reply, calls)),
        them.decodeNs,
        them.encodeNs,
      ];
    });
    printTable(
      "codec beside WPILib's C++ DSCommPacket (same bytes; ratio: ours / theirs in speed)",
      [
        peerRow(
          `decode ds-to-rio, 6 joysticks (${dsBytes.length} B), every value (DecodeUDP)`,
          'WPILib',
          decodeNs,
          theirDecodeNs,
        ),
        peerRow(
          `encode the reply, 6 joystick outputs (${ours.length / 2} B) (SetupSendBuffer)`,
          'WPILib',
          encodeNs,
          theirEncodeNs,
        ),
      ],
    );
  }

  // Beside the Rust ds crate (crates.io): its reply header decode and its control packet encode,
  // over a packet both write the same way (its encoder always says 10 buttons and no request).
  const rust = dsCratePeer();
  if (rust) {
    const calls = PEER_CALLS;
    const theirs = rust(toHex(smallRio), calls, 1);
    const header = rioView.wrap(smallRio);
    const read = {
      sequence: header.sequence,
      status: header.statusByte,
      trace: header.traceByte,
      battery: header.battery,
      requestDate: header.requestDate,
    };
    if (JSON.stringify(read) !== JSON.stringify(theirs.decoded))
      throw new Error(
        `the decodes differ: ours ${JSON.stringify(read)}, ds's ${JSON.stringify(theirs.decoded)}`,
      );
    const tenButtons = { ...joystick, buttons: new Array(10).fill(false) };
    const control: DsToRio = {
      ...makeDsToRio({
        sequence: 1,
        enabled: true,
        alliance: { color: 'blue', position: 2 },
        tags: new Array(6).fill(tenButtons),
      }),
      request: {
        dsPresent: false,
        rebootRoborio: false,
        restartCode: false,
        versionInfo: false,
        raw: 0,
      },
    };
    const written = toHex(out.subarray(0, encodeDsToRioInto(out, 0, control)));
    if (written !== theirs.encoded)
      throw new Error(`the encodes differ: ours ${written}, ds's ${theirs.encoded}`);
    const [decodeNs, encodeNs, theirDecodeNs, theirEncodeNs] = inTurns(() => {
      const them = rust(toHex(smallRio), calls, PEER_ROUNDS);
      return [
        bestRound(calls, () => headerLoop(rioView, smallRio, calls)),
        bestRound(calls, () => encodeControlLoop(out, control, calls)),
        them.decodeNs,
        them.encodeNs,
      ];
    });
    printTable('codec beside the Rust ds crate (same bytes; ratio: ours / theirs in speed)', [
      peerRow(
        'decode rio-to-ds header (8 B) (UdpResponsePacket::decode)',
        'ds crate',
        decodeNs,
        theirDecodeNs,
      ),
      peerRow(
        `encode ds-to-rio, 6 joysticks (${written.length / 2} B) (UdpControlPacket::encode)`,
        'ds crate',
        encodeNs,
        theirEncodeNs,
      ),
    ]);
  }
  if (sink === 0.5) console.log(sink); // keeps the loops' reads live

  // A 64 KiB rio-to-ds-tcp stream of stdout and error frames, cut into random chunks (1-1460 B).
  const frames: Uint8Array[] = [];
  let size = 0;
  for (let i = 0; size < 64 * 1024; i++) {
    const f =
      i % 4 === 3
        ? encodeRioToDsFrame({
            type: 'error',
            timestamp: i,
            sequence: i & 0xffff,
            occurrences: 1,
            code: -44007,
            isError: i % 8 === 7,
            isLVCode: false,
            details: 'Loop time of 0.02s overrun',
            location:
              'edu.wpi.first.wpilibj.IterativeRobotBase.printLoopOverrunMessage(IterativeRobotBase.java:412)',
            callStack: '',
          })
        : encodeRioToDsFrame({
            type: 'stdout',
            timestamp: i / 50,
            sequence: i & 0xffff,
            message: `Shooter at ${i} rpm, intake ok\n`,
          });
    frames.push(f);
    size += f.length;
  }
  const stream = new Uint8Array(size);
  let o = 0;
  for (const f of frames) {
    stream.set(f, o);
    o += f.length;
  }
  let seed = 1;
  const chunks: Uint8Array[] = [];
  for (let at = 0; at < stream.length; ) {
    seed = (seed * 1103515245 + 12345) >>> 0;
    const n = 1 + (seed % 1460);
    chunks.push(stream.subarray(at, at + n));
    at += n;
  }
  const splitter = new FrameSplitter('rio-to-ds-tcp');
  const onFrame = (f: Uint8Array) => {
    decodeRioToDsFrame(f);
  };
  const streamRows: Row[] = [1, 10, 100].map((scale) => {
    const seconds = time(() => {
      for (const c of chunks) splitter.push(c, onFrame);
    }, scale * 10);
    const passes = scale * 10;
    return {
      benchmark: `split+decode 64 KiB stdout/error stream (${frames.length} frames, ${chunks.length} chunks)`,
      scale: `${scale}x`,
      'MB/s': +((passes * stream.length) / seconds / 1e6).toFixed(1),
      'frames/s': fmt((passes * frames.length) / seconds),
    };
  });
  printTable('codec: TCP stream', streamRows);
  const mem = peakMemory();
  console.log(`\npeak RSS ${mem.rssMiB} MiB, peak heap ${mem.heapMiB} MiB`);
}

/** A row beside a peer: both rates from ns per call, and ours over theirs. */
function peerRow(work: string, peer: string, oursNs: number, theirsNs: number): Row {
  return {
    work,
    'frc-sim /s': fmt(1e9 / oursNs),
    [`${peer} /s`]: fmt(1e9 / theirsNs),
    ratio: +(theirsNs / oursNs).toFixed(2),
  };
}

/**
 * Each figure's best over three turns of `turn` (the peer's run and ours, one after the other):
 * on a shared machine a slow stretch then lands on either side, not on whichever ran alone in it
 * (issue 25: interleaved rounds). `turn` returns ns per call, one entry per figure.
 */
function inTurns(turn: () => number[]): number[] {
  let best = turn();
  for (let t = 1; t < 3; t++) best = turn().map((ns, i) => Math.min(ns, best[i]));
  return best;
}

/**
 * The rows beside a peer: PEER_ROUNDS rounds of PEER_CALLS calls on each side, each side's best
 * round kept. Rounds of 2-50 ms: this machine's slow stretches last seconds and land on rounds
 * of seconds whole (five rounds of millions of calls swung a figure by 2x from run to run); among
 * sixty short ones some fall where nothing else ran.
 */
const PEER_CALLS = 50_000;
const PEER_ROUNDS = 60;

/** ns per call, the best of PEER_ROUNDS rounds of `calls` (as bench/peers/* time theirs). */
function bestRound(calls: number, round: () => number): number {
  let best = Number.POSITIVE_INFINITY;
  for (let r = 0; r < PEER_ROUNDS; r++) {
    const t = performance.now();
    if (round() === -1) console.log('never');
    best = Math.min(best, ((performance.now() - t) * 1e6) / calls);
  }
  return best;
}

/** What DSCommPacket::DecodeUDP does per packet: the header and every joystick value, kept. */
function decodeLoop(view: DsToRioView, bytes: Uint8Array, values: JoystickValues, calls: number) {
  let seen = 0;
  for (let i = 0; i < calls; i++) {
    bytes[1] = i; // a new sequence each call, as on the wire
    const v = view.wrap(bytes);
    seen = (seen + v.sequence + v.controlByte + v.station + v.joysticksInto(values)) | 0;
  }
  return seen;
}

function encodeLoop(out: Uint8Array, reply: RioToDs, calls: number) {
  let written = 0;
  for (let i = 0; i < calls; i++) written = (written + encodeRioToDsInto(out, 0, reply)) | 0;
  return written;
}

/** What UdpResponsePacket::decode reads of a reply: sequence, status, trace, battery, date. */
function headerLoop(view: RioToDsView, bytes: Uint8Array, calls: number) {
  let seen = 0;
  for (let i = 0; i < calls; i++) {
    const v = view.wrap(bytes);
    seen =
      (seen + v.sequence + v.statusByte + v.traceByte + v.battery * 256 + (v.requestDate ? 1 : 0)) |
      0;
  }
  return seen;
}

function encodeControlLoop(out: Uint8Array, control: DsToRio, calls: number) {
  let written = 0;
  for (let i = 0; i < calls; i++) written = (written + encodeDsToRioInto(out, 0, control)) | 0;
  return written;
}
