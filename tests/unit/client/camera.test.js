import { createCamera, MARGIN } from '../../../client/course/camera.js';
import { fitCourse, zoomForBall } from '../../../client/course/layout.js';

/** A built-in hole (960 × 600, ball r = 7) on a 320 × 568 phone's stage: zoomed in. */
function phoneCamera() {
  const fit = fitCourse([0, 0, 960, 600], 320, 358);
  const zoom = zoomForBall(fit.scale, 7);
  const camera = createCamera();
  camera.setFit(fit, 320, 358, zoom);
  return camera;
}

const centreX = (/** @type {number[]} */ box) => box[0] + box[2] / 2;
const inside = (/** @type {number[]} */ box, /** @type {number} */ x) =>
  x >= box[0] + MARGIN * box[2] - 1e-9 && x <= box[0] + box[2] * (1 - MARGIN) + 1e-9;

describe('the camera of a zoomed course', () => {
  test('with nothing to follow it shows the middle of the hole and stays', () => {
    const camera = phoneCamera();
    expect(centreX(camera.box)).toBeCloseTo(480, 9);
    expect(camera.step(0)).toBe(false);
    expect(camera.step(16)).toBe(false);
  });

  test('the first point it is given is shown at once, not glided to', () => {
    const camera = phoneCamera();
    camera.follow({ x: 120, y: 300 });
    camera.step(0);
    expect(camera.box[0]).toBe(0); // the tee is near the hole's left edge: the box stops there
  });

  test('a ball rolling away is glided after and never leaves the view', () => {
    const camera = phoneCamera();
    camera.follow({ x: 120, y: 300 });
    camera.step(0);
    // A full-power shot: 1050 units per second for 0.8 s, drawn at 60 Hz.
    for (let t = 16; t <= 800; t += 16) {
      const x = Math.min(900, 120 + 1.05 * t);
      camera.follow({ x, y: 300 });
      camera.step(t);
      // Inside the margin, or the box is against the hole's edge on the ball's side.
      const [left, , width] = camera.box;
      const atEdge = (x < 480 && left === 0) || (x > 480 && left + width >= 960 - 1e-9);
      expect({ t, x, shown: inside(camera.box, x) || atEdge }).toEqual({ t, x, shown: true });
    }
    // At rest, it settles on the ball (here against the hole's right edge).
    for (let t = 816; t <= 2000; t += 16) camera.step(t);
    expect(camera.box[0] + camera.box[2]).toBeCloseTo(960, 6);
  });

  test('a new fit (the whole hole) is shown at once, and at zoom 1 it is the whole hole', () => {
    const camera = phoneCamera();
    camera.follow({ x: 120, y: 300 });
    camera.step(0);
    const fit = fitCourse([0, 0, 960, 600], 320, 358);
    camera.setFit(fit, 320, 358, 1);
    const [x, y, w, h] = camera.box;
    expect(x).toBeCloseTo(0, 9);
    expect(w).toBeCloseTo(960, 9);
    expect(y).toBeLessThanOrEqual(0);
    expect(y + h).toBeGreaterThanOrEqual(600);
    expect(camera.step(16)).toBe(false);
  });
});
