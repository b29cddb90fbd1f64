/**
 * Binds the aiming rules of aim.js to the course: pointer drags (mouse, touch, pen, one
 * pointer at a time, captured so a drag that leaves the window still ends in a shot) and
 * the keyboard (arrows turn, space held charges, released shoots; Escape cancels).
 */
import {
  DEAD_ZONE_PX,
  arrowTurn,
  chargePower,
  directionOf,
  dragAim,
  maxDragForViewport,
  rotateAim,
  shotVector,
} from './aim.js';

/** A released space with less power than this is a cancel, not a shot. */
const MIN_KEY_POWER = 0.02;

/**
 * @typedef {{ x: number, y: number, dirX: number, dirY: number, power: number }} AimState
 *   the ball's position and the shot's unit direction, in scene units; power 0..1
 */

/**
 * @param {{ svg: SVGSVGElement | SVGElement, sceneDirection(dx: number, dy: number): { x: number, y: number } }} view
 * @param {object} hooks
 * @param {() => boolean} hooks.canShoot          whether the local player may shoot now
 * @param {() => { x: number, y: number } | null} hooks.ballPosition  own ball, scene units
 * @param {() => number} hooks.defaultAngle       scene angle to aim at first (e.g. at the cup)
 * @param {(aim: AimState | null) => void} hooks.onAim
 * @param {(shot: { vx: number, vy: number }) => void} hooks.onShoot
 * @param {(reason: string) => void} [hooks.onRefused]  a try to aim while not allowed
 */
