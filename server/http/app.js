/**
 * The HTTP application: static client, shared modules for the browser, health.
 */
import express from 'express';
import { fileURLToPath } from 'node:url';
import { securityHeaders, pageCsp } from './security.js';

const root = fileURLToPath(new URL('../../', import.meta.url));

/**
 * @param {{ version: string, startedAt: number }} info
 * @returns {import('express').Express}
 */
export function createApp({ version, startedAt }) {
  const app = express();
  app.disable('x-powered-by');
  app.use(securityHeaders({ csp: pageCsp() }));

  app.get('/healthz', (_req, res) => {
    res.json({ status: 'ok', version, uptimeS: Math.round((Date.now() - startedAt) / 1000) });
  });

  const statics = { index: 'index.html', fallthrough: true, maxAge: 0 };
  app.use('/shared', express.static(`${root}shared`, statics));
  app.use('/vendor/three', express.static(`${root}node_modules/three/build`, statics));
  app.use(express.static(`${root}client`, statics));

  app.use((_req, res) => {
    res.status(404).json({ error: { code: 'NOT_FOUND', message: 'no such resource' } });
  });
  return app;
}
