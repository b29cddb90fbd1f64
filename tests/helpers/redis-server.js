/**
 * A real `redis-server` (Debian's package, installed by tools/setup-test.sh) for the tests
 * that need Redis: started on a free loopback port with no persistence, in a temporary
 * directory, and stopped again. It can be stopped and started again on the same port, for
 * the tests of what happens while Redis is away. A missing redis-server is a failure that
 * says how to install it, never a skip.
 */
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const BINARY = process.env.REDIS_SERVER_BIN ?? 'redis-server';

/** A port that was free a moment ago (the kernel's choice for port 0). */
function freePort() {
  return new Promise((resolve, reject) => {
    const probe = createServer();
    probe.once('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const address = probe.address();
      const port = typeof address === 'object' && address ? address.port : 0;
      probe.close(() => resolve(port));
    });
  });
}

/**
 * @param {{ timeoutMs?: number, persist?: boolean }} [options]  persist: an append-only file
 *   written at every command, so that what was stored survives a stop and a start
 * @returns {Promise<{ url: string, port: number, stop: () => Promise<void>,
 *   start: () => Promise<void>, close: () => Promise<void> }>}
 *   stop: SIGTERM, and wait for it to exit (the port stays reserved for start);
 *   start: again on the same port (empty, unless persist); close: stop and remove its directory
 */
export async function startRedis({ timeoutMs = 10_000, persist = false } = {}) {
  const found = spawnSync(BINARY, ['--version'], { encoding: 'utf8' });
  if (found.error || found.status !== 0) {
    throw new Error(
      `the tests need Debian's redis-server ("${BINARY}" did not run: ${found.error?.message ?? found.stderr}); ` +
        'install it with `apt-get install redis-server`, or run `sh tools/setup-test.sh`',
    );
  }
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-redis-'));
  const port = await freePort();
  /** @type {import('node:child_process').ChildProcess | null} */
  let child = null;

  const start = () =>
    new Promise((resolve, reject) => {
      const args = [
        '--port',
        String(port),
        '--bind',
        '127.0.0.1',
        '--save',
        '',
        '--appendonly',
        persist ? 'yes' : 'no',
        '--appendfsync',
        'always',
        '--dir',
        dir,
        '--loglevel',
        'notice',
      ];
      const proc = spawn(BINARY, args, { stdio: ['ignore', 'pipe', 'pipe'] });
      child = proc;
      let output = '';
      const timer = setTimeout(() => {
        proc.kill('SIGKILL');
        reject(new Error(`redis-server did not start in ${timeoutMs} ms: ${output}`));
      }, timeoutMs);
      const onData = (/** @type {Buffer} */ chunk) => {
        output += chunk;
        if (output.includes('Ready to accept connections')) {
          clearTimeout(timer);
          resolve(undefined);
        }
      };
      proc.stdout?.on('data', onData);
      proc.stderr?.on('data', onData);
      proc.once('exit', (code) => {
        clearTimeout(timer);
        reject(new Error(`redis-server exited with ${code} before it was ready: ${output}`));
      });
    });

  const stop = async () => {
    const proc = child;
    child = null;
    if (!proc || proc.exitCode !== null) return;
    const exited = new Promise((resolve) => proc.once('exit', resolve));
    proc.kill('SIGTERM');
    const force = setTimeout(() => proc.kill('SIGKILL'), 5000);
    await exited;
    clearTimeout(force);
  };

  await start();
  return {
    url: `redis://127.0.0.1:${port}`,
    port,
    stop,
    start,
    async close() {
      await stop();
      rmSync(dir, { recursive: true, force: true });
    },
  };
}
