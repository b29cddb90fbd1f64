/**
 * A replay of a hole with a mover (issue 16), on the real physics: the timeline simulates
 * each shot from its hole tick, so the replay verifies, and the page draws the blades at the
 * replayed moment of the hole (`holeTimeAt`), jumping over a cut wait while no ball moves.
 */
import { simulateShot, buildTimeline, createHoleReplay, boxHole } from './replay-modules.js';
import { PHYSICS_VERSION } from '../../../shared/game/replay/replay.js';

/** The replay tests' 400 × 200 box with a two-bladed rotor about (200, 80), once every 2 s. */
const { physics, world } = boxHole({
  movers: [
    {
      id: 'rotor',
      segments: [[200, 40, 200, 160]],
      motion: { kind: 'rotate', pivot: [200, 80], periodS: 2, phase: 0 },
    },
  ],
});
const { dtS, maxTimeS, tee } = physics;
const serverShot = (start, vx, vy, tick) =>
  simulateShot(world, { ...start, vx, vy }, { dtS, maxTimeS, startTick: tick });

// Ada at tick 0, Bob 10 s later (tick 1200): the same shot, at other moments of the rotor.
const ada = serverShot(tee, 300, 0, 0);
const bob = serverShot(tee, 300, 0, 1200 + 37);
const replay = {
  v: 1,
  physics: PHYSICS_VERSION,
  levelId: 'u-0123456789abcdef',
  levelName: 'Rotor',
  par: 2,
  startedAt: 1765742400000,
  hole: { tee: { ...tee }, dtS, maxTimeS, maxShotSpeed: physics.maxShotSpeed },
  maxStrokes: 1,
  players: [
    { id: 'p1', name: 'Ada', color: '#e6194b' },
    { id: 'p2', name: 'Bob', color: '#4363d8' },
  ],
  shots: [
    { playerId: 'p1', tick: 0, vx: 300, vy: 0, outcome: ada.outcome, hash: ada.hash },
    { playerId: 'p2', tick: 1237, vx: 300, vy: 0, outcome: bob.outcome, hash: bob.hash },
  ],
  results: [
    { playerId: 'p1', strokes: 1, status: 'capped' },
    { playerId: 'p2', strokes: 1, status: 'capped' },
  ],
};
const simulate = await createHoleReplay(physics);

describe('a replay with a mover', () => {
  test('the rotor decides: the same shot from the two ticks ends in different places', () => {
    expect(ada.hash).not.toBe(bob.hash);
    expect(serverShot(tee, 300, 0, 0).hash).toBe(ada.hash);
  });

  test('every shot is simulated from its tick, so the replay verifies', () => {
    const timeline = buildTimeline(replay, simulate);
    expect(timeline.verified).toMatchObject({ ok: true, firstMismatch: null });
    expect(timeline.finalPositions().map((p) => [p.x, p.y])).toEqual([
      [ada.x, ada.y],
      [bob.x, bob.y],
    ]);
    // Simulated all from tick 0, Bob's shot is not what the server played.
    const fromZero = buildTimeline(replay, (start, v) => simulate(start, v, 0));
    expect(fromZero.verified).toMatchObject({ ok: false, firstMismatch: 1 });
  });

  test('without a cut, the hole time is the playback time', () => {
    const timeline = buildTimeline(replay, simulate);
    for (const tS of [0, 0.5, 3, 10.3, 12]) expect(timeline.holeTimeAt(tS)).toBe(tS);
  });

  test('with the wait cut, the hole time jumps ahead in the middle of the cut stretch', () => {
    const timeline = buildTimeline(replay, simulate, { maxIdleS: 2 });
    const [first, second] = timeline.shots;
    const cutS = second.holeS - second.startS;
    // Ada's ball rolls for ada.t; 2 s of waiting are kept, the rest is cut.
    expect(cutS).toBeCloseTo(1237 * dtS - ada.t - 2, 9);
    const jumpS = first.endS + 1; // the middle of the 2 s kept
    expect(timeline.holeTimeAt(first.startS + 0.25)).toBe(first.holeS + 0.25);
    expect(timeline.holeTimeAt(jumpS - 1e-6)).toBeCloseTo(jumpS - 1e-6, 9);
    expect(timeline.holeTimeAt(jumpS + 1e-6)).toBeCloseTo(jumpS + 1e-6 + cutS, 9);
    // While Bob's ball rolls, the blades are where they were when it rolled in the room.
    for (const d of [0, 0.3, 1.1]) {
      expect(timeline.holeTimeAt(second.startS + d)).toBeCloseTo(second.holeS + d, 9);
    }
  });
});
