/**
 * Game rules shared by the server (the authority) and the client (to predict and show):
 * defaults in ball radii, the level-to-physics adapter, shot checks, scoring, options,
 * names, the modes and the Match state machine (./match/).
 */
export { GAME_DEFAULTS, PLAYER_COLORS } from './defaults.js';
export { holePhysics } from './world.js';
export { checkShotVector, shotVelocity } from './shot.js';
export {
  scoreShot,
  timeoutScore,
  missedScore,
  absentScore,
  isHoleOver,
  isCourseOver,
  buildScoreboard,
} from './scoring.js';
export { DEFAULT_OPTIONS, OPTION_KEYS, optionsRefusal, holeCountRefusal } from './options.js';
export { checkPlayerName, uniqueName } from './player-name.js';
export { shotRefusal, isTimeUp } from './shootability.js';
export { modePolicy, MODE_NAMES, MODE_POLICIES } from './modes/index.js';
export { ANNOUNCE, announcementText, scoreName, BIG_SCORES } from './announcements.js';
export { GameError } from './game-error.js';
