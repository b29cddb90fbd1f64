/**
 * Starts the real server (`node server/index.js`, with `npm start`'s flags) as a child
 * process on a free port and resolves once it logs that it is listening. Shared by the
 * integration and browser suites. Without a DATA_DIR it gets a fresh temporary one, removed
 * when it exits, so tests never write into the checkout.
 */
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { SERVER_NODE_FLAGS } from '../../server/node-flags.js';

const entry = fileURLToPath(new URL('../../server/index.js', import.meta.url));

/**
 * @param {Record<string, string>} [env]  extra environment variables
 * @param {{ timeoutMs?: number }} [options]
 * @returns {Promise<{ child: import('node:child_process').ChildProcess, port: number, url: string,
 *   logs: object[], stop: (signal?: NodeJS.Signals) => Promise<number | null> }>}
 */
export function spawnServer(env = {}, { timeoutMs = 15000 } = {}) {
  // Start-up is detected from the `listening` log line, which is logged at info.
  if (env.LOG_LEVEL && !['info', 'debug', 'trace'].includes(env.LOG_LEVEL)) {
    throw new Error(
      `spawnServer needs LOG_LEVEL info or lower to see "listening", got ${env.LOG_LEVEL}`,
    );
  }
  const ownDataDir = env.DATA_DIR ? null : mkdtempSync(join(tmpdir(), 'flagstick-data-'));
  const child = spawn(process.execPath, [...SERVER_NODE_FLAGS, entry], {
    env: {
      ...process.env,
      PORT: '0',
      HOST: '127.0.0.1',
      LOG_LEVEL: 'info',
      ...(ownDataDir ? { DATA_DIR: ownDataDir } : {}),
      ...env,
    },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  const logs = [];
  let stderr = '';
  child.stderr.on('data', (chunk) => (stderr += chunk));
  const exited = new Promise((resolve) =>
    child.once('close', (code) => {
      if (ownDataDir) rmSync(ownDataDir, { recursive: true, force: true });
      resolve(code);
    }),
  );

  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      reject(new Error(`server did not start in ${timeoutMs} ms; stderr: ${stderr}`));
    }, timeoutMs);
    let buffered = '';
    child.stdout.on('data', (chunk) => {
      buffered += chunk;
      let newline;
      while ((newline = buffered.indexOf('\n')) >= 0) {
        const line = buffered.slice(0, newline);
        buffered = buffered.slice(newline + 1);
        let entry;
        try {
          entry = JSON.parse(line);
        } catch {
          continue;
        }
        logs.push(entry);
        if (entry.event === 'listening') {
          clearTimeout(timer);
          const port = entry.port;
          resolve({
            child,
            port,
            url: `http://127.0.0.1:${port}`,
            logs,
            stop: (signal = 'SIGTERM') => {
              if (child.exitCode === null) child.kill(signal);
              return exited;
            },
          });
        }
      }
    });
    exited.then((code) => {
      clearTimeout(timer);
      reject(new Error(`server exited with code ${code} before listening; stderr: ${stderr}`));
    });
  });
}
