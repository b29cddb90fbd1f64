/**
 * The hole clock (docs/protocol.md, "The hole clock"): the one home of its rules. A hole's
 * time runs from its `startedAt` (server ms) in ticks of its `dtS`; the movers' pose is a
 * function of it (shared/physics/movers.js), so every shot starts at a tick, and every
 * screen draws the blades and the balls from the same clock.
 *
 * Which tick a shot starts at: the player's own, when they send it (the client reads the
 * hole clock when the mouse button goes up, so what they aimed at is what they hit), if it
 * is within SHOT_TICK_WINDOW of the server's hole clock when the shot arrives; the nearest
 * end of the window otherwise (a shot is never refused for its tick, and the `shot` message
 * says which tick was played). Without a tick, the server's own. A tick in the past costs
 * nothing physical: a resting ball is outside every mover's swept area at any time (a shot
 * ends only there), and balls do not meet each other.
 */

/**
 * How far a shot's own tick may be from the server's hole clock when the shot arrives, ms:
 * `pastMs` covers the trip of the message (a slow phone link), `aheadMs` the error of the
 * client's estimate of the server's clock.
 */
export const SHOT_TICK_WINDOW = Object.freeze({ pastMs: 1000, aheadMs: 250 });

/**
 * @typedef {{ startedAt: number, dtS: number }} HoleTime  the Hole object's fields used here
 */

/**
 * The hole's tick at server time `atMs`: the last tick begun by then (tickTimeMs of it at or
 * before atMs; 0 before the hole started). The division's rounding (1000 ms / (1/120 s) is
 * 119.99999999999999) is corrected with tickTimeMs itself, so the two always agree.
 * @param {HoleTime} hole
 * @param {number} atMs
 */
export function holeTick(hole, atMs) {
  let tick = Math.max(0, Math.floor((atMs - hole.startedAt) / (hole.dtS * 1000)));
  while (tickTimeMs(hole, tick + 1) <= atMs) tick++;
  while (tick > 0 && tickTimeMs(hole, tick) > atMs) tick--;
  return tick;
}

/**
 * The server time (ms, not rounded) at which tick `tick` of the hole begins.
 * @param {HoleTime} hole
 * @param {number} tick
 */
export function tickTimeMs(hole, tick) {
  return hole.startedAt + tick * hole.dtS * 1000;
}

/**
 * The tick a shot arriving at server time `atMs` starts at (above).
 * @param {HoleTime} hole
 * @param {number} atMs
 * @param {number} [requested]  the player's own tick (an integer >= 0), if they sent one
 */
export function shotTick(hole, atMs, requested) {
  if (requested === undefined) return holeTick(hole, atMs);
  const earliest = holeTick(hole, atMs - SHOT_TICK_WINDOW.pastMs);
  const latest = holeTick(hole, atMs + SHOT_TICK_WINDOW.aheadMs);
  return Math.min(latest, Math.max(earliest, requested));
}

/**
 * When a shot's ball comes to rest on the server's clock, whole ms: its start tick's time
 * plus the simulated time, rounded up, never before the shot arrived.
 * @param {HoleTime} hole
 * @param {number} tick
 * @param {number} durationS  the simulation's `t`
 * @param {number} arrivedAt  the shot event's `at`
 */
export function shotRestAt(hole, tick, durationS, arrivedAt) {
  return Math.max(arrivedAt, Math.ceil(tickTimeMs(hole, tick) + durationS * 1000));
}
