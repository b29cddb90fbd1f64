/**
 * Heavy levels against the server: `node bench/load-heavy.js`.
 *
 * Two costs a large uploaded hole puts on the server's one event loop, each measured against
 * the way it was paid before, in the same run:
 *   1. Checking the upload: the real server (startServer, real loader and physics) takes a
 *      valid hole with a 19,000-segment wall while another thread asks /healthz every 10 ms:
 *      the longest /healthz wait and the event loop's longest delay during the upload, with
 *      the checks on the level workers (now) and in place (before, LEVEL_WORKERS had no say).
 *   2. Answering `sync`: a room on that hole answers 15 syncs; the time per answer with the
 *      hole's JSON cached per hole (now) and with the whole snapshot stringified per answer
 *      (before).
 * It writes its section of docs/bench/server.md (after the load benchmark's, which
 * `npm run bench:load` keeps), with the machine, the command and the date.
 *
 *   node bench/load-heavy.js [--segments 19000] [--rounds 5] [--out docs/bench/server.md]
 */
import { readFileSync, writeFileSync, mkdtempSync, rmSync, existsSync } from 'node:fs';
import { tmpdir, cpus, totalmem, release, platform, loadavg } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { monitorEventLoopDelay, performance } from 'node:perf_hooks';
import { Worker } from 'node:worker_threads';
import pino from 'pino';
import { loadConfig } from '../server/config.js';
import { startServer } from '../server/server.js';
import { engines } from '../server/levels/engines.js';
import { checkLevel } from '../server/levels/prepare.js';
import { Room } from '../server/game/room.js';
import { encodeMessage } from '../shared/protocol.js';
import { holeSvg, zigzag } from '../tests/integration/helpers/svg.js';

const root = fileURLToPath(new URL('../', import.meta.url));
export const SECTION_MARKER =
  '<!-- bench/load-heavy.js: generated below, kept by bench/load.js -->';

/** @param {string[]} argv */
function parseArgs(argv) {
  const options = { segments: 19000, rounds: 5, out: join(root, 'docs/bench/server.md') };
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, '');
    if (!(key in options) || argv[i + 1] === undefined) throw new Error(`bad option ${argv[i]}`);
    options[key] = key === 'out' ? argv[i + 1] : Number(argv[i + 1]);
  }
  return options;
}

/**
 * A thread that asks /healthz every 10 ms and, told to stop, answers every wait in ms
 * (its first message says it is running).
 */
const PROBER = `
const { parentPort, workerData } = require('node:worker_threads');
const waits = [];
let stop = false;
parentPort.once('message', () => (stop = true));
(async () => {
  for (let first = true; !stop; first = false) {
    const t = performance.now();
    await fetch(workerData.url + '/healthz').then((r) => r.arrayBuffer());
    if (first) parentPort.postMessage('running');
    else waits.push(performance.now() - t);
    await new Promise((resolve) => setTimeout(resolve, 10));
  }
  parentPort.postMessage(waits);
})();
`;

/** @param {number[]} values */
const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

/**
 * Uploads one heavy hole to a fresh server while asking /healthz every 10 ms.
 * @param {'workers' | 'in place'} mode
 * @param {string} svg
 */
async function uploadWhileProbing(mode, svg) {
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-bench-heavy-'));
  const config = loadConfig({
    PORT: '0',
    HOST: '127.0.0.1',
    DATA_DIR: dir,
    LEVEL_WORKERS: '1',
    UPLOADS_PER_IP_PER_HOUR: '0',
  });
  const server = await startServer({
    config,
    logger: pino({ level: 'silent' }),
    // Injected engines without a worker module: the checks run in place, as before.
    ...(mode === 'in place' ? { engines } : {}),
  });
  const url = `http://127.0.0.1:${server.port}`;
  try {
    const loop = monitorEventLoopDelay({ resolution: 5 });
    loop.enable();
    // The prober is a thread of its own, so it measures how long /healthz waits even while
    // this thread's event loop is blocked.
    const prober = new Worker(PROBER, { eval: true, workerData: { url } });
    await new Promise((resolve) => prober.once('message', resolve)); // first answer
    const send = async (/** @type {string} */ body) => {
      const started = performance.now();
      const res = await fetch(`${url}/api/levels`, {
        method: 'POST',
        headers: { 'content-type': 'image/svg+xml' },
        body,
      });
      return { status: res.status, ms: performance.now() - started };
    };
    // The first upload starts the level worker; the second finds it running.
    const first = await send(svg);
    const second = await send(svg.replace('<title>', '<title>Again '));
    loop.disable();
    prober.postMessage('stop');
    const waits = await new Promise((resolve) => prober.once('message', resolve));
    return {
      mode,
      statuses: [first.status, second.status],
      uploadMs: first.ms,
      warmUploadMs: second.ms,
      healthzMaxMs: Math.max(...waits),
      healthzCount: waits.length,
      loopMaxMs: loop.max / 1e6,
    };
  } finally {
    await server.close();
    rmSync(dir, { recursive: true, force: true });
  }
}

