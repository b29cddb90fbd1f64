import { createPlayback, sampleAt, sampleClock } from '../../../client/course/playback.js';

// A ball rolling +x at 100 units/s for 0.1 s in steps of 0.025 s, then at rest.
const trajectory = new Float64Array([
  0, 10, 20, 0.025, 12.5, 20, 0.05, 15, 20, 0.075, 17.5, 20.5, 0.1, 20, 21,
]);

describe('shot playback', () => {
  test('starts at the shot start and ends exactly at the recorded rest position', () => {
    const p = createPlayback(trajectory, 1000);
    expect(sampleAt(p, 0)).toEqual({ x: 10, y: 20, done: false });
    expect(sampleAt(p, -1)).toEqual({ x: 10, y: 20, done: false });
    expect(sampleAt(p, 0.1)).toEqual({ x: 20, y: 21, done: true });
    expect(sampleAt(p, 99)).toEqual({ x: 20, y: 21, done: true });
  });

  test('interpolates linearly between recorded steps', () => {
    const p = createPlayback(trajectory, 0);
    const mid = sampleAt(p, 0.0625);
    expect(mid.x).toBeCloseTo(16.25, 12);
    expect(mid.y).toBeCloseTo(20.25, 12);
    expect(mid.done).toBe(false);
  });

  test('samples in real time from its start and may be sampled backwards', () => {
    const p = createPlayback(trajectory, 5000);
    expect(sampleClock(p, 5050).x).toBeCloseTo(15, 12);
    expect(sampleClock(p, 5090).x).toBeCloseTo(19, 12);
    expect(sampleClock(p, 5010).x).toBeCloseTo(11, 12);
  });

  test('is monotonic along a straight roll when sampled every display frame', () => {
    const p = createPlayback(trajectory, 0);
    let last = -Infinity;
    for (let ms = 0; ms <= 120; ms += 16.7) {
      const { x } = sampleClock(p, ms);
      expect(x).toBeGreaterThanOrEqual(last);
      last = x;
    }
    expect(last).toBe(20);
  });

  test('rejects something that is not a trajectory', () => {
    expect(() => createPlayback(new Float64Array(4), 0)).toThrow(/triples/);
    expect(() => createPlayback(null, 0)).toThrow(/triples/);
  });
});
