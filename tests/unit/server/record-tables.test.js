/**
 * The record rules (server/records/tables.js): periods, order, ties, one line per player,
 * table size, and the tables as shown at a time.
 */
import {
  periodKeys,
  placeEntry,
  withFinish,
  tablesAt,
  recordKind,
  replayIdsOf,
  betterBest,
  readTables,
  RECORD_TABLE_SIZE,
} from '../../../server/records/tables.js';

const at = (iso) => Date.parse(iso);
const entry = (name, strokes, time, who = name, replayId = `r-${name}-${strokes}`) => ({
  name,
  strokes,
  at: typeof time === 'string' ? at(time) : time,
  replayId,
  who,
});

test('the day is the UTC date and the week the ISO 8601 week, from Monday', () => {
  // Calendar facts: 2026-12-21 is a Monday; 1 January 2021 was a Friday, in week 53 of
  // 2020; 30 December 2024 was a Monday, in week 1 of 2025; 2026 has 53 weeks.
  expect(periodKeys(at('2026-12-22T08:00:00Z'))).toEqual({ day: '2026-12-22', week: '2026-W52' });
  expect(periodKeys(at('2026-12-21T00:00:00Z')).week).toBe('2026-W52');
  expect(periodKeys(at('2026-12-20T23:59:59.999Z')).week).toBe('2026-W51');
  expect(periodKeys(at('2021-01-01T12:00:00Z'))).toEqual({ day: '2021-01-01', week: '2020-W53' });
  expect(periodKeys(at('2024-12-30T00:00:00Z')).week).toBe('2025-W01');
  expect(periodKeys(at('2026-12-31T23:00:00Z')).week).toBe('2026-W53');
  expect(periodKeys(at('2027-01-04T00:00:00Z')).week).toBe('2027-W01');
  // UTC, whatever the server's zone: 23:30 UTC is still that day.
  expect(periodKeys(at('2026-12-22T23:30:00Z')).day).toBe('2026-12-22');
});

test('fewer strokes rank first, a tie goes to the earlier finish', () => {
  let entries = [];
  for (const e of [
    entry('Cy', 3, 3000),
    entry('Ada', 2, 5000),
    entry('Bob', 2, 4000),
    entry('Dee', 4, 1000),
  ]) {
    entries = placeEntry(entries, e).entries;
  }
  expect(entries.map((e) => e.name)).toEqual(['Bob', 'Ada', 'Cy', 'Dee']);
  // A later tie with the leader does not take the lead.
  const tie = placeEntry(entries, entry('Eve', 2, 6000));
  expect(tie.rank).toBe(3);
});

test('a table holds each player once, with their best; a finish without identity stands alone', () => {
  let entries = placeEntry([], entry('Ada', 4, 1000)).entries;
  // Worse and equal finishes of the same player change nothing.
  expect(placeEntry(entries, entry('Ada', 5, 2000))).toEqual({ entries, rank: null });
  expect(placeEntry(entries, entry('Ada', 4, 3000))).toEqual({ entries, rank: null });
  const better = placeEntry(entries, entry('Ada', 3, 4000));
  expect(better.rank).toBe(1);
  expect(better.entries).toEqual([entry('Ada', 3, 4000)]);
  entries = better.entries;
  entries = placeEntry(entries, entry('Guest', 5, 5000, null, 'r-1')).entries;
  entries = placeEntry(entries, entry('Guest', 5, 6000, null, 'r-2')).entries;
  expect(entries.map((e) => e.replayId)).toEqual(['r-Ada-3', 'r-1', 'r-2']);
});

