/**
 * One game server process for bench/cluster.js: `node server/index.js` of a checkout (with
 * `npm start`'s flags, server/node-flags.js), in a session of its own (setsid, as systemd or
 * Docker start a service: Linux then shares the cores between it, the bots and the other
 * services), its JSON log lines (pino, stdout and stderr) written to a file, with a
 * temporary DATA_DIR.
 */
import { spawn } from 'node:child_process';
import { mkdtempSync, openSync, closeSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { freePort } from './proc-stats.js';
import { SERVER_NODE_FLAGS } from '../server/node-flags.js';

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/**
 * The node flags a bench's server runs with: `npm start`'s, then `extra` (a run's own),
 * then diagnostics: BENCH_SERVER_NODE_ARGS (e.g. "--cpu-prof", or "--v8-pool-size=4" to
 * compare) go to node in every run. Later flags win.
 * @param {string[]} [extra]
 * @returns {string[]}
 */
export function serverNodeArgs(extra = []) {
  const diagnostics = (process.env.BENCH_SERVER_NODE_ARGS ?? '').split(/\s+/).filter(Boolean);
  return [...SERVER_NODE_FLAGS, ...extra, ...diagnostics];
}

/**
 * @param {object} options
 * @param {string} options.root  the checkout whose server/index.js runs
 * @param {Record<string, string>} options.env  added to this process's environment
 * @param {string} options.logFile  where its output goes
 * @param {number} [options.startTimeoutMs]
 */
export async function startServerProcess({ root, env, logFile, startTimeoutMs = 20_000 }) {
  const port = await freePort();
  const dataDir = mkdtempSync(join(tmpdir(), 'flagstick-bench-data-'));
  const out = openSync(logFile, 'a');
  const child = spawn(process.execPath, [...serverNodeArgs(), join(root, 'server/index.js')], {
    env: { ...process.env, PORT: String(port), HOST: '127.0.0.1', DATA_DIR: dataDir, ...env },
    stdio: ['ignore', out, out],
    detached: true, // a session of its own (setsid), hence its own scheduling group
  });
  closeSync(out); // the child has its own copy
  const url = `http://127.0.0.1:${port}`;
  const until = Date.now() + startTimeoutMs;
  for (;;) {
    if (child.exitCode !== null) {
      throw new Error(`server exited with ${child.exitCode}: ${readFileSync(logFile, 'utf8')}`);
    }
    try {
      if ((await fetch(`${url}/healthz`)).ok) break;
    } catch {
      // not listening yet
    }
    if (Date.now() > until) throw new Error(`server not healthy after ${startTimeoutMs} ms`);
    await sleep(100);
  }
  const exited = new Promise((resolve) =>
    child.once('exit', (code, signal) => resolve(code ?? signal)),
  );
  return {
    child,
    pid: /** @type {number} */ (child.pid),
    url,
    logFile,
    /** Resolves with the exit code (or the signal's name) once the process has gone. */
    exited,
    get alive() {
      return child.exitCode === null && child.signalCode === null;
    },
    /** SIGKILL: the process dies at once, as in a crash or an OOM kill. */
    kill() {
      child.kill('SIGKILL');
      return exited;
    },
    /** SIGTERM (a graceful stop), then its DATA_DIR goes. */
    async stop() {
      if (this.alive) child.kill('SIGTERM');
      const force = setTimeout(() => child.kill('SIGKILL'), 15_000);
      const code = await exited;
      clearTimeout(force);
      rmSync(dataDir, { recursive: true, force: true });
      return code;
    },
  };
}

/**
 * The lines of a server's log file (pino JSON lines) with this `event`, in order.
 * @param {string} logFile
 * @param {string} event
 * @returns {Array<Record<string, any>>}
 */
export function logEvents(logFile, event) {
  let text;
  try {
    text = readFileSync(logFile, 'utf8');
  } catch {
    return [];
  }
  const needle = `"event":"${event}"`;
  /** @type {Array<Record<string, any>>} */
  const found = [];
  for (const line of text.split('\n')) {
    if (!line.includes(needle)) continue;
    try {
      const entry = JSON.parse(line);
      if (entry.event === event) found.push(entry);
    } catch {
      // not a line of pino's: logProblems counts it
    }
  }
  return found;
}

/**
 * The warnings and errors in a server's log file (pino JSON lines, level 40 and above),
 * counted by their `event`, with the first line of each kind.
 * @param {string} logFile
 * @param {{ fromMs?: number, untilMs?: number }} [during]  only lines whose `time` (epoch ms)
 *   is in [fromMs, untilMs); a line that is not JSON counts in every span
 * @returns {Array<{ event: string, level: number, count: number, first: string }>}
 */
export function logProblems(logFile, { fromMs = -Infinity, untilMs = Infinity } = {}) {
  /** @type {Map<string, { event: string, level: number, count: number, first: string }>} */
  const kinds = new Map();
  let text;
  try {
    text = readFileSync(logFile, 'utf8');
  } catch {
    return [];
  }
  for (const line of text.split('\n')) {
    if (!line.trim()) continue;
    let entry;
    try {
      entry = JSON.parse(line);
    } catch {
      entry = { level: 50, event: 'not-json', msg: line };
    }
    if (!(entry.level >= 40)) continue;
    if (entry.time < fromMs || entry.time >= untilMs) continue;
    const event = String(entry.event ?? entry.msg ?? 'unknown');
    const known = kinds.get(event);
    if (known) known.count += 1;
    else kinds.set(event, { event, level: entry.level, count: 1, first: line.slice(0, 400) });
  }
  return [...kinds.values()].sort((a, b) => b.count - a.count);
}
