/**
 * The ball's fate (client/game/shot-moments.js and client/course/fate-effects.js): the
 * moments of real replays in the box hole of the replay tests, played with shared/physics
 * and events on, exactly as the client replays a shot; and the effects each moment makes.
 */
import { mapShared } from './import-map.js';
import { boxHole } from './box-hole.js';
import { simulateShot } from '../../../shared/physics/index.js';

mapShared('level/geometry.js');
const { shotMoments, MOMENT } = await import('../../../client/game/shot-moments.js');
const { momentEffects, effectShape, litStretch, EFFECT, EFFECT_MS, HARD_HIT_FRACTION } =
  await import('../../../client/course/fate-effects.js');

const TEE = { x: 60, y: 100 };
const CUP = { x: 340, y: 100 };
const R = 5;
const BOX = [
  [10, 10, 390, 10],
  [390, 10, 390, 190],
  [390, 190, 10, 190],
  [10, 190, 10, 10],
];
const SQUARE = [
  [150, 50],
  [250, 50],
  [250, 150],
  [150, 150],
];

/** A shot in the box hole, replayed as the client does, and its moments. */
function moments(vx, vy, zones = []) {
  const { physics, world } = boxHole({ zones });
  const result = simulateShot(
    world,
    { ...TEE, vx, vy },
    { dtS: physics.dtS, maxTimeS: physics.maxTimeS, record: true, events: true },
  );
  return { result, moments: shotMoments(result, { zones: physics.world.zones, cup: CUP }) };
}

const context = { maxShotSpeed: 750, segments: BOX, r: R, color: '#ff3366' };

describe('the moments of a shot', () => {
  test('start with the putt at the tee; each contact is a wall moment at its own time and place', () => {
    const { result, moments: all } = moments(600, 260);
    expect(all[0]).toEqual({ kind: MOMENT.PUTT, tS: 0, x: TEE.x, y: TEE.y, speed: 0 });
    const walls = all.filter((m) => m.kind === MOMENT.WALL);
    expect(walls.map((m) => [m.tS, m.x, m.y])).toEqual(result.contacts.map((c) => [c.t, c.x, c.y]));
    expect(walls[0].speed).toBeGreaterThan(walls.at(-1).speed);
    const times = all.map((m) => m.tS);
    expect(times).toEqual([...times].sort((a, b) => a - b));
  });

  test('a holed ball drops at the cup centre at its rest time, last', () => {
    const { result, moments: all } = moments(360, 0);
    expect(result.outcome).toBe('holed');
    expect(all.at(-1)).toEqual({ kind: MOMENT.CUP, tS: result.restTime, ...CUP, speed: 0 });
  });

  test('water: where the ball goes in, at its last zone crossing, with its speed', () => {
    const { result, moments: all } = moments(500, 0, [{ kind: 'water', polygon: SQUARE }]);
    expect(result.outcome).toBe('water');
    const entry = result.events.filter((e) => e.kind === 'zone').at(-1);
    const water = all.at(-1);
    expect(water).toMatchObject({ kind: MOMENT.WATER, tS: entry.t, x: entry.x, y: entry.y });
    expect(water.x).toBe(150);
    expect(water.speed).toBeGreaterThan(100);
    expect(all.some((m) => m.kind === MOMENT.CUP)).toBe(false);
  });

  test('sand: each time the ball runs in, never when it runs out', () => {
    const { result, moments: all } = moments(700, 0, [{ kind: 'sand', polygon: SQUARE }]);
    const crossings = result.events.filter((e) => e.kind === 'zone');
    expect(crossings.map((e) => e.x)).toEqual([150, 250, 250]); // in, out, in
    const sand = all.filter((m) => m.kind === MOMENT.SAND);
    expect(sand.map((m) => [m.tS, m.x])).toEqual([
      [crossings[0].t, 150],
      [crossings[2].t, 250],
    ]);
  });
});

