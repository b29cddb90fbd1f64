import {
  fitCourse,
  screenToSceneDirection,
  sceneToDisplay,
  zoomForBall,
  cameraBox,
  glide,
  keepInside,
  MIN_ROTATION_GAIN,
  MIN_BALL_PX,
} from '../../../client/course/layout.js';

describe('fitting a hole into the window', () => {
  test('a wide hole on a desktop is drawn upright, filling the width', () => {
    const fit = fitCourse([0, 0, 800, 400], 1000, 700);
    expect(fit).toMatchObject({ rotated: false, scale: 1.25, displayViewBox: [0, 0, 800, 400] });
  });

  test('a wide hole on a phone held upright is turned a quarter, and fills more', () => {
    const fit = fitCourse([10, 20, 800, 400], 390, 700);
    expect(fit.rotated).toBe(true);
    expect(fit.transform).toBe('rotate(90)');
    // rotate(90) maps (x, y) to (-y, x): the turned box.
    expect(fit.displayViewBox).toEqual([-420, 10, 400, 800]);
    expect(fit.scale).toBeGreaterThan(MIN_ROTATION_GAIN * Math.min(390 / 800, 700 / 400));
  });

  test('a nearly square hole never flips for a few pixels', () => {
    expect(fitCourse([0, 0, 500, 480], 600, 640).rotated).toBe(false);
  });

  test('screen directions map back into scene directions through the turn', () => {
    expect(screenToSceneDirection(3, 4, false)).toEqual({ x: 3, y: 4 });
    // Scene +x is drawn pointing down the screen after rotate(90).
    expect(screenToSceneDirection(0, 1, true)).toEqual({ x: 1, y: -0 });
    expect(screenToSceneDirection(-1, 0, true)).toEqual({ x: 0, y: 1 });
  });
});

/** The built-in holes: 960 × 600 with a ball of radius 7. */
const BUILT_IN = /** @type {[number, number, number, number]} */ ([0, 0, 960, 600]);
const BALL_R = 7;

describe('zooming in where the ball would be drawn too small', () => {
  test('on a 320 × 568 phone the fit draws a built-in ball 4.7 px across: zoomed, it is 6 px or more', () => {
    const fit = fitCourse(BUILT_IN, 320, 358);
    expect(2 * BALL_R * fit.scale).toBeCloseTo(4.67, 2);
    const zoom = zoomForBall(fit.scale, BALL_R);
    expect(zoom).toBeGreaterThan(1);
    expect(2 * BALL_R * fit.scale * zoom).toBeGreaterThanOrEqual(MIN_BALL_PX);
    // No more than it takes: a quarter pixel over, not a bigger ball.
    expect(2 * BALL_R * fit.scale * zoom).toBeLessThanOrEqual(MIN_BALL_PX + 0.25 + 1e-9);
  });

  test('where the fit draws the ball 6 px or more (a desktop, a phone on its side), nothing is zoomed', () => {
    expect(zoomForBall(fitCourse(BUILT_IN, 1000, 487).scale, BALL_R)).toBe(1);
    expect(zoomForBall(fitCourse(BUILT_IN, 844, 290).scale, BALL_R)).toBe(1);
    expect(zoomForBall(MIN_BALL_PX / (2 * BALL_R), BALL_R)).toBe(1);
  });

  test('an uploaded hole with a tiny ball is zoomed as much as it needs', () => {
    // 20 000 units wide with a ball of radius 2: 0.2 px across on a desktop.
    const fit = fitCourse([0, 0, 20000, 10000], 1000, 500);
    expect(2 * 2 * fit.scale).toBeCloseTo(0.2, 9);
    const zoom = zoomForBall(fit.scale, 2);
    expect(zoom).toBeCloseTo((MIN_BALL_PX + 0.25) / 0.2, 9);
    expect(2 * 2 * fit.scale * zoom).toBeGreaterThanOrEqual(MIN_BALL_PX);
  });
});

