/**
 * A redis-server for bench/cluster.js: started in a session of its own (setsid, as a service
 * runs), so that its pid is ours to read CPU from (/proc) and it competes for the cores as
 * a service would. Persistence as docker-compose.cluster.yml runs it: an append-only file
 * flushed every second (`--appendonly yes --appendfsync everysec`), in a temporary directory.
 * (tests/helpers/redis-server.js is the tests' own; bench/ does not import tests/helpers.)
 */
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { freePort } from './proc-stats.js';

const BINARY = process.env.REDIS_SERVER_BIN ?? 'redis-server';

/**
 * @param {{ timeoutMs?: number }} [options]
 * @returns {Promise<{ url: string, port: number, pid: number, version: string,
 *   child: import('node:child_process').ChildProcess, stop: () => Promise<void> }>}
 */
export async function startRedisServer({ timeoutMs = 10_000 } = {}) {
  const found = spawnSync(BINARY, ['--version'], { encoding: 'utf8' });
  if (found.error || found.status !== 0) {
    throw new Error(
      `bench:cluster needs redis-server ("${BINARY}" did not run: ${found.error?.message ?? found.stderr}); ` +
        'install it with `apt-get install redis-server`, or set REDIS_SERVER_BIN',
    );
  }
  const version = /v=(\S+)/.exec(found.stdout)?.[1] ?? 'unknown';
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-bench-redis-'));
  const port = await freePort();
  const args = [
    ...['--port', String(port), '--bind', '127.0.0.1', '--dir', dir, '--save', ''],
    ...['--appendonly', 'yes', '--appendfsync', 'everysec', '--loglevel', 'notice'],
  ];
  const child = spawn(BINARY, args, { stdio: ['ignore', 'pipe', 'pipe'], detached: true });
  let output = '';
  await new Promise((resolve, reject) => {
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      reject(new Error(`redis-server did not start in ${timeoutMs} ms: ${output}`));
    }, timeoutMs);
    const onData = (/** @type {Buffer} */ chunk) => {
      output += chunk;
      if (output.includes('Ready to accept connections')) {
        clearTimeout(timer);
        resolve(undefined);
      }
    };
    child.stdout?.on('data', onData);
    child.stderr?.on('data', onData);
    child.once('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`redis-server exited with ${code} before it was ready: ${output}`));
    });
  });
  // Its later notices are not read; the pipes are drained so that it never blocks on them.
  child.stdout?.resume();
  child.stderr?.resume();
  return {
    url: `redis://127.0.0.1:${port}`,
    port,
    pid: /** @type {number} */ (child.pid),
    version,
    child,
    async stop() {
      if (child.exitCode === null && child.signalCode === null) {
        const exited = new Promise((resolve) => child.once('exit', resolve));
        child.kill('SIGTERM');
        const force = setTimeout(() => child.kill('SIGKILL'), 5000);
        await exited;
        clearTimeout(force);
      }
      rmSync(dir, { recursive: true, force: true });
    },
  };
}