export function attachAimController(view, hooks) {
  const svg = view.svg;
  /** @type {{ pointerId: number, from: { x: number, y: number }, maxDragPx: number, aim: AimState | null } | null} */
  let drag = null;
  /** Keyboard aim: scene angle, and when space went down (null = not charging). */
  let keyAngle = /** @type {number | null} */ (null);
  let chargeStartMs = /** @type {number | null} */ (null);
  let chargeFrame = 0;
  let lastKeyAim = /** @type {AimState | null} */ (null);
  /** What the player last aimed with: the HUD's hint speaks of it. */
  let input = /** @type {'pointer' | 'keyboard'} */ ('pointer');

  function ballOrNull() {
    return hooks.canShoot() ? hooks.ballPosition() : null;
  }

  /** @param {PointerEvent} event */
  function onPointerDown(event) {
    if (drag || (event.pointerType === 'mouse' && event.button !== 0)) return;
    const ball = ballOrNull();
    if (!ball) {
      hooks.onRefused?.('not-now');
      return;
    }
    event.preventDefault();
    input = 'pointer';
    cancelCharge();
    svg.focus({ preventScroll: true });
    try {
      svg.setPointerCapture(event.pointerId);
    } catch {
      // A pointer that is already gone cannot be captured; its drag still works in-window.
    }
    drag = {
      pointerId: event.pointerId,
      from: { x: event.clientX, y: event.clientY },
      maxDragPx: maxDragForViewport(window.innerWidth, window.innerHeight),
      aim: null,
    };
  }

  /** @param {PointerEvent} event */
  function onPointerMove(event) {
    if (!drag || event.pointerId !== drag.pointerId) return;
    event.preventDefault();
    const ball = ballOrNull();
    if (!ball) return cancelDrag();
    const aim = dragAim(
      drag.from,
      { x: event.clientX, y: event.clientY },
      {
        deadZonePx: DEAD_ZONE_PX,
        maxDragPx: drag.maxDragPx,
      },
    );
    if (!aim) {
      drag.aim = null;
      hooks.onAim(null);
      return;
    }
    const dir = view.sceneDirection(aim.dirX, aim.dirY);
    drag.aim = { x: ball.x, y: ball.y, dirX: dir.x, dirY: dir.y, power: aim.power };
    hooks.onAim(drag.aim);
  }

  /** @param {PointerEvent} event */
  function onPointerUp(event) {
    if (!drag || event.pointerId !== drag.pointerId) return;
    event.preventDefault();
    onPointerMove(event);
    const aim = drag.aim;
    endDrag();
    if (aim && hooks.canShoot()) {
      keyAngle = Math.atan2(aim.dirY, aim.dirX);
      hooks.onShoot(shotVector(aim.dirX, aim.dirY, aim.power));
    }
  }

  /** @param {PointerEvent} event */
  function onPointerCancel(event) {
    if (drag && event.pointerId === drag.pointerId) cancelDrag();
  }

  function endDrag() {
    if (!drag) return;
    const { pointerId } = drag;
    drag = null;
    hooks.onAim(null);
    if (svg.hasPointerCapture?.(pointerId)) svg.releasePointerCapture(pointerId);
  }

  function cancelDrag() {
    endDrag();
  }

  function keyAim(power) {
    const ball = ballOrNull();
    if (!ball) return null;
    if (keyAngle === null) keyAngle = hooks.defaultAngle();
    const { dirX, dirY } = directionOf(keyAngle);
    return { x: ball.x, y: ball.y, dirX, dirY, power };
  }

  function chargeTick() {
    if (chargeStartMs === null) return;
    const aim = keyAim(chargePower(performance.now() - chargeStartMs));
    if (!aim) return cancelCharge();
    lastKeyAim = aim;
    hooks.onAim(aim);
    chargeFrame = requestAnimationFrame(chargeTick);
  }

  function cancelCharge() {
    if (chargeStartMs === null) return;
    chargeStartMs = null;
    cancelAnimationFrame(chargeFrame);
    lastKeyAim = null;
    hooks.onAim(null);
  }

  /** Whether a key event belongs to a form control rather than to the game. */
  function isForControl(event) {
    const target = /** @type {HTMLElement} */ (event.target);
    return !!target?.closest?.('input, select, textarea, button, a, [contenteditable="true"]');
  }

  /** @param {KeyboardEvent} event */
  function onKeyDown(event) {
    if (isForControl(event) || event.altKey || event.ctrlKey || event.metaKey) return;
    if (event.key === 'Escape') {
      if (drag || chargeStartMs !== null) event.preventDefault();
      cancelDrag();
      cancelCharge();
      return;
    }
    const turn = arrowTurn(event.key, event.shiftKey);
    if (turn) {
      event.preventDefault();
      if (!ballOrNull()) return hooks.onRefused?.('not-now');
      input = 'keyboard';
      if (keyAngle === null) keyAngle = hooks.defaultAngle();
      else keyAngle = rotateAim(keyAngle, turn.steps, turn.stepRad);
      const power = chargeStartMs === null ? 0 : chargePower(performance.now() - chargeStartMs);
      lastKeyAim = keyAim(power);
      hooks.onAim(lastKeyAim);
      return;
    }
    if (event.key === ' ' || event.code === 'Space') {
      event.preventDefault();
      if (event.repeat || chargeStartMs !== null || drag) return;
      if (!ballOrNull()) return hooks.onRefused?.('not-now');
      input = 'keyboard';
      chargeStartMs = performance.now();
      chargeTick();
    }
  }

  /** @param {KeyboardEvent} event */
  function onKeyUp(event) {
    if (event.key !== ' ' && event.code !== 'Space') return;
    if (chargeStartMs === null) return;
    event.preventDefault();
    const aim = keyAim(chargePower(performance.now() - chargeStartMs));
    chargeStartMs = null;
    cancelAnimationFrame(chargeFrame);
    lastKeyAim = null;
    hooks.onAim(null);
    if (aim && aim.power >= MIN_KEY_POWER) hooks.onShoot(shotVector(aim.dirX, aim.dirY, aim.power));
  }

  /** @param {Event} event */
  function onContextMenu(event) {
    event.preventDefault();
    cancelDrag();
  }

  function onBlur() {
    cancelCharge();
  }

  svg.addEventListener('pointerdown', onPointerDown);
  svg.addEventListener('pointermove', onPointerMove);
  svg.addEventListener('pointerup', onPointerUp);
  svg.addEventListener('pointercancel', onPointerCancel);
  svg.addEventListener('lostpointercapture', onPointerCancel);
  svg.addEventListener('contextmenu', onContextMenu);
  window.addEventListener('keydown', onKeyDown);
  window.addEventListener('keyup', onKeyUp);
  window.addEventListener('blur', onBlur);

  return {
    /** Forgets the keyboard direction (a new hole aims at the cup again). */
    resetAim() {
      keyAngle = null;
      cancelCharge();
      cancelDrag();
    },
    /** Whether a drag or a charge is in progress. */
    get busy() {
      return drag !== null || chargeStartMs !== null;
    },
    /** Whether space is held, charging a keyboard shot. */
    get charging() {
      return chargeStartMs !== null;
    },
    /** What the player last aimed with ('pointer' until a key aims). */
    get input() {
      return input;
    },
    /** The keyboard aim being shown, if any. */
    get keyboardAim() {
      return lastKeyAim;
    },
    /** Stops aiming now (the ball started moving, the hole ended, ...). */
    cancel() {
      cancelDrag();
      cancelCharge();
    },
    dispose() {
      cancelDrag();
      cancelCharge();
      svg.removeEventListener('pointerdown', onPointerDown);
      svg.removeEventListener('pointermove', onPointerMove);
      svg.removeEventListener('pointerup', onPointerUp);
      svg.removeEventListener('pointercancel', onPointerCancel);
      svg.removeEventListener('lostpointercapture', onPointerCancel);
      svg.removeEventListener('contextmenu', onContextMenu);
      window.removeEventListener('keydown', onKeyDown);
      window.removeEventListener('keyup', onKeyUp);
      window.removeEventListener('blur', onBlur);
    },
  };
}