describe('the part of a zoomed course that is shown', () => {
  test('at zoom 1 the box is the whole hole, letterboxed as preserveAspectRatio meet draws it', () => {
    const fit = fitCourse([0, 0, 800, 400], 1000, 700); // scale 1.25: 1000 × 500 px of 700
    const box = cameraBox(fit, 1000, 700, 1, { x: 0, y: 0 });
    expect(box).toEqual([0, -80, 800, 560]);
  });

  test('zoomed in, the box is the stage at the new scale, centred on the point followed', () => {
    const fit = fitCourse(BUILT_IN, 320, 358);
    const box = cameraBox(fit, 320, 358, 2, { x: 480, y: 300 });
    const unitsPerPx = 1 / (fit.scale * 2);
    expect(box[2]).toBeCloseTo(320 * unitsPerPx, 9);
    expect(box[3]).toBeCloseTo(358 * unitsPerPx, 9);
    expect(box[0] + box[2] / 2).toBeCloseTo(480, 9);
    expect(box[1] + box[3] / 2).toBeCloseTo(300, 9);
  });

  test('the box never shows past the hole: near an edge it stops there', () => {
    const fit = fitCourse(BUILT_IN, 320, 358);
    const [x, y, w, h] = cameraBox(fit, 320, 358, 2, { x: 5, y: 590 });
    expect(x).toBe(0);
    expect(y + h).toBeCloseTo(600, 9);
    const [x2] = cameraBox(fit, 320, 358, 2, { x: 10000, y: 300 });
    expect(x2 + w).toBeCloseTo(960, 9);
  });

  test('along an axis where the window is longer than the hole, the hole stays centred', () => {
    // 1.3 × zoom on 320 × 358: 738 units wide (under 960), 826 high (over 600).
    const fit = fitCourse(BUILT_IN, 320, 358);
    const [, y, , h] = cameraBox(fit, 320, 358, 1.3, { x: 120, y: 40 });
    expect(h).toBeGreaterThan(600);
    expect(y + h / 2).toBeCloseTo(300, 9);
  });

  test('a turned course is followed in display units: rotate(90) maps (x, y) to (-y, x)', () => {
    expect(sceneToDisplay(120, 300, true)).toEqual({ x: -300, y: 120 });
    expect(sceneToDisplay(120, 300, false)).toEqual({ x: 120, y: 300 });
    const fit = fitCourse(BUILT_IN, 200, 900); // turned: [-600, 0, 600, 960]
    expect(fit.rotated).toBe(true);
    // Scene y = 590 is near the bottom of the hole, drawn near the turned hole's left edge.
    const [x, y, w, h] = cameraBox(fit, 200, 900, 2, sceneToDisplay(480, 590, true));
    expect(x).toBe(-600);
    expect(w).toBeCloseTo(300, 9);
    // 1350 units high, over the hole's 960: centred on it.
    expect(y + h / 2).toBeCloseTo(480, 9);
  });
});

describe('the camera glides after the ball', () => {
  test('the gap shrinks by e every time constant, whatever the frame rate', () => {
    expect(glide(0, 100, 120, 120)).toBeCloseTo(100 * (1 - Math.exp(-1)), 9);
    // Two frames of 8 ms land where one of 16 ms does.
    expect(glide(glide(0, 100, 8, 120), 100, 8, 120)).toBeCloseTo(glide(0, 100, 16, 120), 9);
    expect(glide(30, 100, 0, 120)).toBe(30);
  });

  test('a point nearer an edge than the margin moves the window just enough', () => {
    expect(keepInside(0, 100, 50, 20)).toBe(0);
    expect(keepInside(0, 100, 95, 20)).toBe(15);
    expect(keepInside(0, 100, -10, 20)).toBe(-30);
    // A margin over half the window centres the point.
    expect(keepInside(0, 100, 90, 80)).toBe(40);
  });
});
