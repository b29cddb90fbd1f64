/**
 * The largest replay a hole can make, and how long it plays. A hole has no time limit until
 * someone holes out, so it may last days; its shots are bounded by the stroke cap and by
 * LIMITS.maxPlayersPerHole (players who keep leaving and joining: a joiner past that bound
 * plays from the next hole). Here the worst case is played on a real hole with the real
 * physics: 16 players, 20 strokes each, ten minutes between shots (53 hours), with a joiner
 * turned away; the replay is a few tens of kilobytes, verifies, and the replay page plays it
 * in minutes, its waiting cut (client/replay/timeline.js `maxIdleS`).
 */
import { mapShared } from '../client/import-map.js';
import { simulateShot, createWorld } from '../../../shared/physics/index.js';
import { replayProblem } from '../../../shared/game/replay/replay.js';
import { verifyReplay } from '../../../shared/game/replay/verify.js';
import { LIMITS, HOLE_STATUS } from '../../../shared/protocol.js';
import { fakeConnection } from '../server/fake-room-deps.js';
import { roomOnRealHole } from './real-hole.js';

for (const path of ['plural.js', 'game/scoring.js', 'game/replay/verify.js', 'physics/index.js']) {
  mapShared(path);
  await import(`@shared/${path}`);
}
const { buildTimeline } = await import('../../../client/replay/timeline.js');
const { createHoleReplay } = await import('../../../client/game/replay.js');

const STROKES = LIMITS.maxStrokesMax;
const GAP_MS = 10 * 60_000;

/** The worst case, played once for every test of this file. */
function playLargestHole() {
  const { def, room, clock, replays } = roomOnRealHole('01-first-putt.svg');
  let n = 0;
  const join = () => {
    const conn = fakeConnection(`c${n}`);
    const { id } = room.join(conn, { name: `Player ${(n += 1)}` });
    return { conn, id };
  };
  // A putt too soft to reach the cup from anywhere it rests: every stroke counts, none holes.
  const putt = (who, k) => {
    const angle = (k * 2.399) % (2 * Math.PI); // a new direction each time
    room.handle(who.conn, { type: 'shot', vx: 0.02 * Math.cos(angle), vy: 0.02 * Math.sin(angle) });
    clock.advance(GAP_MS);
  };
  /** Takes the stroke cap. */
  const playOut = (who) => {
    for (let k = 0; k < STROKES; k += 1) putt(who, k);
  };
  const seated = Array.from({ length: LIMITS.maxPlayers }, join);
  room.handle(seated[0].conn, { type: 'configure', maxStrokes: STROKES });
  room.handle(seated[0].conn, { type: 'start' });
  // The last seat keeps the hole open; everyone else plays it out and leaves, and new
  // players take their seats, until the hole has had its players.
  const keeper = seated[LIMITS.maxPlayers - 1];
  const goers = seated.slice(0, -1);
  while (goers.length > 0) {
    const who = /** @type {(typeof goers)[number]} */ (goers.shift());
    playOut(who);
    room.leave(who.conn);
    if (n < LIMITS.maxPlayersPerHole) goers.push(join());
  }
  // One more comes: the hole is full, so it is missed and the next hole is theirs.
  const late = join();
  const lateView = room.state.players.find((p) => p.id === late.id);
  playOut(keeper);
  return { replays, def, lateStatus: lateView?.holeStatus, room };
}

const played = playLargestHole();
const replay = played.replays[0];

test('the hole had its 16 players at 20 strokes each, and the 17th was turned away', () => {
  expect(played.replays).toHaveLength(1);
  expect(new Set(replay.shots.map((s) => s.playerId)).size).toBe(LIMITS.maxPlayersPerHole);
  expect(replay.shots).toHaveLength(LIMITS.maxPlayersPerHole * STROKES);
  expect(replay.shots.every((s) => s.outcome === 'rest')).toBe(true);
  expect(played.lateStatus).toBe(HOLE_STATUS.MISSED);
  // It lasted more than two days, in hole ticks.
  const last = /** @type {any} */ (replay.shots.at(-1));
  expect(last.tick * replay.hole.dtS).toBeGreaterThan(48 * 3600);
});

test('its replay is a valid replay of a few tens of kilobytes, and it verifies', () => {
  expect(replayProblem(replay)).toBeNull();
  const bytes = Buffer.byteLength(JSON.stringify(replay));
  expect(bytes).toBeLessThan(64 * 1024);
  expect(bytes).toBeGreaterThan(20 * 1024); // 320 shots: it is the large one
  const checked = verifyReplay(replay, createWorld(played.def.physics.world), simulateShot);
  expect(checked.ok).toBe(true);
  // Everyone who played it, and the late one (seated at its end: "missed").
  expect(replay.players).toHaveLength(LIMITS.maxPlayersPerHole + 1);
});

test('the replay page plays it in minutes: the waiting is cut, every ball still ends where it did', async () => {
  const simulate = await createHoleReplay(played.def.physics);
  const paced = buildTimeline(replay, simulate);
  const cut = buildTimeline(replay, simulate, { maxIdleS: 2 });
  expect(paced.durationS).toBeGreaterThan(48 * 3600);
  // Each shot rolls a few seconds at most; every wait is 2 s: a few minutes in all.
  const rollingS = cut.shots.reduce((sum, s) => sum + (s.endS - s.startS), 0);
  expect(cut.durationS).toBeLessThanOrEqual(rollingS + 2 * replay.shots.length + 1e-6);
  expect(cut.durationS).toBeLessThan(30 * 60);
  expect(cut.finalPositions()).toEqual(paced.finalPositions());
  expect(cut.shots.map((s) => s.holeS)).toEqual(paced.shots.map((s) => s.startS));
  expect(cut.verified.ok).toBe(true);
});
