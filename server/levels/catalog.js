/**
 * The levels the server knows: the built-in courses (LEVELS_DIR/<course>/course.json and
 * its SVG files, loaded at start) and the uploads in the level store (loaded on first use
 * and cached). It turns a level into what a room plays (a HoleDef with the compiled physics
 * world), resolves a host's course choice, and checks and stores uploads.
 *
 * The level loader and the physics are injected (shared/level, shared/physics), so this
 * module is tested on its own.
 */
import { readdir, readFile } from 'node:fs/promises';
import { join, basename } from 'node:path';
import { createHash } from 'node:crypto';
import { ERROR, LIMITS } from '../../shared/protocol.js';
import { holePhysics } from '../../shared/game/world.js';
import { GameError } from '../game/game-error.js';

/** Parsed uploads and compiled worlds kept in memory, most recently used last. */
const CACHE_ENTRIES = 256;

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
 * @property {any} level              loadLevel output
 * @property {Uint8Array} svg          the file's bytes
 */

/** Thrown by `upload` for a rejected file; `status` is the HTTP status to answer. */
export class UploadError extends Error {
  /**
   * @param {number} status
   * @param {string} code
   * @param {string} message
   * @param {{ element?: string | null, errors?: any[], warnings?: any[] }} [details]
   */
  constructor(status, code, message, details = {}) {
    super(message);
    this.name = 'UploadError';
    this.status = status;
    this.code = code;
    this.element = details.element ?? null;
    this.errors = details.errors ?? [];
    this.warnings = details.warnings ?? [];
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

/** A file or course name as an id: lower case letters, digits and dashes. */
function slug(text) {
  return text
    .toLowerCase()
    .replace(/\.svg$/, '')
    .replace(/[^a-z0-9]+/g, '-')
    .replace(/^-+|-+$/g, '')
    .slice(0, 40);
}

/**
 * @param {object} deps
 * @param {string} deps.levelsDir
 * @param {import('../store/level-store.js').LevelStore} deps.store
 * @param {Engines} deps.engines
 * @param {number} deps.maxStoredLevels
 * @param {any} [deps.log]
 */
export async function createCatalog({ levelsDir, store, engines, maxStoredLevels, log }) {
  /** @type {Map<string, LevelEntry>} */
  const builtins = new Map();
  /** @type {Array<{ id: string, name: string, holes: string[] }>} */
  const courses = [];
  const uploads = new Cache(CACHE_ENTRIES);
  const holes = new Cache(CACHE_ENTRIES);
  const sanitized = new Cache(CACHE_ENTRIES);
  /** @type {Map<string, import('../game/room.js').HoleDef>} built-ins stay compiled */
  const builtinHoles = new Map();

  await loadBuiltins();

  async function loadBuiltins() {
    let dirs;
    try {
      dirs = (await readdir(levelsDir, { withFileTypes: true }))
        .filter((d) => d.isDirectory())
        .map((d) => d.name)
        .sort();
    } catch (err) {
      log?.warn({ event: 'builtin_missing', levelsDir, err: String(err) }, 'no built-in levels');
      return;
    }
    for (const dir of dirs) {
      const file = join(levelsDir, dir, 'course.json');
      let course;
      try {
        course = JSON.parse(await readFile(file, 'utf8'));
      } catch (err) {
        if (/** @type {any} */ (err).code !== 'ENOENT') {
          log?.error({ event: 'course_invalid', file, err: String(err) }, 'course.json unreadable');
        }
        continue;
      }
      const courseId = slug(typeof course.id === 'string' ? course.id : dir);
      const list = Array.isArray(course.holes) ? course.holes : [];
      const ids = [];
      for (const [i, hole] of list.entries()) {
        const fileName = typeof hole === 'string' ? hole : (hole?.file ?? hole?.svg ?? hole?.path);
        if (typeof fileName !== 'string') {
          log?.error({ event: 'course_invalid', file, hole: i }, 'course.json hole without a file');
          continue;
        }
        const path = join(levelsDir, dir, fileName);
        let bytes;
        try {
          bytes = await readFile(path);
        } catch (err) {
          log?.error({ event: 'builtin_unreadable', path, err: String(err) }, 'hole file missing');
          continue;
        }
        const level = engines.loadLevel(bytes, {
          parseXml: engines.parseXml,
          fileName: basename(path),
        });
        if (!level.ok) {
          log?.error(
            { event: 'builtin_invalid', path, errors: level.errors },
            'built-in hole does not load',
          );
          continue;
        }
        const id = `${courseId}-${slug(basename(fileName))}`;
        const par = typeof hole?.par === 'number' ? hole.par : level.par;
        const name = typeof hole?.name === 'string' ? hole.name : level.name || `Hole ${i + 1}`;
        builtins.set(id, { id, name, par, builtin: true, course: courseId, level, svg: bytes });
        ids.push(id);
      }
      const playable = ids.filter((id) => {
        try {
          builtinHoles.set(id, compile(/** @type {LevelEntry} */ (builtins.get(id))));
          return true;
        } catch (err) {
          log?.error(
            { event: 'builtin_invalid', id, err: String(err) },
            'physics rejects the hole',
          );
          builtins.delete(id);
          return false;
        }
      });
      if (playable.length === 0) continue;
      const name = typeof course.name === 'string' ? course.name : dir;
      courses.push({ id: courseId, name, holes: playable });
      log?.info(
        { event: 'course_loaded', course: courseId, holes: playable.length },
        'course loaded',
      );
    }
  }

  /**
   * @param {LevelEntry} entry
   * @returns {import('../game/room.js').HoleDef}
   */
  function compile(entry) {
    const physics = holePhysics(entry.level);
    return {
      levelId: entry.id,
      name: entry.name,
      par: entry.par,
      physics,
      world: engines.createWorld(physics.world),
    };
  }

  /**
   * @param {string} id
   * @returns {Promise<LevelEntry | null>}
   */
  async function getLevel(id) {
    const builtin = builtins.get(id);
    if (builtin) return builtin;
    const cached = uploads.get(id);
    if (cached) return cached;
    if (!store.has(id)) return null;
    const stored = await store.get(id);
    if (!stored) return null;
    const level = engines.loadLevel(stored.svg, {
      parseXml: engines.parseXml,
      fileName: `${id}.svg`,
    });
    if (!level.ok) {
      log?.error(
        { event: 'stored_invalid', id, errors: level.errors },
        'stored level no longer loads',
      );
      return null;
    }
    /** @type {LevelEntry} */
    const entry = {
      id,
      name: stored.meta.name,
      par: stored.meta.par,
      builtin: false,
      course: null,
      level,
      svg: stored.svg,
    };
    uploads.set(id, entry);
    return entry;
  }

  /** @param {string} id */
  async function getHole(id) {
    const builtin = builtinHoles.get(id);
    if (builtin) return builtin;
    const cached = holes.get(id);
    if (cached) return cached;
    const entry = await getLevel(id);
    if (!entry) return null;
    const def = compile(entry);
    holes.set(id, def);
    return def;
  }

  return {
    /** Built-in courses, in LEVELS_DIR order. */
    courses: () => courses.map((c) => ({ ...c, holes: [...c.holes] })),

    /** Every level: built-ins first (course order), then uploads (oldest first). */
    listLevels() {
      const list = [];
      for (const course of courses) {
        for (const id of course.holes) {
          const e = /** @type {LevelEntry} */ (builtins.get(id));
          list.push({ id, name: e.name, par: e.par, builtin: true, course: course.id });
        }
      }
      for (const meta of store.list()) {
        list.push({ id: meta.id, name: meta.name, par: meta.par, builtin: false, course: null });
      }
      return list;
    },

    getLevel,
    getHole,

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
          throw new GameError(ERROR.UNKNOWN_LEVEL, `course.id: no built-in course "${spec.id}"`, {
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
      if (ids.length === 0 || ids.length > LIMITS.maxHoles) {
        throw new GameError(ERROR.BAD_OPTIONS, `course.holes: 1 to ${LIMITS.maxHoles} holes`, {
          field: 'course.holes',
        });
      }
      const defs = [];
      for (const [i, id] of ids.entries()) {
        const def = await getHole(id);
        if (!def) {
          throw new GameError(ERROR.UNKNOWN_LEVEL, `course.holes[${i}]: no level "${id}"`, {
            field: `course.holes[${i}]`,
          });
        }
        defs.push(def);
      }
      return { id: null, name: 'Custom course', holes: defs };
    },

    /**
     * The level's artwork through the allowlist sanitizer (never the uploaded bytes).
     * @param {string} id
     * @returns {Promise<string | null>}
     */
    async sanitizedSvg(id) {
      const cached = sanitized.get(id);
      if (cached) return cached;
      const entry = await getLevel(id);
      if (!entry) return null;
      const text = new TextDecoder('utf-8').decode(entry.svg);
      const svg = engines.sanitizeSvg(text, { parseXml: engines.parseXml });
      sanitized.set(id, svg);
      return svg;
    },

    /**
     * Checks an uploaded file with the level loader and the physics, and stores it under
     * its content address. Same bytes, same id: a second upload is answered as a duplicate.
     * @param {Uint8Array} bytes
     * @returns {Promise<{ created: boolean, id: string, name: string, par: number | null, warnings: any[] }>}
     */
    async upload(bytes) {
      let level;
      try {
        level = engines.loadLevel(bytes, { parseXml: engines.parseXml, fileName: 'upload.svg' });
      } catch (err) {
        log?.error({ event: 'loader_failed', err }, 'level loader threw');
        throw new UploadError(400, 'LEVEL_UNREADABLE', 'the level could not be read');
      }
      if (!level.ok) {
        const first = level.errors[0] ?? { code: 'LEVEL_INVALID', message: 'invalid level' };
        throw new UploadError(400, first.code, first.message, {
          element: first.element ?? null,
          errors: level.errors,
          warnings: level.warnings,
        });
      }
      try {
        engines.createWorld(holePhysics(level).world);
      } catch (err) {
        const e = /** @type {any} */ (err);
        throw new UploadError(400, e.code ?? 'PHYSICS_INVALID', `physics: ${e.message}`, {
          element: null,
          warnings: level.warnings,
        });
      }
      const sha256 = createHash('sha256').update(bytes).digest('hex');
      let id = `u-${sha256.slice(0, 16)}`;
      const existing = store.has(id) ? (await store.get(id))?.meta : null;
      // 64 bits make a collision of different files practically impossible; if one ever
      // happens, the longer address keeps both.
      if (existing && existing.sha256 !== sha256) id = `u-${sha256.slice(0, 40)}`;
      const name = level.name || 'Untitled hole';
      const par = level.par ?? null;
      if (store.has(id)) return { created: false, id, name, par, warnings: level.warnings };
      if (store.size >= maxStoredLevels) {
        throw new UploadError(
          507,
          'STORE_FULL',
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
      return { created, id, name, par, warnings: level.warnings };
    },
  };
}
