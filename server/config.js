/**
 * Server configuration, read once from environment variables.
 *
 * Every option has an embedded default, so `npm start` needs no set-up. Each value is
 * checked here, at the boundary; the rest of the server trusts the frozen result.
 * docs/hosting.md lists every variable.
 */
import { resolve } from 'node:path';
import { availableParallelism, hostname } from 'node:os';
import { fileURLToPath } from 'node:url';
import { LIMITS } from '../shared/protocol.js';
import { LIMITS as LEVEL_LIMITS } from '../shared/level/limits.js';

const repoRoot = fileURLToPath(new URL('../', import.meta.url));

/**
 * @typedef {object} Config
 * @property {number} port               TCP port to listen on (0 = any free port).
 * @property {string} host               Interface to bind.
 * @property {string} logLevel           pino level: fatal, error, warn, info, debug, trace, silent.
 * @property {number} shutdownGraceMs    How long a graceful shutdown waits for open connections.
 * @property {string} dataDir            Uploaded levels live here (absolute path).
 * @property {string} levelsDir          The built-in courses (absolute path).
 * @property {string | null} publicUrl   Origin for share links, e.g. https://golf.example.org.
 * @property {boolean} trustProxy        Take the client address from X-Forwarded-For.
 * @property {number} maxPlayers         Seats per room, 1 to 8.
 * @property {number} maxSpectators      Spectators per room.
 * @property {number} maxRooms           Rooms per process.
 * @property {number} reconnectGraceMs   How long a dropped player's seat is kept.
 * @property {number} emptyRoomTtlMs     How long a room with no connection lives.
 * @property {number} hostHandoverMs     How long a dropped host keeps the role.
 * @property {number} turnResumeGraceMs  How long a dropped player is still waited for (a reload):
 *   their turn is kept and the hole does not end without them.
 * @property {boolean} roomLogs          Write each room's event log to DATA_DIR/rooms/.
 * @property {number} betweenHolesMs     Pause between the end of a hole and the next.
 * @property {number} wsMaxMessagesPerS  Flood limit per connection (close 4008 above).
 * @property {number} wsHeartbeatMs      Ping interval; a peer silent for one interval is dropped.
 * @property {number} wsSlowReaderBytes  Send buffer above which a connection is closed (4009).
 * @property {number} wsMaxPerIp         Open connections per address (0 = no limit).
 * @property {string[]} allowedOrigins   WebSocket Origins allowed (empty = any).
 * @property {number} roomsPerIpPerMin   Rooms one address may create per minute (0 = no limit).
 * @property {number} joinFailuresPerIpPerMin  Unknown join codes one address may try per minute.
 * @property {boolean} uploadsEnabled    Whether POST /api/levels accepts uploads.
 * @property {number} uploadMaxBytes     Largest level upload.
 * @property {number} uploadsPerIpPerHour  Uploads per address per hour (0 = no limit).
 * @property {number} maxStoredLevels    Uploads kept at most; further uploads get 507.
 * @property {number} levelWorkers       Worker threads that check levels (1 to 64).
 * @property {number} levelQueueMax      Level checks waiting for a worker; more get 503.
 * @property {number} levelJobTimeoutMs  Longest one level check may run (422 above).
 * @property {number} levelWorkerMemoryMb  Heap limit of each level worker (422 above).
 * @property {number} wsSyncBurst        `sync` messages one connection may send at once.
 * @property {number} wsSyncIntervalMs   Then one `sync` per this long (0 = no limit).
 * @property {boolean} metricsEnabled    Whether GET /metrics answers.
 * @property {number} replaysPerLevel    Replays kept per level (the oldest go first).
 * @property {number} replaysMaxBytes    Replays kept in all, in bytes.
 * @property {string | null} redisUrl    REDIS_URL: run as one node of a cluster on this Redis.
 * @property {string} nodeId             NODE_ID: this process's name in the cluster.
 * @property {string} redisPrefix        REDIS_PREFIX: what every key in Redis starts with.
 * @property {number} clusterLeaseMs     How long a node and its rooms stay owned unrenewed:
 *   a hung node's rooms are adopted by the others after about this long (a killed node's
 *   sooner: server/cluster/presence.js).
 */

