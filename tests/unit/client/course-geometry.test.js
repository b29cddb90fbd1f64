/**
 * What the course view draws of a hole (client/course/course-geometry.js): the physics
 * segments as walls, bumpers and one-way walls apart, teleporters, and the slopes with their
 * pull, so the game shades them and draws arrows down them.
 */
import { courseGeometry } from '../../../client/course/course-geometry.js';

const square = [
  [0, 0],
  [10, 0],
  [10, 10],
  [0, 10],
];

test('slopes come with their polygon and pull; other zones are the artwork', () => {
  const geometry = courseGeometry({
    name: 'Hill',
    tee: { x: 1, y: 1 },
    world: {
      radius: 5,
      segments: [[0, 0, 10, 0]],
      walls: [
        { segment: [0, 5, 10, 5], restitution: 1.5 },
        { segment: [5, 0, 5, 10], oneWay: true },
      ],
      zones: [
        { kind: 'sand', polygon: square },
        { kind: 'slope', polygon: square, g: [0, 30] },
      ],
      bounds: { minX: 0, minY: 0, maxX: 100, maxY: 50 },
    },
  });
  expect(geometry.slopes).toEqual([{ polygon: square, g: [0, 30] }]);
  expect(geometry.viewBox).toEqual([0, 0, 100, 50]);
  expect(geometry.walls.map((w) => [w.id, w.segments.length])).toEqual([
    ['physics', 1],
    ['bumpers', 1],
    ['one-way', 1],
  ]);
});

test('a hole without slopes has none to draw', () => {
  const geometry = courseGeometry({
    name: 'Flat',
    tee: { x: 1, y: 1 },
    world: { radius: 5, segments: [], zones: [{ kind: 'water', polygon: square }] },
  });
  expect(geometry.slopes).toEqual([]);
});

test('movers come with their segments as drawn and a rotor its pivot', () => {
  const geometry = courseGeometry({
    name: 'Mill',
    tee: { x: 1, y: 1 },
    world: {
      radius: 5,
      segments: [[0, 0, 10, 0]],
      movers: [
        { segments: [[40, 10, 40, 30]], motion: { kind: 'rotate', pivot: [40, 20], periodS: 4 } },
        { segments: [[60, 10, 60, 20]], motion: { kind: 'slide', offset: [0, 20], periodS: 2 } },
      ],
      bounds: { minX: 0, minY: 0, maxX: 100, maxY: 50 },
    },
  });
  expect(geometry.movers).toEqual([
    { segments: [[40, 10, 40, 30]], pivot: [40, 20] },
    { segments: [[60, 10, 60, 20]], pivot: null },
  ]);
});