describe('the effects of a moment', () => {
  const wall = (speed, x = 10 + R, y = 100) => ({ kind: MOMENT.WALL, tS: 1, x, y, speed });

  test('a hard wall hit flashes a stretch of the wall it struck, centred where it struck', () => {
    const [flash] = momentEffects(wall(0.5 * 750), context);
    expect(flash.kind).toBe(EFFECT.FLASH);
    const [x1, y1, x2, y2] = flash.line;
    expect([x1, x2]).toEqual([10, 10]); // on the left wall
    expect((y1 + y2) / 2).toBeCloseTo(100, 9);
    expect(Math.abs(y2 - y1)).toBeCloseTo(7 * R, 9);
  });

  test('a soft hit does not flash; the threshold is HARD_HIT_FRACTION of the fastest shot', () => {
    expect(momentEffects(wall(0.99 * HARD_HIT_FRACTION * 750), context)).toEqual([]);
    expect(momentEffects(wall(HARD_HIT_FRACTION * 750), context)).toHaveLength(1);
  });

  test('the lit stretch stays inside its segment near a corner, and needs a wall within reach', () => {
    const line = litStretch(10 + R, 10 + R + 1, BOX, R);
    expect(line).not.toBeNull();
    for (const v of /** @type {number[]} */ (line)) expect(v).toBeGreaterThanOrEqual(10);
    // In the open, 3 radii from every wall: a bumper's or a teleporter's contact, not a wall's.
    expect(litStretch(200, 100, BOX, R)).toBeNull();
    expect(momentEffects(wall(700, 200, 100), context)).toEqual([]);
  });

  test('sand puffs; water splashes and the ball sinks there; the cup sinks the ball with a ripple', () => {
    const at = { tS: 1, x: 200, y: 100, speed: 300 };
    expect(momentEffects({ kind: MOMENT.SAND, ...at }, context)).toEqual([
      { kind: EFFECT.PUFF, x: 200, y: 100 },
    ]);
    expect(momentEffects({ kind: MOMENT.WATER, ...at }, context)).toEqual([
      { kind: EFFECT.SPLASH, x: 200, y: 100 },
      { kind: EFFECT.SINK, x: 200, y: 100, color: '#ff3366' },
    ]);
    expect(momentEffects({ kind: MOMENT.CUP, ...at, ...CUP }, context)).toEqual([
      { kind: EFFECT.SINK, ...CUP, color: '#ff3366' },
      { kind: EFFECT.RIPPLE, ...CUP },
    ]);
    expect(momentEffects({ kind: MOMENT.PUTT, ...at }, context)).toEqual([]);
  });

  test('every effect is short, starts seen and fades out by its end', () => {
    for (const kind of Object.values(EFFECT)) {
      expect(EFFECT_MS[kind]).toBeGreaterThan(100);
      expect(EFFECT_MS[kind]).toBeLessThanOrEqual(1200);
      expect(effectShape(kind, 0).opacity).toBeGreaterThan(0.7);
      expect(effectShape(kind, 1).opacity).toBeLessThanOrEqual(0.2);
      // Clamped outside [0, 1].
      expect(effectShape(kind, 2)).toEqual(effectShape(kind, 1));
      expect(effectShape(kind, -1)).toEqual(effectShape(kind, 0));
    }
  });

  test('a sinking ball shrinks as it goes down; a ripple and a splash spread out', () => {
    const steps = [0, 0.25, 0.5, 0.75, 1];
    const sizes = (kind) => steps.map((p) => effectShape(kind, p).size);
    const falling = sizes(EFFECT.SINK);
    for (let i = 1; i < steps.length; i++) expect(falling[i]).toBeLessThan(falling[i - 1]);
    expect(falling[0]).toBe(1); // the ball's own size
    for (const kind of [EFFECT.RIPPLE, EFFECT.SPLASH]) {
      const growing = sizes(kind);
      for (let i = 1; i < steps.length; i++) expect(growing[i]).toBeGreaterThan(growing[i - 1]);
    }
  });
});
