/**
 * The work of checking one level, as plain functions of the injected engines (shared/level
 * and shared/physics, or stand-ins in tests). The level workers run them for uploads
 * (server/levels/level-worker.js), so a level that takes seconds to check never holds up the
 * event loop; the built-in courses and the tests run them in place.
 *
 * What a check hands the catalog (`checkLevel`) is made to cross threads cheaply: the large
 * parts (the geometry of GET /api/levels/:id, the world definition every holeStart and
 * snapshot carries) as JSON text, which moves as one string, and the compiled world as typed
 * arrays, which move without a copy. Received as objects, a 19,000-segment level's nested
 * arrays cost the event loop tens of milliseconds to rebuild, and more to stringify again.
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
function prepareLevel(engines, bytes, fileName, progress = () => {}) {
  progress({ stage: 'level', bytes: bytes.byteLength });
  const level = engines.loadLevel(bytes, { parseXml: engines.parseXml, fileName });
  if (!level.ok) {
    return { ok: false, stage: 'level', errors: level.errors, warnings: level.warnings };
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
      errors: [
        { code: e?.code ?? 'PHYSICS_INVALID', message: `physics: ${e?.message}`, element: null },
      ],
      warnings: level.warnings,
    };
  }
}

/**
 * @typedef {object} CheckedLevel  a level ready to store, serve and play
 * @property {true} ok
 * @property {string} name        the loader's (the title, or the file name)
 * @property {number | null} par
 * @property {any[]} warnings
 * @property {string} levelText   JSON members of the loader's output but name and par,
 *   without the braces: the body of GET /api/levels/:id
 * @property {{ tee: { x: number, y: number }, dtS: number, maxTimeS: number,
 *   maxShotSpeed: number }} physics  holePhysics's small fields
 * @property {string} worldText   JSON of holePhysics's world definition
 * @property {unknown} world      the compiled world
 */

/**
 * Loads, compiles and encodes a level (prepareLevel, then the parts as text).
 * @param {import('./catalog.js').Engines} engines
 * @param {Uint8Array} bytes
 * @param {string} fileName
 * @param {(progress: Progress) => void} [progress]
 * @returns {CheckedLevel | RejectedLevel}
 */
export function checkLevel(engines, bytes, fileName, progress) {
  const prepared = prepareLevel(engines, bytes, fileName, progress);
  if (!prepared.ok) return prepared;
  const { level, physics, world } = prepared;
  const { name, par, ...rest } = level;
  const { world: definition, ...small } = physics;
  return {
    ok: true,
    name,
    par: par ?? null,
    warnings: level.warnings,
    levelText: JSON.stringify(rest).slice(1, -1),
    physics: small,
    worldText: JSON.stringify(definition),
    world,
  };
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