/** The largest level file the loader reads: the upload limit's default and its ceiling. */
const LEVEL_BYTES = LEVEL_LIMITS.maxBytes;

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
 * @param {Record<string, string | undefined>} env
 * @param {string} name
 * @param {boolean} fallback
 */
function boolean(env, name, fallback) {
  const raw = env[name];
  if (raw === undefined || raw.trim() === '') return fallback;
  const text = raw.trim().toLowerCase();
  if (['1', 'true', 'yes', 'on'].includes(text)) return true;
  if (['0', 'false', 'no', 'off'].includes(text)) return false;
  throw new ConfigError(name, `expected true or false, got "${raw}"`);
}

/**
 * @param {Record<string, string | undefined>} env
 * @param {string} name
 */
function origin(env, name) {
  const raw = env[name]?.trim();
  if (!raw) return null;
  let url;
  try {
    url = new URL(raw);
  } catch {
    throw new ConfigError(name, `expected an absolute http(s) URL, got "${raw}"`);
  }
  if (url.protocol !== 'http:' && url.protocol !== 'https:') {
    throw new ConfigError(name, `expected an http or https URL, got "${raw}"`);
  }
  return url.origin;
}

/** One core stays with the event loop; a few workers are plenty for uploads. */
/**
 * REDIS_URL: a redis:// or rediss:// URL, or null when unset.
 * @param {Record<string, string | undefined>} env
 */
function redisUrl(env) {
  const text = env.REDIS_URL?.trim();
  if (!text) return null;
  let url;
  try {
    url = new URL(text);
  } catch {
    throw new ConfigError('REDIS_URL', `must be a URL like redis://host:6379, got "${text}"`);
  }
  if (url.protocol !== 'redis:' && url.protocol !== 'rediss:') {
    throw new ConfigError('REDIS_URL', `must start with redis:// or rediss://, got "${text}"`);
  }
  if (!url.hostname) {
    throw new ConfigError(
      'REDIS_URL',
      `must be a URL like redis://host:6379 (no host in "${text}")`,
    );
  }
  return text;
}

/**
 * NODE_ID: letters, digits and . _ - (it names Redis keys), by default hostname-pid.
 * @param {Record<string, string | undefined>} env
 */
function nodeId(env) {
  const text =
    env.NODE_ID?.trim() || `${hostname()}-${process.pid}`.replace(/[^A-Za-z0-9._-]/g, '_');
  if (!/^[A-Za-z0-9._-]{1,100}$/.test(text)) {
    throw new ConfigError(
      'NODE_ID',
      `must be 1 to 100 letters, digits, ".", "_" or "-", got "${text}"`,
    );
  }
  return text;
}

/**
 * REDIS_PREFIX: one Redis may hold several deployments (server/cluster/keys.js).
 * @param {Record<string, string | undefined>} env
 */
function redisPrefix(env) {
  const text = env.REDIS_PREFIX?.trim() || 'flagstick:';
  if (!/^[A-Za-z0-9:._-]{1,64}$/.test(text)) {
    throw new ConfigError(
      'REDIS_PREFIX',
      `must be 1 to 64 letters, digits, ":", ".", "_" or "-", got "${text}"`,
    );
  }
  return text;
}

function defaultLevelWorkers() {
  return Math.max(1, Math.min(4, availableParallelism() - 1));
}

/**
 * Builds the configuration from an environment (normally `process.env`).
 * @param {Record<string, string | undefined>} env
 * @param {{ cwd?: string }} [options]  relative directories resolve against cwd
 * @returns {Readonly<Config>}
 */
