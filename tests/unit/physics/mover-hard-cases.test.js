/**
 * Movers (issue 16): the hard cases. A blade hitting a resting ball, a ball caught between a
 * blade and a wall (the pinch rule), a fast blade tip against a slow ball, a ball grazing the
 * pivot, a slide reversing at the moment of contact; at every dt.
 */
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { DTS, rectangle } from './helpers.js';
import { referenceShot } from './mover-reference.js';

const R = 5;
const K = 0.8;
const BOX = rectangle(0, 0, 400, 400);
/** A windmill blade from the pivot (200, 200) to (300, 200), and its opposite. */
const windmill = (periodS, extra = {}) => ({
  segments: [
    [200, 200, 300, 200],
    [200, 200, 100, 200],
  ],
  motion: { kind: 'rotate', pivot: [200, 200], periodS },
  restitution: K,
  ...extra,
});

/** Every step's centre of a recorded shot is finite and at least r - 1e-9 from each wall. */
function expectClearOfBox(res) {
  const tr = res.trajectory;
  for (let i = 0; i < tr.length; i += 3) {
    const x = tr[i + 1];
    const y = tr[i + 2];
    expect(Number.isFinite(x) && Number.isFinite(y)).toBe(true);
    const clear = Math.min(x, y, 400 - x, 400 - y);
    if (!(clear >= R - 1e-9 * 400)) throw new Error(`step ${i / 3}: centre ${clear} from the box`);
  }
}

