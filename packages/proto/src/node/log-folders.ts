// Where the Driver Stations keep their logs on a Windows DS laptop, as the default for
// `frc-dashboard --logs` and `frc-proto logs`: the NI DS writes C:\Users\Public\Documents\FRC\Log
// Files. (The FIRST DS writes .wpilog under Public Documents\firstds; this reader has no .wpilog
// yet.) Platform, environment and the file check are injectable, so it is tested on any OS.
import { existsSync } from 'node:fs';
import { win32 } from 'node:path';

export interface Host {
  platform: NodeJS.Platform;
  env: NodeJS.ProcessEnv;
  exists(path: string): boolean;
}

const thisHost: Host = { platform: process.platform, env: process.env, exists: existsSync };

/** The NI DS's log folder where it would be on this machine, or undefined off Windows. */
export function niLogFolderPath(host: Host = thisHost): string | undefined {
  if (host.platform !== 'win32') return undefined;
  const publicDir = host.env.PUBLIC ?? win32.join(host.env.SystemDrive ?? 'C:', '\\Users\\Public');
  return win32.join(publicDir, 'Documents', 'FRC', 'Log Files');
}

/** That folder when it exists (the default for --logs), else undefined. */
export function defaultLogFolder(host: Host = thisHost): string | undefined {
  const path = niLogFolderPath(host);
  return path !== undefined && host.exists(path) ? path : undefined;
}
