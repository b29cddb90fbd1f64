/**
 * The levels the server knows: the built-in courses (LEVELS_DIR/<course>/course.json and
 * its SVG files, loaded at start) and the uploads in the level store (loaded on first use
 * and cached). It turns a level into what a room plays (a HoleDef with the compiled physics
 * world), resolves a host's course choice, and checks, stores, replaces and deletes uploads.
 *
 * An upload's level id is the content address of its first file; a replace adds a version
 * under the same id, and every version's content is addressed on its own (shared/protocol.js
 * `versionAddress`) and never changes, so what rooms play, replays replay and records count
 * is always one version. Only the edit token an upload answered may replace or delete its
 * level (server/levels/edit-token.js). A deleted level leaves the list and new courses, but
 * its versions stay readable: a room playing it plays on, and its replays still verify.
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
import { basename, join } from 'node:path';
import { createHash } from 'node:crypto';
import { API_ERROR, ERROR, parseVersionAddress, versionAddress } from '../../shared/protocol.js';
import { holeCountRefusal } from '../../shared/game/options.js';
import { GameError } from '../../shared/game/game-error.js';
import { checkLevel, sanitizeLevel } from './prepare.js';
import { JsonText, objectText } from '../game/message-text.js';
import { inlineLevelJobs } from './level-jobs.js';
import { builtinCourses } from './builtin-courses.js';
import { analysisFor, readCourseAnalyses } from './builtin-analysis.js';
import { editRefusal, hashEditToken, newEditToken } from './edit-token.js';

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
 * @property {(level: any, options?: { timeLimitMs?: number }) =>
 *   { analysis: any, problems: any[] } | null} [analyzeHole]  the hole analysis
 *   (shared/analysis), for uploads and checks; stand-in engines may leave it out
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
 * @property {any} analysis            its hole analysis (shared/analysis), or null: a built-in
 *   hole's from its course's analysis.json, an upload's from its upload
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
   * @param {{ element?: string | null, errors?: any[], warnings?: any[], retryAfterMs?: number,
   *   analysis?: unknown }} [details]
   */
  constructor(code, message, details = {}) {
    super(message);
    this.name = 'LevelError';
    this.code = code;
    this.element = details.element ?? null;
    this.errors = details.errors ?? [];
    this.warnings = details.warnings ?? [];
    this.retryAfterMs = details.retryAfterMs ?? 0;
    /** The level check's analysis of the hole, when it made one. */
    this.analysis = details.analysis;
  }
}

/**
 * @typedef {object} UploadAnswer  what an upload or a replace answers
 * @property {boolean} created   a new level, or a new version, was stored
 * @property {string} id         the level's id
 * @property {number} version
 * @property {string} versionId  that version's address: what rooms and artwork name
 * @property {string} name
 * @property {number | null} par
 * @property {any[]} warnings
 * @property {string} createdAt  the level's first upload
 * @property {string} updatedAt  this version's upload
 * @property {string} [editToken] only in the answer that created the level
 * @property {unknown} [analysis] the level check's, when it made one
 *
 * @typedef {object} CheckAnswer  what a check without storing answers
 * @property {true} checked
 * @property {string} name
 * @property {number | null} par
 * @property {any[]} warnings
 * @property {string | null} duplicateOf  the level whose version these bytes already are, if any
 * @property {unknown} [analysis]
 */

/**
 * The analysis of a check result, as a field to spread into an answer (none when it has none).
 * @param {{ analysis?: unknown }} checked
 */
