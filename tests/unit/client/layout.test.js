import {
  fitCourse,
  screenToSceneDirection,
  MIN_ROTATION_GAIN,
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
