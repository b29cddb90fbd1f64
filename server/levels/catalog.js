/**
 * The levels the server knows: the built-in courses (LEVELS_DIR/<course>/course.json and
 * its SVG files, loaded at start) and the uploads in the level store (loaded on first use
 * and cached). It turns a level into what a room plays (a HoleDef with the compiled physics
 * world), resolves a host's course choice, and checks and stores uploads.
 *
 * Built-in holes are loaded in place at start-up (they are the operator's, and small).
 * Everything that comes from an upload, checking a new file, loading a stored one and
 * sanitizing its artwork, goes through `jobs` (server/levels/level-jobs.js): on worker
 * threads, so a level that takes seconds to check never holds up a game, and bounded, so a
 * burst of them is refused (SERVER_BUSY, 503) rather than queued without end.
 *
 * The level loader and the physics are injected (shared/level, shared/physics), so this
 * module is tested on its own.
 */
import { readFile } from 'node:fs/promises';
import { basename } from 'node:path';
import { createHash } from 'node:crypto';
import { API_ERROR, ERROR } from '../../shared/protocol.js';
import { holeCountRefusal } from '../../shared/game/options.js';
import { GameError } from '../../shared/game/game-error.js';
import { checkLevel, sanitizeLevel } from './prepare.js';
import { JsonText, objectText } from '../game/message-text.js';
import { inlineLevelJobs } from './level-jobs.js';
import { builtinCourses } from './builtin-courses.js';

/** Parsed uploads and compiled worlds kept in memory, most recently used last. */
const CACHE_ENTRIES = 256;

/** A stored level too heavy to load is not tried again for this long. */
const TOO_COMPLEX_RETRY_MS = 60_000;

/**
 * @typedef {object} Engines
 * @property {(input: string | Uint8Array, options: { parseXml: Function, fileName?: string }) => any} loadLevel
 * @property {(svg: string, options: { parseXml: Function }) => string} sanitizeSvg
 * @property {(text: string) => Document} parseXml
 * @property {(definition: any) => unknown} createWorld
 */

/**
 * @typedef {object} LevelEntry
 * @property {string} id
 * @property {string} name
 * @property {number | null} par
 * @property {boolean} builtin
 * @property {string | null} course   built-in course id
 * @property {import('./prepare.js').CheckedLevel} checked  the geometry and physics, partly as text
 * @property {Uint8Array} svg          the file's bytes
 */

/**
 * A level refused or not available now; `code` is the stable code (the loader's, or one of
 * API_ERROR: LEVEL_TOO_COMPLEX, SERVER_BUSY, STORE_FULL, ...). What it means in HTTP is the
 * API's to say (server/http/http-status.js).
 */
export class LevelError extends Error {
  /**
   * @param {string} code
   * @param {string} message
   * @param {{ element?: string | null, errors?: any[], warnings?: any[], retryAfterMs?: number }} [details]
   */
  constructor(code, message, details = {}) {
    super(message);
    this.name = 'LevelError';
    this.code = code;
    this.element = details.element ?? null;
    this.errors = details.errors ?? [];
    this.warnings = details.warnings ?? [];
    this.retryAfterMs = details.retryAfterMs ?? 0;
  }
}

/**
 * A level job that gave no result, as the error to answer.
 * @param {any} err  a JobError (or anything else a job rejected with)
 * @param {{ timeoutMs: number, memoryMb: number }} limits
 * @param {number} bytes  the file's size
 * @returns {LevelError}
 */