/**
 * The time one `sync` answer costs the room, with the hole text cached (now) and with the
 * snapshot stringified whole (before), on a room playing `def`.
 * @param {any} def
 * @param {number} rounds
 */
function syncCost(def, rounds) {
  let sent = 0;
  const conn = { send: (/** @type {string} */ text) => (sent = text.length), close() {} };
  const clock = {
    now: () => Date.now(),
    setTimeout: (/** @type {any} */ fn, /** @type {number} */ ms) => setTimeout(fn, ms),
    clearTimeout: (/** @type {any} */ t) => clearTimeout(t),
  };
  const room = new Room({
    code: 'BENCH2',
    clock,
    limits: {
      maxPlayers: 8,
      maxSpectators: 8,
      reconnectGraceMs: 1000,
      emptyTtlMs: 60000,
      hostHandoverMs: 1000,
      betweenHolesMs: 1000,
    },
    course: { id: null, name: 'Heavy', holes: [def] },
    simulate: () => ({ x: 0, y: 0, t: 0, outcome: 'rest', hash: null }),
    newSecret: () => 'secret',
  });
  room.join(conn, { name: 'Ada' });
  room.handle(conn, { type: 'start' });
  const snapshotObject = room.snapshot(); // what the room used to stringify per sync
  const now = [];
  const before = [];
  for (let r = 0; r < rounds; r += 1) {
    let t = performance.now();
    for (let i = 0; i < 15; i += 1) room.handle(conn, { type: 'sync' });
    now.push((performance.now() - t) / 15);
    t = performance.now();
    for (let i = 0; i < 15; i += 1) {
      conn.send(
        encodeMessage({ type: 'snapshot', room: { ...snapshotObject, serverTime: Date.now() } }),
      );
    }
    before.push((performance.now() - t) / 15);
  }
  room.dispose();
  return { bytes: sent, nowMs: median(now), beforeMs: median(before) };
}

async function main() {
  const options = parseArgs(process.argv.slice(2));
  const startedAt = new Date();
  const svg = holeSvg({ title: 'Heavy', extraWalls: zigzag(options.segments) });
  const checked = checkLevel(engines, Buffer.from(svg), 'heavy.svg');
  if (!checked.ok) throw new Error(`the heavy hole does not load: ${checked.errors[0]?.message}`);
  const segments = JSON.parse(checked.worldText).segments.length;

  const uploads = [];
  for (let r = 0; r < options.rounds; r += 1) {
    // A different title each time: a new file, never a duplicate.
    for (const mode of /** @type {const} */ (['workers', 'in place'])) {
      uploads.push(await uploadWhileProbing(mode, svg.replace('Heavy', `Heavy ${r} ${mode}`)));
    }
  }
  const by = (mode, key) => median(uploads.filter((u) => u.mode === mode).map((u) => u[key]));
  const measures = (mode) => ({
    healthzMaxMs: by(mode, 'healthzMaxMs'),
    loopMaxMs: by(mode, 'loopMaxMs'),
    uploadMs: by(mode, 'uploadMs'),
    warmUploadMs: by(mode, 'warmUploadMs'),
  });
  const def = {
    levelId: 'u-heavy',
    name: 'Heavy',
    par: 3,
    physics: checked.physics,
    world: checked.world,
    worldText: checked.worldText,
  };
  const sync = syncCost(def, options.rounds);

  const result = {
    segments,
    bytes: Buffer.byteLength(svg),
    workers: measures('workers'),
    inPlace: measures('in place'),
    statuses: [...new Set(uploads.flatMap((u) => u.statuses))],
    sync,
    load: loadavg(),
  };
  console.log(JSON.stringify(result));
  const command = `node bench/load-heavy.js ${process.argv.slice(2).join(' ')}`.trim();
  writeSection(options.out, section(result, options, command, startedAt));
  console.log(`wrote ${options.out}`);
}

