/**
 * Replays as the server keeps them: a hole's replay from its room (shared/game/replay) is
 * given the level's content hash and its id, a content address (`r-` and 16 hex digits of the
 * SHA-256 of the replay), and stored (server/store/replay-store.js). The room sends the hole's
 * end, which names the replay, once it is stored; a failure is logged, never the room's.
 */
import { createHash } from 'node:crypto';
import { canonicalJson } from '../../shared/game/match/hash.js';
import { levelHashText } from '../../shared/game/replay/level-hash.js';

/**
 * @param {object} deps
 * @param {import('../store/replay-store.js').ReplayStore} deps.store
 * @param {{ warn: Function }} [deps.log]
 */
export function createReplays({ store, log }) {
  const sha256 = (/** @type {string} */ text) => createHash('sha256').update(text).digest('hex');
  /** @type {WeakMap<object, string>} a hole's level hash, made once (its world does not change) */
  const levelHashes = new WeakMap();
  /** @param {import('../game/course-info.js').HoleDef} def */
  const levelHashOf = (def) => {
    let hash = levelHashes.get(def);
    if (hash === undefined) {
      const world = def.physics.world ?? JSON.parse(/** @type {string} */ (def.worldText));
      hash = sha256(levelHashText({ ...def.physics, world }));
      levelHashes.set(def, hash);
    }
    return hash;
  };
  return {
    store,
    /**
     * @param {import('../../shared/game/replay/replay.js').HoleReplay} replay
     * @param {import('../game/course-info.js').HoleDef | undefined} def  the hole it was played on
     * @returns {Promise<string | null> | null}  its id once stored (null when it could not
     *   be: logged), or null at once without the hole
     */
    record(replay, def) {
      if (!def) return null;
      const levelHash = levelHashOf(def);
      const content = { ...replay, levelHash };
      const id = `r-${sha256(canonicalJson(content)).slice(0, 16)}`;
      return store.put({ id, ...content }).then(
        () => id,
        (err) => {
          log?.warn({ event: 'replay_store_failed', replay: id, err }, 'replay not stored');
          return null;
        },
      );
    },
    /** @param {string} id */
    get: (id) => store.get(id),
  };
}
