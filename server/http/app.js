/**
 * The HTTP application: static client, shared modules for the browser, health.
 *
 * The browser gets `shared/`, `shaders/` and three.js as plain files; pages map
 * the bare specifiers with an inline import map:
 *   { "imports": { "three": "/vendor/three/three.module.js",
 *                  "three/addons/": "/vendor/three/addons/", "@shared/": "/shared/",
 *                  "svg-path-parser": "/vendor/svg-path-parser.js" } }
 */
import express from 'express';
import { fileURLToPath } from 'node:url';
import { securityHeaders, pageCsp, scriptHash } from './security.js';
import { collectImportMaps } from './inline-scripts.js';
import { svgPathParserModule } from './vendor.js';

const root = fileURLToPath(new URL('../../', import.meta.url));

/**
 * @param {{ version: string, startedAt: number }} info
 * @returns {import('express').Express}
 */
export function createApp({ version, startedAt }) {
  const app = express();
  app.disable('x-powered-by');
  const importMapHashes = collectImportMaps(`${root}client`).map(scriptHash);
  app.use(securityHeaders({ csp: pageCsp(importMapHashes) }));

  app.get('/healthz', (_req, res) => {
    res.json({ status: 'ok', version, uptimeS: Math.round((Date.now() - startedAt) / 1000) });
  });

  const pathParser = svgPathParserModule();
  app.get('/vendor/svg-path-parser.js', (_req, res) => {
    res.type('text/javascript').send(pathParser);
  });

  const statics = { index: 'index.html', fallthrough: true, maxAge: 0 };
  app.use('/shared', express.static(`${root}shared`, statics));
  app.use('/shaders', express.static(`${root}shaders`, statics));
  app.use(
    '/vendor/three/addons',
    express.static(`${root}node_modules/three/examples/jsm`, statics),
  );
  app.use('/vendor/three', express.static(`${root}node_modules/three/build`, statics));
  app.use(express.static(`${root}client`, statics));

  app.use((_req, res) => {
    res.status(404).json({ error: { code: 'NOT_FOUND', message: 'no such resource' } });
  });
  return app;
}
