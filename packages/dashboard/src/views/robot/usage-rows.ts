// The usage report as a readable table: resource, instance, context, what it means.
import { type UsageEntry, usageResources } from '@frc-sim/proto';

export interface UsageRow {
  code: string;
  resource: string;
  instance: string;
  context: string;
  meaning: string;
}

export function usageRows(entries: readonly UsageEntry[]): UsageRow[] {
  return entries.map((e) => {
    const row = usageResources[e.code];
    const instance = `${row?.instance ?? 'instance'} ${e.instance}`;
    const context = e.context === undefined ? '' : `${row?.context ?? 'context'} ${e.context}`;
    const meaning =
      [e.label, e.feature].filter(Boolean).join(', ') ||
      (row ? `${e.resource} in use` : 'not in the spec table');
    return { code: e.code, resource: e.resource, instance, context, meaning };
  });
}