const analysisOf = (checked) =>
  checked.analysis === undefined ? {} : { analysis: checked.analysis };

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
  const analysing = progress?.stage === 'analysis';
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
          : analysing
            ? `playing this hole to analyse it (${progress.segments} wall segments) took longer than this server allows (${seconds}): use fewer, shorter wall segments (Path > Simplify in Inkscape)`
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
      const analyses = await readCourseAnalyses(join(levelsDir, course.dir), log);
      for (const [i, { id, path, fileName, hole }] of course.holes.entries()) {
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
        const analysis = analysisFor(analyses, fileName, bytes) ?? null;
        if (!analysis) {
          log?.warn(
            { event: 'builtin_not_analysed', path },
            'built-in hole has no analysis for this file: run node tools/analyse-courses.js',
          );
        }
        /** @type {LevelEntry} */
        const entry = {
          id,
          name,
          par,
          builtin: true,
          course: courseId,
          checked,
          svg: bytes,
          analysis,
        };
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
   * A stored upload's version, by its address, loaded and compiled by a level job and
   * cached (a version never changes); null when it is not stored or the file no longer
   * loads. A deleted level's versions load too: rooms playing them go on. Rejects with a
   * LevelError when the server cannot load it now (SERVER_BUSY) or at all
   * (LEVEL_TOO_COMPLEX); the stored files are never touched.
   * @param {string} id  a version's address
   * @returns {Promise<{ entry: LevelEntry, hole: import('../game/room.js').HoleDef } | null>}
   */
  async function loadUpload(id) {
    const cached = uploads.get(id);
    if (cached) return cached;
    const refused = tooComplex.get(id);
    if (refused && refused.until > now()) throw refused.error;
    return once(`load:${id}`, async () => {
      const { levelId, version } = parseVersionAddress(id);
      const stored = await store.get(levelId, version);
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
   * @param {string} id  a version's address
   * @param {{ name: string, par: number | null, analysis?: any }} meta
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
      analysis: meta.analysis ?? checked.analysis ?? null,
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

  /**
   * A file checked as an upload: the loader and the physics, on a level job. Rejects with
   * the LevelError to answer (the loader's first error, with all of them; too complex;
   * busy).
   * @param {Uint8Array} bytes
   * @returns {Promise<import('./prepare.js').CheckedLevel>}
   */
  async function checkUpload(bytes) {
    let checked;
    try {
      checked = await jobs.prepare(bytes, 'upload.svg', { analyse: true });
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
        analysis: /** @type {any} */ (checked).analysis,
      });
    }
    return checked;
  }

  /** Rejects with STORE_FULL when the store holds as many levels as it may. */
  async function roomForOneMore() {
    if ((await store.size()) >= maxStoredLevels) {
      throw new LevelError(
        API_ERROR.STORE_FULL,
        `this server stores at most ${maxStoredLevels} levels`,
      );
    }
  }

  /** @param {string} id */
  const notFound = (id) =>
    new LevelError(API_ERROR.LEVEL_NOT_FOUND, `no level "${id.slice(0, 64)}"`);

  /**
   * The answer for bytes that are already a stored version: that version, no token.
   * @param {import('../store/level-store.js').LevelMeta} meta
   * @param {{ checked: { warnings: any[] } }} entry
   * @returns {UploadAnswer}
   */
  function duplicateAnswer(meta, { checked }) {
    return {
      created: false,
      id: meta.id,
      version: meta.version,
      versionId: versionAddress(meta.id, meta.version),
      name: meta.name,
      par: meta.par,
      warnings: checked.warnings,
      createdAt: meta.createdAt,
      updatedAt: meta.updatedAt,
      ...(meta.analysis ? { analysis: meta.analysis } : {}),
    };
  }

  /**
   * @param {string} id
   * @param {string | null} token
   * @returns {Promise<import('../store/level-store.js').LevelMeta>}
   */
  async function authorize(id, token) {
    if (builtins.has(id)) {
      throw new LevelError(
        API_ERROR.LEVEL_NOT_EDITABLE,
        `"${id}" is a built-in hole: it changes with the server's own files (LEVELS_DIR), not through the API`,
      );
    }
    const { levelId, version } = parseVersionAddress(id);
    if (version !== 1) {
      throw new LevelError(
        API_ERROR.LEVEL_NOT_FOUND,
        `"${id}" is version ${version} of level "${levelId}": a level is replaced or deleted by its id`,
      );
    }
    const stored = await store.get(id);
    if (!stored || stored.meta.deleted) throw notFound(id);
    const refusal = editRefusal(token, stored.meta.editTokenHash, id);
    if (refusal) throw new LevelError(refusal.code, refusal.message);
    return stored.meta;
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
          list.push({
            id,
            name: e.name,
            par: e.par,
            builtin: true,
            course: course.id,
            analysis: e.analysis,
          });
        }
      }
      for (const meta of await store.list()) {
        list.push({
          id: meta.id,
          name: meta.name,
          par: meta.par,
          builtin: false,
          course: null,
          version: meta.version,
          versionId: versionAddress(meta.id, meta.version),
          createdAt: meta.createdAt,
          updatedAt: meta.updatedAt,
          analysis: meta.analysis ?? null,
        });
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
     * A host's `configure.course`: a built-in course id, or a list of level ids (an upload's
     * by a version's address: the room plays that version, whatever replaces it later). A
     * deleted level is no longer offered to new courses; a room rebuilt from its log, which
     * chose it before, still gets it (`deleted: true`).
     * @param {{ id?: string, holes?: string[] }} spec
     * @param {{ deleted?: boolean }} [options]
     */
    async resolveCourse(spec, { deleted = false } = {}) {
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
        const upload = !builtins.has(id);
        if (upload && !deleted && !(await store.has(parseVersionAddress(id).levelId))) {
          throw new GameError(ERROR.UNKNOWN_LEVEL, `${field}: no level "${id}"`, { field });
        }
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
     * stores it as a new level under its content address, with a new edit token (answered
     * this once). Same bytes as a level's first version, same id: a second upload is
     * answered as a duplicate, without the token. With `check`, runs every check the upload
     * runs and stores nothing.
     * @param {Uint8Array} bytes
     * @param {{ check?: boolean }} [options]
     * @returns {Promise<UploadAnswer | CheckAnswer>}
     */
    async upload(bytes, { check = false } = {}) {
      const sha256 = createHash('sha256').update(bytes).digest('hex');
      let id = `u-${sha256.slice(0, 16)}`;
      const first = (await store.get(id, 1))?.meta ?? null;
      // 64 bits make a collision of different files practically impossible; if one ever
      // happens, the longer address keeps both.
      if (first && first.sha256 !== sha256) id = `u-${sha256.slice(0, 40)}`;
      const existing = id === first?.id ? first : ((await store.get(id, 1))?.meta ?? null);
      const live = existing !== null && !existing.deleted;
      if (check) {
        const checked = await checkUpload(bytes);
        if (!live) await roomForOneMore();
        return {
          checked: true,
          name: checked.name || 'Untitled hole',
          par: checked.par,
          warnings: checked.warnings,
          duplicateOf: live ? id : null,
          ...analysisOf(checked),
        };
      }
      if (live) {
        const loaded = await loadUpload(id);
        if (loaded) return duplicateAnswer(existing, loaded.entry);
      }
      // The same file sent twice at once is checked once; the second answer is the duplicate
      // (and never carries the edit token).
      const inFlight = pending.get(`upload:${id}`);
      if (inFlight) {
        return inFlight.then(({ editToken: _token, ...answer }) => ({ ...answer, created: false }));
      }
      return once(`upload:${id}`, async () => {
        const checked = await checkUpload(bytes);
        const name = checked.name || 'Untitled hole';
        const par = checked.par;
        if (!(await store.has(id))) await roomForOneMore();
        const editToken = newEditToken();
        const editTokenHash = hashEditToken(editToken);
        const createdAt = new Date().toISOString();
        const content = {
          sha256,
          name,
          par,
          bytes: bytes.byteLength,
          createdAt,
          ...analysisOf(checked),
        };
        let version = 1;
        if (existing?.deleted) {
          // Its first file again, after its designer deleted it: the level comes back, as a
          // new version (its old ones are still what its replays name), with a new token.
          const revived = await store.replace(id, content, bytes, { editTokenHash, revive: true });
          if (!revived) throw new LevelError(API_ERROR.INTERNAL, 'the level could not be stored');
          version = revived.version;
        } else {
          const { created } = await store.put({ id, ...content, editTokenHash }, bytes);
          if (!created) {
            // Another process stored these bytes first: theirs is the upload, this a duplicate.
            const stored = /** @type {any} */ (await store.get(id, 1)).meta;
            remember(id, stored, Uint8Array.from(bytes), checked);
            return duplicateAnswer(stored, { checked });
          }
        }
        const versionId = versionAddress(id, version);
        log?.info(
          { event: 'level_uploaded', id, version, bytes: bytes.byteLength },
          'level stored',
        );
        remember(versionId, { name, par }, Uint8Array.from(bytes), checked);
        return {
          created: true,
          id,
          version,
          versionId,
          name,
          par,
          warnings: checked.warnings,
          createdAt: existing?.createdAt ?? createdAt,
          updatedAt: createdAt,
          editToken,
          ...analysisOf(checked),
        };
      });
    },

    /**
     * The stored level `id` may be edited with `token`; rejects with a LevelError saying why
     * not (a built-in hole, no such level, no token or another one).
     * @param {string} id
     * @param {string | null} token
     * @returns {Promise<import('../store/level-store.js').LevelMeta>}  its latest version
     */
    authorize,

    /**
     * Replaces level `id` with a new file, checked as an upload is: a new version under the
     * same id. Rooms playing an earlier version go on with it. The same bytes as the latest
     * version change nothing (answered as a duplicate). With `check`, runs every check the
     * replace runs (the token included) and stores nothing.
     * @param {string} id
     * @param {string | null} token
     * @param {Uint8Array} bytes
     * @param {{ check?: boolean }} [options]
     * @returns {Promise<UploadAnswer | CheckAnswer>}
     */
    async replace(id, token, bytes, { check = false } = {}) {
      const latest = await authorize(id, token);
      const sha256 = createHash('sha256').update(bytes).digest('hex');
      if (check) {
        const checked = await checkUpload(bytes);
        return {
          checked: true,
          name: checked.name || 'Untitled hole',
          par: checked.par,
          warnings: checked.warnings,
          duplicateOf: sha256 === latest.sha256 ? id : null,
          ...analysisOf(checked),
        };
      }
      if (sha256 === latest.sha256) {
        const loaded = await loadUpload(versionAddress(id, latest.version));
        if (loaded) return duplicateAnswer(latest, loaded.entry);
      }
      const checked = await checkUpload(bytes);
      const name = checked.name || 'Untitled hole';
      const updatedAt = new Date().toISOString();
      const content = {
        sha256,
        name,
        par: checked.par,
        bytes: bytes.byteLength,
        createdAt: updatedAt,
        ...analysisOf(checked),
      };
      const replaced = await store.replace(id, content, bytes);
      // Deleted between the token check and now.
      if (!replaced) throw notFound(id);
      const versionId = versionAddress(id, replaced.version);
      remember(versionId, { name, par: checked.par }, Uint8Array.from(bytes), checked);
      log?.info(
        { event: 'level_replaced', id, version: replaced.version, bytes: bytes.byteLength },
        'level replaced',
      );
      return {
        created: true,
        id,
        version: replaced.version,
        versionId,
        name,
        par: checked.par,
        warnings: checked.warnings,
        createdAt: latest.createdAt,
        updatedAt,
        ...analysisOf(checked),
      };
    },

    /**
     * Deletes level `id`: out of the list and of new courses at once. Its versions stay
     * stored, so rooms playing it go on and its replays still verify.
     * @param {string} id
     * @param {string | null} token
     * @returns {Promise<{ id: string, deleted: true }>}
     */
    async remove(id, token) {
      await authorize(id, token);
      if (!(await store.remove(id))) throw notFound(id);
      log?.info({ event: 'level_deleted', id }, 'level deleted');
      return { id, deleted: true };
    },
  };
}