export function loadConfig(env, { cwd = process.cwd() } = {}) {
  const logLevel = (env.LOG_LEVEL ?? 'info').trim().toLowerCase();
  if (!LOG_LEVELS.includes(logLevel)) {
    throw new ConfigError(
      'LOG_LEVEL',
      `must be one of ${LOG_LEVELS.join(', ')}, got "${logLevel}"`,
    );
  }
  const allowedOrigins = (env.ALLOWED_ORIGINS ?? '')
    .split(',')
    .map((s) => s.trim())
    .filter(Boolean)
    .map((text) => origin({ ALLOWED_ORIGINS: text }, 'ALLOWED_ORIGINS'));
  return Object.freeze({
    port: integer(env, 'PORT', 3000, 0, 65535),
    host: (env.HOST ?? '0.0.0.0').trim() || '0.0.0.0',
    logLevel,
    shutdownGraceMs: integer(env, 'SHUTDOWN_GRACE_MS', 5000, 0, 600000),
    dataDir: resolve(cwd, env.DATA_DIR?.trim() || 'data'),
    levelsDir: resolve(cwd, env.LEVELS_DIR?.trim() || `${repoRoot}levels`),
    publicUrl: origin(env, 'PUBLIC_URL'),
    trustProxy: boolean(env, 'TRUST_PROXY', false),
    maxPlayers: integer(env, 'MAX_PLAYERS', LIMITS.maxPlayers, 1, LIMITS.maxPlayers),
    maxSpectators: integer(env, 'MAX_SPECTATORS', 16, 0, 1000),
    maxRooms: integer(env, 'MAX_ROOMS', 10000, 1, 1000000),
    reconnectGraceMs: integer(env, 'RECONNECT_GRACE_MS', 120000, 0, 86400000),
    emptyRoomTtlMs: integer(env, 'EMPTY_ROOM_TTL_MS', 300000, 0, 86400000),
    hostHandoverMs: integer(env, 'HOST_HANDOVER_MS', 10000, 0, 3600000),
    turnResumeGraceMs: integer(env, 'TURN_RESUME_GRACE_MS', 10000, 0, 600000),
    roomLogs: boolean(env, 'ROOM_LOGS', false),
    betweenHolesMs: integer(env, 'BETWEEN_HOLES_MS', 5000, 0, 600000),
    wsMaxMessagesPerS: integer(env, 'WS_MAX_MESSAGES_PER_S', LIMITS.maxMessagesPerS, 1, 100000),
    wsHeartbeatMs: integer(env, 'WS_HEARTBEAT_MS', 30000, 100, 3600000),
    wsSlowReaderBytes: integer(env, 'WS_SLOW_READER_BYTES', 1048576, 1024, 1073741824),
    wsMaxPerIp: integer(env, 'WS_MAX_PER_IP', 64, 0, 1000000),
    allowedOrigins: /** @type {string[]} */ (allowedOrigins),
    roomsPerIpPerMin: integer(env, 'ROOMS_PER_IP_PER_MIN', 10, 0, 1000000),
    joinFailuresPerIpPerMin: integer(env, 'JOIN_FAILURES_PER_IP_PER_MIN', 10, 0, 1000000),
    uploadsEnabled: boolean(env, 'UPLOADS_ENABLED', true),
    // Never above what the level loader reads (shared/level/limits.js): a larger body could
    // only be refused after it was received.
    uploadMaxBytes: integer(env, 'UPLOAD_MAX_BYTES', LEVEL_BYTES, 1024, LEVEL_BYTES),
    uploadsPerIpPerHour: integer(env, 'UPLOADS_PER_IP_PER_HOUR', 30, 0, 1000000),
    maxStoredLevels: integer(env, 'MAX_STORED_LEVELS', 10000, 1, 10000000),
    levelWorkers: integer(env, 'LEVEL_WORKERS', defaultLevelWorkers(), 1, 64),
    levelQueueMax: integer(env, 'LEVEL_QUEUE_MAX', 16, 0, 10000),
    levelJobTimeoutMs: integer(env, 'LEVEL_JOB_TIMEOUT_MS', 10000, 1, 600000),
    levelWorkerMemoryMb: integer(env, 'LEVEL_WORKER_MEMORY_MB', 512, 64, 16384),
    wsSyncBurst: integer(env, 'WS_SYNC_BURST', LIMITS.syncBurst, 1, 1000),
    wsSyncIntervalMs: integer(env, 'WS_SYNC_INTERVAL_MS', LIMITS.syncIntervalMs, 0, 3600000),
    metricsEnabled: boolean(env, 'METRICS_ENABLED', true),
    replaysPerLevel: integer(env, 'REPLAYS_PER_LEVEL', 1000, 1, 10000000),
    replaysMaxBytes: integer(env, 'REPLAYS_MAX_BYTES', 268435456, 65536, 1099511627776),
    redisUrl: redisUrl(env),
    nodeId: nodeId(env),
    redisPrefix: redisPrefix(env),
    clusterLeaseMs: integer(env, 'CLUSTER_LEASE_MS', 3000, 200, 60000),
  });
}
