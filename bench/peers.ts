// Native peers for the benchmarks (issue 25), installed and built by the bench itself from the
// registries, never by hand: WPILib's C++ DataLogReader from robotpy-native-wpiutil, and WPILib's
// DS packet code (halsim::DSCommPacket) from robotpy-halsim-ds-socket (PyPI, into the Python
// peer's venv, .venv-peer), built with the machine's g++; the Rust `ds` crate (crates.io) built
// with cargo; and a native DS stand-in (udp-rtt.cpp) that times frc-sim's replies without a Node
// client's own jitter. A peer that cannot be had is said in one line and its rows are left out (the
// stand-in's, to the Node client); nothing fails on it.
import { execFile, execFileSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';

const root = join(import.meta.dirname, '..');
const venv = join(root, '.venv-peer');
const built = join(root, 'bench', '.peers');
/** The wheels, at the WPILib version the tests use (halsim-ds-socket brings wpinet and the HAL). */
const WHEELS = ['robotpy-native-wpiutil==2026.2.2', 'robotpy-halsim-ds-socket==2026.2.2'];

const run = (cmd: string, args: string[]) =>
  execFileSync(cmd, args, { cwd: root, stdio: ['ignore', 'pipe', 'pipe'] }).toString();

interface Native {
  /** native/<name> folders (include/, lib/) by name, and halsim_ds_socket's lib folder. */
  lib: (name: string) => string;
  include: (name: string) => string;
  halsim: string;
}

/** The venv's native WPILib folders, installing the wheels when they are not there. */
function native(): Native {
  const python = join(venv, 'bin', 'python');
  if (!existsSync(python)) run('python3', ['-m', 'venv', venv]);
  const site = () =>
    run(python, ['-c', 'import sysconfig; print(sysconfig.get_paths()["purelib"])']).trim();
  const has = () =>
    existsSync(join(site(), 'native', 'wpiutil', 'include', 'wpi', 'DataLogReader.h')) &&
    existsSync(join(site(), 'halsim_ds_socket', 'lib', 'libhalsim_ds_socket.so'));
  if (!has()) run(join(venv, 'bin', 'pip'), ['install', '-q', ...WHEELS]);
  if (!has()) throw new Error(`${WHEELS.join(' and ')} did not install their libraries`);
  const dir = site();
  return {
    lib: (name) => join(dir, 'native', name, 'lib'),
    include: (name) => join(dir, 'native', name, 'include'),
    halsim: join(dir, 'halsim_ds_socket', 'lib'),
  };
}

/** Builds bench/peers/<source> into bench/.peers/<name>; its path, or null (said why). */
function build(name: string, source: string, args?: (n: Native) => string[]): string | null {
  try {
    const exe = join(built, name);
    const flags = args ? args(native()) : []; // only a harness of WPILib's needs the wheels
    mkdirSync(built, { recursive: true });
    run('g++', ['-O2', '-std=c++20', join(root, 'bench', 'peers', source), ...flags, '-o', exe]);
    return exe;
  } catch (error) {
    console.log(`(no ${name} peer: ${(error as Error).message.split('\n')[0]})`);
    return null;
  }
}

/**
 * The native DS stand-in (bench/peers/udp-rtt.cpp): `count` packets to 127.0.0.1:`port` every
 * `intervalMs`, replies taken on `listen`; resolves to the latencies in ms. Null if not built.
 */
export function udpRttPeer():
  | ((
      port: number,
      listen: number,
      count: number,
      intervalMs: number,
      hex: string,
    ) => Promise<number[]>)
  | null {
  const exe = build('udp-rtt', 'udp-rtt.cpp');
  if (!exe) return null;
  return (port, listen, count, intervalMs, hex) =>
    new Promise((resolve, reject) =>
      execFile(exe, [port, listen, count, intervalMs, hex].map(String), (error, stdout) =>
        error ? reject(error) : resolve((JSON.parse(stdout) as { latencies: number[] }).latencies),
      ),
    );
}

/** The C++ DataLogReader harness (bench/peers/wpilog-reader.cpp); null if it cannot be built. */
export function wpilogReaderPeer(): string | null {
  return build('wpilog-reader', 'wpilog-reader.cpp', (n) => [
    `-I${n.include('wpiutil')}`,
    `-L${n.lib('wpiutil')}`,
    '-lwpiutil',
    `-Wl,-rpath,${n.lib('wpiutil')}`,
  ]);
}

/**
 * WPILib's DSCommPacket over one control packet (hex), `rounds` rounds of `calls` calls: ns per
 * DecodeUDP and per SetupSendBuffer (each the best round), and the reply's hex; null if the peer
 * cannot be built.
 */
export function dscommPacketPeer():
  | ((packetHex: string, calls: number, rounds: number) => DsCommFigures)
  | null {
  let libs: string[] = [];
  const exe = build('dscomm-packet', 'dscomm-packet.cpp', (n) => {
    libs = [n.halsim, n.lib('wpihal'), n.lib('wpinet'), n.lib('wpiutil')];
    return [
      `-I${n.include('wpiutil')}`,
      `-I${n.include('wpinet')}`,
      `-L${n.halsim}`,
      '-lhalsim_ds_socket',
      ...['wpinet', 'wpiutil'].flatMap((l) => [`-L${n.lib(l)}`, `-l${l}`]),
      `-L${n.lib('wpihal')}`,
      '-lwpiHal',
    ];
  });
  if (!exe) return null;
  // The wheel's library finds its own dependencies by its RUNPATH ($ORIGIN), not ours.
  const env = { ...process.env, LD_LIBRARY_PATH: libs.join(':') };
  return (hex, calls, rounds) => {
    const out = execFileSync(exe, [hex, String(calls), String(rounds)], {
      env,
      stdio: ['ignore', 'pipe', 'ignore'],
    });
    return JSON.parse(out.toString().trim().split('\n').at(-1) as string) as DsCommFigures;
  };
}
export interface DsCommFigures {
  decodeNs: number;
  encodeNs: number;
  reply: string;
}

/** The peer's answer for one file: best ms of `rounds`, and the checksum its reading gave. */
export function runWpilogReaderPeer(exe: string, file: string, rounds: number) {
  return JSON.parse(run(exe, [file, String(rounds)])) as {
    ms: number;
    records: number;
    controls: number;
    sum: number;
    trues: number;
    bytes: number;
  };
}

/** The ds crate's version the harness is written against. */
const DS_CRATE = '1.2.4';

/**
 * The ds crate's source from crates.io with its codec made reachable: `mod proto` public, the
 * control packet's fields and its Tag trait public (the crate's own code, nothing else changed).
 */
function dsCrateSource(): string {
  const src = join(built, 'ds-src');
  const probe = join(built, 'ds-fetch');
  mkdirSync(join(probe, 'src'), { recursive: true });
  writeFileSync(
    join(probe, 'Cargo.toml'),
    `[package]\nname = "ds-fetch"\nversion = "0.0.0"\nedition = "2021"\n\n[dependencies]\nds = "=${DS_CRATE}"\n\n[workspace]\n`,
  );
  writeFileSync(join(probe, 'src', 'main.rs'), 'fn main() {}\n');
  const meta = JSON.parse(
    run('cargo', [
      'metadata',
      '--format-version',
      '1',
      '--manifest-path',
      join(probe, 'Cargo.toml'),
    ]),
  ) as { packages: { name: string; version: string; manifest_path: string }[] };
  const ds = meta.packages.find((p) => p.name === 'ds' && p.version === DS_CRATE);
  if (!ds) throw new Error(`cargo found no ds ${DS_CRATE}`);
  rmSync(src, { recursive: true, force: true });
  cpSync(dirname(ds.manifest_path), src, { recursive: true });
  const patch = (file: string, from: RegExp, to: string) => {
    const path = join(src, file);
    const text = readFileSync(path, 'utf8');
    if (!from.test(text)) throw new Error(`ds ${DS_CRATE}: ${file} is not as the harness expects`);
    writeFileSync(path, text.replace(from, to));
  };
  patch('src/lib.rs', /^mod proto;/m, 'pub mod proto;');
  patch('src/proto/udp/outbound.rs', /pub\(crate\) /g, 'pub ');
  patch('src/proto/udp/outbound/types/tags.rs', /^pub\(crate\) trait Tag/m, 'pub trait Tag');
  return src;
}

export interface DsCrateFigures {
  decodeNs: number;
  encodeNs: number;
  decoded: {
    sequence: number;
    status: number;
    trace: number;
    battery: number;
    requestDate: boolean;
  };
  encoded: string;
}

/**
 * The ds crate's decode of `replyHex` and its encode of 6 joysticks, `rounds` rounds of `calls`
 * calls (ns per call of the best round); or null.
 */
export function dsCratePeer():
  | ((replyHex: string, calls: number, rounds: number) => DsCrateFigures)
  | null {
  try {
    dsCrateSource();
    const target = join(built, 'ds-target');
    run('cargo', [
      'build',
      '--release',
      '--quiet',
      '--manifest-path',
      join(root, 'bench', 'peers', 'ds-crate', 'Cargo.toml'),
      '--target-dir',
      target,
    ]);
    const exe = join(target, 'release', 'ds-crate-peer');
    return (hex, calls, rounds) =>
      JSON.parse(run(exe, [hex, String(calls), String(rounds)])) as DsCrateFigures;
  } catch (error) {
    console.log(`(no ds crate peer: ${(error as Error).message.split('\n')[0]})`);
    return null;
  }
}