test('a table keeps its best RECORD_TABLE_SIZE; a finish below them is not placed', () => {
  let entries = [];
  for (let i = 0; i < RECORD_TABLE_SIZE; i += 1) {
    entries = placeEntry(entries, entry(`P${i}`, 2 + i, 1000 + i)).entries;
  }
  expect(entries).toHaveLength(RECORD_TABLE_SIZE);
  expect(placeEntry(entries, entry('Late', 2 + RECORD_TABLE_SIZE, 99_000)).rank).toBeNull();
  const placed = placeEntry(entries, entry('New', 3, 99_000));
  expect(placed.rank).toBe(3);
  expect(placed.entries).toHaveLength(RECORD_TABLE_SIZE);
  expect(placed.entries.at(-1).name).toBe(`P${RECORD_TABLE_SIZE - 2}`);
});

test('the week and the day start afresh; all time keeps everything', () => {
  const monday = '2026-12-21T10:00:00Z';
  let { doc, ranks } = withFinish(null, entry('Ada', 2, monday));
  expect(ranks).toEqual({ allTime: 1, week: 1, day: 1 });
  expect(recordKind(ranks)).toBe('allTime');
  // Tuesday, worse: a new day, the same week.
  ({ doc, ranks } = withFinish(doc, entry('Bob', 3, '2026-12-22T10:00:00Z')));
  expect(ranks).toEqual({ allTime: 2, week: 2, day: 1 });
  expect(recordKind(ranks)).toBe('day');
  const tuesday = tablesAt(doc, at('2026-12-22T20:00:00Z'));
  expect(tuesday.allTime.map((e) => e.name)).toEqual(['Ada', 'Bob']);
  expect(tuesday.week.map((e) => e.name)).toEqual(['Ada', 'Bob']);
  expect(tuesday.day.map((e) => e.name)).toEqual(['Bob']);
  // Next Monday: a new week; nothing this week or today yet.
  const nextWeek = tablesAt(doc, at('2026-12-28T09:00:00Z'));
  expect(nextWeek).toEqual({ allTime: tuesday.allTime, week: [], day: [] });
  ({ doc, ranks } = withFinish(doc, entry('Cy', 4, '2026-12-28T09:30:00Z')));
  expect(ranks).toEqual({ allTime: 3, week: 1, day: 1 });
  expect(recordKind(ranks)).toBe('week');
  // A finish stamped before the table's period (a clock behind) goes to all time only.
  ({ doc, ranks } = withFinish(doc, entry('Old', 1, '2026-12-27T23:00:00Z')));
  expect(ranks).toEqual({ allTime: 1, week: null, day: null });
  expect(tablesAt(doc, at('2026-12-28T10:00:00Z')).week.map((e) => e.name)).toEqual(['Cy']);
});

test("the tables as shown never name a player's identity; their replays are the kept ones", () => {
  const { doc } = withFinish(null, entry('Ada', 2, 1000, 'secret-hash'));
  const shown = tablesAt(doc, 1000);
  expect(shown.allTime).toEqual([{ name: 'Ada', strokes: 2, at: 1000, replayId: 'r-Ada-2' }]);
  expect(JSON.stringify(shown)).not.toContain('secret-hash');
  expect(replayIdsOf(doc)).toEqual(new Set(['r-Ada-2']));
  expect(replayIdsOf(null)).toEqual(new Set());
});

test('a personal best is the fewest strokes, the earlier keeping a tie', () => {
  const first = { strokes: 4, at: 1, replayId: 'r-a' };
  expect(betterBest(null, first)).toBe(first);
  expect(betterBest(first, { strokes: 4, at: 2, replayId: 'r-b' })).toBe(first);
  const better = { strokes: 3, at: 3, replayId: 'r-c' };
  expect(betterBest(first, better)).toBe(better);
});

test('a damaged tables document reads as none', () => {
  const { doc } = withFinish(null, entry('Ada', 2, 1000));
  expect(readTables(JSON.parse(JSON.stringify(doc)))).toEqual(doc);
  expect(readTables(null)).toBeNull();
  expect(readTables({ ...doc, v: 2 })).toBeNull();
  expect(readTables({ ...doc, allTime: [{ name: 'x' }] })).toBeNull();
  expect(readTables({ ...doc, day: { key: 1, entries: [] } })).toBeNull();
});
