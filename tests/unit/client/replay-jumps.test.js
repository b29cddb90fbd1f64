/**
 * A teleport in the local replay (client/game/replay.js): the trajectory the client draws
 * jumps from the entry to the exit at the teleport's time, instead of sliding across the
 * course between two recorded steps; without teleporters the trajectory is the physics' own.
 */
import { mapShared } from './import-map.js';

mapShared('physics/index.js');
await import('@shared/physics/index.js');
const { createHoleReplay, withJumps } = await import('../../../client/game/replay.js');
const { createPlayback, sampleAt } = await import('../../../client/course/playback.js');

// At 100 units/s along +x the centre enters the circle (200, 0, 17) at x = 183, t = 1.83 s
// (between the steps at 1.825 and 1.8333), and comes out at (0, 100).
const hole = {
  world: {
    segments: [],
    radius: 5,
    rollDecelPerS2: 0,
    teleports: [{ entry: { x: 200, y: 0, r: 17 }, exit: { x: 0, y: 100 } }],
  },
  dtS: 1 / 120,
  maxTimeS: 3,
};

test('the ball is drawn at the entry up to the teleport, at the exit from then on', async () => {
  const simulate = await createHoleReplay(hole);
  const result = simulate({ x: 0, y: 0 }, { vx: 100, vy: 0 });
  const playback = createPlayback(result.trajectory, 0);
  const before = sampleAt(playback, 1.8299);
  expect(before.x).toBeCloseTo(182.99, 6);
  expect(before.y).toBe(0);
  const after = sampleAt(playback, 1.8301);
  expect(after.x).toBeCloseTo(0.01, 6);
  expect(after.y).toBe(100);
  // Never anywhere between the two (the slide a plain trajectory would draw).
  for (let t = 1.8; t < 1.86; t += 0.0005) {
    const p = sampleAt(playback, t);
    expect(p.y === 0 || p.y === 100).toBe(true);
  }
  // The end is the physics' own.
  expect([result.x, result.y]).toEqual([117, 100]);
});

test('without teleporters the trajectory is the physics own, untouched', async () => {
  const simulate = await createHoleReplay({ ...hole, world: { ...hole.world, teleports: [] } });
  const result = simulate({ x: 0, y: 0 }, { vx: 100, vy: 0 });
  expect(result.trajectory).toBeInstanceOf(Float64Array);
  // The events are asked for all the same: the sounds read them (client/audio/sounds.js).
  expect(result.events.some((e) => e.kind === 'teleport')).toBe(false);
});

test('withJumps writes each jump at its time, in order, and leaves the rest', () => {
  const trajectory = [0, 0, 0, 1, 10, 0, 2, 55, 5, 3, 65, 5];
  // Out at (50, 5) at t = 1.5: the entry is where the ball had got to by then at the speed it
  // comes out with (10 per s): (15, 0).
  expect(withJumps(trajectory, [{ t: 1.5, x: 50, y: 5 }])).toEqual([
    0, 0, 0, 1, 10, 0, 1.5, 15, 0, 1.5, 50, 5, 2, 55, 5, 3, 65, 5,
  ]);
});
