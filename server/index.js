/**
 * `npm start`: runs Flagstick on embedded defaults. Configuration comes from the
 * environment (see server/config.js and docs/hosting.md).
 */
import { loadConfig, ConfigError } from './config.js';
import { createLogger } from './log.js';
import { startServer } from './server.js';

let config;
try {
  config = loadConfig(process.env);
} catch (err) {
  if (!(err instanceof ConfigError)) throw err;
  process.stderr.write(`flagstick: bad configuration: ${err.message}\n`);
  process.exit(2);
}

const logger = createLogger(config.logLevel);

// Signal handlers go in before the server listens, so a signal that arrives during
// start-up still ends in a graceful shutdown rather than the default abrupt exit.
/** @type {NodeJS.Signals | null} */
let stopSignal = null;
/** @type {(() => Promise<void>) | null} */
let closeServer = null;

/** @param {NodeJS.Signals} signal */
async function shutdown(signal) {
  if (stopSignal) return;
  stopSignal = signal;
  if (!closeServer) return; // start-up finishes first, then shuts down
  logger.info({ event: 'shutdown', signal }, 'shutting down');
  await closeServer();
  process.exit(0);
}
process.on('SIGINT', shutdown);
process.on('SIGTERM', shutdown);

try {
  const server = await startServer({ config, logger });
  closeServer = server.close;
} catch (err) {
  // A busy port, an unreadable DATA_DIR, a broken install: say which, then exit 1.
  logger.fatal(
    { event: 'start_failed', err, host: config.host, port: config.port },
    `cannot start: ${err instanceof Error ? err.message : String(err)}`,
  );
  process.exit(1);
}
if (stopSignal) {
  const signal = stopSignal;
  stopSignal = null;
  await shutdown(signal);
}
