/**
 * Records end to end (issue 17), on the real server in this process with the real physics
 * and its file stores, and a clock the test moves across days and weeks: the holes played
 * fill the tables of all time, the week and the day (UTC), the hole's end tells each player
 * what they set (a hole record, the week's or the day's best, a new personal best, kept
 * under the device's identity token), `GET /api/levels/:id/records` shows them after a
 * restart too, nothing takes a score from outside, and the replay retention keeps the
 * replays the records point at while it forgets the others.
 */
import { jest } from '@jest/globals';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import pino from 'pino';
import { loadConfig } from '../../server/config.js';
import { startServer } from '../../server/server.js';
import { systemClock } from '../../server/game/clock.js';
import { connect, ask } from './helpers/ws-client.js';
import { FIXTURE_LEVELS, aimAt, shortOf } from './helpers/game.js';

jest.setTimeout(120_000);

/** The system's clock, moved by `offsetMs`: timers run in real time, the date jumps. */
const clock = {
  offsetMs: 0,
  now: () => Date.now() + clock.offsetMs,
  setTimeout: systemClock.setTimeout,
  clearTimeout: systemClock.clearTimeout,
};
/** @param {string} iso */
const setDate = (iso) => (clock.offsetMs = Date.parse(iso) - Date.now());

const dataDir = mkdtempSync(join(tmpdir(), 'flagstick-records-'));
/** @type {Awaited<ReturnType<typeof startServer>> | null} */
let server = null;
let url = '';
let straight = '';

async function start() {
  const config = loadConfig({
    PORT: '0',
    HOST: '127.0.0.1',
    LEVELS_DIR: FIXTURE_LEVELS,
    DATA_DIR: dataDir,
    BETWEEN_HOLES_MS: '600000',
    REPLAYS_PER_LEVEL: '1', // every replay no record points at goes once another comes
  });
  server = await startServer({ config, logger: pino({ level: 'silent' }), clock });
  url = `http://127.0.0.1:${server.port}`;
}

beforeAll(async () => {
  await start();
  const { levels } = await (await fetch(`${url}/api/levels`)).json();
  straight = levels.find((l) => l.name === 'Straight').id;
});
afterAll(async () => {
  await server?.close();
  rmSync(dataDir, { recursive: true, force: true });
});

/** A device's identity token (shared/protocol.js IDENTITY_PATTERN). */
const device = (name) => `device-${name}-0123456789abcdef`;

/**
 * Plays the Straight hole in one room: each player takes `strokes - 1` short putts, then
 * rolls in from where the ball rests. Everyone plays at once (the default mode).
 * @param {Array<{ name: string, strokes: number, identity?: string }>} players
 * @returns {Promise<any>} the hole's end
 */
async function play(players) {
  const clients = [];
  let code = '';
  for (const p of players) {
    const c = await connect(url);
    const who = { name: p.name, ...(p.identity ? { identity: p.identity } : {}) };
    const welcome = code
      ? await ask(c, { type: 'join', code, ...who }, 'welcome')
      : await ask(c, { type: 'create', ...who }, 'welcome');
    code = welcome.room.code;
    clients.push(Object.assign(c, { id: welcome.you.id }));
  }
  const host = clients[0];
  await ask(host, { type: 'configure', course: { holes: [straight] }, maxStrokes: 10 }, 'options');
  const { hole } = await ask(host, { type: 'start' }, 'holeStart');
  await Promise.all(
    players.map(async (p, i) => {
      const c = clients[i];
      let ball = hole.tee;
      for (let k = 1; k <= p.strokes; k += 1) {
        const vector = k < p.strokes ? shortOf(ball, hole) : aimAt(ball, hole);
        c.send({ type: 'shot', ...vector });
        // Everyone hears every shot: this player's is the one with their id.
        const { shot } = await c.next('shot', (m) => m.shot.playerId === c.id);
        const result = await c.next('shotResult', (m) => m.shotId === shot.shotId, 20_000);
        ball = result.ball;
        expect(result.outcome).toBe(k < p.strokes ? 'rest' : 'holed');
      }
    }),
  );
  const end = await host.next('holeEnd', () => true, 20_000);
  for (const c of clients) c.ws.close();
  expect(end.results.map((r) => r.strokes)).toEqual(players.map((p) => p.strokes));
  return end;
}

const recordsOf = async (levelId) => {
  const res = await fetch(`${url}/api/levels/${levelId}/records`);
  expect(res.status).toBe(200);
  return res.json();
};
const names = (entries) => entries.map((e) => `${e.name} ${e.strokes}`);

