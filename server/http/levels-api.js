/**
 * The levels API:
 *   GET    /api/levels          built-in courses and every level, with name and par (and an
 *                               upload's version and dates)
 *   GET    /api/levels/:id      the geometry (loadLevel output) and the physics it plays with
 *   GET    /api/levels/:id/svg  the sanitized artwork, image/svg+xml under a sandboxing CSP
 *   POST   /api/levels          an upload: raw image/svg+xml, or multipart/form-data with a
 *                               file; answers the new level's edit token
 *   PUT    /api/levels/:id      a new version of an upload, with its edit token
 *   DELETE /api/levels/:id      an upload deleted, with its edit token
 * `?check=1` on POST and PUT runs every check and stores nothing. The edit token comes as
 * `Authorization: Bearer TOKEN`. `:id` of the GETs is a version's address (a level id is
 * its first version's). Errors are `{ error: { code, message, element } }` (400 adds every
 * `errors` and `warnings`).
 * Levels are checked on worker threads (server/levels/level-jobs.js): a level too heavy for
 * the server's limits is 422 LEVEL_TOO_COMPLEX, a full queue of checks 503 SERVER_BUSY.
 */
import express from 'express';
import { KeyedLimiter } from '../net/rate-limit.js';
import { LevelError } from '../levels/catalog.js';
import { boundaryOf, parseParts, isFile } from './multipart.js';
import { API_ERROR, LEVEL_ID_PATTERN } from '../../shared/protocol.js';
import { problem } from '../../shared/level/problems.js';
import { httpStatus, sendApiError } from './http-status.js';

/** flagstick_level_uploads_total's `result` for the refusals that are not plain invalid. */
const UPLOAD_RESULT = /** @type {Record<string, string>} */ ({
  FILE_TOO_LARGE: 'too_large',
  [API_ERROR.LEVEL_TOO_COMPLEX]: 'too_complex',
  [API_ERROR.SERVER_BUSY]: 'busy',
  [API_ERROR.STORE_FULL]: 'store_full',
  [API_ERROR.EDIT_TOKEN_MISSING]: 'forbidden',
  [API_ERROR.EDIT_TOKEN_WRONG]: 'forbidden',
  [API_ERROR.LEVEL_NOT_EDITABLE]: 'forbidden',
  [API_ERROR.LEVEL_NOT_FOUND]: 'not_found',
});

/** Multipart framing (boundaries, part headers) on top of the file itself. */
const MULTIPART_OVERHEAD_BYTES = 16 * 1024;

/**
 * The artwork can never run anything: no script, no plugin, no network, and `sandbox`
 * gives it an opaque origin even when opened directly. Inline styles stay allowed, because
 * Inkscape writes presentation as style attributes.
 */
export const SVG_CSP =
  "default-src 'none'; style-src 'unsafe-inline'; img-src data:; font-src data:; sandbox";

/**
 * A LevelError as its answer: 503 says when to come back.
 * @param {import('express').Response} res
 * @param {LevelError} err
 * @param {Record<string, unknown>} [extra]
 */
function sendLevelError(res, err, extra = {}) {
  if (err.retryAfterMs > 0) {
    res.setHeader('Retry-After', String(Math.ceil(err.retryAfterMs / 1000)));
    extra = { ...extra, retryAfterMs: err.retryAfterMs };
  }
  sendApiError(res, err.code, err.message, { element: err.element, ...extra });
}

/**
 * Runs a catalog lookup; a LevelError (too complex, busy) is answered, anything else is a
 * server error for express.
 * @template T
 * @param {import('express').Response} res
 * @param {() => Promise<T>} lookup
 * @returns {Promise<T | undefined>}  undefined when an error was answered
 */
async function answering(res, lookup) {
  try {
    return await lookup();
  } catch (err) {
    if (!(err instanceof LevelError)) throw err;
    sendLevelError(res, err);
    return undefined;
  }
}

