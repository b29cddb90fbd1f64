import { distanceToSegment } from '../../../shared/level/geometry.js';
import { buildGrid, cellOf, flood, reaches } from '../../../shared/level/reach.js';

/** A deterministic pseudo-random sequence in [0, 1). */
function random(seed) {
  let s = seed;
  return () => {
    s = (s * 1103515245 + 12345) % 2147483648;
    return s / 2147483648;
  };
}

describe('the reachability grid', () => {
  test('blocks exactly the cells whose centre is within 0.9 ball radii of a wall', () => {
    const next = random(7);
    const segments = Array.from({ length: 40 }, () => [
      next() * 200,
      next() * 100,
      next() * 200,
      next() * 100,
    ]);
    const r = 3;
    const grid = buildGrid(segments, [0, 0, 200, 100], r);
    let blocked = 0;
    for (let j = 0; j < grid.ny; j += 1) {
      for (let i = 0; i < grid.nx; i += 1) {
        const x = (i + 0.5) * grid.cell;
        const y = (j + 0.5) * grid.cell;
        const near = segments.some((s) => distanceToSegment(x, y, s) < 0.9 * r);
        expect(grid.blocked[j * grid.nx + i]).toBe(near ? 1 : 0);
        blocked += near ? 1 : 0;
      }
    }
    expect(blocked).toBeGreaterThan(100);
  });

  test('floods around walls and finds the way out of an open box', () => {
    const box = [
      [10, 10, 90, 10],
      [90, 10, 90, 90],
      [90, 90, 10, 90],
    ];
    const open = buildGrid(box, [0, 0, 100, 100], 2);
    expect(flood(open, 50, 50).escape).not.toBeNull();
    const closed = buildGrid([...box, [10, 90, 10, 10]], [0, 0, 100, 100], 2);
    const { steps, escape } = flood(closed, 50, 50);
    expect(escape).toBeNull();
    expect(reaches(closed, steps, 80, 80, 3)).toBe(true);
    expect(reaches(closed, steps, 95, 95, 3)).toBe(false);
    expect(steps[cellOf(closed, 50, 50)]).toBe(0);
  });

  test('gives up (no check, no warning) when the walls are too long to rasterize quickly', () => {
    const long = Array.from({ length: 2000 }, (_, i) => [0, i % 100, 1000, 100 - (i % 100)]);
    expect(buildGrid(long, [0, 0, 1000, 100], 5)).toBeNull();
    // ...or when the page is too large for cells finer than the ball.
    expect(buildGrid([[0, 0, 1, 1]], [0, 0, 1e5, 1e5], 1)).toBeNull();
  });
});
