/**
 * The hole clock on this screen (pure): the server's (shared/game/hole-clock.js, the movers'
 * clock) read on the local time line of performance.now(), which the animation frames and the
 * balls' playback use, through the measured offset between the two clocks. Every ball's shot
 * starts when its tick began, and the movers are drawn at the same hole time, so a ball meets
 * a blade on screen where the physics has it meet.
 */
import { holeTick, tickTimeMs } from '@shared/game/hole-clock.js';

/**
 * @param {{ startedAt: number, dtS: number }} hole  the protocol's Hole object
 * @param {number} serverMinusLocalMs  the server's clock minus performance.now(): the
 *   measured offset to Date.now() (room-state.js clockOffsetMs) plus Date.now() -
 *   performance.now()
 */
export function localHoleClock(hole, serverMinusLocalMs) {
  return {
    /** The hole time (s) at local time `localMs`. @param {number} localMs */
    holeS: (localMs) => (localMs + serverMinusLocalMs - hole.startedAt) / 1000,
    /** The hole tick at local time `localMs`: the one a shot sent now is hit at. @param {number} localMs */
    tickAt: (localMs) => holeTick(hole, localMs + serverMinusLocalMs),
    /** When tick `tick` began, on the local time line. @param {number} tick */
    tickStartMs: (tick) => tickTimeMs(hole, tick) - serverMinusLocalMs,
  };
}
