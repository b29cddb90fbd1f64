/**
 * The levels API over HTTP (docs/protocol.md, "HTTP endpoints a client uses"): list, geometry,
 * artwork, records, and a designer's upload, check, replace and delete. Every
 * function answers a value, never throws: a network failure becomes an error object
 * with a message a player can read.
 */

/**
 * @typedef {{ code: string, message: string, element: string | null }} ApiError
 */

/**
 * @param {Response} res
 * @param {any} [parsed]  the body, when already read
 * @returns {Promise<ApiError>}
 */
async function errorOf(res, parsed) {
  let body = parsed ?? null;
  if (parsed === undefined) {
    try {
      body = await res.json();
    } catch {
      // Not JSON (a proxy's error page): described by the status below.
    }
  }
  const err = body?.error;
  if (err && typeof err.message === 'string') {
    return {
      code: String(err.code ?? `HTTP_${res.status}`),
      message: err.message,
      element: err.element ?? null,
    };
  }
  const messages = {
    403: 'Uploads are switched off on this server.',
    413: 'The file is too large for this server.',
    415: 'The server only takes SVG files.',
    429: 'Too many uploads from here; wait a minute and try again.',
  };
  return {
    code: `HTTP_${res.status}`,
    message: messages[res.status] ?? `The server answered ${res.status} ${res.statusText}.`,
    element: null,
  };
}

/** @param {unknown} err @returns {ApiError} */
function networkError(err) {
  return {
    code: 'NETWORK',
    message: `Cannot reach the server (${err instanceof Error ? err.message : err}).`,
    element: null,
  };
}

/**
 * Every level: an upload also has its latest `version`, that version's address (`versionId`:
 * what to show and play it by) and its dates.
 * @returns {Promise<{ ok: true, courses: Array<{ id: string, name: string, holes: string[] }>,
 *   levels: Array<{ id: string, name: string, par: number | null, builtin: boolean,
 *     course?: string | null, version?: number, versionId?: string, createdAt?: string,
 *     updatedAt?: string }> }
 *   | { ok: false, error: ApiError }>}
 */
export async function listLevels() {
  try {
    const res = await fetch('/api/levels', { headers: { Accept: 'application/json' } });
    if (!res.ok) return { ok: false, error: await errorOf(res) };
    const body = await res.json();
    return { ok: true, courses: body.courses ?? [], levels: body.levels ?? [] };
  } catch (err) {
    return { ok: false, error: networkError(err) };
  }
}

/** @type {Map<string, Promise<any>>} */
const levelCache = new Map();

/**
 * The geometry and settings of one level (cached: a level id, or an upload's version
 * address, names content that never changes).
 * @param {string} id
 * @returns {Promise<any | null>}
 */
export function getLevel(id) {
  if (!levelCache.has(id)) {
    const request = fetch(`/api/levels/${encodeURIComponent(id)}`, {
      headers: { Accept: 'application/json' },
    })
      .then((res) => (res.ok ? res.json() : null))
      .catch(() => null);
    levelCache.set(id, request);
    request.then((level) => level === null && levelCache.delete(id));
  }
  return /** @type {Promise<any>} */ (levelCache.get(id));
}

/**
 * A level's record tables (GET /api/levels/:id/records): `{ allTime, week, day }`, or null
 * when they cannot be read. Never cached: they change with every hole played.
 * @param {string} id
 * @returns {Promise<{ allTime: any[], week: any[], day: any[] } | null>}
 */
export function getRecords(id) {
  return fetch(`/api/levels/${encodeURIComponent(id)}/records`, {
    headers: { Accept: 'application/json' },
  })
    .then((res) => (res.ok ? res.json() : null))
    .catch(() => null);
}

/** @param {string} id */
export function artworkUrl(id) {
  return `/api/levels/${encodeURIComponent(id)}/svg`;
}

/**
 * @typedef {{ id: string, version?: number, versionId?: string, name?: string,
 *   par?: number | null, duplicate?: boolean, warnings?: ApiError[], createdAt?: string,
 *   updatedAt?: string, editToken?: string, checked?: boolean, duplicateOf?: string | null,
 *   analysis?: unknown }} LevelAnswer
 *   what an upload, a replace or a check answers (docs/hosting.md "Levels API")
 * @typedef {{ ok: true, level: LevelAnswer }
 *   | { ok: false, error: ApiError, errors?: ApiError[], warnings?: ApiError[] }} SendAnswer
 */

/**
 * Sends a hole's raw bytes (an upload, a replace, or either's check) and reads the answer.
 * @param {string} method
 * @param {string} url
 * @param {Uint8Array} bytes
 * @param {Record<string, string>} headers
 * @param {boolean} check  a check answers no id
 * @returns {Promise<SendAnswer>}
 */
async function sendLevel(method, url, bytes, headers, check) {
  try {
    const res = await fetch(url, {
      method,
      headers: { 'Content-Type': 'image/svg+xml', Accept: 'application/json', ...headers },
      body: bytes,
    });
    let body = null;
    try {
      body = await res.json();
    } catch {
      // Described by the status.
    }
    if (!res.ok) {
      return {
        ok: false,
        error: await errorOf(res, body),
        errors: Array.isArray(body?.errors) ? body.errors : undefined,
        warnings: Array.isArray(body?.warnings) ? body.warnings : undefined,
      };
    }
    const level = body?.level ?? body;
    if (check ? level?.checked !== true : typeof level?.id !== 'string') {
      return {
        ok: false,
        error: {
          code: 'BAD_ANSWER',
          message: check
            ? 'The server answered without checking the hole.'
            : 'The server answered without a level id.',
          element: null,
        },
      };
    }
    return { ok: true, level };
  } catch (err) {
    return { ok: false, error: networkError(err) };
  }
}

/**
 * Uploads a hole's raw bytes. A rejection carries every problem the server's loader found.
 * With `check`, the server checks it as an upload and stores nothing.
 * @param {Uint8Array} bytes
 * @param {{ check?: boolean }} [options]
 * @returns {Promise<SendAnswer>}
 */
export function uploadLevel(bytes, { check = false } = {}) {
  return sendLevel('POST', `/api/levels${check ? '?check=1' : ''}`, bytes, {}, check);
}

/**
 * Replaces an uploaded hole with a new version, with the edit token its upload answered.
 * @param {string} id  the level's id
 * @param {string} token
 * @param {Uint8Array} bytes
 * @param {{ check?: boolean }} [options]
 * @returns {Promise<SendAnswer>}
 */
export function replaceLevel(id, token, bytes, { check = false } = {}) {
  return sendLevel(
    'PUT',
    `/api/levels/${encodeURIComponent(id)}${check ? '?check=1' : ''}`,
    bytes,
    { Authorization: `Bearer ${token}` },
    check,
  );
}

/**
 * Deletes an uploaded hole, with its edit token.
 * @param {string} id
 * @param {string} token
 * @returns {Promise<{ ok: true } | { ok: false, error: ApiError }>}
 */
export async function deleteLevel(id, token) {
  try {
    const res = await fetch(`/api/levels/${encodeURIComponent(id)}`, {
      method: 'DELETE',
      headers: { Authorization: `Bearer ${token}`, Accept: 'application/json' },
    });
    if (!res.ok) return { ok: false, error: await errorOf(res) };
    return { ok: true };
  } catch (err) {
    return { ok: false, error: networkError(err) };
  }
}
