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
import { ANIMATED_LAYERS } from '../../shared/level/parse.js';

/**
 * @typedef {object} PreparedLevel
 * @property {true} ok
 * @property {any} level    loadLevel output
 * @property {import('../../shared/game/world.js').HolePhysics} physics
 * @property {unknown} world  createWorld(physics.world): plain data, so it crosses threads
 * @property {any} [analysis]  the hole analysis, when asked for
 * @property {any[]} [problems]  its warnings
 *
 * @typedef {object} RejectedLevel
 * @property {false} ok
 * @property {'level' | 'world'} stage   the loader refused it, or the physics did
 * @property {Array<{ code: string, message: string, element: string | null }>} errors
 * @property {any[]} warnings
 * @property {any} [analysis]  a proved "no" (CUP_UNREACHABLE), when the analysis was asked for
 *
 * @typedef {{ stage: 'level', bytes: number } | { stage: 'world' | 'analysis', segments: number }} Progress
 *   what a job was doing when it ran out of time
 */

/**
 * Loads a level file and builds its physics world; with `analyse`, also plays it (the hole
 * analysis, shared/analysis), whose warnings join the loader's. A hole the route check proved
 * unreachable is refused with its analysis ("no"); other refused holes have none.
 * @param {import('./catalog.js').Engines} engines
 * @param {Uint8Array} bytes
 * @param {string} fileName  for the loader's messages (a missing title falls back to it)
 * @param {(progress: Progress) => void} [progress]
 * @param {{ analyse?: boolean, analysisTimeLimitMs?: number }} [options]  the analysis's
 *   guard against running out of the job's time (shared/analysis/shooter.js `deadline`)
 * @returns {PreparedLevel | RejectedLevel}
 */
function prepareLevel(engines, bytes, fileName, progress = () => {}, options = {}) {
  progress({ stage: 'level', bytes: bytes.byteLength });
  const level = engines.loadLevel(bytes, { parseXml: engines.parseXml, fileName });
  const analyse = options.analyse === true && engines.analyzeHole !== undefined;
  const analysisOptions = { timeLimitMs: options.analysisTimeLimitMs };
  if (!level.ok) {
    const analysed = analyse ? engines.analyzeHole?.(level, analysisOptions) : null;
    return {
      ok: false,
      stage: 'level',
      errors: level.errors,
      warnings: level.warnings,
      ...(analysed ? { analysis: analysed.analysis } : {}),
    };
  }
  const physics = holePhysics(level);
  progress({ stage: 'world', segments: physics.world.segments.length });
  let world;
  try {
    world = engines.createWorld(physics.world);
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
  if (!analyse) return { ok: true, level, physics, world };
  progress({ stage: 'analysis', segments: physics.world.segments.length });
  const analysed = engines.analyzeHole?.(level, analysisOptions);
  if (!analysed) return { ok: true, level, physics, world };
  return { ok: true, level, physics, world, ...analysed };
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
 * @property {any} [analysis]     the hole analysis, when asked for (its warnings are in
 *   `warnings`)
 */

/**
 * Loads, compiles and encodes a level (prepareLevel, then the parts as text).
 * @param {import('./catalog.js').Engines} engines
 * @param {Uint8Array} bytes
 * @param {string} fileName
 * @param {(progress: Progress) => void} [progress]
 * @param {{ analyse?: boolean, analysisTimeLimitMs?: number }} [options]  analyse: also the
 *   hole analysis (uploads, checks), stopped after analysisTimeLimitMs whatever its budget
 * @returns {CheckedLevel | RejectedLevel}
 */
export function checkLevel(engines, bytes, fileName, progress, options) {
  const prepared = prepareLevel(engines, bytes, fileName, progress, options);
  if (!prepared.ok) return prepared;
  const { level, physics, world, analysis, problems = [] } = prepared;
  const { name, par, ...rest } = level;
  const { world: definition, ...small } = physics;
  return {
    ok: true,
    name,
    par: par ?? null,
    // The loader's, then the analysis's (GET /api/levels/:id keeps the loader's only: the same
    // whether the version was just uploaded or loaded again from the store).
    warnings: [...level.warnings, ...problems],
    levelText: JSON.stringify(rest).slice(1, -1),
    physics: small,
    worldText: JSON.stringify(definition),
    world,
    ...(analysis ? { analysis } : {}),
  };
}

/**
 * The artwork rebuilt through the loader's allowlist sanitizer (never the uploaded bytes),
 * without the layers the game draws moving (the movers: shared/level ANIMATED_LAYERS).
 * @param {import('./catalog.js').Engines} engines
 * @param {Uint8Array} bytes
 * @returns {string}
 */
export function sanitizeLevel(engines, bytes) {
  const text = new TextDecoder('utf-8').decode(bytes);
  return engines.sanitizeSvg(text, {
    parseXml: engines.parseXml,
    dropLayers: [...ANIMATED_LAYERS],
  });
}
