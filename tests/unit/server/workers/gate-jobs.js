/**
 * Level jobs for the server's tests that hold a check for as long as the test wants: a file
 * containing `<!--gate:PATH-->` is checked (with the fake engines) only once PATH exists, and
 * `<!--gate:never-->` never is. The worker thread is blocked meanwhile, as it would be by a
 * genuinely heavy level, without the test depending on how fast this machine is.
 */
import { existsSync } from 'node:fs';
import { serveJobs } from '../../../../server/levels/worker-runtime.js';
import { checkLevel, sanitizeLevel } from '../../../../server/levels/prepare.js';
import { fakeEngines } from '../fake-engines.js';

const engines = fakeEngines();
const sleeper = new Int32Array(new SharedArrayBuffer(4));

/** @param {Uint8Array} bytes */
function waitForGate(bytes) {
  const gate = /<!--gate:([^>]*?)-->/.exec(Buffer.from(bytes).toString('utf8'))?.[1];
  if (!gate) return;
  while (gate === 'never' || !existsSync(gate)) Atomics.wait(sleeper, 0, 0, 2);
}

serveJobs({
  prepare({ bytes, fileName }, progress) {
    progress({ stage: 'level', bytes: bytes.byteLength });
    waitForGate(bytes);
    return { result: checkLevel(engines, bytes, fileName) };
  },
  sanitize({ bytes }) {
    return { result: sanitizeLevel(engines, bytes) };
  },
});
