/**
 * "Race the record" (client/game/ghost.js) on the real physics: the ghost is the record
 * holder's ball from the record's replay, waiting on the tee until the player's first shot,
 * then playing the holder's shots at their own pace, into the cup.
 */
import { jest } from '@jest/globals';
import { mapShared } from './import-map.js';
import { PHYSICS_VERSION } from '../../../shared/game/replay/replay.js';

for (const path of ['plural.js', 'game/scoring.js', 'game/replay/verify.js', 'physics/index.js']) {
  mapShared(path);
  await import(`@shared/${path}`);
}
const { ghostOf, loadGhost } = await import('../../../client/game/ghost.js');
const { createHoleReplay } = await import('../../../client/game/replay.js');
const { boxHole } = await import('./box-hole.js');

/** A walled 400 × 200 box, the tee at (60, 100), the cup at (340, 100). */
const { physics, serverShot } = boxHole();
const { dtS, maxTimeS, tee } = physics;

// Bob (the record holder, 2 strokes) waits 2 s before his first shot, hits his second 3 s
// after it; Ada's shot is the other ball of the room.
const bob1 = serverShot(tee, 120, 0);
const bob2 = serverShot(bob1, 350, 0);
const ada1 = serverShot(tee, 100, 20);
const shots = [
  { playerId: 'p1', tick: 60, vx: 100, vy: 20, sim: ada1 },
  { playerId: 'p2', tick: 240, vx: 120, vy: 0, sim: bob1 },
  { playerId: 'p2', tick: 600, vx: 350, vy: 0, sim: bob2 },
];
const replay = {
  v: 1,
  physics: PHYSICS_VERSION,
  levelId: 'u-0123456789abcdef',
  levelName: 'Box',
  par: 2,
  startedAt: 1765742400000,
  hole: { tee: { ...tee }, dtS, maxTimeS, maxShotSpeed: physics.maxShotSpeed },
  maxStrokes: 5,
  players: [
    { id: 'p1', name: 'Ada', color: '#e6194b' },
    { id: 'p2', name: 'Bob', color: '#4363d8' },
  ],
  shots: shots.map(({ sim, ...s }) => ({ ...s, outcome: sim.outcome, hash: sim.hash })),
  results: [
    { playerId: 'p1', strokes: 5, status: 'capped' },
    { playerId: 'p2', strokes: 2, status: 'holed' },
  ],
};
const simulate = await createHoleReplay(physics);
const record = { name: 'Bob', strokes: 2, at: 1765742460000, replayId: 'r-0123456789abcdef' };

test('the scene holes out in two', () => {
  expect([bob1.outcome, bob2.outcome]).toEqual(['rest', 'holed']);
});

test("the ghost waits on the tee, then plays the holder's shots at their own pace", () => {
  const ghost = ghostOf(replay, record, simulate);
  expect(ghost).toMatchObject({ name: 'Bob', strokes: 2 });
  // Before the player's first shot (and at it) the ghost is on the tee, about to be hit.
  expect(ghost.positionAt(0)).toMatchObject({ x: tee.x, y: tee.y });
  // His first shot has ended before his second (3 s after the first): at rest where it stopped.
  expect(ghost.positionAt(2.9)).toEqual({ x: bob1.x, y: bob1.y, moving: false, holed: false });
  // The second rolls from 3 s on, and is in the cup once it ends.
  const rolling = ghost.positionAt(3 + bob2.t / 2);
  expect(rolling.moving).toBe(true);
  expect(rolling.x).toBeGreaterThan(bob1.x);
  expect(ghost.positionAt(3 + bob2.t + 0.01)).toEqual({
    x: bob2.x,
    y: bob2.y,
    moving: false,
    holed: true,
  });
  expect(ghost.durationS).toBeCloseTo(3 + bob2.t, 12);
  // His first shot was hit 2 s into his hole (tick 240): a mover hole's ghost plays from there.
  expect(ghost.firstS).toBeCloseTo(2, 12);
  // Negative elapsed (a clock read early) is the start.
  expect(ghost.positionAt(-1)).toEqual(ghost.positionAt(0));
});

test('a record whose holder is not in the replay has no ghost', () => {
  expect(ghostOf(replay, { ...record, name: 'Mallory' }, simulate)).toBeNull();
});

test('loading: the record of all time, its replay, and nothing when either is missing', async () => {
  const getRecords = jest.fn(async () => ({ allTime: [record], week: [], day: [] }));
  const loadReplay = jest.fn(async () => ({ ok: true, replay, level: {} }));
  const ghost = await loadGhost(replay.levelId, simulate, { getRecords, loadReplay });
  expect(ghost?.name).toBe('Bob');
  expect(getRecords).toHaveBeenCalledWith(replay.levelId);
  expect(loadReplay).toHaveBeenCalledWith(record.replayId);
  const none = async () => ({ allTime: [], week: [], day: [] });
  expect(await loadGhost(replay.levelId, simulate, { getRecords: none, loadReplay })).toBeNull();
  const gone = async () => ({ ok: false, error: { code: 'REPLAY_NOT_FOUND' } });
  expect(await loadGhost(replay.levelId, simulate, { getRecords, loadReplay: gone })).toBeNull();
  // A replay of another level (never, from a sound server) is no ghost of this one.
  expect(await loadGhost('u-ffffffffffffffff', simulate, { getRecords, loadReplay })).toBeNull();
});
