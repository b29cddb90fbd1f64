/**
 * The event log rebuilds the room, whatever happened in it: 10,000 random games driven
 * through the live Room (random joins, drops, resumes, second tabs, leaves, spectators,
 * host changes, options, starts, shots good and bad, and time passing so that every timer
 * fires: shot ends, turn and hole deadlines, reload graces, seat expiries, host hand-overs,
 * the next hole; and the holes' replays kept), in both modes with 1 to 8 players. Each game's log is read back from its
 * JSON lines and applied event by event with nothing but the Match: after every prefix the
 * rebuilt state hash equals the live room's at that point, while Date.now, performance.now
 * and Math.random throw (nothing in the Match reads a clock or draws a random number).
 */
import { jest } from '@jest/globals';
import { apply, stateHash, EVENT_TYPES } from '../../../shared/game/match/index.js';
import { memoryEventLog } from '../../../server/game/event-log.js';
import { Room } from '../../../server/game/room.js';
import { createManualClock } from './manual-clock.js';
import { holeDef } from './fake-room-deps.js';
import { rng } from '../../fixtures/random.js';

const GAMES = 10_000;

const COURSES = [
  { id: 'one', name: 'One', holes: [holeDef('h-1', 'One', 50)] },
  { id: 'two', name: 'Two', holes: [holeDef('h-1', 'One', 50), holeDef('h-2', 'Two', 70)] },
  {
    id: null,
    name: 'Custom',
    holes: [holeDef('h-2', 'Two', 70), holeDef('h-3', 'Three', 40), holeDef('h-1', 'One', 50)],
  },
];
const NAMES = ['Ada', 'ada', 'Bob', '😀😀', 'Zoë', 'Ada (2)', 'Cy', 'Dee', 'Eve', 'Fay'];
const OUTCOMES = ['rest', 'rest', 'rest', 'holed', 'holed', 'water', 'out', 'timeout'];

/** A connection that drops what it is sent: this test reads the log, not the messages. */
const quietConnection = () => ({ send() {}, close() {} });

/** A stand-in for the physics: deterministic in its inputs, varied in its outcomes. */
function fakeSimulate(world, s) {
  const h = Math.abs(Math.sin(s.x * 12.9898 + s.y * 78.233 + s.vx * 3.1 + s.vy * 7.7)) * 1e4;
  const outcome = OUTCOMES[Math.floor(h) % OUTCOMES.length];
  const t = 0.25 + (Math.floor(h * 10) % 40) / 10;
  return { x: s.x + s.vx * 0.01, y: s.y + s.vy * 0.01, t, outcome, hash: `f${Math.floor(h)}` };
}

/**
 * @param {number} seed
 * @returns {{ lines: string[], hashes: string[], finished: boolean }}
 */
