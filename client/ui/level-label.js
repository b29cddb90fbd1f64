/**
 * How an uploaded hole's version is shown wherever levels are listed (the lobby's cards, the
 * upload screen's own holes): "v2 · 22 Dec 2026", the version and the day it was uploaded,
 * in the player's time zone. Month names are spelled here, so every browser shows the same.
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
