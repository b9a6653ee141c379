// Match control from the page: only when the server runs --allow-control, which puts its per-run
// token in a meta tag of the page (docs/security.md); every request carries it and JSON.

/** The control token the page was served with, or null when match control is off. */
export function controlToken(): string | null {
  return document.querySelector('meta[name="frc-control-token"]')?.getAttribute('content') ?? null;
}

/** POSTs a field action; the server's error in words, or null when it was done. */
export async function fieldAction(path: string, body: unknown = {}): Promise<string | null> {
  const token = controlToken();
  if (!token) return 'match control is off: start frc-dashboard with --field --allow-control';
  try {
    const r = await fetch(`/api/field/${path}`, {
      method: 'POST',
      headers: { 'content-type': 'application/json', 'x-frc-token': token },
      body: JSON.stringify(body),
    });
    if (r.ok) return null;
    const answer = (await r.json().catch(() => ({}))) as { error?: string };
    return answer.error ?? `the server answered ${r.status}`;
  } catch {
    return 'the server did not answer';
  }
}