function playRandomGame(seed) {
  const random = rng(seed);
  const pick = (list) => list[Math.floor(random() * list.length)];
  const chance = (p) => random() < p;
  const clock = createManualClock();
  const log = memoryEventLog();
  /** @type {string[]} the live room's hash after each logged event */
  const hashes = [];
  /** @type {{ room: Room | null }} the room, once made (its create event is logged first) */
  const live = { room: null };
  const eventLog = {
    append(event) {
      log.append(event);
      hashes.push(live.room ? live.room.stateHash() : '');
    },
  };
  const players = 1 + (seed % 8);
  let secret = 0;
  const room = new Room({
    code: 'ABC234',
    clock,
    limits: {
      maxPlayers: 8,
      maxSpectators: 2,
      reconnectGraceMs: pick([3_000, 20_000, 120_000]),
      emptyTtlMs: 10_000_000,
      hostHandoverMs: pick([0, 2_000, 10_000]),
      betweenHolesMs: pick([0, 1_000, 4_000]),
      resumeGraceMs: pick([0, 1_000, 10_000]),
    },
    course: pick(COURSES),
    simulate: fakeSimulate,
    newSecret: () => `s${++secret}`,
    eventLog,
    // A store in memory: the hole is kept at once (holeKept logged), now and then not at all.
    onReplay: (replay) =>
      chance(0.2)
        ? null
        : {
            replayId:
              `r-${String(seed).padStart(8, '0')}${String(replay.startedAt % 1e8).padStart(8, '0')}`.slice(
                0,
                18,
              ),
            records: replay.results
              .filter((r) => r.status === 'holed')
              .map((r) => ({
                playerId: r.playerId,
                record: pick(['allTime', 'week', 'day', null]),
                personalBest: chance(0.5),
              })),
          },
  });
  live.room = room;
  hashes[0] = room.stateHash(); // the create event was logged while the room was being made
  /** @type {Array<{ conn: any, token?: string, online: boolean }>} */
  const seats = [];
  const watchers = [];
  const attempt = (fn) => {
    try {
      fn();
    } catch (err) {
      if (!err.code) throw err; // only the game's refusals are expected
    }
  };
  const host = () => seats.find((s) => s.online && room.members.idOf(s.conn) === room.hostId);
  const steps = 20 + Math.floor(random() * 60);
  for (let step = 0; step < steps; step += 1) {
    const online = seats.filter((s) => s.online);
    const offline = seats.filter((s) => !s.online && s.token);
    const r = random();
    if (seats.length < players && (r < 0.25 || seats.length === 0)) {
      const conn = quietConnection();
      attempt(() => {
        const you = room.join(conn, { name: pick(NAMES) });
        seats.push({ conn, token: you.token, online: true });
      });
    } else if (r < 0.3) {
      const conn = quietConnection();
      if (chance(0.5) && watchers.length > 0) attempt(() => room.leave(watchers.pop()));
      else attempt(() => (room.join(conn, { name: 'tv', spectator: true }), watchers.push(conn)));
    } else if (r < 0.38 && online.length > 0) {
      const s = pick(online);
      room.disconnect(s.conn);
      s.online = false;
    } else if (r < 0.46 && (offline.length > 0 || online.length > 0)) {
      const s =
        offline.length > 0 && chance(0.8) ? pick(offline) : pick(online.length ? online : offline);
      const conn = quietConnection();
      attempt(() => {
        room.resume(conn, s.token);
        for (const other of seats)
          if (other.conn !== s.conn && other.token === s.token) other.online = false;
        s.conn = conn;
        s.online = true;
      });
      if (room.members.idOf(s.conn) === undefined) s.online = false;
    } else if (r < 0.5 && online.length > 0) {
      const s = pick(online);
      attempt(() => room.leave(s.conn));
      s.online = false;
      s.token = undefined;
    } else if (r < 0.58) {
      const h = chance(0.85) ? host() : pick(online);
      if (h) {
        const options = {};
        if (chance(0.6)) options.mode = pick(['simultaneous', 'turns', 'solo']);
        if (chance(0.5)) options.maxStrokes = pick([1, 2, 3, 6, 0]);
        if (chance(0.4)) options.holeTimeLimitS = pick([0, 3, 10]);
        if (chance(0.4)) options.turnTimeLimitS = pick([0, 2, 8]);
        if (chance(0.2)) options.maxPlayers = pick([1, 4, 8, 9]);
        if (chance(0.3)) options.course = pick(COURSES);
        attempt(() => room.handle(h.conn, { type: 'configure', ...options }));
      }
    } else if (r < 0.66) {
      const h = chance(0.9) ? host() : pick(online);
      if (h) attempt(() => room.handle(h.conn, { type: 'start' }));
    } else if (r < 0.88 && online.length > 0) {
      const s = pick(online);
      const v = chance(0.05)
        ? { vx: pick([NaN, 2, 0]), vy: 0 }
        : { vx: random() * 2 - 1, vy: (random() * 2 - 1) * 0.7 };
      if (v.vx * v.vx + v.vy * v.vy > 1) v.vx /= 2;
      attempt(() => room.handle(s.conn, { type: 'shot', ...v }));
    } else if (r < 0.9 && online.length > 0) {
      attempt(() => room.handle(pick(online).conn, { type: 'sync' }));
    } else {
      clock.advance(pick([10, 500, 1_500, 4_000, 12_000, 30_000]));
    }
  }
  clock.advance(200_000); // everything that is due fires
  room.dispose();
  return { lines: log.lines, hashes, finished: room.phase === 'finished' };
}

/**
 * Applies a log's lines with the Match alone and compares every prefix's hash.
 * @param {string[]} lines
 * @param {string[]} hashes
 * @returns {string | null}  where they first differ
 */
function rebuildAndCompare(lines, hashes) {
  let state = null;
  for (let i = 0; i < lines.length; i += 1) {
    state = apply(state, JSON.parse(lines[i])).state;
    const rebuilt = stateHash(state);
    if (rebuilt !== hashes[i])
      return `event ${i + 1} (${lines[i].slice(0, 80)}): ${rebuilt} != ${hashes[i]}`;
  }
  return null;
}

test(`${GAMES} random games rebuild from their logs to the live room's hash at every prefix`, () => {
  const seen = new Map(EVENT_TYPES.map((t) => [t, 0]));
  let finished = 0;
  const modes = new Set();
  let events = 0;
  const failures = [];
  const forbid = () => {
    throw new Error('the Match must not read a clock or draw a random number');
  };
  for (let seed = 1; seed <= GAMES; seed += 1) {
    const game = playRandomGame(seed);
    const spies = [
      jest.spyOn(Date, 'now').mockImplementation(forbid),
      jest.spyOn(performance, 'now').mockImplementation(forbid),
      jest.spyOn(Math, 'random').mockImplementation(forbid),
    ];
    let problem;
    try {
      problem = rebuildAndCompare(game.lines, game.hashes);
      // And, for one game in ten, once more from nothing up to a random prefix: no state
      // may leak between rebuilds.
      if (seed % 10 === 0) {
        const k = 1 + (seed % game.lines.length);
        problem ??= rebuildAndCompare(game.lines.slice(0, k), game.hashes.slice(0, k));
      }
    } finally {
      for (const spy of spies) spy.mockRestore();
    }
    if (problem) failures.push(`seed ${seed}: ${problem}`);
    if (failures.length >= 3) break;
    for (const line of game.lines) {
      const event = JSON.parse(line);
      seen.set(event.type, (seen.get(event.type) ?? 0) + 1);
      if (event.type === 'configure' && event.options.mode) modes.add(event.options.mode);
    }
    events += game.lines.length;
    if (game.finished) finished += 1;
  }
  expect(failures).toEqual([]);
  // The generator reached every kind of event, both modes, and finished many courses.
  for (const [type, count] of seen) expect([type, count > 0]).toEqual([type, true]);
  expect([...modes].sort()).toEqual(['simultaneous', 'turns']);
  expect(finished).toBeGreaterThan(GAMES / 20);
  expect(events).toBeGreaterThan(GAMES * 20);
});
