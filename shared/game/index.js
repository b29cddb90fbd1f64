/**
 * Game rules shared by the server (the authority) and the client (to predict and show):
 * defaults in ball radii, the level-to-physics adapter, shot checks and scoring.
 */
export { GAME_DEFAULTS, PLAYER_COLORS } from './defaults.js';
export { holePhysics } from './world.js';
export { checkShotVector, shotVelocity } from './shot.js';
export {
  scoreShot,
  timeoutScore,
  missedScore,
  isHoleOver,
  isCourseOver,
  nextTurnSeat,
  buildScoreboard,
} from './scoring.js';