/**
 * The `check` flag of POST and PUT: check the level and store nothing. Undefined when the
 * value is neither, answered with 400 BAD_REQUEST.
 * @param {import('express').Request} req
 * @param {import('express').Response} res
 * @returns {boolean | undefined}
 */
function checkFlag(req, res) {
  const value = req.query.check;
  if (value === undefined || value === '0' || value === 'false') return false;
  if (value === '1' || value === 'true') return true;
  sendApiError(
    res,
    API_ERROR.BAD_REQUEST,
    `check: 1 (check the level and store nothing) or 0, not ${JSON.stringify(String(value).slice(0, 20))}`,
  );
  return undefined;
}

/**
 * The edit token of a request: `Authorization: Bearer TOKEN`; null when it has none.
 * @param {import('express').Request} req
 */
function editTokenOf(req) {
  const match = /^Bearer +(\S+) *$/i.exec(req.headers.authorization ?? '');
  return match ? match[1] : null;
}

/**
 * Reads the body up to `limit` bytes. A larger body is drained (so the client reads the
 * answer instead of a reset connection) up to a hard cap, and reported as too large.
 * @param {import('express').Request} req
 * @param {number} limit
 * @returns {Promise<Buffer | null>}  null when too large
 */
function readBody(req, limit) {
  return new Promise((resolve, reject) => {
    const hardCap = Math.max(limit * 8, 8 * 1024 * 1024);
    /** @type {Buffer[]} */
    const chunks = [];
    let size = 0;
    req.on('data', (chunk) => {
      size += chunk.length;
      if (size <= limit) chunks.push(chunk);
      else if (size > hardCap) req.destroy();
    });
    req.on('end', () => resolve(size <= limit ? Buffer.concat(chunks) : null));
    req.on('error', reject);
    req.on('close', () => {
      if (!req.complete) resolve(null);
    });
  });
}

/**
 * @param {object} deps
 * @param {Awaited<ReturnType<typeof import('../levels/catalog.js').createCatalog>>} deps.catalog
 * @param {import('../config.js').Config} deps.config
 * @param {(result: string) => void} deps.countUpload
 * @param {() => number} deps.now
 * @param {(req: import('express').Request) => string} deps.clientIp
 * @param {import('pino').Logger} deps.logger
 */
