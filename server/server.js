/**
 * The server's lifecycle: open the level store, load the courses, build the HTTP app and
 * the WebSocket endpoint, listen, and close gracefully. Process concerns (signals, exit
 * codes) stay in index.js so tests can start and stop many servers in one process.
 */
import http from 'node:http';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { createApp } from './http/app.js';
import { createSocketServer } from './net/socket-server.js';
import { Registry } from './game/registry.js';
import { systemClock } from './game/clock.js';
import { openFileLevelStore } from './store/file-level-store.js';
import { createCatalog } from './levels/catalog.js';
import { createLevelWorkers, inlineLevelJobs } from './levels/level-jobs.js';
import { createServerMetrics } from './metrics.js';
import { fileEventLogs } from './game/event-log.js';
import { startClusterNode } from './cluster/cluster-node.js';
import { createRedisLevelStore } from './store/redis-level-store.js';
import { openFileReplayStore } from './store/file-replay-store.js';
import { createRedisReplayStore } from './store/redis-replay-store.js';
import { createReplays } from './replays/replays.js';
import { openFileRecordStore } from './store/file-record-store.js';
import { createRedisRecordStore } from './store/redis-record-store.js';
import { createRecords } from './records/records.js';

/**
 * Connections the kernel queues for this process before it accepts them (capped by the
 * kernel's net.core.somaxconn). Node's default, 511, overflows when the clients of a dead
 * cluster node all reconnect to the others at once, and every connection dropped there waits
 * for its client's SYN to be sent again (1 s, then 3 s, then 7 s): docs/hosting.md, Cluster.
 */
const LISTEN_BACKLOG = 4096;

const { version } = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8'));

/**
 * @typedef {object} RunningServer
 * @property {number} port         The port actually bound (useful with PORT=0).
 * @property {string} host
 * @property {() => Promise<void>} close  Closes sockets with 1001, stops accepting, waits for
 *   open requests up to the grace period.
 */

/**
 * @param {{ config: import('./config.js').Config, logger: import('pino').Logger,
 *   store?: import('./store/level-store.js').LevelStore,
 *   engines?: import('./levels/catalog.js').Engines & { simulateShot: Function },
 *   levelWorkerUrl?: URL, clock?: import('./game/clock.js').Clock }} deps
 *   `store` and `engines` default to the file store in DATA_DIR and shared/level + physics,
 *   `clock` (the rooms' and the records' time) to the system's.
 *   Uploads are checked on worker threads running server/levels/level-worker.js (or
 *   `levelWorkerUrl`, a module with the same jobs); with injected `engines` and no
 *   `levelWorkerUrl` they are checked in place.
 * @returns {Promise<RunningServer>}
 */
