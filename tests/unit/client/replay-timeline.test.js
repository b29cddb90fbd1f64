/**
 * The replay page's timeline (client/replay/timeline.js) on the real physics, in a small
 * world of the game's own making (holePhysics: a walled box, a cup and a pond): two players
 * whose shots overlap in time, a shot into the water that puts the ball back on the tee,
 * strokes with their penalty, a hole-out, and the stored results at the end.
 */
import { simulateShot, buildTimeline, createHoleReplay, boxHole } from './replay-modules.js';
import { PHYSICS_VERSION } from '../../../shared/game/replay/replay.js';

/** A 400 × 200 box, walls 10 in, the tee at (60, 100), the cup at (340, 100), a pond below. */
const pond = [
  [150, 140],
  [250, 140],
  [250, 185],
  [150, 185],
];
const { physics, world, serverShot } = boxHole({ zones: [{ kind: 'water', polygon: pond }] });
const { dtS, maxTimeS, tee } = physics;

// The shots, by hole tick (of dtS = 1/120 s): Ada into the pond, Bob rolls while Ada's ball
// is still moving, Ada again from the tee, Bob holes out.
const ada1 = serverShot(tee, 239, 102);
const bob1 = serverShot(tee, 120, 0);
const ada2 = serverShot(tee, 200, -40);
const bob2 = serverShot(bob1, 350, 0);
const plan = [
  { playerId: 'p1', tick: 0, vx: 239, vy: 102, sim: ada1 },
  { playerId: 'p2', tick: 30, vx: 120, vy: 0, sim: bob1 },
  { playerId: 'p1', tick: 120, vx: 200, vy: -40, sim: ada2 },
  { playerId: 'p2', tick: 150, vx: 350, vy: 0, sim: bob2 },
];

/** The replay the Match would have made of that hole (shared/game/replay/replay.js). */
function replayOf({ maxStrokes = 5, results = undefined } = {}) {
  return {
    v: 1,
    physics: PHYSICS_VERSION,
    levelId: 'u-0123456789abcdef',
    levelName: 'Pond',
    par: 2,
    startedAt: 1765742400000,
    hole: { tee: { ...tee }, dtS, maxTimeS, maxShotSpeed: physics.maxShotSpeed },
    maxStrokes,
    players: [
      { id: 'p1', name: 'Ada', color: '#e6194b' },
      { id: 'p2', name: 'Bob', color: '#4363d8' },
    ],
    shots: plan.map(({ playerId, tick, vx, vy, sim }) => ({
      playerId,
      tick,
      vx,
      vy,
      outcome: sim.outcome,
      hash: sim.hash,
    })),
    // Ada never holed out: the hole's time limit gave her the cap.
    results: results ?? [
      { playerId: 'p1', strokes: 5, status: 'timeout' },
      { playerId: 'p2', strokes: 2, status: 'holed' },
    ],
  };
}

const simulate = await createHoleReplay(physics);
const timeline = buildTimeline(replayOf(), simulate);
const at = (tS, playerId) => timeline.positionsAt(tS).find((p) => p.playerId === playerId);
/** Where a server trajectory has the ball `tS` after the hit, between two recorded steps. */
const sampled = (sim, tS) => {
  const tr = sim.trajectory;
  const i = Math.floor(tS / dtS + 1e-9);
  const f = (tS - tr[3 * i]) / dtS;
  return {
    x: tr[3 * i + 1] + (tr[3 * i + 4] - tr[3 * i + 1]) * f,
    y: tr[3 * i + 2] + (tr[3 * i + 5] - tr[3 * i + 2]) * f,
  };
};

