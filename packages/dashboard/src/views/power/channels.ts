// Power-distribution channels: how many the data has, and the names a team gives them.

/** 24 once any PDP/PDH report had more than 16 channels, else 16. */
export function detectChannels(reports: readonly (readonly number[])[]): 16 | 24 {
  return reports.some((r) => r.length > 16) ? 24 : 16;
}

const KEY = 'frc-dashboard.channel-names';

export function loadChannelNames(storage: Pick<Storage, 'getItem'> = localStorage): string[] {
  try {
    const parsed = JSON.parse(storage.getItem(KEY) ?? '[]');
    return Array.isArray(parsed) ? parsed.map((v) => String(v ?? '')) : [];
  } catch {
    return [];
  }
}

export function saveChannelNames(
  names: string[],
  storage: Pick<Storage, 'setItem'> = localStorage,
): void {
  storage.setItem(KEY, JSON.stringify(names));
}
