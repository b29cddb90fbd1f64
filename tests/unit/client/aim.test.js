import {
  DEAD_ZONE_PX,
  FINE_STEP_RAD,
  COARSE_STEP_RAD,
  arrowTurn,
  chargePower,
  clampUnit,
  directionOf,
  dragAim,
  maxDragForViewport,
  rotateAim,
  shotVector,
} from '../../../client/input/aim.js';

const magnitude = ({ vx, vy }) => Math.sqrt(vx * vx + vy * vy);

describe('dragAim', () => {
  const options = { maxDragPx: 200 };

  test('a drag inside the dead zone is no shot, in every direction', () => {
    for (let a = 0; a < 16; a++) {
      const angle = (a * Math.PI) / 8;
      const r = DEAD_ZONE_PX - 1e-6;
      const to = { x: 100 + r * Math.cos(angle), y: 100 + r * Math.sin(angle) };
      expect(dragAim({ x: 100, y: 100 }, to, options)).toBeNull();
    }
    expect(dragAim({ x: 5, y: 5 }, { x: 5, y: 5 }, options)).toBeNull();
  });

  test('the shot points opposite to the drag (drag back)', () => {
    const aim = dragAim({ x: 100, y: 100 }, { x: 40, y: 100 }, options);
    expect(aim.dirX).toBeCloseTo(1, 12);
    expect(aim.dirY).toBeCloseTo(0, 12);
    const down = dragAim({ x: 100, y: 100 }, { x: 100, y: 20 }, options);
    expect(down.dirY).toBeCloseTo(1, 12);
  });

  test('power grows from 0 at the dead zone edge to 1 at maxDragPx, then saturates', () => {
    const just = dragAim({ x: 0, y: 0 }, { x: DEAD_ZONE_PX + 0.5, y: 0 }, options);
    expect(just.power).toBeGreaterThan(0);
    expect(just.power).toBeLessThan(0.01);
    const half = dragAim(
      { x: 0, y: 0 },
      { x: DEAD_ZONE_PX + (200 - DEAD_ZONE_PX) / 2, y: 0 },
      options,
    );
    expect(half.power).toBeCloseTo(0.5, 12);
    expect(dragAim({ x: 0, y: 0 }, { x: 200, y: 0 }, options).power).toBe(1);
    expect(dragAim({ x: 0, y: 0 }, { x: 5000, y: 3000 }, options).power).toBe(1);
  });

  test('a drag that leaves the screen (negative or huge coordinates) still aims', () => {
    const aim = dragAim({ x: 3, y: 400 }, { x: -250, y: 400 }, options);
    expect(aim).toMatchObject({ power: 1 });
    expect(aim.dirX).toBeCloseTo(1, 12);
  });

  test('non-finite pointer coordinates give no shot', () => {
    expect(dragAim({ x: 0, y: 0 }, { x: NaN, y: 40 }, options)).toBeNull();
    expect(dragAim({ x: 0, y: 0 }, { x: Infinity, y: 40 }, options)).toBeNull();
  });
});

describe('shotVector and clampUnit', () => {
  test('never exceeds magnitude 1, for many directions at full power', () => {
    for (let i = 0; i < 10000; i++) {
      const angle = (i / 10000) * 2 * Math.PI;
      const { dirX, dirY } = directionOf(angle);
      const v = shotVector(dirX, dirY, 1);
      expect(v.vx * v.vx + v.vy * v.vy).toBeLessThanOrEqual(1);
      expect(Math.hypot(v.vx, v.vy)).toBeLessThanOrEqual(1);
      expect(magnitude(v)).toBeGreaterThan(1 - 1e-9);
    }
  });

  test('scales the direction by the power and clamps power into [0, 1]', () => {
    expect(magnitude(shotVector(0.6, 0.8, 0.25))).toBeCloseTo(0.25, 12);
    expect(magnitude(shotVector(0.6, 0.8, 7))).toBeLessThanOrEqual(1);
    expect(magnitude(shotVector(0.6, 0.8, -3))).toBe(0);
    expect(magnitude(shotVector(0.6, 0.8, NaN))).toBe(0);
  });

  test('clampUnit brings a long vector to the unit circle and leaves a short one alone', () => {
    expect(magnitude(clampUnit(30, 40))).toBeLessThanOrEqual(1);
    expect(magnitude(clampUnit(30, 40))).toBeCloseTo(1, 12);
    expect(clampUnit(0.3, 0.4)).toEqual({ vx: 0.3, vy: 0.4 });
  });
});

describe('maxDragForViewport', () => {
  test('full power is reachable from the middle of any screen, phone or desktop', () => {
    for (const [w, h] of [
      [320, 568],
      [568, 320],
      [390, 844],
      [1920, 1080],
      [3840, 2160],
      [120, 90],
    ]) {
      const max = maxDragForViewport(w, h);
      expect(max).toBeLessThanOrEqual(0.4 * Math.min(w, h) + 1e-9);
      expect(max).toBeGreaterThan(DEAD_ZONE_PX);
    }
  });

  test('is 32 % of the smaller side between the bounds', () => {
    expect(maxDragForViewport(1000, 500)).toBeCloseTo(160, 9);
    expect(maxDragForViewport(3840, 2160)).toBe(260);
  });
});

describe('keyboard aim', () => {
  test('left and right arrows turn coarsely, up and down (or Shift) finely', () => {
    expect(arrowTurn('ArrowLeft', false)).toEqual({ steps: -1, stepRad: COARSE_STEP_RAD });
    expect(arrowTurn('ArrowRight', false)).toEqual({ steps: 1, stepRad: COARSE_STEP_RAD });
    expect(arrowTurn('ArrowRight', true)).toEqual({ steps: 1, stepRad: FINE_STEP_RAD });
    expect(arrowTurn('ArrowUp', false)).toEqual({ steps: -1, stepRad: FINE_STEP_RAD });
    expect(arrowTurn('ArrowDown', false)).toEqual({ steps: 1, stepRad: FINE_STEP_RAD });
    expect(arrowTurn(' ', false)).toBeNull();
  });

  test('rotateAim wraps into [-π, π) and is exact for whole turns', () => {
    expect(rotateAim(0, 120, COARSE_STEP_RAD)).toBeCloseTo(0, 9);
    expect(rotateAim(Math.PI - 0.01, 1, 0.02)).toBeCloseTo(-Math.PI + 0.01, 12);
    expect(rotateAim(-Math.PI + 0.01, -1, 0.02)).toBeCloseTo(Math.PI - 0.01, 12);
    const a = rotateAim(0.3, -7, FINE_STEP_RAD);
    expect(a).toBeGreaterThanOrEqual(-Math.PI);
    expect(a).toBeLessThan(Math.PI);
  });

  test('the charge meter climbs to full, falls back, and repeats', () => {
    expect(chargePower(0, 1000)).toBe(0);
    expect(chargePower(-5, 1000)).toBe(0);
    expect(chargePower(250, 1000)).toBeCloseTo(0.25, 12);
    expect(chargePower(1000, 1000)).toBe(1);
    expect(chargePower(1500, 1000)).toBeCloseTo(0.5, 12);
    expect(chargePower(2250, 1000)).toBeCloseTo(0.25, 12);
    for (let t = 0; t < 10000; t += 37) {
      expect(chargePower(t)).toBeGreaterThanOrEqual(0);
      expect(chargePower(t)).toBeLessThanOrEqual(1);
    }
  });
});
