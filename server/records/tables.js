/**
 * The records of a hole, as rules (pure): the best finishes of all time, of this week and of
 * today, and each player's personal best. Every store (server/store/*record-store.js) and
 * the records service (records.js) use these and no other copy.
 *
 *   - A finish is a hole the server played in which the player's ball went in (status
 *     `holed`), with the player's strokes; nothing else counts.
 *   - Fewer strokes is better; a tie goes to the earlier finish (then the smaller replay id,
 *     so that the order is total and every store agrees).
 *   - A table holds each player once, with their best: a player is their device's identity
 *     (its hash, `who`); a finish without one stands for itself.
 *   - Periods are UTC: the day is its date (2026-12-22), the week its ISO 8601 week
 *     (2026-W52, from Monday). A table of another period than the finish's starts afresh.
 *
 * @typedef {object} Entry  one line of a table; `who` is never shown (tablesAt drops it)
 * @property {string} name      the player's display name in their room (already cleaned)
 * @property {number} strokes
 * @property {number} at        when the hole ended (server ms)
 * @property {string} replayId
 * @property {string | null} who  the identity hash
 *
 * @typedef {{ key: string, entries: Entry[] }} PeriodTable
 * @typedef {{ v: 1, allTime: Entry[], week: PeriodTable, day: PeriodTable }} TablesDoc
 * @typedef {{ strokes: number, at: number, replayId: string }} Best
 * @typedef {{ allTime: number | null, week: number | null, day: number | null }} Ranks
 *   1-based places in each table; null where the finish is not in it
 */

/** How many finishes each table shows. */
export const RECORD_TABLE_SIZE = 10;

const DAY_MS = 86_400_000;

/**
 * The UTC day and ISO week a time falls in.
 * @param {number} atMs
 * @returns {{ day: string, week: string }}
 */
export function periodKeys(atMs) {
  const date = new Date(atMs);
  const day = date.toISOString().slice(0, 10);
  // ISO 8601: a week belongs to the year of its Thursday, and week 1 holds the year's first
  // Thursday, so the week number is 1 + the whole weeks from 1 January to that Thursday.
  const midnight = Math.floor(atMs / DAY_MS) * DAY_MS;
  const weekday = (date.getUTCDay() + 6) % 7; // Monday 0 … Sunday 6
  const thursday = new Date(midnight + (3 - weekday) * DAY_MS);
  const year = thursday.getUTCFullYear();
  const week = 1 + Math.floor((thursday.getTime() - Date.UTC(year, 0, 1)) / (7 * DAY_MS));
  return { day, week: `${year}-W${String(week).padStart(2, '0')}` };
}

/**
 * Whether finish `a` ranks above finish `b`.
 * @param {{ strokes: number, at: number, replayId: string }} a
 * @param {{ strokes: number, at: number, replayId: string }} b
 */
export function beats(a, b) {
  if (a.strokes !== b.strokes) return a.strokes < b.strokes;
  if (a.at !== b.at) return a.at < b.at;
  return a.replayId < b.replayId;
}

/** @returns {TablesDoc} */
export function emptyTables() {
  return { v: 1, allTime: [], week: { key: '', entries: [] }, day: { key: '', entries: [] } };
}

/**
 * A table with a finish placed in it.
 * @param {Entry[]} entries  in rank order
 * @param {Entry} entry
 * @returns {{ entries: Entry[], rank: number | null }}
 */
export function placeEntry(entries, entry) {
  const same = entry.who === null ? -1 : entries.findIndex((e) => e.who === entry.who);
  if (same >= 0 && !beats(entry, entries[same])) return { entries, rank: null };
  const others = entries.filter((_, i) => i !== same);
  let index = others.findIndex((e) => beats(entry, e));
  if (index < 0) index = others.length;
  if (index >= RECORD_TABLE_SIZE) return { entries, rank: null };
  const placed = [...others.slice(0, index), entry, ...others.slice(index)];
  return { entries: placed.slice(0, RECORD_TABLE_SIZE), rank: index + 1 };
}

/**
 * A period's table with a finish of period `key` placed in it: a table of an earlier period
 * starts afresh; a finish of an earlier period than the table's (a node's clock behind
 * another's) is not placed.
 * @param {PeriodTable} table
 * @param {string} key
 * @param {Entry} entry
 * @returns {{ table: PeriodTable, rank: number | null }}
 */