function jobFailure(err, limits, bytes) {
  const progress = err?.progress;
  const world = progress?.stage === 'world';
  const seconds = `${limits.timeoutMs / 1000} s`;
  switch (err?.reason) {
    case 'busy':
      return new LevelError(
        API_ERROR.SERVER_BUSY,
        'the server is checking as many levels as it can; try again shortly',
        { retryAfterMs: err.retryAfterMs },
      );
    case 'timeout':
      return new LevelError(
        API_ERROR.LEVEL_TOO_COMPLEX,
        world
          ? `building the physics of ${progress.segments} wall segments took longer than this server allows (${seconds}): use fewer, shorter wall segments (Path > Simplify in Inkscape)`
          : `reading this ${Math.round(bytes / 1024)} KB level took longer than this server allows (${seconds}): simplify the gameplay layers (Path > Simplify in Inkscape) or remove detail`,
      );
    case 'memory':
      return new LevelError(
        API_ERROR.LEVEL_TOO_COMPLEX,
        `building this level needs more memory than this server allows (${limits.memoryMb} MB)${world ? ` for its ${progress.segments} wall segments` : ''}: use fewer, shorter wall segments`,
      );
    case 'closed':
      return new LevelError(API_ERROR.SERVER_BUSY, 'the server is shutting down', {
        retryAfterMs: 5000,
      });
    case 'failed':
      return new LevelError(API_ERROR.LEVEL_UNREADABLE, 'the level could not be read');
    default:
      return new LevelError(API_ERROR.INTERNAL, 'the level could not be checked (a server error)');
  }
}

/** A small LRU map. */
class Cache {
  /** @param {number} max */
  constructor(max) {
    this.max = max;
    /** @type {Map<string, any>} */
    this.map = new Map();
  }
  /** @param {string} key */
  get(key) {
    const value = this.map.get(key);
    if (value !== undefined) {
      this.map.delete(key);
      this.map.set(key, value);
    }
    return value;
  }
  /**
   * @param {string} key
   * @param {any} value
   */
  set(key, value) {
    this.map.delete(key);
    this.map.set(key, value);
    if (this.map.size > this.max)
      this.map.delete(/** @type {string} */ (this.map.keys().next().value));
  }
}

/**
 * @param {object} deps
 * @param {string} deps.levelsDir
 * @param {import('../store/level-store.js').LevelStore} deps.store
 * @param {Engines} deps.engines        for the built-in courses, at start-up
 * @param {import('./level-jobs.js').LevelJobs} [deps.jobs]  for uploads (default: in place)
 * @param {number} deps.maxStoredLevels
 * @param {any} [deps.log]
 * @param {() => number} [deps.now]     ms, for the retry of levels too heavy to load
 */