export function levelsApi({ catalog, config, countUpload, now, clientIp, logger }) {
  const router = express.Router();
  const uploadLimiter = new KeyedLimiter({
    capacity: config.uploadsPerIpPerHour,
    refillPerS: config.uploadsPerIpPerHour / 3600,
    now,
  });

  router.get('/api/levels', async (_req, res) => {
    const levels = await answering(res, () => catalog.listLevels());
    if (levels === undefined) return;
    res.json({ courses: catalog.courses(), levels });
  });

  router.get('/api/levels/:id', async (req, res) => {
    const id = req.params.id;
    const json = LEVEL_ID_PATTERN.test(id)
      ? await answering(res, () => catalog.levelJson(id))
      : null;
    if (json === undefined) return;
    if (json === null)
      return sendApiError(res, API_ERROR.LEVEL_NOT_FOUND, `no level "${id.slice(0, 64)}"`);
    res.type('application/json; charset=utf-8').send(json);
  });

  router.get('/api/levels/:id/svg', async (req, res) => {
    const id = req.params.id;
    const svg = LEVEL_ID_PATTERN.test(id)
      ? await answering(res, () => catalog.sanitizedSvg(id))
      : null;
    if (svg === undefined) return;
    if (svg === null)
      return sendApiError(res, API_ERROR.LEVEL_NOT_FOUND, `no level "${id.slice(0, 64)}"`);
    res.setHeader('Content-Type', 'image/svg+xml; charset=utf-8');
    res.setHeader('X-Content-Type-Options', 'nosniff');
    res.setHeader('Content-Security-Policy', SVG_CSP);
    res.setHeader('Content-Disposition', `inline; filename="${id}.svg"`);
    res.send(svg);
  });

  /**
   * Whether this server takes an upload from this address now; answered when not.
   * @param {import('express').Request} req
   * @param {import('express').Response} res
   */
  function uploadAllowed(req, res) {
    if (!config.uploadsEnabled) {
      countUpload('disabled');
      sendApiError(res, API_ERROR.UPLOADS_DISABLED, 'this server does not accept uploads');
      return false;
    }
    const allowed = uploadLimiter.take(clientIp(req));
    if (!allowed.ok) {
      countUpload('rate_limited');
      res.setHeader('Retry-After', String(Math.ceil(allowed.retryAfterMs / 1000)));
      sendApiError(res, API_ERROR.RATE_LIMITED, 'too many uploads from this address', {
        retryAfterMs: allowed.retryAfterMs,
      });
      return false;
    }
    return true;
  }

  /**
   * The level file of an upload or a replace: the raw body, or a multipart form's file part.
   * Null when the request was refused (answered).
   * @param {import('express').Request} req
   * @param {import('express').Response} res
   * @returns {Promise<Buffer | null>}
   */
  async function readLevelFile(req, res) {
    const type = (req.headers['content-type'] ?? '').split(';')[0].trim().toLowerCase();
    const multipart = type === 'multipart/form-data';
    if (type !== 'image/svg+xml' && !multipart) {
      countUpload('unsupported_type');
      sendApiError(
        res,
        API_ERROR.UNSUPPORTED_MEDIA_TYPE,
        `send the level as image/svg+xml or multipart/form-data, not "${type.slice(0, 60) || 'nothing'}"`,
      );
      return null;
    }
    const limit = config.uploadMaxBytes + (multipart ? MULTIPART_OVERHEAD_BYTES : 0);
    const declared = Number(req.headers['content-length']);
    // The loader's answer to a file over its size limit, so that level-check and the server
    // refuse an oversized file with the same code, whichever of them reads it first.
    const tooLarge = () => {
      countUpload('too_large');
      const p = problem(
        'FILE_TOO_LARGE',
        `The file is larger than this server's limit of ${Math.ceil(config.uploadMaxBytes / 1024)} KB (${config.uploadMaxBytes} bytes); it was read no further.`,
      );
      sendApiError(res, p.code, p.message);
      return null;
    };
    const body =
      Number.isFinite(declared) && declared > limit * 8 ? null : await readBody(req, limit);
    if (body === null) return tooLarge();
    if (!multipart) return body;
    const boundary = boundaryOf(String(req.headers['content-type']));
    const parts = boundary ? parseParts(body, boundary) : null;
    if (!parts) {
      countUpload('invalid');
      sendApiError(
        res,
        API_ERROR.MULTIPART_INVALID,
        boundary
          ? 'the multipart body cannot be read: a part or the closing boundary is missing'
          : 'the multipart Content-Type has no boundary',
      );
      return null;
    }
    const part = parts.find(isFile);
    if (!part) {
      countUpload('invalid');
      const names = parts.map((p) => JSON.stringify((p.name ?? '').slice(0, 40))).join(', ');
      sendApiError(
        res,
        API_ERROR.NO_FILE,
        `the form has no file: ${parts.length ? `its fields (${names}) hold` : 'it holds'} no file part; send the SVG as a file field, for example "level" (curl -F 'level=@hole.svg')`,
      );
      return null;
    }
    const svgLike =
      part.contentType === 'image/svg+xml' || (part.filename ?? '').toLowerCase().endsWith('.svg');
    if (!svgLike) {
      countUpload('unsupported_type');
      sendApiError(
        res,
        API_ERROR.UNSUPPORTED_MEDIA_TYPE,
        `the file "${String(part.filename).slice(0, 60)}" must be an SVG file (.svg, image/svg+xml), not ${part.contentType ? `"${part.contentType.slice(0, 60)}"` : 'a file without a type'}`,
      );
      return null;
    }
    if (part.data.length > config.uploadMaxBytes) return tooLarge();
    return part.data;
  }

  /**
   * Runs a catalog change and answers it: `ok` sends the answer; a LevelError is answered
   * with its code (a level that does not load lists all its problems), anything else is 500.
   * @template T
   * @param {import('express').Response} res
   * @param {() => Promise<T>} work
   * @param {(answer: T) => void} ok
   * @param {(result: string) => void} [count]  where a refusal is counted (uploads by default)
   */
  async function changing(res, work, ok, count = countUpload) {
    let answer;
    try {
      answer = await work();
    } catch (err) {
      if (err instanceof LevelError) {
        count(UPLOAD_RESULT[err.code] ?? 'invalid');
        const loads = [400, 413].includes(httpStatus(err.code));
        return sendLevelError(
          res,
          err,
          loads
            ? {
                errors: err.errors,
                warnings: err.warnings,
                ...(err.analysis === undefined ? {} : { analysis: err.analysis }),
              }
            : {},
        );
      }
      logger.error({ event: 'upload_failed', err }, 'upload failed');
      count('error');
      return sendApiError(res, API_ERROR.INTERNAL, 'the level could not be stored');
    }
    ok(answer);
  }

  /**
   * A check's answer: 200, nothing stored.
   * @param {import('express').Response} res
   * @param {import('../levels/catalog.js').CheckAnswer} checked
   */
  function sendChecked(res, checked) {
    countUpload('checked');
    res.status(200).json(checked);
  }

  /**
   * An upload's or a replace's answer, without the catalog's `created`.
   * @param {import('../levels/catalog.js').UploadAnswer} answer
   */
  const stored = ({ created, ...answer }) => ({ ...answer, duplicate: !created });

  router.post('/api/levels', async (req, res) => {
    const check = checkFlag(req, res);
    if (check === undefined || !uploadAllowed(req, res)) return;
    const body = await readLevelFile(req, res);
    if (body === null) return;
    await changing(
      res,
      () => catalog.upload(body, { check }),
      (answer) => {
        if ('checked' in answer) return sendChecked(res, answer);
        countUpload(answer.created ? 'created' : 'duplicate');
        res.status(answer.created ? 201 : 200).json(stored(answer));
      },
    );
  });

  router.put('/api/levels/:id', async (req, res) => {
    const id = req.params.id;
    const check = checkFlag(req, res);
    if (check === undefined) return;
    if (!config.uploadsEnabled) {
      countUpload('disabled');
      return sendApiError(res, API_ERROR.UPLOADS_DISABLED, 'this server does not accept uploads');
    }
    if (!LEVEL_ID_PATTERN.test(id)) {
      return sendApiError(res, API_ERROR.LEVEL_NOT_FOUND, `no level "${id.slice(0, 64)}"`);
    }
    const token = editTokenOf(req);
    // The token first: a refused replace costs no body and no check.
    let authorized = false;
    await changing(
      res,
      () => catalog.authorize(id, token),
      () => (authorized = true),
    );
    if (!authorized || !uploadAllowed(req, res)) return;
    const body = await readLevelFile(req, res);
    if (body === null) return;
    await changing(
      res,
      () => catalog.replace(id, token, body, { check }),
      (answer) => {
        if ('checked' in answer) return sendChecked(res, answer);
        countUpload(answer.created ? 'replaced' : 'duplicate');
        res.status(200).json(stored(answer));
      },
    );
  });

  router.delete('/api/levels/:id', async (req, res) => {
    const id = req.params.id;
    if (!LEVEL_ID_PATTERN.test(id)) {
      return sendApiError(res, API_ERROR.LEVEL_NOT_FOUND, `no level "${id.slice(0, 64)}"`);
    }
    await changing(
      res,
      () => catalog.remove(id, editTokenOf(req)),
      (answer) => res.status(200).json(answer),
      () => {}, // a delete is not an upload
    );
  });

  return router;
}