function placeInPeriod(table, key, entry) {
  if (key < table.key) return { table, rank: null };
  const { entries, rank } = placeEntry(table.key === key ? table.entries : [], entry);
  return { table: { key, entries }, rank };
}

/**
 * The tables with one more finish.
 * @param {TablesDoc | null} doc
 * @param {Entry} entry
 * @returns {{ doc: TablesDoc, ranks: Ranks }}
 */
export function withFinish(doc, entry) {
  const tables = doc ?? emptyTables();
  const keys = periodKeys(entry.at);
  const allTime = placeEntry(tables.allTime, entry);
  const week = placeInPeriod(tables.week, keys.week, entry);
  const day = placeInPeriod(tables.day, keys.day, entry);
  return {
    doc: { v: 1, allTime: allTime.entries, week: week.table, day: day.table },
    ranks: { allTime: allTime.rank, week: week.rank, day: day.rank },
  };
}

/**
 * The widest table a finish now leads: a hole record, the week's best or the day's.
 * @param {Ranks} ranks
 * @returns {'allTime' | 'week' | 'day' | null}
 */
export function recordKind(ranks) {
  if (ranks.allTime === 1) return 'allTime';
  if (ranks.week === 1) return 'week';
  if (ranks.day === 1) return 'day';
  return null;
}

/**
 * @typedef {{ name: string, strokes: number, at: number, replayId: string }} PublicEntry
 */

/**
 * The tables as shown at `nowMs`: a week or a day that is over shows nothing.
 * @param {TablesDoc | null} doc
 * @param {number} nowMs
 * @returns {{ allTime: PublicEntry[], week: PublicEntry[], day: PublicEntry[] }}
 */
export function tablesAt(doc, nowMs) {
  const keys = periodKeys(nowMs);
  const shown = (/** @type {Entry[]} */ entries) =>
    entries.map(({ name, strokes, at, replayId }) => ({ name, strokes, at, replayId }));
  return {
    allTime: shown(doc?.allTime ?? []),
    week: doc?.week.key === keys.week ? shown(doc.week.entries) : [],
    day: doc?.day.key === keys.day ? shown(doc.day.entries) : [],
  };
}

/**
 * Every replay the tables point at: those the replay retention keeps.
 * @param {TablesDoc | null} doc
 * @returns {Set<string>}
 */
export function replayIdsOf(doc) {
  if (!doc) return new Set();
  return new Set([...doc.allTime, ...doc.week.entries, ...doc.day.entries].map((e) => e.replayId));
}

/**
 * A personal best after a finish: the finish when it has fewer strokes (the earlier keeps a
 * tie).
 * @param {Best | null} best
 * @param {Best} finish
 */
export function betterBest(best, finish) {
  return best === null || finish.strokes < best.strokes ? finish : best;
}

/** @param {unknown} e */
const isEntry = (e) => {
  const x = /** @type {any} */ (e);
  return (
    x !== null &&
    typeof x === 'object' &&
    typeof x.name === 'string' &&
    Number.isInteger(x.strokes) &&
    Number.isFinite(x.at) &&
    typeof x.replayId === 'string' &&
    (x.who === null || typeof x.who === 'string')
  );
};

/**
 * A tables document read from a store, or null when it is not one (damaged).
 * @param {unknown} value
 * @returns {TablesDoc | null}
 */
export function readTables(value) {
  const d = /** @type {any} */ (value);
  const period = (/** @type {any} */ p) =>
    p && typeof p.key === 'string' && Array.isArray(p.entries) && p.entries.every(isEntry);
  if (!d || d.v !== 1 || !Array.isArray(d.allTime) || !d.allTime.every(isEntry)) return null;
  return period(d.week) && period(d.day) ? d : null;
}

/**
 * A personal best read from a store, or null when it is not one.
 * @param {unknown} value
 * @returns {Best | null}
 */
export function readBest(value) {
  const b = /** @type {any} */ (value);
  return b && Number.isInteger(b.strokes) && Number.isFinite(b.at) && typeof b.replayId === 'string'
    ? { strokes: b.strokes, at: b.at, replayId: b.replayId }
    : null;
}
