/**
 * The match state: everything the rules decide with, as plain JSON (no Maps, no class
 * instances, no functions), so that it can be logged, hashed, sent to another process and
 * rebuilt from its events. Field names follow the wire's (docs/protocol.md) where the wire
 * shows the same thing, so one rule reads the server's state and a client's snapshot
 * alike (shared/game/shootability.js).
 *
 * Times are server milliseconds since the Unix epoch, as carried by the events.
 */
import { PHASE, SHARE_PATH_PREFIX } from '../../protocol.js';
import { DEFAULT_OPTIONS } from '../options.js';

/**
 * @typedef {object} HoleInfo  what the rules need of one hole (never its world)
 * @property {string} levelId
 * @property {string} name
 * @property {number | null} par
 * @property {{ x: number, y: number }} tee
 * @property {number} dtS
 * @property {number} maxTimeS
 * @property {number} maxShotSpeed  scene units per second of a full-power shot
 */

/**
 * @typedef {object} CourseInfo
 * @property {string | null} id   a built-in course id, or null for a custom list
 * @property {string} name
 * @property {HoleInfo[]} holes
 */

/**
 * @typedef {object} MatchLimits  the server's settings a room is created with
 * @property {number} maxPlayers        seats the server allows per room (1 to 8)
 * @property {number} maxSpectators
 * @property {number} reconnectGraceMs  how long a dropped player's seat is kept
 * @property {number} hostHandoverMs    how long a dropped host keeps the role
 * @property {number} betweenHolesMs    pause between holeEnd and the next holeStart
 * @property {number} resumeGraceMs     how long a dropped player is still waited for: their
 *   turn is kept and the hole does not end without them (a reload)
 */

/**
 * @typedef {object} Shot
 * @property {number} shotId
 * @property {string} playerId
 * @property {number} hole
 * @property {{ x: number, y: number }} start
 * @property {{ x: number, y: number }} vector
 * @property {{ vx: number, vy: number }} velocity
 * @property {number} tick
 * @property {number} startedAt
 * @property {number} strokes
 * @property {ShotResult} result  the server's simulation, carried by the `shot` event
 */

/**
 * @typedef {object} ShotResult
 * @property {number} x
 * @property {number} y
 * @property {number} t        simulated seconds to the end
 * @property {string} outcome  'rest' | 'holed' | 'water' | 'out' | 'timeout'
 * @property {string | null} hash
 */

/**
 * @typedef {object} Player
 * @property {string} id
 * @property {string} name
 * @property {string} color
 * @property {number} seat
 * @property {string} tokenHash        the reconnect token's hash (the token itself is never kept)
 * @property {string | null} identityHash  the hash of the device's identity token, which its
 *   personal bests are kept under (server/records/); null without one
 * @property {boolean} connected
 * @property {number | null} awaySince when the connection dropped
 * @property {number | null} expiresAt when the seat is freed unless resumed
 * @property {{ x: number, y: number }} ball
 * @property {Shot | null} shot
 * @property {number} strokes
 * @property {string | null} holeStatus
 * @property {Array<number | null>} scores
 * @property {Array<string | null>} statuses
 */

/**
 * @typedef {object} Departed  a player who left during a course: kept in its results
 * @property {string} id
 * @property {string} name
 * @property {string} color
 * @property {number} seat
 * @property {string} reason  'left' | 'expired'
 * @property {string | null} identityHash
 * @property {Array<number | null>} scores
 * @property {Array<string | null>} statuses
 */

/**
 * @typedef {object} Hole  the hole being played (or just played, between holes)
 * @property {number} index
 * @property {number} count
 * @property {number} startedAt
 * @property {number | null} deadline  the hole time limit's end, once it runs
 * @property {HoleShot[]} shots  every shot of this hole, in order: its replay (shared/game/replay)
 */

/**
 * @typedef {object} HoleShot  a shot as a replay keeps it: enough to simulate it again
 * @property {string} playerId
 * @property {number} tick     hole ticks (of dtS) from the hole's start to the shot
 * @property {number} vx       the velocity, scene units per second
 * @property {number} vy
 * @property {string} outcome  the server's simulation: 'rest' | 'holed' | 'water' | 'out' | 'timeout'
 * @property {string | null} hash  the state hash the server's simulation ended with
 */

