import { createBallMotion } from '../../../client/game/ball-motion.js';

// A fake physics: the ball rolls from start along the velocity for 1 s (11 steps of 0.1 s);
// velocity.vx === 666 lands in the water; the hash names start and velocity.
function fakeSimulate(start, velocity, startTick) {
  const steps = [];
  for (let i = 0; i <= 10; i++) {
    const t = i / 10;
    steps.push(t, start.x + velocity.vx * t, start.y + velocity.vy * t);
  }
  const x = start.x + velocity.vx;
  const y = start.y + velocity.vy;
  return {
    trajectory: new Float64Array(steps),
    hash: `${start.x},${start.y},${velocity.vx},${velocity.vy}${startTick ? `@${startTick}` : ''}`,
    x,
    y,
    outcome: velocity.vx === 666 ? 'water' : 'rest',
  };
}

function setup() {
  const mismatches = [];
  const motion = createBallMotion({
    simulate: fakeSimulate,
    onMismatch: (r) => mismatches.push(r),
  });
  motion.reset(
    [
      { id: 'a', ball: { x: 0, y: 0 }, holeStatus: null, shot: null },
      { id: 'b', ball: { x: 100, y: 0 }, holeStatus: null, shot: null },
    ],
    () => 0,
  );
  return { motion, mismatches };
}