describe('the timeline of a hole', () => {
  test('the scene plays as planned: the first shot finds the pond, the last the cup', () => {
    expect(plan.map((s) => s.sim.outcome)).toEqual(['water', 'rest', 'rest', 'holed']);
  });

  test('lists every ball, named and coloured as the replay says', () => {
    expect(timeline.balls).toEqual([
      { playerId: 'p1', name: 'Ada', color: '#e6194b' },
      { playerId: 'p2', name: 'Bob', color: '#4363d8' },
    ]);
  });

  test('lasts until the last shot ends', () => {
    // Bob's hole-out is hit at tick 150 and rolls for its simulated t.
    expect(timeline.durationS).toBeCloseTo(150 * dtS + bob2.t, 12);
    expect(timeline.durationS).toBeCloseTo(2.15, 12);
  });

  test('every ball starts on the tee; Ada hits hers at tick 0', () => {
    expect(timeline.positionsAt(0)).toEqual([
      { playerId: 'p1', x: 60, y: 100, moving: true, holed: false },
      { playerId: 'p2', x: 60, y: 100, moving: false, holed: false },
    ]);
  });

  test('a ball follows its shot from the tick it was hit, others rest meanwhile', () => {
    const ada = at(0.2, 'p1');
    const want = sampled(ada1, 0.2);
    expect(ada.moving).toBe(true);
    expect(ada.x).toBeCloseTo(want.x, 9);
    expect(ada.y).toBeCloseTo(want.y, 9);
    // Bob is hit at tick 30 (0.25 s): still on the tee at 0.2 s.
    expect(at(0.2, 'p2')).toMatchObject({ x: 60, y: 100, moving: false });
    // Both roll at once at 0.4 s (simultaneous play).
    const bob = at(0.4, 'p2');
    const bobWant = sampled(bob1, 0.4 - 30 * dtS);
    expect([at(0.4, 'p1').moving, bob.moving]).toEqual([true, true]);
    expect(bob.x).toBeCloseTo(bobWant.x, 9);
    expect(bob.y).toBeCloseTo(bobWant.y, 9);
  });

  test('a ball rests where its shot ended until its next shot', () => {
    // Bob's first shot ends at 0.25 + 0.6 s; his next is hit at 1.25 s.
    for (const tS of [0.86, 1, 1.2, 1.25 - 1e-9]) {
      expect(at(tS, 'p2')).toEqual({
        playerId: 'p2',
        x: bob1.x,
        y: bob1.y,
        moving: false,
        holed: false,
      });
    }
    expect(at(1.25 + 0.05, 'p2').moving).toBe(true);
  });

  test('after the water the ball is back where that shot started, and the next starts there', () => {
    // In the pond at 0.483 s: at the water's edge just before, on the tee just after.
    expect(ada1.t).toBeCloseTo(58 * dtS, 12);
    const before = at(ada1.t - 0.5 * dtS, 'p1');
    expect(before.moving).toBe(true);
    expect(before.y).toBeGreaterThan(130);
    expect(at(ada1.t, 'p1')).toEqual({
      playerId: 'p1',
      x: 60,
      y: 100,
      moving: false,
      holed: false,
    });
    expect(at(0.9, 'p1')).toMatchObject({ x: 60, y: 100, moving: false });
    expect(timeline.shots[0]).toMatchObject({
      outcome: 'water',
      end: { x: ada1.x, y: ada1.y },
      rest: { x: 60, y: 100 },
      penalty: 1,
    });
    expect(timeline.shots[2].start).toEqual({ x: 60, y: 100 });
    const early = at(1 + 0.1, 'p1');
    const want = sampled(ada2, 0.1);
    expect(early.x).toBeCloseTo(want.x, 9);
    expect(early.y).toBeCloseTo(want.y, 9);
  });

  test('counts a stroke when hit and its penalty when it ends, then the stored results', () => {
    const scores = (tS) => Object.fromEntries(timeline.scoresAt(tS));
    expect(scores(0)).toEqual({
      p1: { strokes: 1, status: null },
      p2: { strokes: 0, status: null },
    });
    expect(scores(0.3)).toEqual({
      p1: { strokes: 1, status: null },
      p2: { strokes: 1, status: null },
    });
    // The pond: one stroke and one penalty.
    expect(scores(0.6).p1).toEqual({ strokes: 2, status: null });
    expect(scores(1.1).p1).toEqual({ strokes: 3, status: null });
    expect(scores(2.1)).toEqual({
      p1: { strokes: 3, status: null },
      p2: { strokes: 2, status: null },
    });
    expect(scores(2.149).p2).toEqual({ strokes: 2, status: null });
    // At the end the hole's results stand: Bob holed in 2, Ada timed out at the cap.
    expect(scores(timeline.durationS)).toEqual({
      p1: { strokes: 5, status: 'timeout' },
      p2: { strokes: 2, status: 'holed' },
    });
    expect(scores(99)).toEqual(scores(timeline.durationS));
  });

  test('a shot counts the penalty up to the stroke cap, and the cap ends the hole', () => {
    const capped = buildTimeline(
      replayOf({
        maxStrokes: 2,
        results: [
          { playerId: 'p1', strokes: 2, status: 'capped' },
          { playerId: 'p2', strokes: 2, status: 'holed' },
        ],
      }),
      simulate,
    );
    expect(capped.scoresAt(0.6).get('p1')).toEqual({ strokes: 2, status: 'capped' });
    expect(capped.shots[0]).toMatchObject({ strokes: 2, penalty: 1, status: 'capped' });
  });

  test('every ball ends exactly where the physics left it', () => {
    const end = timeline.finalPositions();
    expect(end).toEqual(timeline.positionsAt(timeline.durationS));
    expect(end).toEqual([
      { playerId: 'p1', x: ada2.x, y: ada2.y, moving: false, holed: false },
      { playerId: 'p2', x: bob2.x, y: bob2.y, moving: false, holed: true },
    ]);
    expect(timeline.positionsAt(timeline.durationS + 10)).toEqual(end);
    // Sampled backwards after the end, the playback still answers each moment.
    expect(at(0.2, 'p1').x).toBeCloseTo(sampled(ada1, 0.2).x, 9);
  });

  test('every shot ends with the state hash the server stored, so the replay verifies', () => {
    expect(timeline.shots.map((s) => s.hash)).toEqual(plan.map((s) => s.sim.hash));
    expect(timeline.shots.map((s) => s.ok)).toEqual([true, true, true, true]);
    expect(timeline.shots.map((s) => [s.startS, s.endS])).toEqual(
      plan.map((s) => [s.tick * dtS, s.tick * dtS + s.sim.t]),
    );
    expect(timeline.verified).toMatchObject({ ok: true, firstMismatch: null });
  });

  test('a changed shot is named as the first that does not verify', () => {
    const replay = replayOf();
    replay.shots[2].vx = 201;
    const changed = buildTimeline(replay, simulate);
    expect(changed.verified).toMatchObject({ ok: false, firstMismatch: 2 });
    expect(changed.shots.map((s) => s.ok)).toEqual([true, true, false, true]);
    expect(changed.shots[2].stored.hash).toBe(ada2.hash);
    expect(changed.shots[2].hash).not.toBe(ada2.hash);
  });

  test('a hole without shots has every ball on the tee and lasts no time', () => {
    const replay = {
      ...replayOf(),
      shots: [],
      results: [
        { playerId: 'p1', strokes: 5, status: 'absent' },
        { playerId: 'p2', strokes: 5, status: 'absent' },
      ],
    };
    const empty = buildTimeline(replay, simulate);
    expect(empty.durationS).toBe(0);
    expect(empty.finalPositions().map((p) => [p.x, p.y])).toEqual([
      [60, 100],
      [60, 100],
    ]);
    expect(empty.scoresAt(0).get('p1')).toEqual({ strokes: 5, status: 'absent' });
  });

  test('refuses a simulation that records no trajectory', () => {
    const bare = (start, v) =>
      simulateShot(world, { ...start, ...v }, { dtS, maxTimeS, record: false });
    expect(() => buildTimeline(replayOf(), bare)).toThrow(/record the trajectory/);
  });
});
