/**
 * How a hole is labelled wherever levels are listed (the lobby's cards and course, the upload
 * screen's own holes): an upload's version, "v2 · 22 Dec 2026", the version and the day it was
 * uploaded, in the player's time zone (month names are spelled here, so every browser shows
 * the same); and its par beside the hole analysis's, "Par 3 · suggested 2 · fair (2/5)".
 */

const MONTHS = ['Jan', 'Feb', 'Mar', 'Apr', 'May', 'Jun', 'Jul', 'Aug', 'Sep', 'Oct', 'Nov', 'Dec'];

/**
 * @param {{ version?: number, updatedAt?: string }} level  a `GET /api/levels` entry
 * @returns {string}  empty for a built-in hole (no version) or an unreadable date
 */
export function versionLabel(level) {
  if (typeof level.version !== 'number') return '';
  const when = new Date(level.updatedAt ?? '');
  if (Number.isNaN(when.getTime())) return `v${level.version}`;
  return `v${level.version} · ${when.getDate()} ${MONTHS[when.getMonth()]} ${when.getFullYear()}`;
}

/**
 * The analysis's difficulty in a word.
 * @param {number} d  1 (easy) to 5
 */
export const difficultyWord = (d) =>
  ['', 'easy', 'fair', 'tricky', 'hard', 'very hard'][d] ?? String(d);

/**
 * A hole's par and what the hole analysis makes of it: "Par 3 · suggested 2 · fair (2/5)";
 * just the par when the hole has no analysis.
 * @param {number | null | undefined} par
 * @param {{ suggestedPar?: number | null, difficulty?: number | null } | null | undefined} analysis
 * @returns {string}
 */
export function parLabel(par, analysis) {
  const parts = [typeof par === 'number' ? `Par ${par}` : 'No par'];
  if (typeof analysis?.suggestedPar === 'number') parts.push(`suggested ${analysis.suggestedPar}`);
  if (typeof analysis?.difficulty === 'number') {
    parts.push(`${difficultyWord(analysis.difficulty)} (${analysis.difficulty}/5)`);
  }
  return parts.join(' · ');
}
