import { holePhysics } from '../../../shared/game/world.js';
import { GAME_DEFAULTS } from '../../../shared/game/defaults.js';

const level = {
  viewBox: [10, 20, 800, 600],
  ball: { x: 100, y: 300, r: 5 },
  cup: { x: 700, y: 300, r: 9 },
  walls: [
    {
      id: 'outer',
      segments: [
        [10, 20, 810, 20],
        [810, 20, 810, 620],
      ],
    },
    { id: 'block', segments: [[400, 200, 400, 400]] },
  ],
  zones: [
    {
      kind: 'sand',
      id: 'bunker',
      polygon: [
        [300, 100],
        [350, 100],
        [350, 150],
      ],
    },
  ],
  settings: {},
};

describe('holePhysics', () => {
  test('flattens the walls into one segment list, in order', () => {
    expect(holePhysics(level).world.segments).toEqual([
      [10, 20, 810, 20],
      [810, 20, 810, 620],
      [400, 200, 400, 400],
    ]);
  });

  test('expresses the defaults in ball radii, so the drawing scale does not change play', () => {
    const small = holePhysics(level);
    expect(small.world.radius).toBe(5);
    expect(small.world.rollDecelPerS2).toBe(GAME_DEFAULTS.rollDecelRadiiPerS2 * 5);
    expect(small.world.captureSpeed).toBe(GAME_DEFAULTS.captureSpeedRadiiPerS * 5);
    expect(small.maxShotSpeed).toBe(GAME_DEFAULTS.maxShotSpeedRadiiPerS * 5);
    const big = holePhysics({ ...level, ball: { ...level.ball, r: 10 } });
    expect(big.maxShotSpeed / big.world.radius).toBe(small.maxShotSpeed / small.world.radius);
    expect(big.world.rollDecelPerS2 / big.world.radius).toBe(
      small.world.rollDecelPerS2 / small.world.radius,
    );
  });

  test('lets the level settings override restitution and rolling deceleration', () => {
    const hole = holePhysics({ ...level, settings: { restitution: 0.5, rollDecel: 20 } });
    expect(hole.world.restitution).toBe(0.5);
    expect(hole.world.rollDecelPerS2).toBe(100);
  });

  test('takes the tee, cup, zones and the viewBox as bounds', () => {
    const hole = holePhysics(level);
    expect(hole.tee).toEqual({ x: 100, y: 300 });
    expect(hole.world.cup).toEqual({ x: 700, y: 300, r: 9 });
    expect(hole.world.zones).toEqual([{ kind: 'sand', polygon: level.zones[0].polygon }]);
    expect(hole.world.bounds).toEqual({ minX: 10, minY: 20, maxX: 810, maxY: 620 });
    expect(hole.world.solver).toBe('swept');
    expect(hole.dtS).toBe(1 / 120);
  });

  test("passes a sand zone's own multiplier to the physics, which slows the ball more there", async () => {
    const { createWorld, simulateShot } = await import('../../../shared/physics/index.js');
    const square = [
      [300, 250],
      [600, 250],
      [600, 350],
      [300, 350],
    ];
    const withSand = (zone) => holePhysics({ ...level, walls: [], zones: [zone] });
    const plain = withSand({ kind: 'sand', id: 's', polygon: square });
    const heavy = withSand({ kind: 'sand', id: 's', polygon: square, decelMultiplier: 12 });
    expect(plain.world.zones[0]).not.toHaveProperty('decelMultiplier');
    expect(heavy.world.zones[0].decelMultiplier).toBe(12);
    const roll = (hole) =>
      simulateShot(
        createWorld(hole.world),
        { x: 250, y: 300, vx: 150, vy: 0 },
        { dtS: hole.dtS, maxTimeS: hole.maxTimeS },
      );
    const a = roll(plain);
    const b = roll(heavy);
    expect(a.outcome).toBe('rest');
    expect(b.outcome).toBe('rest');
    // Both enter the sand at the same speed and stop inside it: under 12 a instead of the
    // default 4 a the ball stops 3 times sooner (s = v^2 / 2a).
    expect(b.x - 300).toBeCloseTo((a.x - 300) / 3, 6);
  });

  test("passes the level's movers to createWorld, copied and without their ids; none without", () => {
    const movers = [
      {
        id: 'mill',
        segments: [[200, 300, 260, 300]],
        motion: { kind: 'rotate', pivot: [200, 300], periodS: -4, phase: 0.25 },
      },
      {
        id: 'gate',
        segments: [[500, 250, 500, 350]],
        motion: { kind: 'slide', offset: [0, -60], periodS: 3, phase: 0 },
        restitution: 0.4,
      },
    ];
    const { world } = holePhysics({ ...level, movers });
    expect(world.movers).toEqual(movers.map(({ id: _id, ...m }) => m));
    world.movers[0].segments[0][0] = 999;
    world.movers[0].motion.pivot[0] = 999;
    expect(movers[0].segments[0][0]).toBe(200);
    expect(movers[0].motion.pivot[0]).toBe(200);
    expect(holePhysics(level).world).not.toHaveProperty('movers');
    expect(holePhysics({ ...level, movers: [] }).world).not.toHaveProperty('movers');
  });

  test('copies the geometry, so the level object can be changed or frozen freely', () => {
    const hole = holePhysics(level);
    hole.world.segments[0][0] = 999;
    expect(level.walls[0].segments[0][0]).toBe(10);
    expect(JSON.parse(JSON.stringify(hole))).toEqual(hole);
  });
});
