/**
 * Aiming, as pure functions: a pointer drag or the keyboard becomes a shot vector
 * { vx, vy } with |v| <= 1 (the server scales it by the level's maximum speed).
 *
 * Drag back, like a slingshot: the shot goes opposite to the drag. The drag may start
 * anywhere on the course, not only on the ball, so a ball at the screen's edge can be
 * shot in every direction; full power is reached within `maxDragPx`, which is at most
 * 40 % of the viewport's smaller side, so from the middle of the screen full power is
 * reachable in every direction. A drag shorter than `deadZonePx` is no shot (a tap or
 * a jitter never shoots), and power grows from 0 at the dead zone's edge.
 *
 * Directions here are in screen pixels (y down). The caller maps them into scene units
 * with the linear part of the course's screen transform (aim-controller.js), so a
 * scaled or rotated course aims true.
 */

/** Screen pixels a drag must exceed before it aims at all. */
export const DEAD_ZONE_PX = 14;

/** Bounds of the drag length that gives full power, in CSS pixels. */
export const MIN_MAX_DRAG_PX = 90;
export const MAX_MAX_DRAG_PX = 260;

/** Keyboard: coarse and fine rotation per arrow press, in radians (3° and 0.5°). */
export const COARSE_STEP_RAD = (3 * Math.PI) / 180;
export const FINE_STEP_RAD = (0.5 * Math.PI) / 180;

/** Keyboard: milliseconds for the charging meter to climb from 0 to full power. */
export const CHARGE_RISE_MS = 1200;

/**
 * The drag length that gives full power on a viewport: 32 % of its smaller side,
 * kept between MIN_MAX_DRAG_PX and MAX_MAX_DRAG_PX, and never more than 40 % of the
 * smaller side (so tiny screens still reach full power from the middle).
 * @param {number} widthPx
 * @param {number} heightPx
 */
export function maxDragForViewport(widthPx, heightPx) {
  const side = Math.max(1, Math.min(widthPx, heightPx));
  const preferred = Math.min(MAX_MAX_DRAG_PX, Math.max(MIN_MAX_DRAG_PX, 0.32 * side));
  return Math.max(DEAD_ZONE_PX * 2, Math.min(preferred, 0.4 * side));
}

/**
 * Scales (vx, vy) down by the smallest amount that makes both vx² + vy² <= 1 and
 * sqrt(vx² + vy²) <= 1 hold in floating point, however the server measures it.
 * @param {number} vx
 * @param {number} vy
 * @returns {{ vx: number, vy: number }}
 */
export function clampUnit(vx, vy) {
  const length = Math.sqrt(vx * vx + vy * vy);
  if (length > 1) {
    vx /= length;
    vy /= length;
  }
  // Division can leave |v| one ulp above 1; shrink by 2^-40 steps until it is not.
  while (vx * vx + vy * vy > 1 || Math.sqrt(vx * vx + vy * vy) > 1 || Math.hypot(vx, vy) > 1) {
    vx *= 1 - 2 ** -40;
    vy *= 1 - 2 ** -40;
  }
  return { vx, vy };
}

/**
 * The aim of a drag from `from` to `to` (screen pixels).
 * @param {{ x: number, y: number }} from  where the pointer went down
 * @param {{ x: number, y: number }} to    where it is now
 * @param {{ deadZonePx?: number, maxDragPx: number }} options
 * @returns {{ dirX: number, dirY: number, power: number } | null}
 *   a unit direction (opposite to the drag) and power in (0, 1]; null inside the dead zone
 */
export function dragAim(from, to, { deadZonePx = DEAD_ZONE_PX, maxDragPx }) {
  const dx = to.x - from.x;
  const dy = to.y - from.y;
  if (!Number.isFinite(dx) || !Number.isFinite(dy)) return null;
  const length = Math.sqrt(dx * dx + dy * dy);
  if (length <= deadZonePx) return null;
  const span = Math.max(1, maxDragPx - deadZonePx);
  const power = Math.min(1, (length - deadZonePx) / span);
  return { dirX: -dx / length, dirY: -dy / length, power };
}

/**
 * A shot vector from a unit direction and a power, with |v| <= 1 guaranteed.
 * @param {number} dirX
 * @param {number} dirY
 * @param {number} power  0..1 (clamped)
 */
export function shotVector(dirX, dirY, power) {
  const p = Math.min(1, Math.max(0, Number.isFinite(power) ? power : 0));
  return clampUnit(dirX * p, dirY * p);
}

/**
 * The direction (radians, screen convention: 0 = +x, positive = clockwise as y points
 * down) after `steps` arrow presses of `stepRad` each. Kept in [-π, π).
 * @param {number} angleRad
 * @param {number} steps     positive = clockwise (ArrowRight), negative = anticlockwise
 * @param {number} stepRad
 */
export function rotateAim(angleRad, steps, stepRad) {
  const turned = angleRad + steps * stepRad;
  return turned - 2 * Math.PI * Math.floor((turned + Math.PI) / (2 * Math.PI));
}

/**
 * What an arrow key does to the keyboard aim: the signed number of steps and the step.
 * ←/→ turn by COARSE_STEP_RAD, ↑/↓ by FINE_STEP_RAD (↑ anticlockwise, like ←);
 * Shift makes ←/→ fine too.
 * @param {string} key  KeyboardEvent.key
 * @param {boolean} shift
 * @returns {{ steps: number, stepRad: number } | null}  null for other keys
 */
export function arrowTurn(key, shift) {
  switch (key) {
    case 'ArrowLeft':
      return { steps: -1, stepRad: shift ? FINE_STEP_RAD : COARSE_STEP_RAD };
    case 'ArrowRight':
      return { steps: 1, stepRad: shift ? FINE_STEP_RAD : COARSE_STEP_RAD };
    case 'ArrowUp':
      return { steps: -1, stepRad: FINE_STEP_RAD };
    case 'ArrowDown':
      return { steps: 1, stepRad: FINE_STEP_RAD };
    default:
      return null;
  }
}

/**
 * The charging meter while space is held: a triangle wave that climbs from 0 to 1 in
 * `riseMs`, falls back to 0 in the next `riseMs`, and repeats, so a player who misses
 * the power they wanted can wait for it to come round again.
 * @param {number} heldMs  how long space has been held
 * @param {number} [riseMs]
 */
export function chargePower(heldMs, riseMs = CHARGE_RISE_MS) {
  if (!(heldMs > 0)) return 0;
  const phase = (heldMs / riseMs) % 2;
  return phase <= 1 ? phase : 2 - phase;
}

/**
 * The angle of a direction vector, for starting keyboard aim where the last aim
 * pointed (or at the cup).
 * @param {number} x
 * @param {number} y
 */
export function angleOf(x, y) {
  return Math.atan2(y, x);
}

/**
 * The unit direction of an angle.
 * @param {number} angleRad
 */
export function directionOf(angleRad) {
  return { dirX: Math.cos(angleRad), dirY: Math.sin(angleRad) };
}
