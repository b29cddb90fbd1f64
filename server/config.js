/**
 * Server configuration, read once from environment variables.
 *
 * Every option has an embedded default, so `npm start` needs no set-up. Each value is
 * checked here, at the boundary; the rest of the server trusts the frozen result.
 * docs/hosting.md lists every variable.
 */

/**
 * @typedef {object} Config
 * @property {number} port             TCP port to listen on (0 = any free port).
 * @property {string} host             Interface to bind.
 * @property {string} logLevel         pino level: fatal, error, warn, info, debug, trace, silent.
 * @property {number} shutdownGraceMs  How long a graceful shutdown waits for open connections.
 */

const LOG_LEVELS = ['fatal', 'error', 'warn', 'info', 'debug', 'trace', 'silent'];

/** Thrown for a bad environment variable; `variable` names it. */
export class ConfigError extends Error {
  /**
   * @param {string} variable
   * @param {string} message
   */
  constructor(variable, message) {
    super(`${variable}: ${message}`);
    this.name = 'ConfigError';
    this.variable = variable;
  }
}

/**
 * @param {Record<string, string | undefined>} env
 * @param {string} name
 * @param {number} fallback
 * @param {number} min
 * @param {number} max
 */
function integer(env, name, fallback, min, max) {
  const raw = env[name];
  if (raw === undefined || raw === '') return fallback;
  if (!/^\d+$/.test(raw.trim())) throw new ConfigError(name, `expected an integer, got "${raw}"`);
  const value = Number(raw);
  if (value < min || value > max) {
    throw new ConfigError(name, `must be between ${min} and ${max}, got ${value}`);
  }
  return value;
}

/**
 * Builds the configuration from an environment (normally `process.env`).
 * @param {Record<string, string | undefined>} env
 * @returns {Readonly<Config>}
 */
export function loadConfig(env) {
  const logLevel = (env.LOG_LEVEL ?? 'info').trim().toLowerCase();
  if (!LOG_LEVELS.includes(logLevel)) {
    throw new ConfigError(
      'LOG_LEVEL',
      `must be one of ${LOG_LEVELS.join(', ')}, got "${logLevel}"`,
    );
  }
  return Object.freeze({
    port: integer(env, 'PORT', 3000, 0, 65535),
    host: (env.HOST ?? '0.0.0.0').trim() || '0.0.0.0',
    logLevel,
    shutdownGraceMs: integer(env, 'SHUTDOWN_GRACE_MS', 5000, 0, 600000),
  });
}