/**
 * @typedef {object} MatchState
 * @property {number} version
 * @property {string} code
 * @property {string} sharePath
 * @property {string} shareUrl
 * @property {number} createdAt
 * @property {MatchLimits} limits
 * @property {string} phase
 * @property {import('../options.js').Options} options
 * @property {CourseInfo | null} course   the course the next `start` plays
 * @property {CourseInfo | null} played   the course being played (kept when another is configured)
 * @property {string | null} hostId
 * @property {number} idSeq
 * @property {number} shotSeq
 * @property {Player[]} players           in seat order
 * @property {Departed[]} departed
 * @property {Array<{ id: string, name: string }>} spectators
 * @property {(Hole & HoleInfo) | null} hole
 * @property {{ playerId: string | null, deadline: number | null, seq: number } | null} turn
 *   the turn-based modes' state (shared/game/modes/turns.js); null in others
 * @property {number | null} nextHoleAt
 * @property {HoleKept[]} [kept]  the course's holes whose replay the shell kept (holeKept)
 * @property {number} [courseStartedAt]  when the course being played started
 */

/**
 * @typedef {object} HoleKept
 * @property {number} index
 * @property {string} replayId
 * @property {Array<{ playerId: string, record: string | null, personalBest: boolean }>} records
 */

/**
 * A course as the match keeps it: frozen, all the way down, since nothing may change it (a
 * room holds the same default course object as every other room on its server).
 * @template T
 * @param {T} value
 * @returns {T}
 */
export function frozenCourse(value) {
  if (value !== null && typeof value === 'object' && !Object.isFrozen(value)) {
    for (const v of Object.values(value)) frozenCourse(v);
    Object.freeze(value);
  }
  return value;
}

/** Bumped when the state's shape changes, so an old log is never misread. */
export const STATE_VERSION = 1;

/**
 * @param {{ at: number, code: string, shareUrl?: string, limits: MatchLimits,
 *   course: CourseInfo | null }} event  the `create` event
 * @returns {MatchState}
 */
export function initialState(event) {
  const sharePath = `${SHARE_PATH_PREFIX}${event.code}`;
  return {
    version: STATE_VERSION,
    code: event.code,
    sharePath,
    shareUrl: event.shareUrl ?? sharePath,
    createdAt: event.at,
    limits: { ...event.limits },
    phase: PHASE.LOBBY,
    options: { ...DEFAULT_OPTIONS, maxPlayers: event.limits.maxPlayers },
    course: frozenCourse(event.course),
    played: null,
    hostId: null,
    idSeq: 0,
    shotSeq: 0,
    players: [],
    departed: [],
    spectators: [],
    hole: null,
    turn: null,
    nextHoleAt: null,
    kept: [],
    courseStartedAt: 0,
  };
}

/**
 * @param {MatchState} state
 * @param {string} id
 */
export function playerById(state, id) {
  return state.players.find((p) => p.id === id) ?? null;
}

/**
 * Whether the rules still wait for this player: connected, or dropped so recently that a
 * reload is the likely reason (limits.resumeGraceMs).
 * @param {MatchState} state
 * @param {Player} player
 * @param {number} at
 */
export function isWaitedFor(state, player, at) {
  if (player.connected) return true;
  return player.awaySince !== null && at - player.awaySince < state.limits.resumeGraceMs;
}

/**
 * The holes finished so far: all before the current, plus the current once it ended.
 * @param {MatchState} state
 */
export function finishedHoles(state) {
  if (!state.hole) return 0;
  return state.phase === PHASE.PLAYING ? state.hole.index : state.hole.index + 1;
}

/**
 * @param {Player | Departed} p
 * @param {number} index
 * @param {{ strokes: number, status: string | null }} score
 */
export function recordScore(p, index, score) {
  p.scores[index] = score.strokes;
  p.statuses[index] = score.status;
}

/**
 * @param {Player} p
 * @param {CourseInfo | null} course
 */
export function resetScores(p, course) {
  const count = course ? course.holes.length : 0;
  p.scores = new Array(count).fill(null);
  p.statuses = new Array(count).fill(null);
}
