/**
 * The HTTP status of every error code the HTTP API answers with: the one place they are
 * mapped (docs/hosting.md, "Levels API", lists them). Codes not listed here are the level
 * loader's problems (shared/level/problems.js): a level that does not load is the client's
 * request at fault, 400, except a file above the size limit, 413.
 */
import { API_ERROR } from '../../shared/protocol.js';

/** @type {Readonly<Record<string, number>>} */
const STATUS = Object.freeze({
  [API_ERROR.BAD_REQUEST]: 400,
  [API_ERROR.MULTIPART_INVALID]: 400,
  [API_ERROR.NO_FILE]: 400,
  [API_ERROR.LEVEL_INVALID]: 400,
  [API_ERROR.LEVEL_UNREADABLE]: 400,
  [API_ERROR.UPLOADS_DISABLED]: 403,
  [API_ERROR.EDIT_TOKEN_MISSING]: 403,
  [API_ERROR.EDIT_TOKEN_WRONG]: 403,
  [API_ERROR.LEVEL_NOT_EDITABLE]: 403,
  [API_ERROR.NOT_FOUND]: 404,
  [API_ERROR.LEVEL_NOT_FOUND]: 404,
  [API_ERROR.REPLAY_NOT_FOUND]: 404,
  FILE_TOO_LARGE: 413,
  [API_ERROR.UNSUPPORTED_MEDIA_TYPE]: 415,
  [API_ERROR.LEVEL_TOO_COMPLEX]: 422,
  [API_ERROR.RATE_LIMITED]: 429,
  [API_ERROR.INTERNAL]: 500,
  [API_ERROR.SERVER_BUSY]: 503,
  [API_ERROR.STORE_FULL]: 507,
});

/**
 * @param {string} code
 * @returns {number}
 */
export function httpStatus(code) {
  return STATUS[code] ?? 400;
}

/**
 * The API's error body, with its status.
 * @param {import('express').Response} res
 * @param {string} code
 * @param {string} message
 * @param {Record<string, unknown>} [extra]  `element` goes into the error; the rest beside it
 */
export function sendApiError(res, code, message, extra = {}) {
  const { element = null, ...rest } = extra;
  res.status(httpStatus(code)).json({ error: { code, message, element }, ...rest });
}
