import { availableParallelism } from 'node:os';
import { loadConfig, ConfigError } from '../../server/config.js';

describe('loadConfig', () => {
  test('gives the embedded defaults for an empty environment', () => {
    const config = loadConfig({}, { cwd: '/srv/golf' });
    expect(config).toEqual({
      port: 3000,
      host: '0.0.0.0',
      logLevel: 'info',
      shutdownGraceMs: 5000,
      dataDir: '/srv/golf/data',
      levelsDir: expect.stringMatching(/levels$/),
      publicUrl: null,
      trustProxy: false,
      maxPlayers: 8,
      maxSpectators: 16,
      maxRooms: 10000,
      reconnectGraceMs: 120000,
      emptyRoomTtlMs: 300000,
      hostHandoverMs: 10000,
      turnResumeGraceMs: 10000,
      roomLogs: false,
      betweenHolesMs: 5000,
      wsMaxMessagesPerS: 20,
      wsHeartbeatMs: 30000,
      wsSlowReaderBytes: 1048576,
      wsMaxPerIp: 64,
      allowedOrigins: [],
      roomsPerIpPerMin: 10,
      joinFailuresPerIpPerMin: 10,
      uploadsEnabled: true,
      uploadMaxBytes: 524288,
      uploadsPerIpPerHour: 30,
      maxStoredLevels: 10000,
      levelWorkers: Math.max(1, Math.min(4, availableParallelism() - 1)),
      levelQueueMax: 16,
      levelJobTimeoutMs: 10000,
      levelWorkerMemoryMb: 512,
      wsSyncBurst: 3,
      wsSyncIntervalMs: 5000,
      metricsEnabled: true,
      replaysPerLevel: 1000,
      replaysMaxBytes: 268435456,
      redisUrl: null,
      nodeId: expect.stringMatching(new RegExp(`-${process.pid}$`)),
      redisPrefix: 'flagstick:',
      clusterLeaseMs: 3000,
    });
  });

  test('REDIS_URL makes a cluster node, named by NODE_ID (by default host and pid)', () => {
    const config = loadConfig({
      REDIS_URL: ' redis://cache.internal:6380/2 ',
      NODE_ID: 'golf-1',
      REDIS_PREFIX: 'golf:',
      CLUSTER_LEASE_MS: '1500',
    });
    expect(config).toMatchObject({
      redisUrl: 'redis://cache.internal:6380/2',
      nodeId: 'golf-1',
      redisPrefix: 'golf:',
      clusterLeaseMs: 1500,
    });
    expect(loadConfig({ REDIS_URL: 'rediss://h:1' }).redisUrl).toBe('rediss://h:1');
    expect(loadConfig({}).nodeId).toMatch(/^[A-Za-z0-9._-]+$/);
  });

  test('every variable documented in docs/hosting.md is read, and every one read is documented', async () => {
    const { readFileSync } = await import('node:fs');
    const docs = readFileSync(new URL('../../docs/hosting.md', import.meta.url), 'utf8');
    const source = readFileSync(new URL('../../server/config.js', import.meta.url), 'utf8');
    const read = new Set(
      [...source.matchAll(/\(env, '([A-Z_]+)'|env\.([A-Z_]+)/g)].map((m) => m[1] ?? m[2]),
    );
    // The variables' tables are those of "## Configuration" (the API's error codes, in their own
    // table further on, look the same).
    const section = docs.slice(docs.indexOf('\n## Configuration'), docs.indexOf('\n## Endpoints'));
    const documented = new Set([...section.matchAll(/^\| `([A-Z_]+)`/gm)].map((m) => m[1]));
    expect([...read].sort()).toEqual([...documented].sort());
  });

  test('reads directories relative to the working directory, and the share-link origin', () => {
    const config = loadConfig(
      { DATA_DIR: 'var/golf', PUBLIC_URL: 'https://golf.example.org/some/path' },
      { cwd: '/srv' },
    );
    expect(config.dataDir).toBe('/srv/var/golf');
    expect(config.publicUrl).toBe('https://golf.example.org');
  });

  test('reads booleans and lists', () => {
    const config = loadConfig({
      UPLOADS_ENABLED: 'off',
      TRUST_PROXY: 'yes',
      ALLOWED_ORIGINS: 'https://a.example, http://b.example:8080',
    });
    expect(config.uploadsEnabled).toBe(false);
    expect(config.trustProxy).toBe(true);
    expect(config.allowedOrigins).toEqual(['https://a.example', 'http://b.example:8080']);
  });

  test('reads PORT and HOST', () => {
    const config = loadConfig({ PORT: '8080', HOST: '127.0.0.1' });
    expect(config.port).toBe(8080);
    expect(config.host).toBe('127.0.0.1');
  });

  test('reads the level-check and sync settings', () => {
    expect(
      loadConfig({
        LEVEL_WORKERS: '2',
        LEVEL_QUEUE_MAX: '0',
        LEVEL_JOB_TIMEOUT_MS: '1',
        LEVEL_WORKER_MEMORY_MB: '64',
        WS_SYNC_BURST: '1',
        WS_SYNC_INTERVAL_MS: '0',
      }),
    ).toMatchObject({
      levelWorkers: 2,
      levelQueueMax: 0,
      levelJobTimeoutMs: 1,
      levelWorkerMemoryMb: 64,
      wsSyncBurst: 1,
      wsSyncIntervalMs: 0,
    });
  });

  test.each([
    ['PORT', 'abc', /PORT: expected an integer/],
    ['PORT', '70000', /PORT: must be between 0 and 65535/],
    ['PORT', '-1', /PORT: expected an integer/],
    ['LOG_LEVEL', 'loud', /LOG_LEVEL: must be one of/],
    ['MAX_PLAYERS', '9', /MAX_PLAYERS: must be between 1 and 8/],
    ['MAX_PLAYERS', '0', /MAX_PLAYERS: must be between 1 and 8/],
    ['UPLOADS_ENABLED', 'maybe', /UPLOADS_ENABLED: expected true or false/],
    ['PUBLIC_URL', 'golf.example.org', /PUBLIC_URL: expected an absolute/],
    ['PUBLIC_URL', 'ftp://golf.example.org', /PUBLIC_URL: expected an http/],
    ['ALLOWED_ORIGINS', 'nope', /ALLOWED_ORIGINS: expected an absolute/],
    ['LEVEL_WORKERS', '0', /^LEVEL_WORKERS: must be between 1 and 64/],
    ['LEVEL_WORKERS', '65', /^LEVEL_WORKERS: must be between 1 and 64/],
    ['LEVEL_QUEUE_MAX', '-1', /^LEVEL_QUEUE_MAX: expected an integer/],
    ['LEVEL_JOB_TIMEOUT_MS', '0', /^LEVEL_JOB_TIMEOUT_MS: must be between 1/],
    ['LEVEL_WORKER_MEMORY_MB', '32', /^LEVEL_WORKER_MEMORY_MB: must be between 64/],
    ['WS_SYNC_BURST', '0', /^WS_SYNC_BURST: must be between 1/],
    ['WS_SYNC_INTERVAL_MS', 'soon', /^WS_SYNC_INTERVAL_MS: expected an integer/],
    ['REDIS_URL', 'localhost:6379', /^REDIS_URL: must start with redis:\/\/ or rediss:\/\//],
    ['REDIS_URL', 'http://localhost:6379', /^REDIS_URL: must start with redis:\/\//],
    ['REDIS_URL', 'redis://', /^REDIS_URL: must be a URL like redis:\/\/host:6379/],
    ['NODE_ID', 'node 1', /^NODE_ID: must be 1 to 100 letters/],
    ['REDIS_PREFIX', 'a b', /^REDIS_PREFIX: must be 1 to 64/],
    ['CLUSTER_LEASE_MS', '100', /^CLUSTER_LEASE_MS: must be between 200/],
  ])('rejects %s=%s with an error naming the variable', (name, value, message) => {
    expect(() => loadConfig({ [name]: value })).toThrow(ConfigError);
    expect(() => loadConfig({ [name]: value })).toThrow(message);
  });

  test('returns a frozen object', () => {
    expect(Object.isFrozen(loadConfig({}))).toBe(true);
  });
});
