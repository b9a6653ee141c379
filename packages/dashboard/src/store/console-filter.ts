// Console filters: words to include, `!word` to exclude, all case-insensitive; and the pieces of a
// message to highlight for a search.

export interface ConsoleFilter {
  include: string[];
  exclude: string[];
}

export function parseFilter(text: string): ConsoleFilter {
  const include: string[] = [];
  const exclude: string[] = [];
  for (const word of text.trim().toLowerCase().split(/\s+/)) {
    if (word === '' || word === '!') continue;
    if (word.startsWith('!')) exclude.push(word.slice(1));
    else include.push(word);
  }
  return { include, exclude };
}

/** True when every include word is in the text and no exclude word is. */
export function matchesFilter(text: string, filter: ConsoleFilter): boolean {
  const t = text.toLowerCase();
  for (const w of filter.exclude) if (t.includes(w)) return false;
  for (const w of filter.include) if (!t.includes(w)) return false;
  return true;
}

/** The text split into [piece, isMatch] runs for a search term (case-insensitive). */
export function highlight(text: string, term: string): [string, boolean][] {
  if (term === '') return [[text, false]];
  const out: [string, boolean][] = [];
  const lower = text.toLowerCase();
  const needle = term.toLowerCase();
  let at = 0;
  for (let i = lower.indexOf(needle); i >= 0; i = lower.indexOf(needle, at)) {
    if (i > at) out.push([text.slice(at, i), false]);
    out.push([text.slice(i, i + needle.length), true]);
    at = i + needle.length;
  }
  if (at < text.length) out.push([text.slice(at), false]);
  return out;
}