export async function createCatalog({
  levelsDir,
  store,
  engines,
  jobs = inlineLevelJobs(engines),
  maxStoredLevels,
  log,
  now = Date.now,
}) {
  /** @type {Map<string, LevelEntry>} */
  const builtins = new Map();
  /** @type {Array<{ id: string, name: string, holes: string[] }>} */
  const courses = [];
  /** @type {Map<string, import('../game/room.js').HoleDef>} built-ins stay compiled */
  const builtinHoles = new Map();
  /** @type {Map<string, string>} */
  const builtinSvg = new Map();
  /** Loaded uploads: { entry: LevelEntry, hole: HoleDef }. */
  const uploads = new Cache(CACHE_ENTRIES);
  /** Sanitized artwork of uploads. */
  const sanitized = new Cache(CACHE_ENTRIES);
  /** The JSON text of GET /api/levels/:id. */
  const levelJson = new Cache(CACHE_ENTRIES);
  /** One job per level at a time, however many requests want it. @type {Map<string, Promise<any>>} */
  const pending = new Map();
  /** @type {Map<string, { error: LevelError, until: number }>} */
  const tooComplex = new Map();

  await loadBuiltins();

  async function loadBuiltins() {
    for (const course of await builtinCourses(levelsDir, log)) {
      const courseId = course.id;
      const ids = [];
      for (const [i, { id, path, hole }] of course.holes.entries()) {
        let bytes;
        try {
          bytes = await readFile(path);
        } catch (err) {
          log?.error({ event: 'builtin_unreadable', path, err: String(err) }, 'hole file missing');
          continue;
        }
        let checked;
        try {
          checked = checkLevel(engines, bytes, basename(path));
        } catch (err) {
          checked = { ok: false, errors: [{ code: 'INTERNAL_ERROR', message: String(err) }] };
        }
        if (!checked.ok) {
          log?.error(
            { event: 'builtin_invalid', path, errors: checked.errors },
            'built-in hole does not load',
          );
          continue;
        }
        const par = typeof hole?.par === 'number' ? hole.par : checked.par;
        const name = typeof hole?.name === 'string' ? hole.name : checked.name || `Hole ${i + 1}`;
        /** @type {LevelEntry} */
        const entry = { id, name, par, builtin: true, course: courseId, checked, svg: bytes };
        builtins.set(id, entry);
        builtinHoles.set(id, holeDef(entry));
        ids.push(id);
      }
      if (ids.length === 0) continue;
      courses.push({ id: courseId, name: course.name, holes: ids });
      log?.info({ event: 'course_loaded', course: courseId, holes: ids.length }, 'course loaded');
    }
  }

  /**
   * @param {LevelEntry} entry
   * @returns {import('../game/room.js').HoleDef}
   */
  function holeDef({ id, name, par, checked }) {
    return {
      levelId: id,
      name,
      par,
      physics: checked.physics,
      world: checked.world,
      worldText: checked.worldText,
    };
  }

  /**
   * Runs `work` once for `key` while it is pending: concurrent callers share its promise.
   * @template T
   * @param {string} key
   * @param {() => Promise<T>} work
   * @returns {Promise<T>}
   */
  function once(key, work) {
    const running = pending.get(key);
    if (running) return running;
    const promise = work().finally(() => pending.delete(key));
    pending.set(key, promise);
    return promise;
  }

  /**
   * A stored upload, loaded and compiled by a level job and cached; null when the id is
   * not stored or the file no longer loads. Rejects with a LevelError when the server
   * cannot load it now (SERVER_BUSY) or at all (LEVEL_TOO_COMPLEX); the stored files are
   * never touched.
   * @param {string} id
   * @returns {Promise<{ entry: LevelEntry, hole: import('../game/room.js').HoleDef } | null>}
   */
  async function loadUpload(id) {
    const cached = uploads.get(id);
    if (cached) return cached;
    if (!(await store.has(id))) return null;
    const refused = tooComplex.get(id);
    if (refused && refused.until > now()) throw refused.error;
    return once(`load:${id}`, async () => {
      const stored = await store.get(id);
      if (!stored) return null;
      let checked;
      try {
        checked = await jobs.prepare(stored.svg, `${id}.svg`);
      } catch (err) {
        const error = jobFailure(err, jobs.limits, stored.svg.byteLength);
        if (error.code === API_ERROR.LEVEL_TOO_COMPLEX) {
          tooComplex.set(id, { error, until: now() + TOO_COMPLEX_RETRY_MS });
          log?.warn({ event: 'stored_too_complex', id, reason: err?.reason }, error.message);
        } else if (error.code !== API_ERROR.SERVER_BUSY) {
          log?.error({ event: 'stored_unreadable', id, err }, 'stored level could not be read');
        }
        throw error;
      }
      if (!checked.ok) {
        log?.error(
          { event: 'stored_invalid', id, errors: checked.errors },
          'stored level no longer loads',
        );
        return null;
      }
      return remember(id, stored.meta, stored.svg, checked);
    });
  }

  /**
   * @param {string} id
   * @param {{ name: string, par: number | null }} meta
   * @param {Uint8Array} svg
   * @param {import('./prepare.js').CheckedLevel} checked
   */
  function remember(id, meta, svg, checked) {
    /** @type {LevelEntry} */
    const entry = {
      id,
      name: meta.name,
      par: meta.par,
      builtin: false,
      course: null,
      checked,
      svg,
    };
    const loaded = { entry, hole: holeDef(entry) };
    uploads.set(id, loaded);
    tooComplex.delete(id);
    return loaded;
  }

  /**
   * @param {string} id
   * @returns {Promise<LevelEntry | null>}
   */
  async function getLevel(id) {
    return builtins.get(id) ?? (await loadUpload(id))?.entry ?? null;
  }

  /**
   * @param {string} id
   * @returns {Promise<import('../game/room.js').HoleDef | null>}
   */
  async function getHole(id) {
    return builtinHoles.get(id) ?? (await loadUpload(id))?.hole ?? null;
  }

  return {
    /** Built-in courses, in LEVELS_DIR order. */
    courses: () => courses.map((c) => ({ ...c, holes: [...c.holes] })),

    /** Every level: built-ins first (course order), then uploads (oldest first). */
    async listLevels() {
      const list = [];
      for (const course of courses) {
        for (const id of course.holes) {
          const e = /** @type {LevelEntry} */ (builtins.get(id));
          list.push({ id, name: e.name, par: e.par, builtin: true, course: course.id });
        }
      }
      for (const meta of await store.list()) {
        list.push({ id: meta.id, name: meta.name, par: meta.par, builtin: false, course: null });
      }
      return list;
    },

    getLevel,
    getHole,

    /**
     * The JSON text of GET /api/levels/:id (the geometry and the physics it is played
     * with), built once per level: a large level's text is big, and many clients ask.
     * @param {string} id
     * @returns {Promise<string | null>}
     */
    async levelJson(id) {
      const cached = levelJson.get(id);
      if (cached) return cached;
      const entry = await getLevel(id);
      if (!entry) return null;
      const { checked } = entry;
      // { id, builtin, course, ...level, name, par, physics } with the large parts spliced.
      const head = objectText({ id: entry.id, builtin: entry.builtin, course: entry.course });
      const tail = objectText({
        name: entry.name,
        par: entry.par,
        physics: new JsonText(
          objectText({ world: new JsonText(checked.worldText), ...checked.physics }),
        ),
      });
      const members = [head.slice(1, -1), checked.levelText, tail.slice(1, -1)];
      const text = `{${members.filter(Boolean).join(',')}}`;
      levelJson.set(id, text);
      return text;
    },

    /** The first built-in course, ready to play, or null. */
    defaultCourse() {
      const course = courses[0];
      if (!course) return null;
      return {
        id: course.id,
        name: course.name,
        holes: course.holes.map((id) => /** @type {any} */ (builtinHoles.get(id))),
      };
    },

    /**
     * A host's `configure.course`: a built-in course id, or a list of level ids.
     * @param {{ id?: string, holes?: string[] }} spec
     */
    async resolveCourse(spec) {
      const hasId = spec.id !== undefined;
      const hasHoles = spec.holes !== undefined;
      if (hasId === hasHoles) {
        throw new GameError(ERROR.BAD_OPTIONS, 'course: give either id or holes', {
          field: 'course',
        });
      }
      if (hasId) {
        const course = courses.find((c) => c.id === spec.id);
        if (!course) {
          throw new GameError(ERROR.UNKNOWN_COURSE, `course.id: no built-in course "${spec.id}"`, {
            field: 'course.id',
          });
        }
        return {
          id: course.id,
          name: course.name,
          holes: course.holes.map((id) => /** @type {any} */ (builtinHoles.get(id))),
        };
      }
      const ids = /** @type {string[]} */ (spec.holes);
      const tooMany = holeCountRefusal(ids.length);
      if (tooMany) throw new GameError(tooMany.code, tooMany.message, { field: tooMany.field });
      const defs = [];
      // One hole after the other: a course of heavy uploads never fills the level queue alone.
      for (const [i, id] of ids.entries()) {
        const field = `course.holes[${i}]`;
        let def;
        try {
          def = await getHole(id);
        } catch (err) {
          if (!(err instanceof LevelError)) throw err;
          throw new GameError(err.code, `${field}: level "${id}": ${err.message}`, {
            field,
            retryAfterMs: err.retryAfterMs || undefined,
          });
        }
        if (!def) {
          throw new GameError(ERROR.UNKNOWN_LEVEL, `${field}: no level "${id}"`, { field });
        }
        defs.push(def);
      }
      return { id: null, name: 'Custom course', holes: defs };
    },

    /**
     * The level's artwork through the allowlist sanitizer (never the uploaded bytes); null
     * for an unknown id. Uploads are sanitized by a level job.
     * @param {string} id
     * @returns {Promise<string | null>}
     */
    async sanitizedSvg(id) {
      const builtin = builtins.get(id);
      if (builtin) {
        let svg = builtinSvg.get(id);
        if (svg === undefined) {
          svg = sanitizeLevel(engines, builtin.svg);
          builtinSvg.set(id, svg);
        }
        return svg;
      }
      const cached = sanitized.get(id);
      if (cached) return cached;
      const loaded = await loadUpload(id);
      if (!loaded) return null;
      return once(`svg:${id}`, async () => {
        let svg;
        try {
          svg = await jobs.sanitize(loaded.entry.svg);
        } catch (err) {
          throw jobFailure(err, jobs.limits, loaded.entry.svg.byteLength);
        }
        sanitized.set(id, svg);
        return svg;
      });
    },

    /**
     * Checks an uploaded file with the level loader and the physics (a level job), and
     * stores it under its content address. Same bytes, same id: a second upload is
     * answered as a duplicate.
     * @param {Uint8Array} bytes
     * @returns {Promise<{ created: boolean, id: string, name: string, par: number | null, warnings: any[] }>}
     */
    async upload(bytes) {
      const sha256 = createHash('sha256').update(bytes).digest('hex');
      let id = `u-${sha256.slice(0, 16)}`;
      const existing = (await store.get(id))?.meta ?? null;
      // 64 bits make a collision of different files practically impossible; if one ever
      // happens, the longer address keeps both.
      if (existing && existing.sha256 !== sha256) id = `u-${sha256.slice(0, 40)}`;
      if (await store.has(id)) {
        const loaded = await loadUpload(id);
        if (loaded) {
          const { entry } = loaded;
          return {
            created: false,
            id,
            name: entry.name,
            par: entry.par,
            warnings: entry.checked.warnings,
          };
        }
      }
      // The same file sent twice at once is checked once; the second answer is the duplicate.
      const inFlight = pending.get(`upload:${id}`);
      if (inFlight) return inFlight.then((first) => ({ ...first, created: false }));
      return once(`upload:${id}`, async () => {
        let checked;
        try {
          checked = await jobs.prepare(bytes, 'upload.svg');
        } catch (err) {
          const error = jobFailure(err, jobs.limits, bytes.byteLength);
          if (error.code === API_ERROR.INTERNAL || error.code === API_ERROR.LEVEL_UNREADABLE) {
            log?.error({ event: 'loader_failed', err }, 'level check failed');
          }
          throw error;
        }
        if (!checked.ok) {
          const first = checked.errors[0] ?? {
            code: API_ERROR.LEVEL_INVALID,
            message: 'invalid level',
          };
          throw new LevelError(first.code, first.message, {
            element: first.element ?? null,
            errors: checked.errors,
            warnings: checked.warnings,
          });
        }
        const name = checked.name || 'Untitled hole';
        const par = checked.par;
        if (!(await store.has(id)) && (await store.size()) >= maxStoredLevels) {
          throw new LevelError(
            API_ERROR.STORE_FULL,
            `this server stores at most ${maxStoredLevels} levels`,
          );
        }
        const meta = {
          id,
          sha256,
          name,
          par,
          bytes: bytes.byteLength,
          createdAt: new Date().toISOString(),
        };
        const { created } = await store.put(meta, bytes);
        if (created)
          log?.info({ event: 'level_uploaded', id, bytes: bytes.byteLength }, 'level stored');
        remember(id, meta, Uint8Array.from(bytes), checked);
        return { created, id, name, par, warnings: checked.warnings };
      });
    },
  };
}
