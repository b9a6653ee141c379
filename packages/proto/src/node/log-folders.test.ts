// The Windows defaults, on a simulated win32 host.
import { describe, expect, it } from 'vitest';
import { defaultLogFolder, niLogFolderPath } from './log-folders.js';

const win = (env: NodeJS.ProcessEnv, existing: string[]) => ({
  platform: 'win32' as const,
  env,
  exists: (p: string) => existing.includes(p),
});

describe('log folders', () => {
  it("finds the NI DS's folder on a Windows DS laptop, only when it exists", () => {
    const folder = 'C:\\Users\\Public\\Documents\\FRC\\Log Files';
    expect(niLogFolderPath(win({ PUBLIC: 'C:\\Users\\Public' }, []))).toBe(folder);
    expect(defaultLogFolder(win({ PUBLIC: 'C:\\Users\\Public' }, [folder]))).toBe(folder);
    expect(defaultLogFolder(win({ PUBLIC: 'C:\\Users\\Public' }, []))).toBeUndefined();
    // PUBLIC unset: from the system drive.
    expect(niLogFolderPath(win({ SystemDrive: 'D:' }, []))).toBe(
      'D:\\Users\\Public\\Documents\\FRC\\Log Files',
    );
    // Off Windows there is no default.
    expect(defaultLogFolder({ platform: 'linux', env: {}, exists: () => true })).toBeUndefined();
  });
});
