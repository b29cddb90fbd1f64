/**
 * The work of checking one level, as plain functions of the injected engines (shared/level
 * and shared/physics, or stand-ins in tests). The level workers run them for uploads
 * (server/levels/level-worker.js), so a level that takes seconds to check never holds up the
 * event loop; the built-in courses and the tests run them in place.
 */
import { holePhysics } from '../../shared/game/world.js';

/**
 * @typedef {object} PreparedLevel
 * @property {true} ok
 * @property {any} level    loadLevel output
 * @property {import('../../shared/game/world.js').HolePhysics} physics
 * @property {unknown} world  createWorld(physics.world): plain data, so it crosses threads
 *
 * @typedef {object} RejectedLevel
 * @property {false} ok
 * @property {'level' | 'world'} stage   the loader refused it, or the physics did
 * @property {any} level
 * @property {Array<{ code: string, message: string, element: string | null }>} errors
 * @property {any[]} warnings
 *
 * @typedef {{ stage: 'level', bytes: number } | { stage: 'world', segments: number }} Progress
 *   what a job was doing when it ran out of time
 */

/**
 * Loads a level file and builds its physics world.
 * @param {import('./catalog.js').Engines} engines
 * @param {Uint8Array} bytes
 * @param {string} fileName  for the loader's messages (a missing title falls back to it)
 * @param {(progress: Progress) => void} [progress]
 * @returns {PreparedLevel | RejectedLevel}
 */
export function prepareLevel(engines, bytes, fileName, progress = () => {}) {
  progress({ stage: 'level', bytes: bytes.byteLength });
  const level = engines.loadLevel(bytes, { parseXml: engines.parseXml, fileName });
  if (!level.ok) {
    return { ok: false, stage: 'level', level, errors: level.errors, warnings: level.warnings };
  }
  const physics = holePhysics(level);
  progress({ stage: 'world', segments: physics.world.segments.length });
  try {
    return { ok: true, level, physics, world: engines.createWorld(physics.world) };
  } catch (err) {
    const e = /** @type {any} */ (err);
    return {
      ok: false,
      stage: 'world',
      level,
      errors: [
        { code: e?.code ?? 'PHYSICS_INVALID', message: `physics: ${e?.message}`, element: null },
      ],
      warnings: level.warnings,
    };
  }
}

/**
 * The artwork rebuilt through the loader's allowlist sanitizer (never the uploaded bytes).
 * @param {import('./catalog.js').Engines} engines
 * @param {Uint8Array} bytes
 * @returns {string}
 */
export function sanitizeLevel(engines, bytes) {
  const text = new TextDecoder('utf-8').decode(bytes);
  return engines.sanitizeSvg(text, { parseXml: engines.parseXml });
}
