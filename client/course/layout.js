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
