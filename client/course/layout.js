/**
 * How a hole is fitted into the stage, as a pure function: the scale (screen pixels per
 * scene unit) and whether to turn the course a quarter turn. A wide hole on a phone held
 * upright is turned, so it fills the window instead of a strip in the middle; the turn is
 * only taken when it makes the course clearly bigger (by MIN_ROTATION_GAIN), so square-ish
 * holes never flip as the window is resized by a few pixels.
 */

export const MIN_ROTATION_GAIN = 1.25;

/**
 * @param {[number, number, number, number]} viewBox  [x, y, w, h] of the hole
 * @param {number} stageWidthPx
 * @param {number} stageHeightPx
 * @returns {{ rotated: boolean, scale: number, displayViewBox: [number, number, number, number],
 *   transform: string }}
 *   displayViewBox and transform for the outer <svg> and the scene group: rotate(90) maps
 *   a scene point (x, y) to (-y, x), so the turned hole occupies
 *   [-(y + h), -y] × [x, x + w].
 */
export function fitCourse(viewBox, stageWidthPx, stageHeightPx) {
  const [x, y, w, h] = viewBox;
  const width = Math.max(1, stageWidthPx);
  const height = Math.max(1, stageHeightPx);
  const upright = Math.min(width / w, height / h);
  const turned = Math.min(width / h, height / w);
  if (turned > upright * MIN_ROTATION_GAIN) {
    return {
      rotated: true,
      scale: turned,
      displayViewBox: [-(y + h), x, h, w],
      transform: 'rotate(90)',
    };
  }
  return { rotated: false, scale: upright, displayViewBox: [x, y, w, h], transform: '' };
}

/**
 * A screen-space direction turned into scene space: the inverse of the course's turn
 * (rotate(90) maps scene (dx, dy) to screen (-dy, dx), so screen (X, Y) comes from scene
 * (Y, -X)). The scale is uniform, so it does not change directions.
 * @param {number} dx
 * @param {number} dy
 * @param {boolean} rotated
 */
export function screenToSceneDirection(dx, dy, rotated) {
  return rotated ? { x: dy, y: -dx } : { x: dx, y: dy };
}

/**
 * The ball is drawn at least this many CSS pixels across (issue 15): under it, the course is
 * zoomed in and follows the ball.
 */
export const MIN_BALL_PX = 6;
/**
 * A zoomed course draws the ball this much over MIN_BALL_PX, in CSS pixels, so that the
 * layout's rounding (Chromium keeps boxes in 1/64 px) never draws it under.
 */
const ZOOM_MARGIN_PX = 0.25;

/**
 * How much to zoom in on the fitted course so that the ball is drawn at least MIN_BALL_PX
 * across: 1 where the fit already does. The ball is never drawn bigger than it is; the
 * whole course is, and the view then shows a part of it (cameraBox).
 * @param {number} scale         the fit's screen px per scene unit
 * @param {number} ballRadius    scene units
 * @param {number} [minBallPx]
 */
export function zoomForBall(scale, ballRadius, minBallPx = MIN_BALL_PX) {
  const ballPx = 2 * ballRadius * scale;
  if (!(ballPx > 0) || ballPx >= minBallPx) return 1;
  return (minBallPx + ZOOM_MARGIN_PX) / ballPx;
}

/**
 * A scene point in display units, the outer <svg>'s (rotate(90) maps (x, y) to (-y, x)).
 * @param {number} x
 * @param {number} y
 * @param {boolean} rotated
 */
export function sceneToDisplay(x, y, rotated) {
  return rotated ? { x: -y, y: x } : { x, y };
}

/**
 * The part of the course shown, as the outer <svg>'s viewBox (display units): the stage's
 * shape at `zoom` times the fit's scale, centred on `center` as nearly as the hole allows.
 * Along an axis where the window is at least as long as the hole, the hole is centred (at
 * zoom 1 this is the fit's letterbox, exactly what preserveAspectRatio="meet" draws);
 * along one where it is shorter, the window stays inside the hole's bounds.
 * @param {{ scale: number, displayViewBox: [number, number, number, number] }} fit
 * @param {number} stageWidthPx
 * @param {number} stageHeightPx
 * @param {number} zoom  >= 1
 * @param {{ x: number, y: number }} center  display units
 * @returns {[number, number, number, number]}
 */
export function cameraBox(fit, stageWidthPx, stageHeightPx, zoom, center) {
  const [bx, by, bw, bh] = fit.displayViewBox;
  const unitsPerPx = 1 / (fit.scale * zoom);
  const w = Math.max(1, stageWidthPx) * unitsPerPx;
  const h = Math.max(1, stageHeightPx) * unitsPerPx;
  return [windowStart(bx, bw, w, center.x), windowStart(by, bh, h, center.y), w, h];
}

/**
 * Where a window of length `window` starts along one axis of a hole spanning
 * [start, start + extent], centred on `center` but kept inside the hole.
 * @param {number} start
 * @param {number} extent
 * @param {number} window
 * @param {number} center
 */
function windowStart(start, extent, window, center) {
  if (window >= extent) return start - (window - extent) / 2;
  return Math.min(start + extent - window, Math.max(start, center - window / 2));
}

/**
 * One frame of the camera's glide towards `target`: exponential smoothing with time
 * constant `tauMs`, so the gap shrinks by e in every tauMs whatever the frame rate
 * (x' = target + (x - target) e^(-dt/τ)).
 * @param {number} from
 * @param {number} target
 * @param {number} dtMs
 * @param {number} tauMs
 */
export function glide(from, target, dtMs, tauMs) {
  if (!(dtMs > 0)) return from;
  return target + (from - target) * Math.exp(-dtMs / tauMs);
}

/**
 * The smallest shift of `start` (a window of length `window` along one axis) that puts
 * `point` at least `margin` inside it: the followed ball never leaves the view, however
 * fast it rolls and however far the glide lags behind.
 * @param {number} start
 * @param {number} window
 * @param {number} point
 * @param {number} margin  at most window / 2
 */
export function keepInside(start, window, point, margin) {
  const m = Math.min(margin, window / 2);
  if (point < start + m) return point - m;
  if (point > start + window - m) return point + m - window;
  return start;
}
