/**
 * A replay and the level it was played on, fetched and checked before anything is simulated:
 * the replay is a replay (replayProblem), of the physics this code runs (PHYSICS_VERSION, or
 * an earlier version that rolled the level's world the same: physicsRollsSame),
 * and the level the server has under its id is still the one it was played on: the same
 * content hash (levelHash, over the world and the hole's parameters) and the same hole
 * parameters, as tools/verify-replay.js checks. Every failure is an error with a stable code
 * and a sentence for a person, never a throw.
 */
import {
  replayProblem,
  physicsKnown,
  physicsRollsSame,
  PHYSICS_VERSION,
} from '@shared/game/replay/replay.js';
import { levelHash } from '@shared/game/replay/level-hash.js';
import { API_ERROR, REPLAY_ID_PATTERN } from '@shared/protocol.js';

/** The page's own error codes, beside the API's REPLAY_NOT_FOUND and LEVEL_NOT_FOUND. */
export const REPLAY_ERROR = Object.freeze({
  REPLAY_NOT_FOUND: API_ERROR.REPLAY_NOT_FOUND,
  LEVEL_NOT_FOUND: API_ERROR.LEVEL_NOT_FOUND,
  /** The stored replay is not a valid replay (the field named). */
  REPLAY_INVALID: 'REPLAY_INVALID',
  /** Played with another version of the physics: these shots would not replay the same. */
  OTHER_PHYSICS: 'OTHER_PHYSICS',
  /** The level under the replay's level id is not the one it was played on. */
  LEVEL_CHANGED: 'LEVEL_CHANGED',
  /** The server could not be reached, or answered something else than asked. */
  NETWORK: 'NETWORK',
});

/**
 * @typedef {{ code: string, message: string }} ReplayError
 * @typedef {{ world: object, tee: { x: number, y: number }, dtS: number, maxTimeS: number,
 *   maxShotSpeed: number }} LevelPhysics  the `physics` of GET /api/levels/:id
 */

/**
 * The replay's id in a page path (`/replay/r-…`), or null.
 * @param {string} pathname
 */
export function replayIdFromPath(pathname) {
  const match = /^\/replay\/([^/]+)\/?$/.exec(pathname);
  return match && REPLAY_ID_PATTERN.test(match[1]) ? match[1] : null;
}

/**
 * Whether a level is the one a replay was played on (pure).
 * @param {import('@shared/game/replay/replay.js').HoleReplay} replay
 * @param {LevelPhysics} physics
 * @param {string} hash  levelHash(physics)
 * @returns {ReplayError | null}
 */
export function levelMismatch(replay, physics, hash) {
  if (replay.levelHash !== undefined && replay.levelHash !== hash) {
    return {
      code: REPLAY_ERROR.LEVEL_CHANGED,
      message: `The hole "${replay.levelName}" has changed since this replay was played: its walls, zones or settings are not the same any more (content hash ${hash.slice(0, 12)}…, the replay's ${String(replay.levelHash).slice(0, 12)}…), so its shots cannot be shown as they were played.`,
    };
  }
  for (const key of /** @type {const} */ (['dtS', 'maxTimeS', 'maxShotSpeed'])) {
    if (physics[key] !== replay.hole[key]) {
      return {
        code: REPLAY_ERROR.LEVEL_CHANGED,
        message: `The hole "${replay.levelName}" is played with other settings now (${key} is ${physics[key]}, ${replay.hole[key]} in the replay), so its shots cannot be shown as they were played.`,
      };
    }
  }
  return null;
}

/**
 * Fetches a replay and its level, and checks them.
 * @param {string} id  a replay id (REPLAY_ID_PATTERN)
 * @param {{ fetch?: typeof fetch }} [deps]
 * @returns {Promise<{ ok: true, replay: import('@shared/game/replay/replay.js').HoleReplay,
 *   level: any } | { ok: false, error: ReplayError, replay?: any }>}
 */
export async function loadReplay(id, { fetch = globalThis.fetch } = {}) {
  const got = await getJson(fetch, `/api/replays/${encodeURIComponent(id)}`);
  if (!got.ok) {
    if (got.status === 404) {
      return {
        ok: false,
        error: {
          code: REPLAY_ERROR.REPLAY_NOT_FOUND,
          message: `There is no replay ${id} on this server: it may have been removed to make room for newer ones.`,
        },
      };
    }
    return { ok: false, error: got.error };
  }
  const replay = got.body;
  const problem = replayProblem(replay);
  if (problem) {
    return {
      ok: false,
      error: { code: REPLAY_ERROR.REPLAY_INVALID, message: `This replay is damaged: ${problem}.` },
    };
  }
  /** @type {{ ok: false, replay: any, error: ReplayError }} */
  const otherPhysics = {
    ok: false,
    replay,
    error: {
      code: REPLAY_ERROR.OTHER_PHYSICS,
      message: `This replay was played with another version of the game's physics (${replay.physics}; this page runs ${PHYSICS_VERSION}), so its shots would not roll the same.`,
    },
  };
  if (!physicsKnown(replay.physics)) return otherPhysics;
  const levelGot = await getJson(fetch, `/api/levels/${encodeURIComponent(replay.levelId)}`);
  if (!levelGot.ok) {
    if (levelGot.status === 404) {
      return {
        ok: false,
        replay,
        error: {
          code: REPLAY_ERROR.LEVEL_NOT_FOUND,
          message: `The hole this replay was played on ("${replay.levelName}", ${replay.levelId}) is not on this server any more.`,
        },
      };
    }
    return { ok: false, replay, error: levelGot.error };
  }
  const level = levelGot.body;
  if (!level?.physics?.world) {
    return {
      ok: false,
      replay,
      error: {
        code: REPLAY_ERROR.NETWORK,
        message: 'The server sent the hole without its physics.',
      },
    };
  }
  const mismatch = levelMismatch(replay, level.physics, await levelHash(level.physics));
  if (mismatch) return { ok: false, replay, error: mismatch };
  // An earlier version's replay: only where that version rolled as this one does.
  if (!physicsRollsSame(replay.physics, level.physics.world)) return otherPhysics;
  return { ok: true, replay, level };
}

/**
 * @param {typeof fetch} fetch
 * @param {string} url
 * @returns {Promise<{ ok: true, body: any } | { ok: false, status: number, error: ReplayError }>}
 */
async function getJson(fetch, url) {
  let res;
  try {
    res = await fetch(url, { headers: { Accept: 'application/json' } });
  } catch (err) {
    return {
      ok: false,
      status: 0,
      error: {
        code: REPLAY_ERROR.NETWORK,
        message: `Cannot reach the server (${err instanceof Error ? err.message : err}).`,
      },
    };
  }
  /** @type {any} */
  let body = null;
  try {
    body = await res.json();
  } catch {
    // Not JSON (a proxy's page): described by the status below.
  }
  if (res.ok && body !== null) return { ok: true, body };
  const apiError = body?.error;
  return {
    ok: false,
    status: res.status,
    error: {
      code: typeof apiError?.code === 'string' ? apiError.code : REPLAY_ERROR.NETWORK,
      message:
        typeof apiError?.message === 'string'
          ? `The server answered ${res.status}: ${apiError.message}.`
          : `The server answered ${res.status} ${res.statusText}.`,
    },
  };
}
