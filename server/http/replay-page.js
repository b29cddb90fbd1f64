/**
 * The replay page: `GET /replay/:id` (docs/hosting.md "Replays").
 *
 * The page itself is a static file (client/replay.html), which reads the id from its path
 * and plays the replay in the browser; it is served only for a replay this server has. Any
 * other id is a 404 page saying so (REPLAY_NOT_FOUND), and a store that cannot be read is a
 * 503 page, rather than a player that loads and fails. A program (no text/html in Accept)
 * gets the API's JSON error instead, as for any unknown path.
 *
 * Mounted after the client's static files: client/replay/*.js are the page's modules.
 */
import express from 'express';
import { API_ERROR, REPLAY_ID_PATTERN } from '../../shared/protocol.js';
import { sendApiError } from './http-status.js';
import { serverPage } from './guides.js';
import { escapeHtml } from './markdown.js';

/** How long a client waits before asking again when the store cannot be read, seconds. */
const RETRY_AFTER_S = 5;

/**
 * @param {{ root: string, replays: { get: (id: string) => Promise<any> },
 *   logger: { error: Function } }} deps  root: the install (with client/)
 */
export function replayPage({ root, replays, logger }) {
  const router = express.Router();
  router.get('/replay/:id', async (req, res) => {
    const id = req.params.id;
    const valid = REPLAY_ID_PATTERN.test(id);
    let replay;
    try {
      replay = valid ? await replays.get(id) : null;
    } catch (err) {
      logger.error({ event: 'replay_read_failed', replay: id, err }, 'replay read failed');
      res.setHeader('Retry-After', String(RETRY_AFTER_S));
      res.setHeader('Cache-Control', 'no-store');
      return answerError(req, res, 503, API_ERROR.SERVER_BUSY, unreadablePage());
    }
    res.setHeader('Cache-Control', 'no-cache');
    if (!replay) {
      return answerError(req, res, 404, API_ERROR.REPLAY_NOT_FOUND, notFoundPage(id, valid));
    }
    res.sendFile(`${root}client/replay.html`, { maxAge: 0 });
  });
  return router;
}

/**
 * @param {import('express').Request} req
 * @param {import('express').Response} res
 * @param {number} status
 * @param {string} code
 * @param {{ html: string, message: string }} page
 */
function answerError(req, res, status, code, page) {
  if (req.accepts(['json', 'html']) === 'html') {
    res.status(status).type('html').send(page.html);
    return;
  }
  sendApiError(res, code, page.message);
}

/**
 * The page's error line: the stable code, then what it means to a person.
 * @param {string} code
 */
const codeLine = (code) =>
  `<p class="error-code" data-testid="replay-error" data-code="${code}"><code>${code}</code></p>`;

/**
 * @param {string} id  from the request's path (never trusted: escaped)
 * @param {boolean} valid  whether it is a replay id at all
 */
function notFoundPage(id, valid) {
  const shown = escapeHtml(id.length > 64 ? `${id.slice(0, 64)}…` : id);
  const message = valid
    ? `no replay "${id}" on this server`
    : `"${id.slice(0, 64)}" is not a replay id (r- and 16 hex digits)`;
  const why = valid
    ? `<p>This server has no replay <code>${shown}</code>. A server keeps a limited number of
      replays and removes the oldest first, so an old link may not work any more; or the link
      was copied wrong.</p>`
    : `<p><code>${shown}</code> is not the address of a replay: those end in <code>r-</code>
      and 16 hexadecimal digits, like <code>/replay/r-3f9c2a7d41e0b6c5</code>. Check that the
      whole link was copied.</p>`;
  return {
    message,
    html: serverPage({
      title: 'Replay not found · Flagstick',
      bar: '<a href="/">← Flagstick</a>',
      body: `<h1>No such replay</h1>
      ${codeLine(API_ERROR.REPLAY_NOT_FOUND)}
      ${why}
      <p><a href="/">Play Flagstick</a>: every hole played there is kept as a replay.</p>`,
    }),
  };
}

function unreadablePage() {
  return {
    message: 'the replay cannot be read now: try again',
    html: serverPage({
      title: 'Replay unavailable · Flagstick',
      bar: '<a href="/">← Flagstick</a>',
      body: `<h1>This replay cannot be shown right now</h1>
      ${codeLine(API_ERROR.SERVER_BUSY)}
      <p>The server cannot read its replays at the moment. Try again in a minute.</p>
      <p><a href="/">Back to Flagstick</a></p>`,
    }),
  };
}
