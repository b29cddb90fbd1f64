/**
 * The server's lifecycle: build the HTTP app, listen, and close gracefully.
 * Process concerns (signals, exit codes) stay in index.js so tests can start and
 * stop many servers in one process.
 */
import http from 'node:http';
import { readFileSync } from 'node:fs';
import { createApp } from './http/app.js';

const { version } = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8'));

/**
 * @typedef {object} RunningServer
 * @property {number} port         The port actually bound (useful with PORT=0).
 * @property {string} host
 * @property {() => Promise<void>} close  Stops accepting, waits for open requests up to the grace period.
 */

/**
 * @param {{ config: import('./config.js').Config, logger: import('pino').Logger }} deps
 * @returns {Promise<RunningServer>}
 */
export async function startServer({ config, logger }) {
  const app = createApp({ version, startedAt: Date.now() });
  const httpServer = http.createServer(app);

  await new Promise((resolve, reject) => {
    httpServer.once('error', reject);
    httpServer.listen(config.port, config.host, () => {
      httpServer.off('error', reject);
      resolve(undefined);
    });
  });
  const address = httpServer.address();
  const port = typeof address === 'object' && address ? address.port : config.port;
  logger.info({ event: 'listening', host: config.host, port, version }, 'Flagstick listening');

  let closing = null;
  const close = () => {
    closing ??= new Promise((resolve) => {
      const force = setTimeout(() => httpServer.closeAllConnections(), config.shutdownGraceMs);
      force.unref();
      httpServer.close(() => {
        clearTimeout(force);
        logger.info({ event: 'closed' }, 'Flagstick stopped');
        resolve(undefined);
      });
      httpServer.closeIdleConnections();
    });
    return closing;
  };
  return { port, host: config.host, close };
}