test('records per day, week and all time, news at the hole end, kept across a restart', async () => {
  // Monday 21 December 2026.
  setDate('2026-12-21T10:00:00Z');
  const first = await play([
    { name: 'Ada', strokes: 2, identity: device('ada') },
    { name: 'Bob', strokes: 3, identity: device('bob') },
  ]);
  expect(first.records).toEqual([{ playerId: 'p1', record: 'allTime', personalBest: false }]);
  let tables = await recordsOf(straight);
  expect(names(tables.allTime)).toEqual(['Ada 2', 'Bob 3']);
  expect(tables.week).toEqual(tables.allTime);
  expect(tables.day).toEqual(tables.allTime);
  expect(tables.allTime[0]).toEqual({
    name: 'Ada',
    strokes: 2,
    at: expect.any(Number),
    replayId: first.replayId,
  });
  expect(new Date(tables.allTime[0].at).toISOString().slice(0, 10)).toBe('2026-12-21');

  // A room of one counts: Bob, alone, beats his own best and the record.
  const solo = await play([{ name: 'Bob', strokes: 1, identity: device('bob') }]);
  expect(solo.records).toEqual([{ playerId: 'p1', record: 'allTime', personalBest: true }]);
  // Ada again, worse than her best: nothing new, and her line keeps her best.
  const worse = await play([{ name: 'Ada', strokes: 4, identity: device('ada') }]);
  expect(worse.records).toEqual([]);
  tables = await recordsOf(straight);
  expect(names(tables.allTime)).toEqual(['Bob 1', 'Ada 2']);

  // Tuesday: a new day, the same week.
  setDate('2026-12-22T09:00:00Z');
  tables = await recordsOf(straight);
  expect(tables.day).toEqual([]);
  expect(names(tables.week)).toEqual(['Bob 1', 'Ada 2']);
  const tuesday = await play([{ name: 'Ada', strokes: 3, identity: device('ada') }]);
  expect(tuesday.records).toEqual([{ playerId: 'p1', record: 'day', personalBest: false }]);
  tables = await recordsOf(straight);
  expect(names(tables.day)).toEqual(['Ada 3']);
  expect(names(tables.week)).toEqual(['Bob 1', 'Ada 2']);

  // The next Monday: a new week. A player without an identity token counts in the tables
  // (no personal best to keep).
  setDate('2026-12-28T08:00:00Z');
  tables = await recordsOf(straight);
  expect(tables).toEqual({ allTime: tables.allTime, week: [], day: [] });
  const guest = await play([{ name: 'Cy', strokes: 2 }]);
  expect(guest.records).toEqual([{ playerId: 'p1', record: 'week', personalBest: false }]);
  tables = await recordsOf(straight);
  expect(names(tables.allTime)).toEqual(['Bob 1', 'Ada 2', 'Cy 2']); // the earlier 2 first
  expect(names(tables.week)).toEqual(['Cy 2']);

  // The replays the tables point at are kept; the others went (REPLAYS_PER_LEVEL=1).
  const served = async (id) => (await fetch(`${url}/api/replays/${id}`)).status;
  for (const entry of [...tables.allTime, ...tables.week, ...tables.day]) {
    expect(await served(entry.replayId)).toBe(200);
  }
  expect(await served(worse.replayId)).toBe(404);
  // Tuesday's table is over: its replay goes with the next one stored.
  expect(await served(tuesday.replayId)).toBe(200);
  const late = await play([{ name: 'Ada', strokes: 5, identity: device('ada') }]);
  expect(late.records).toEqual([]); // second in the week and the day: no news
  expect(await served(tuesday.replayId)).toBe(404);
  tables = await recordsOf(straight);
  expect(names(tables.week)).toEqual(['Cy 2', 'Ada 5']);

  // A restart: the same tables.
  await server?.close();
  await start();
  expect(await recordsOf(straight)).toEqual(tables);
});

test('no endpoint takes a record, and an unknown level has none', async () => {
  const post = await fetch(`${url}/api/levels/${straight}/records`, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ name: 'Mallory', strokes: 1 }),
  });
  expect(post.status).toBe(404);
  for (const id of ['no-such-level', 'BAD%20ID']) {
    const res = await fetch(`${url}/api/levels/${id}/records`);
    expect(res.status).toBe(404);
    expect((await res.json()).error.code).toBe('LEVEL_NOT_FOUND');
  }
  // A bad identity token is refused by the schema, naming the field.
  const c = await connect(url);
  const error = await ask(c, { type: 'create', name: 'Eve', identity: 'short' }, 'welcome');
  expect(error).toMatchObject({ type: 'error', code: 'BAD_MESSAGE' });
  expect(error.message).toMatch(/identity/);
  c.ws.close();
});
