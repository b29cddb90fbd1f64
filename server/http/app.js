/**
 * The HTTP application: static client, shared modules for the browser, share links,
 * the levels and replays APIs, the replay page, health and metrics.
 *
 * The browser gets `shared/`, `shaders/` and three.js as plain files; pages map
 * the bare specifiers with an inline import map:
 *   { "imports": { "three": "/vendor/three/three.module.js",
 *                  "three/addons/": "/vendor/three/addons/", "@shared/": "/shared/",
 *                  "svg-path-parser": "/vendor/svg-path-parser.js",
 *                  "@csstools/css-tokenizer": "/vendor/csstools/css-tokenizer.mjs",
 *                  "@csstools/css-parser-algorithms":
 *                    "/vendor/csstools/css-parser-algorithms.mjs" } }
 */
import express from 'express';
import { fileURLToPath } from 'node:url';
import { securityHeaders, pageCsp, scriptHash } from './security.js';
import { collectImportMaps } from './inline-scripts.js';
import { esModulePackages, svgPathParserModule } from './vendor.js';
import { levelsApi } from './levels-api.js';
import { replaysApi } from './replays-api.js';
import { replayPage } from './replay-page.js';
import { recordsApi } from './records-api.js';
import { guides, serverPage, GUIDE_PATH } from './guides.js';
import { escapeHtml } from './markdown.js';
import { API_ERROR, SHARE_PATH_PREFIX, JOIN_CODE_LENGTH } from '../../shared/protocol.js';
import { sendApiError } from './http-status.js';

const root = fileURLToPath(new URL('../../', import.meta.url));

/**
 * A share link, or what a person made of one: one path segment of letters and digits that
 * may be a mistyped code (a 0 for an O, a letter too many). The client answers it, saying
 * that there is no such room; only other paths under /join/ are not found.
 */
const shareLink = new RegExp(`^${SHARE_PATH_PREFIX}[A-Za-z0-9-]{1,32}/?$`);

/**
 * @param {object} deps
 * @param {string} deps.version
 * @param {number} deps.startedAt
 * @param {import('../config.js').Config} [deps.config]
 * @param {any} [deps.catalog]        the level catalog; without it there is no levels API
 * @param {any} [deps.metrics]        createServerMetrics() result
 * @param {import('pino').Logger} [deps.logger]
 * @param {() => { rooms: number, players: number }} [deps.stats]
 * @param {{ get: (id: string) => Promise<any> }} [deps.replays]  the replays (server/replays/)
 * @param {{ tables: (levelId: string) => Promise<any> }} [deps.records]  the records
 *   (server/records/)
 * @param {() => { ok: boolean } & Record<string, unknown>} [deps.health]  what /healthz adds:
 *   not ok (503) while a cluster node cannot reach Redis or drains
 * @returns {import('express').Express}
 */
export function createApp({
  version,
  startedAt,
  config,
  catalog,
  metrics,
  logger,
  stats,
  health,
  replays,
  records,
}) {
  const app = express();
  app.disable('x-powered-by');
  if (config?.trustProxy) app.set('trust proxy', true);
  const importMapHashes = collectImportMaps(`${root}client`).map(scriptHash);
  app.use(securityHeaders({ csp: pageCsp(importMapHashes) }));

  app.get('/healthz', (_req, res) => {
    res.setHeader('Cache-Control', 'no-store');
    const { ok = true, ...more } = health?.() ?? {};
    res.status(ok ? 200 : 503).json({
      status: ok ? 'ok' : 'unavailable',
      ...more,
      version,
      uptimeS: Math.round((Date.now() - startedAt) / 1000),
      ...(stats ? stats() : {}),
    });
  });

  if (metrics && config?.metricsEnabled) {
    app.get('/metrics', (_req, res) => {
      res.setHeader('Cache-Control', 'no-store');
      res.type('text/plain; version=0.0.4; charset=utf-8').send(metrics.registry.render());
    });
  }

  if (catalog && config && logger) {
    app.use(
      levelsApi({
        catalog,
        config,
        countUpload: (result) => metrics?.upload(result),
        now: () => Date.now(),
        clientIp: (req) => req.ip ?? req.socket.remoteAddress ?? 'unknown',
        logger,
      }),
    );
  }

  if (replays && logger) app.use(replaysApi({ replays, logger }));
  if (records && catalog && logger) {
    const levelExists = async (/** @type {string} */ id) => (await catalog.getLevel(id)) !== null;
    app.use(recordsApi({ records, levelExists, logger }));
  }

  app.use(guides({ root, logger }));

  // A share link opens the client, which reads the code from the path and joins (or says
  // that there is no such room).
  app.get(shareLink, (_req, res) => {
    res.sendFile(`${root}client/index.html`, { maxAge: 0 });
  });

  const pathParser = svgPathParserModule();
  app.get('/vendor/svg-path-parser.js', (_req, res) => {
    res.type('text/javascript').send(pathParser);
  });
  for (const { path, file } of esModulePackages()) {
    app.get(path, (_req, res) => {
      res.type('text/javascript').sendFile(file, { maxAge: 0 });
    });
  }

  const statics = { index: 'index.html', fallthrough: true, maxAge: 0 };
  app.use('/shared', express.static(`${root}shared`, statics));
  app.use('/shaders', express.static(`${root}shaders`, statics));
  app.use(
    '/vendor/three/addons',
    express.static(`${root}node_modules/three/examples/jsm`, statics),
  );
  app.use('/vendor/three', express.static(`${root}node_modules/three/build`, statics));
  app.use(express.static(`${root}client`, statics));
  // After the client's files (client/replay/*.js are the page's modules): /replay/ID.
  if (replays && logger) app.use(replayPage({ root, replays, logger }));

  // Not found: a page for a person's browser, JSON for programs (fetch and curl send */*).
  app.use((req, res) => {
    res.status(404);
    if (req.method === 'GET' && req.accepts(['json', 'html']) === 'html') {
      res.type('html').send(notFoundPage(req.path));
      return;
    }
    sendApiError(res, API_ERROR.NOT_FOUND, 'no such resource');
  });
  // Malformed requests (bad URI encoding, ...) get a JSON answer too, never a stack trace.
  app.use(
    /** @type {import('express').ErrorRequestHandler} */ (err, _req, res, _next) => {
      const status = Number(err.status ?? err.statusCode) || 500;
      if (status >= 500) {
        logger?.error({ event: 'http_error', err }, 'request failed');
        sendApiError(res, API_ERROR.INTERNAL, 'internal error');
      } else {
        sendApiError(res, API_ERROR.BAD_REQUEST, String(err.message ?? 'bad request'));
      }
    },
  );
  return app;
}

/** @param {string} path  the request's path (never trusted: escaped) */
function notFoundPage(path) {
  const share = path.startsWith(SHARE_PATH_PREFIX);
  const shown = escapeHtml(path.length > 80 ? `${path.slice(0, 80)}…` : path);
  return serverPage({
    title: 'Not found · Flagstick',
    bar: '<a href="/">← Flagstick</a>',
    body: share
      ? `<h1>This is not a room link</h1>
      <p>A share link ends in a room code of ${JOIN_CODE_LENGTH} letters and digits, like
      <code>${SHARE_PATH_PREFIX}K7M2QX</code>; this one is <code>${shown}</code>.</p>
      <p>Ask for the link again, or <a href="/">open Flagstick</a> and type the code.</p>`
      : `<h1>Not found</h1>
      <p>There is nothing at <code>${shown}</code> on this server.</p>
      <p><a href="/">Play Flagstick</a> or read <a href="${GUIDE_PATH}">how to make holes</a>.</p>`,
  });
}