describe('ball motion', () => {
  test('balls at rest are drawn where the room says', () => {
    const { motion } = setup();
    expect(motion.frame(0).get('b')).toEqual({ x: 100, y: 0, moving: false, holed: false });
  });

  test('my own shot moves at once, before the server answers', () => {
    const { motion } = setup();
    motion.predict('a', { x: 0, y: 0 }, { vx: 10, vy: 0 }, 0, 1000);
    expect(motion.isMoving('a')).toBe(true);
    expect(motion.frame(1500).get('a')).toMatchObject({ x: 5, moving: true });
  });

  test('the server echo of the same shot keeps the prediction rolling undisturbed', () => {
    const { motion, mismatches } = setup();
    motion.predict('a', { x: 0, y: 0 }, { vx: 10, vy: 0 }, 0, 1000);
    motion.shot(
      { shotId: 7, playerId: 'a', start: { x: 0, y: 0 }, velocity: { vx: 10, vy: 0 }, tick: 0 },
      1300,
    );
    expect(motion.frame(1500).get('a').x).toBe(5); // still timed from 1000, not 1300
    expect(
      motion.result({
        shotId: 7,
        playerId: 'a',
        hash: '0,0,10,0',
        ball: { x: 10, y: 0 },
        outcome: 'rest',
        holeStatus: null,
      }),
    ).toEqual({ matched: true });
    expect(motion.frame(2100).get('a')).toEqual({ x: 10, y: 0, moving: false, holed: false });
    expect(motion.isMoving('a')).toBe(false);
    expect(mismatches).toEqual([]);
  });

  test('a server shot that differs from the prediction replaces it', () => {
    const { motion } = setup();
    motion.predict('a', { x: 0, y: 0 }, { vx: 10, vy: 0 }, 0, 1000);
    motion.shot(
      { shotId: 7, playerId: 'a', start: { x: 1, y: 0 }, velocity: { vx: 20, vy: 0 }, tick: 0 },
      1200,
    );
    expect(motion.frame(1700).get('a').x).toBeCloseTo(11, 9);
  });

  test('a rolling ball stays moving until the result arrives, then rests', () => {
    const { motion } = setup();
    motion.shot(
      { shotId: 1, playerId: 'b', start: { x: 100, y: 0 }, velocity: { vx: 0, vy: 10 }, tick: 0 },
      0,
    );
    expect(motion.frame(5000).get('b')).toMatchObject({ y: 10, moving: true });
    motion.result({
      shotId: 1,
      playerId: 'b',
      hash: '100,0,0,10',
      ball: { x: 100, y: 10 },
      outcome: 'rest',
      holeStatus: null,
    });
    expect(motion.frame(5001).get('b')).toMatchObject({ y: 10, moving: false });
  });

  test('a result that arrives before the replay ends lets the ball finish rolling', () => {
    const { motion } = setup();
    motion.shot(
      { shotId: 1, playerId: 'b', start: { x: 100, y: 0 }, velocity: { vx: 0, vy: 10 }, tick: 0 },
      0,
    );
    motion.result({
      shotId: 1,
      playerId: 'b',
      hash: '100,0,0,10',
      ball: { x: 100, y: 10 },
      outcome: 'rest',
      holeStatus: null,
    });
    expect(motion.frame(500).get('b')).toMatchObject({ y: 5, moving: true });
    expect(motion.frame(1000).get('b')).toMatchObject({ y: 10, moving: false });
  });

  test('a hash mismatch snaps to the server and is reported', () => {
    const { motion, mismatches } = setup();
    motion.shot(
      { shotId: 3, playerId: 'b', start: { x: 100, y: 0 }, velocity: { vx: 0, vy: 10 }, tick: 0 },
      0,
    );
    expect(
      motion.result({
        shotId: 3,
        playerId: 'b',
        hash: 'other',
        ball: { x: 42, y: 43 },
        outcome: 'rest',
        holeStatus: null,
      }),
    ).toEqual({ matched: false });
    expect(mismatches).toEqual([{ shotId: 3, hash: '100,0,0,10', x: 100, y: 10, playerId: 'b' }]);
    expect(motion.frame(100).get('b')).toEqual({ x: 42, y: 43, moving: false, holed: false });
  });

  test('water: the ball rolls to the splash, then goes back to where the shot started', () => {
    const { motion } = setup();
    motion.shot(
      { shotId: 4, playerId: 'a', start: { x: 0, y: 0 }, velocity: { vx: 666, vy: 0 }, tick: 0 },
      0,
    );
    motion.result({
      shotId: 4,
      playerId: 'a',
      hash: '0,0,666,0',
      ball: { x: 0, y: 0 },
      outcome: 'water',
      holeStatus: null,
    });
    expect(motion.frame(900).get('a').x).toBeCloseTo(599.4, 6);
    expect(motion.frame(1000).get('a')).toEqual({ x: 0, y: 0, moving: false, holed: false });
  });

  test('a holed ball is marked holed once it has rolled in', () => {
    const { motion } = setup();
    motion.shot(
      { shotId: 5, playerId: 'a', start: { x: 0, y: 0 }, velocity: { vx: 10, vy: 0 }, tick: 0 },
      0,
    );
    motion.result({
      shotId: 5,
      playerId: 'a',
      hash: '0,0,10,0',
      ball: { x: 10, y: 0 },
      outcome: 'holed',
      holeStatus: 'holed',
    });
    expect(motion.frame(1200).get('a')).toEqual({ x: 10, y: 0, moving: false, holed: true });
  });

  test('the hole tick goes to the physics, and the echo of another tick replaces the prediction', () => {
    const { motion, mismatches } = setup();
    motion.predict('a', { x: 0, y: 0 }, { vx: 10, vy: 0 }, 120, 1000);
    expect(motion.playing().get('a').result.hash).toBe('0,0,10,0@120');
    // The server played it at tick 121 (the player's tick was out of its window).
    motion.shot(
      { shotId: 8, playerId: 'a', start: { x: 0, y: 0 }, velocity: { vx: 10, vy: 0 }, tick: 121 },
      1008,
    );
    const m = motion.playing().get('a');
    expect(m).toMatchObject({ shotId: 8, tick: 121 });
    expect(m.result.hash).toBe('0,0,10,0@121');
    expect(motion.frame(1508).get('a').x).toBeCloseTo(5, 9); // timed from its own tick
    expect(mismatches).toEqual([]);
  });

  test('a refused prediction puts the ball back', () => {
    const { motion } = setup();
    motion.predict('a', { x: 0, y: 0 }, { vx: 10, vy: 0 }, 0, 0);
    motion.cancelPrediction('a');
    expect(motion.isMoving('a')).toBe(false);
    expect(motion.frame(500).get('a')).toMatchObject({ x: 0, moving: false });
  });

  test('a snapshot with a shot in flight replays it from the middle', () => {
    const { motion } = setup();
    motion.reset(
      [
        {
          id: 'a',
          ball: { x: 0, y: 0 },
          holeStatus: null,
          shot: { shotId: 9, start: { x: 0, y: 0 }, velocity: { vx: 10, vy: 0 }, tick: 48 },
        },
      ],
      (tick) => 10_000 - 400 + (tick - 48) * 5,
    );
    expect(motion.frame(10_000).get('a')).toMatchObject({ x: 4, moving: true });
    expect(motion.frame(10_000).has('b')).toBe(false);
  });

  test('a result with no replay running (a shot missed while away) just places the ball', () => {
    const { motion } = setup();
    expect(
      motion.result({
        shotId: 9,
        playerId: 'b',
        hash: 'x',
        ball: { x: 7, y: 8 },
        outcome: 'rest',
        holeStatus: null,
      }),
    ).toEqual({ matched: null });
    expect(motion.frame(0).get('b')).toMatchObject({ x: 7, y: 8 });
  });
});