/**
 * @param {any} r
 * @param {{ rounds: number }} options
 * @param {string} command
 * @param {Date} date
 */
function section(r, options, command, date) {
  const f = (/** @type {number} */ n, digits = 1) => n.toFixed(digits);
  const cpu = cpus();
  return `${SECTION_MARKER}

## Heavy levels

Generated by \`node bench/load-heavy.js\` (\`bench/load-heavy.js\`); do not edit by hand.

- **Date:** ${date.toISOString()}
- **Command:** \`${command}\`
- **Machine:** ${cpu.length} × ${cpu[0]?.model ?? 'unknown CPU'}, ${f(totalmem() / 2 ** 30)} GiB RAM,
  ${platform()} ${release()}, Node.js ${process.version}; load average at the end
  ${r.load.map((l) => f(l, 2)).join(' / ')}. Shared cores: compare the two columns of one
  run, not runs.
- **Set-up:** a valid hole of ${f(r.bytes / 1024)} KB whose wall has ${r.segments} segments
  (a zig-zag polyline). Medians of ${options.rounds} rounds, each on a fresh server in this
  process (real loader and physics, \`LEVEL_WORKERS=1\`) taking two new copies one after the
  other (the first starts the level worker, the second finds it running), while another
  thread asks /healthz every 10 ms. Upload answers: ${r.statuses.join(', ')}.

| upload of the heavy hole                 | level workers (now) | in place (before) | before ÷ now |
| ---------------------------------------- | ------------------- | ----------------- | ------------ |
| longest /healthz wait during the upload  | ${f(r.workers.healthzMaxMs)} ms | ${f(r.inPlace.healthzMaxMs)} ms | ${f(r.inPlace.healthzMaxMs / r.workers.healthzMaxMs)} |
| longest event-loop delay                 | ${f(r.workers.loopMaxMs)} ms | ${f(r.inPlace.loopMaxMs)} ms | ${f(r.inPlace.loopMaxMs / r.workers.loopMaxMs)} |
| first upload answered after              | ${f(r.workers.uploadMs)} ms | ${f(r.inPlace.uploadMs)} ms | ${f(r.inPlace.uploadMs / r.workers.uploadMs, 2)} |
| second upload answered after             | ${f(r.workers.warmUploadMs)} ms | ${f(r.inPlace.warmUploadMs)} ms | ${f(r.inPlace.warmUploadMs / r.workers.warmUploadMs, 2)} |

| one \`sync\` answer on that hole (${f(r.sync.bytes / 1024)} KB)  | hole text cached (now) | snapshot stringified (before) | before ÷ now |
| ---------------------------------------------------- | ---------------------- | ----------------------------- | ------------ |
| event-loop time per answer (median of ${options.rounds} × 15) | ${f(r.sync.nowMs, 2)} ms | ${f(r.sync.beforeMs, 2)} ms | ${f(r.sync.beforeMs / r.sync.nowMs)} |

With the workers the event loop only receives the finished level: its geometry and world
definition as JSON text, its compiled world as typed arrays whose buffers are moved, not
copied. The check itself runs beside the game; the first upload also waits for the worker to
start and for its code to warm up, and a check in a worker is slower than in place on a
machine whose two cores are shared (the prober, the server and the worker compete for them).
A \`sync\` still sends the whole snapshot, which is why it is also limited per connection
(\`WS_SYNC_BURST\`, \`WS_SYNC_INTERVAL_MS\`).
`;
}

/**
 * Replaces this benchmark's section at the end of the report (or appends it).
 * @param {string} path
 * @param {string} text
 */
function writeSection(path, text) {
  const current = existsSync(path) ? readFileSync(path, 'utf8') : '';
  const at = current.indexOf(SECTION_MARKER);
  const head = (at >= 0 ? current.slice(0, at) : current).replace(/\s*$/, '\n\n');
  writeFileSync(path, `${head.trim() ? head : ''}${text}`);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  main().catch((err) => {
    console.error(err);
    process.exitCode = 1;
  });
}
