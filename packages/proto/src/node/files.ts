// Reading a file a user or a peer named, safely: regular files only (a FIFO, a device or a folder
// is refused before it is opened for reading), a size limit checked before reading, and errors
// that say what is wrong without quoting the file's bytes. Node only: @frc-sim/proto/node.
import { closeSync, constants, fstatSync, openSync, readSync } from 'node:fs';
import { CliError } from './cli-runner.js';

/** Larger than any real DS log (a 2-hour .dslog is ~16 MB); a limit, not a target. */
export const DEFAULT_MAX_FILE_BYTES = 512 * 1024 * 1024;

/** What a non-regular file is, in words. */
function kindOf(stat: { isDirectory(): boolean; isFIFO(): boolean; isSocket(): boolean }): string {
  if (stat.isDirectory()) return 'a folder';
  if (stat.isFIFO()) return 'a pipe (FIFO)';
  if (stat.isSocket()) return 'a socket';
  return 'a device';
}

/**
 * The bytes of a regular file. Opened non-blocking (so a FIFO never hangs the open), checked with
 * fstat on the same descriptor, read up to its stated size and never past `maxBytes`.
 */
export function readRegularFile(
  path: string,
  label = path,
  maxBytes = DEFAULT_MAX_FILE_BYTES,
): Uint8Array {
  let fd: number;
  try {
    fd = openSync(path, constants.O_RDONLY | (constants.O_NONBLOCK ?? 0));
  } catch (error) {
    const code = (error as NodeJS.ErrnoException).code;
    if (code === 'ENOENT') throw new CliError(`${label}: no such file`);
    if (code === 'EISDIR') throw new CliError(`${label} is a folder, not a file`);
    if (code === 'EACCES' || code === 'EPERM') throw new CliError(`${label}: permission denied`);
    throw new CliError(`${label}: cannot open (${code ?? 'error'})`);
  }
  try {
    const stat = fstatSync(fd);
    if (!stat.isFile()) throw new CliError(`${label} is ${kindOf(stat)}, not a file`);
    if (stat.size > maxBytes)
      throw new CliError(
        `${label} is ${stat.size} bytes, over the ${maxBytes}-byte limit for a log`,
      );
    const bytes = new Uint8Array(stat.size);
    let filled = 0;
    while (filled < bytes.length) {
      const n = readSync(fd, bytes, filled, bytes.length - filled, filled);
      if (n === 0) break; // shrank while reading: what is there is what we have
      filled += n;
    }
    return filled === bytes.length ? bytes : bytes.subarray(0, filled);
  } catch (error) {
    if (error instanceof CliError) throw error;
    const code = (error as NodeJS.ErrnoException).code;
    throw new CliError(
      `${label}: cannot read (${code === 'EISDIR' ? 'a folder' : (code ?? 'error')})`,
    );
  } finally {
    closeSync(fd);
  }
}
