/**
 * Starts the real server object in this process, on a free loopback port, with the fake
 * engines, an in-memory store and a temporary built-in course, for tests of the socket and
 * HTTP layers.
 */
import { mkdtempSync, mkdirSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import pino from 'pino';
import { loadConfig } from '../../../server/config.js';
import { startServer } from '../../../server/server.js';
import { createMemoryLevelStore } from '../../../server/store/level-store.js';
import { fakeEngines } from './fake-engines.js';

/**
 * @param {Record<string, string>} [env]
 * @param {Parameters<typeof fakeEngines>[0]} [engineOptions]
 * @param {{ levelWorkerUrl?: URL }} [options]  level checks on worker threads running this
 *   module (by default they run in place, with the fake engines)
 */
export async function startInProcess(env = {}, engineOptions = {}, { levelWorkerUrl } = {}) {
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-test-'));
  mkdirSync(join(dir, 'levels', 'mini'), { recursive: true });
  writeFileSync(
    join(dir, 'levels', 'mini', 'course.json'),
    JSON.stringify({
      name: 'Mini',
      holes: [
        { file: 'one.svg', par: 2 },
        { file: 'two.svg', par: 3 },
      ],
    }),
  );
  writeFileSync(join(dir, 'levels', 'mini', 'one.svg'), '<svg><title>One</title></svg>');
  writeFileSync(join(dir, 'levels', 'mini', 'two.svg'), '<svg><title>Two</title></svg>');
  const config = loadConfig({
    PORT: '0',
    HOST: '127.0.0.1',
    LEVELS_DIR: join(dir, 'levels'),
    DATA_DIR: join(dir, 'data'),
    BETWEEN_HOLES_MS: '50',
    ...env,
  });
  const store = createMemoryLevelStore();
  const server = await startServer({
    config,
    logger: pino({ level: 'silent' }),
    store,
    engines: fakeEngines(engineOptions),
    levelWorkerUrl,
  });
  const url = `http://127.0.0.1:${server.port}`;
  return {
    url,
    store,
    async stop() {
      await server.close();
      rmSync(dir, { recursive: true, force: true });
    },
  };
}