export async function startServer({
  config,
  logger,
  store,
  engines: injected,
  levelWorkerUrl,
  clock = systemClock,
}) {
  const engines = injected ?? (await import('./levels/engines.js')).engines;
  // REDIS_URL: one node of a cluster (server/cluster/); else one process on its own files.
  const cluster = config.redisUrl
    ? await startClusterNode({
        url: config.redisUrl,
        nodeId: config.nodeId,
        leaseMs: config.clusterLeaseMs,
        prefix: config.redisPrefix,
        log: logger,
      })
    : null;
  /** @type {ReturnType<typeof createServerMetrics> | null} */
  let metrics = null;
  const jobs =
    injected && !levelWorkerUrl
      ? inlineLevelJobs(engines)
      : createLevelWorkers({
          workers: config.levelWorkers,
          queueMax: config.levelQueueMax,
          jobTimeoutMs: config.levelJobTimeoutMs,
          memoryMb: config.levelWorkerMemoryMb,
          workerUrl: levelWorkerUrl,
          onSettled: (result) => metrics?.levelJob(result),
          log: logger,
        });
  const levelStore =
    store ??
    (cluster
      ? createRedisLevelStore({
          redis: cluster.redis,
          prefix: config.redisPrefix,
          log: logger,
        })
      : await openFileLevelStore(config.dataDir, { log: logger }));
  // The records first: the replay retention keeps the replays their tables point at.
  const records = createRecords({
    store: cluster
      ? createRedisRecordStore({ redis: cluster.redis, prefix: config.redisPrefix, log: logger })
      : await openFileRecordStore(config.dataDir, { log: logger }),
    now: clock.now,
    log: logger,
  });
  const retention = {
    perLevel: config.replaysPerLevel,
    maxBytes: config.replaysMaxBytes,
    kept: records.kept,
  };
  const replays = createReplays({
    store: cluster
      ? createRedisReplayStore({
          redis: cluster.redis,
          retention,
          prefix: config.redisPrefix,
          log: logger,
        })
      : await openFileReplayStore(config.dataDir, retention, { log: logger }),
    log: logger,
  });
  const catalog = await createCatalog({
    levelsDir: config.levelsDir,
    store: levelStore,
    engines,
    jobs,
    maxStoredLevels: config.maxStoredLevels,
    log: logger,
  });

  /** @type {ReturnType<typeof createSocketServer> | null} */
  let sockets = null;
  /** @type {Registry | null} */
  let registry = null;
  const stats = () => registry?.stats() ?? { rooms: 0, players: 0, connected: 0, spectators: 0 };
  metrics = createServerMetrics({
    stats,
    connections: () => sockets?.connectionCount ?? 0,
    levelJobs: () => jobs.stats(),
    cluster: cluster ?? undefined,
  });
  registry = new Registry({
    clock,
    limits: {
      maxPlayers: config.maxPlayers,
      maxSpectators: config.maxSpectators,
      reconnectGraceMs: config.reconnectGraceMs,
      emptyTtlMs: config.emptyRoomTtlMs,
      hostHandoverMs: config.hostHandoverMs,
      resumeGraceMs: config.turnResumeGraceMs,
      betweenHolesMs: config.betweenHolesMs,
    },
    maxRooms: config.maxRooms,
    simulate: timedSimulate(engines.simulateShot, (seconds) => metrics?.room.simulated(seconds)),
    eventLog:
      config.roomLogs && !cluster
        ? fileEventLogs(join(config.dataDir, 'rooms'), logger)
        : undefined,
    cluster: cluster ?? undefined,
    defaultCourse: () => catalog.defaultCourse(),
    // A hole's replay is stored, then its finishes counted for the records.
    onReplay: (replay, def, { at, identities }) =>
      replays
        .record(replay, def)
        ?.then(async (replayId) =>
          replayId === null
            ? null
            : { replayId, records: await records.record(replay, replayId, at, identities) },
        ) ?? null,
    metrics: metrics.room,
    log: logger,
  });
  cluster?.attach({ registry, catalog });

  const app = createApp({
    version,
    startedAt: Date.now(),
    config,
    catalog,
    metrics,
    logger,
    stats: () => {
      const s = stats();
      return { rooms: s.rooms, players: s.players };
    },
    replays,
    records,
    health: cluster
      ? () => ({
          ok: cluster.ready() && !cluster.draining,
          node: cluster.nodeId,
          redis: cluster.ready() ? 'up' : 'down',
          ...(cluster.ready() ? {} : { message: 'Redis (REDIS_URL) does not answer' }),
          ...(cluster.draining ? { draining: true } : {}),
        })
      : undefined,
  });
  const httpServer = http.createServer(app);
  sockets = createSocketServer({
    httpServer,
    registry,
    catalog,
    config,
    logger,
    metrics: metrics.socket,
    clock,
    cluster: cluster ?? undefined,
  });

  await new Promise((resolve, reject) => {
    httpServer.once('error', reject);
    httpServer.listen({ port: config.port, host: config.host, backlog: LISTEN_BACKLOG }, () => {
      httpServer.off('error', reject);
      resolve(undefined);
    });
  });
  const address = httpServer.address();
  const port = typeof address === 'object' && address ? address.port : config.port;
  logger.info(
    {
      event: 'listening',
      host: config.host,
      port,
      version,
      ...(cluster ? { node: cluster.nodeId, cluster: true } : {}),
      levels: (await catalog.listLevels()).length,
    },
    'Flagstick listening',
  );

  let closing = null;
  const close = () => {
    closing ??= (async () => {
      const force = setTimeout(() => httpServer.closeAllConnections(), config.shutdownGraceMs);
      force.unref();
      const httpClosed = new Promise((resolve) => httpServer.close(() => resolve(undefined)));
      httpServer.closeIdleConnections();
      // A cluster node hands its rooms over first: its clients resume on the other nodes.
      await cluster?.drain();
      await sockets?.close(Math.min(2000, config.shutdownGraceMs));
      registry?.disposeAll();
      await cluster?.close();
      await jobs.close(); // a level check still running is answered 503 and its worker stopped
      await records.store.close?.();
      await httpClosed;
      clearTimeout(force);
      logger.info({ event: 'closed' }, 'Flagstick stopped');
    })();
    return closing;
  };
  return { port, host: config.host, close };
}

/**
 * The physics with its cost measured for /metrics: the room itself reads no clock but the
 * injected one.
 * @param {Function} simulate
 * @param {(seconds: number) => void} observe
 * @returns {any}
 */
function timedSimulate(simulate, observe) {
  return (/** @type {any[]} */ ...args) => {
    const began = performance.now();
    try {
      return simulate(...args);
    } finally {
      observe((performance.now() - began) / 1000);
    }
  };
}