describe('mover hard cases', () => {
  test.each(DTS)(
    'a blade hits a resting ball at the exact time, with v = (1 + k)(u . n) n, and the shot goes on until the ball rests outside the sweep (dt %f)',
    (dtS) => {
      const world = createWorld({
        segments: BOX,
        radius: R,
        restitution: K,
        rollDecelPerS2: 50,
        movers: [windmill(2)],
      });
      const res = simulateShot(world, { x: 200, y: 260, vx: 0, vy: 0 }, { dtS, maxTimeS: 30 });
      // The +x blade turns clockwise on screen (towards +y) at pi rad/s and touches the ball
      // (60 below the pivot) when its line is r from the centre: theta = pi/2 - asin(r / 60).
      const theta = Math.PI / 2 - Math.asin(R / 60);
      expect(res.contacts[0].t).toBeCloseTo(theta / Math.PI, 11);
      expect(res.contacts[0]).toMatchObject({ x: 200, y: 260 });
      // The blade's velocity at the contact point (the foot of the perpendicular, at
      // distance sqrt(60^2 - r^2) from the pivot) is omega times that, along the normal.
      const events = simulateShot(
        world,
        { x: 200, y: 260, vx: 0, vy: 0 },
        { dtS, maxTimeS: res.contacts[0].t + 1e-3 },
      );
      const speed = Math.hypot(events.vx, events.vy);
      const expected =
        (1 + K) * Math.PI * Math.sqrt(60 * 60 - R * R) - 50 * (events.t - res.contacts[0].t);
      expect(Math.abs(speed - expected)).toBeLessThan(1e-9 * 400);
      // The blade pushes the ball away (towards -x, the way its lower half moves).
      expect(events.vx).toBeLessThan(0);
      expect(res.outcome).toBe('rest');
      expect(Math.hypot(res.x - 200, res.y - 200)).toBeGreaterThanOrEqual(100 + R);
    },
  );

  test.each(DTS)(
    'a ball caught between a blade and a wall never crosses the wall, hangs or becomes NaN: the wall holds and the blade passes through it (dt %f)',
    (dtS) => {
      // The blades' tips pass 4 from the bottom wall: a ball resting there is pinched.
      const world = createWorld({
        segments: BOX,
        radius: R,
        restitution: K,
        rollDecelPerS2: 50,
        movers: [
          {
            ...windmill(1),
            segments: [
              [200, 200, 200, 396],
              [200, 200, 200, 4],
            ],
          },
        ],
      });
      for (const x of [200, 203, 197, 215]) {
        const res = simulateShot(
          world,
          { x, y: 395, vx: 0, vy: 0 },
          { dtS, maxTimeS: 20, record: true },
        );
        expectClearOfBox(res);
        expect(res.steps).toBeLessThanOrEqual(Math.ceil(20 / dtS));
        // It ends: pushed out of the sweep to rest, or held there to the time limit.
        expect(['rest', 'timeout']).toContain(res.outcome);
      }
    },
  );

  test.each(DTS)(
    'a ball crushed by a slide against the floor stays where the floor holds it, and the slide passes through it (dt %f)',
    (dtS) => {
      // The slide comes down to 4 above the floor; the ball (r = 5) rests on the floor under it.
      const world = createWorld({
        segments: BOX,
        radius: R,
        restitution: K,
        rollDecelPerS2: 50,
        movers: [
          {
            segments: [[150, 300, 250, 300]],
            motion: { kind: 'slide', offset: [0, 96], periodS: 2 },
            restitution: K,
          },
        ],
      });
      const res = simulateShot(
        world,
        { x: 200, y: 395, vx: 0, vy: 0 },
        { dtS, maxTimeS: 20, record: true },
      );
      expectClearOfBox(res);
      // Pushed straight down, held by the floor every time: it never moves.
      expect([res.x, res.y]).toEqual([200, 395]);
      expect(res.outcome).toBe('timeout');
      // Each crush spends at most one step's budget before the slide passes through.
      expect(res.limitedSteps).toBeLessThanOrEqual(2 * 10);
      expect(res.contacts.length).toBeGreaterThanOrEqual(10);
    },
  );

  test.each(DTS)(
    'a slide with k = 0 pushes a resting ball ahead of it in hops of at most 1e-6 of the course, never through it (dt %f)',
    (dtS) => {
      // Down at 100 units/s for 3 s (to y = 300), the ball 45 ahead, rolling decel 50.
      const world = createWorld({
        segments: [],
        radius: R,
        rollDecelPerS2: 50,
        movers: [
          {
            segments: [[150, 0, 250, 0]],
            motion: { kind: 'slide', offset: [0, 300], periodS: 6 },
            restitution: 0,
          },
        ],
      });
      const res = simulateShot(
        world,
        { x: 200, y: 50, vx: 0, vy: 0 },
        { dtS, maxTimeS: 20, record: true },
      );
      expect(res.limitedSteps).toBe(0);
      const tr = res.trajectory;
      for (let i = 0; i < tr.length; i += 3) {
        const f = tr[i] / 6 - Math.floor(tr[i] / 6);
        const slideY = 300 * (f < 0.5 ? 2 * f : 2 - 2 * f);
        // Never behind the slide (within 1e-9), never more than the hop ahead while pushed.
        expect(tr[i + 2] - slideY).toBeGreaterThanOrEqual(R - 1e-9 * 300);
        if (tr[i] > 0.45 && tr[i] < 3) expect(tr[i + 2] - slideY - R).toBeLessThan(1e-6 * 300);
      }
      // Pushed to the slide's end at 100 units/s (y = 305), then rolls 100 further.
      expect(res.outcome).toBe('rest');
      expect(res.y).toBeCloseTo(305 + (100 * 100) / (2 * 50), 0);
      expect(res.contacts.length).toBeGreaterThan(100);
    },
  );

  test.each(DTS)(
    'a fast blade tip (1885 units/s, 63 per step at 1/30 s) never passes through a slow ball (dt %f)',
    (dtS) => {
      const mover = windmill(0.5, { segments: [[200, 200, 350, 200]] });
      const def = { segments: [], radius: R, restitution: K, rollDecelPerS2: 20, movers: [mover] };
      const world = createWorld(def);
      const shot = { x: 200, y: 356, vx: 0, vy: -10 };
      const res = simulateShot(world, shot, { dtS, maxTimeS: 3 });
      const ref = referenceShot(def, shot, { holeT0: 0, tEnd: res.t, maxContacts: 4 });
      expect(res.contacts.length).toBeGreaterThan(0);
      expect(res.contacts.length).toBe(ref.contacts.length);
      res.contacts.forEach((c, i) => {
        expect(Math.hypot(c.x - ref.contacts[i].x, c.y - ref.contacts[i].y)).toBeLessThan(
          1e-9 * 400,
        );
      });
      // The tip sends the ball some 1800 units through open ground: 1e-9 of that.
      const travelled = Math.hypot(res.x - shot.x, res.y - shot.y);
      expect(travelled).toBeGreaterThan(1000);
      expect(Math.hypot(res.x - ref.x, res.y - ref.y)).toBeLessThan(1e-9 * travelled);
    },
  );

  test.each(DTS)('a ball grazing the pivot (dt %f) agrees with the reference', (dtS) => {
    const def = {
      segments: [],
      radius: R,
      restitution: K,
      rollDecelPerS2: 30,
      movers: [
        windmill(3, {
          segments: [
            [200, 200, 300, 200],
            [200, 200, 200, 100],
          ],
        }),
      ],
    };
    const world = createWorld(def);
    for (const miss of [0, 1e-9, 1e-6, 0.01]) {
      // Along y = 200 + r + miss, through the pivot's reach, phase so the blades are away.
      const shot = { x: 150, y: 200 + R + miss, vx: 300, vy: 0 };
      const res = simulateShot(world, shot, { dtS, maxTimeS: 3, startTick: Math.round(1.2 / dtS) });
      const ref = referenceShot(def, shot, {
        holeT0: Math.round(1.2 / dtS) * dtS,
        tEnd: res.t,
        maxContacts: 6,
      });
      expect(Number.isFinite(res.x) && Number.isFinite(res.y)).toBe(true);
      if (ref.graze) continue;
      expect(res.contacts.length).toBe(ref.contacts.length);
      expect(Math.hypot(res.x - ref.x, res.y - ref.y)).toBeLessThan(1e-9 * 400);
    }
  });

  test.each(DTS)(
    'a slide reversing at the moment of contact: the approach before the turn, the way back after it (dt %f)',
    (dtS) => {
      // The slide moves down at 40 units/s from y = 0 to 40 (reached at t = 1), then back.
      const slide = {
        segments: [[0, 0, 10, 0]],
        motion: { kind: 'slide', offset: [0, 40], periodS: 2 },
        restitution: K,
      };
      const world = createWorld({ segments: [], radius: R, rollDecelPerS2: 0, movers: [slide] });
      // Up at 50 units/s, meeting the slide exactly at its turn: the contact is found within
      // tolLen before the touch, while the slide still comes down: v' = -50 + 1.8 * 90.
      const atTurn = simulateShot(world, { x: 5, y: 95, vx: 0, vy: -50 }, { dtS, maxTimeS: 1.5 });
      expect(atTurn.contacts).toHaveLength(1);
      expect(atTurn.contacts[0].t).toBeCloseTo(1, 10);
      expect(atTurn.vy).toBeCloseTo(-50 + (1 + K) * 90, 8);
      // One unit behind: it meets the slide on its way back, closing at 10: v' = -50 + 18.
      const after = simulateShot(world, { x: 5, y: 96, vx: 0, vy: -50 }, { dtS, maxTimeS: 1.5 });
      expect(after.contacts).toHaveLength(1);
      expect(after.contacts[0].t).toBeCloseTo(1.1, 10);
      expect(after.vy).toBeCloseTo(-50 + (1 + K) * 10, 8);
      // Slower than the way back (30 < 40), meeting it at the turn: the approach (70) counts.
      const slow = simulateShot(world, { x: 5, y: 75, vx: 0, vy: -30 }, { dtS, maxTimeS: 1.5 });
      expect(slow.contacts).toHaveLength(1);
      expect(slow.vy).toBeCloseTo(-30 + (1 + K) * 70, 8);
      // One unit behind that, it never catches the slide on its way back.
      const behind = simulateShot(world, { x: 5, y: 76, vx: 0, vy: -30 }, { dtS, maxTimeS: 1.5 });
      expect(behind.contacts).toHaveLength(0);
      expect(behind.vy).toBe(-30);
    },
  );
});
