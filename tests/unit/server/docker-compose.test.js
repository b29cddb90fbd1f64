/**
 * The compose files, read as Docker Compose reads them (no Docker engine runs here): the
 * one-server file and the cluster's (docker-compose.cluster.yml with deploy/haproxy.cfg).
 * Their services, ports, volumes, health checks and environment are checked against what
 * the server reads (server/config.js) and what the balancer sends where.
 */
import { readFileSync, existsSync } from 'node:fs';
import { parse } from 'yaml';
import { loadConfig } from '../../../server/config.js';

const root = new URL('../../../', import.meta.url);
const read = (path) => readFileSync(new URL(path, root), 'utf8');
const configSource = read('server/config.js');

/** The port a healthcheck's fetch or request goes to. */
const checkedPort = (service) => {
  const text = service.healthcheck.test.join(' ');
  return Number(/127\.0\.0\.1:(\d+)\//.exec(text)?.[1] ?? /127\.0\.0\.1\/(\d+)/.exec(text)?.[1]);
};

/**
 * Every variable a service sets is one the server reads (a misspelt name would be ignored
 * in silence), and the server accepts its value.
 * @param {Record<string, string>} environment
 */
function checkEnvironment(environment) {
  for (const name of Object.keys(environment)) {
    expect([
      name,
      configSource.includes(`'${name}'`) || configSource.includes(`env.${name}`),
    ]).toEqual([name, true]);
  }
  return loadConfig(environment);
}

describe('docker-compose.yml (one server)', () => {
  const compose = parse(read('docker-compose.yml'));
  const service = compose.services.flagstick;

  test('runs the image on embedded defaults, with no Redis, and checks its health', () => {
    const config = checkEnvironment(service.environment);
    expect(config.redisUrl).toBeNull();
    expect(service.ports).toEqual([`${config.port}:${config.port}`]);
    expect(checkedPort(service)).toBe(config.port);
    expect(service.volumes).toEqual([`flagstick-data:${config.dataDir}`]);
    expect(Object.keys(compose.volumes)).toEqual(['flagstick-data']);
  });
});

describe('docker-compose.cluster.yml', () => {
  const compose = parse(read('docker-compose.cluster.yml'));
  const { redis, flagstick, haproxy } = compose.services;
  const haproxyCfg = read('deploy/haproxy.cfg');
  const lines = haproxyCfg
    .split('\n')
    .map((l) => l.trim())
    .filter((l) => l && !l.startsWith('#'));

  test('has Redis, three Flagstick replicas and a load balancer, each with a health check', () => {
    expect(Object.keys(compose.services).sort()).toEqual(['flagstick', 'haproxy', 'redis']);
    for (const service of Object.values(compose.services)) {
      expect(service.healthcheck.test.length).toBeGreaterThan(1);
      expect(service.restart).toBe('unless-stopped');
    }
    expect(flagstick.deploy.replicas).toBe(3);
    expect(redis.image).toMatch(/^redis:7/);
    expect(haproxy.image).toMatch(/^haproxy:/);
  });

  test('Redis keeps an append-only file on a volume', () => {
    const args = redis.command.join(' ');
    expect(args).toMatch(/--appendonly yes/);
    expect(redis.volumes).toEqual(['redis-data:/data']);
    expect(Object.keys(compose.volumes)).toEqual(['redis-data']);
    expect(redis.healthcheck.test).toEqual(['CMD', 'redis-cli', 'ping']);
  });

  test('each replica is a cluster node on that Redis, behind the proxy, and waits for Redis', () => {
    const config = checkEnvironment(flagstick.environment);
    const url = new URL(/** @type {string} */ (config.redisUrl));
    expect([url.protocol, url.hostname, url.port]).toEqual(['redis:', 'redis', '6379']);
    expect(flagstick.environment.NODE_ID).toBeUndefined(); // unique per container by default
    expect(config.trustProxy).toBe(true);
    expect(flagstick.ports).toBeUndefined(); // reached only through the balancer
    expect(checkedPort(flagstick)).toBe(config.port);
    expect(flagstick.depends_on.redis.condition).toBe('service_healthy');
    // Time to drain (hand the rooms over) before Docker kills it.
    expect(Number(/^(\d+)s$/.exec(flagstick.stop_grace_period)?.[1]) * 1000).toBeGreaterThan(
      config.shutdownGraceMs,
    );
  });

  test('HAProxy balances round-robin over every replica, with no stickiness, checking /healthz', () => {
    const config = loadConfig(flagstick.environment);
    expect(haproxy.volumes).toEqual(['./deploy/haproxy.cfg:/usr/local/etc/haproxy/haproxy.cfg:ro']);
    expect(existsSync(new URL('deploy/haproxy.cfg', root))).toBe(true);
    const [published, inside] = haproxy.ports[0].split(':').map(Number);
    expect(published).toBe(8080);
    expect(lines).toContain(`bind :${inside}`);
    expect(lines).toContain('mode http');
    expect(lines).toContain('balance roundrobin');
    expect(lines.filter((l) => /^(stick|cookie|balance (source|uri|hdr))/.test(l))).toEqual([]);
    const template = lines.find((l) => l.startsWith('server-template'))?.split(/\s+/) ?? [];
    expect(template.slice(1, 4)).toEqual([
      'node',
      String(flagstick.deploy.replicas),
      `flagstick:${config.port}`,
    ]);
    expect(template).toContain('check');
    expect(lines).toContain('option httpchk GET /healthz');
    expect(lines).toContain('http-check expect status 200');
    expect(lines.some((l) => /^timeout tunnel \d+[smh]$/.test(l))).toBe(true);
    const monitor = lines.find((l) => l.startsWith('monitor-uri'))?.split(/\s+/)[1];
    expect(haproxy.healthcheck.test.join(' ')).toContain(`GET ${monitor} `);
    expect(checkedPort(haproxy)).toBe(inside);
  });
});
