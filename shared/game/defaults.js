/**
 * Game defaults: the physics parameters of a hole before the level's own settings
 * override them. Lengths are in ball radii (r) so that the scale a hole was drawn at never
 * changes how it plays: a hole drawn twice as large, ball included, plays the same.
 *
 * The numbers come from a real putt scaled to the screen: a minigolf ball has r = 21 mm.
 *   maxShotSpeed 150 r/s      ≈ 3.2 m/s, a hard putt; stopping distance on open green
 *                             v²/(2a) = 150² / 80 ≈ 281 r, about two lengths of a hole
 *                             of 150 r, in v/a = 3.75 s
 *   rollDecel     40 r/s²     ≈ 0.84 m/s², rolling resistance of felt (μr ≈ 0.09)
 *   captureSpeed  60 r/s      a ball faster than 40 % of full power rolls over the cup
 *   sand ×4                   sand stops a ball four times sooner
 *   restitution 0.75          a rubber-lined wooden border
 * dtS = 1/120 s: the swept solver is exact inside a step, so dt only sets the resolution of
 * the recorded trajectory the clients animate (twice a 60 Hz display's frame rate).
 */

export const GAME_DEFAULTS = Object.freeze({
  maxShotSpeedRadiiPerS: 150,
  rollDecelRadiiPerS2: 40,
  captureSpeedRadiiPerS: 60,
  sandDecelMultiplier: 4,
  restitution: 0.75,
  dtS: 1 / 120,
  /** A shot still rolling after this long ends where it is (outcome 'timeout'). */
  maxShotTimeS: 60,
  /** The fastest a bumper may send the ball: twice a full-power shot. */
  maxBumperSpeedRadiiPerS: 300,
  solver: /** @type {'swept'} */ ('swept'),
});

/** One colour per seat, distinct on green felt and for common colour blindness. */
export const PLAYER_COLORS = Object.freeze([
  '#e6194b',
  '#4363d8',
  '#ffe119',
  '#f58231',
  '#911eb4',
  '#42d4f4',
  '#f032e6',
  '#ffffff',
]);
