/**
 * Cluster benchmark: `npm run bench:cluster`, writes docs/bench/cluster.md.
 *
 * On this machine: one redis-server (bench/redis-process.js) and three game server
 * processes on it (`REDIS_URL=... NODE_ID=nodeN node server/index.js`, each in its own
 * session as a service runs: bench/server-process.js), and the bots in worker threads of
 * this process (bench/cluster-bots.js), in rooms of 4 whose player k of room r connects to
 * node (k + r) % 3: the creator's node owns the room, and every room has players on all
 * three processes. It measures, over steady windows after the ramp-up:
 *   - players held, shots accepted per second;
 *   - shot-to-broadcast latency p50 / p99 / max, apart for receivers on the process that
 *     owns the room and for receivers on another (their broadcast relayed through Redis);
 *   - CPU of the three nodes and of Redis (from /proc), per player;
 * and, in the same run, the single-process baseline at the same load per process: a server
 * without REDIS_URL holding players / 3 (bench/load.js's set-up, on these bots).
 *
 * Then, under load, it kills one node with SIGKILL and reports: the rooms it owned (to
 * recover), those a live node owns again (`room:CODE` in Redis) with every player resumed,
 * the seconds from the kill to the last player's welcome by room, and, from every room's
 * stream read back (bench/stream-check.js), shots lost (seen accepted, not in the log) and
 * shots applied twice (in the log twice, or a resumed welcome whose strokes differ from the
 * log's). A last window measures the two nodes left with every player.
 *
 *   node bench/cluster.js [--players 15000] [--duration-s 40] [--warmup-s 15] [--windows 2]
 *                         [--start-spread-s 60] [--after-s 10] [--recovery-timeout-s 30]
 *                         [--interval-s 8]
 *                         [--workers 4] [--probes 6] [--kill-node 3] [--baseline yes|no]
 *                         [--server-root DIR] [--levels-dir levels] [--out docs/bench/cluster.md]
 *
 * Each room's host starts its game at a random moment within `--start-spread-s` of the room
 * filling (about one hole's length by default), so that in the windows the rooms are at every
 * point of their holes, as a real population's are; `--start-spread-s 0` starts them all at
 * once, and their holes then end in step.
 *
 * `--server-root DIR` runs the server of another checkout (e.g. a clean `git worktree` of
 * HEAD while this one has changes); the report names the version it ran. The nodes' logs
 * (LOG_LEVEL=info, the default) are kept in a temporary directory named at the end: the
 * report counts their warnings and errors by event, and reads when each room was adopted
 * (`room_adopted`).
 */
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { loadavg, tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { performance } from 'node:perf_hooks';
import { Worker } from 'node:worker_threads';
import Redis from 'ioredis';
import { redisKeys } from '../server/cluster/keys.js';
import { processStats, scheduling } from './proc-stats.js';
import { summary } from './percentiles.js';
import { startRedisServer } from './redis-process.js';
import { startServerProcess, serverNodeArgs, logEvents, logProblems } from './server-process.js';
import { clusterReport } from './cluster-report.js';

const root = fileURLToPath(new URL('../', import.meta.url));
const NODES = 3;

/** @param {string[]} argv */
function parseArgs(argv) {
  const options = {
    players: 15000,
    roomSize: 4,
    intervalS: 8,
    startSpreadS: 60,
    durationS: 40,
    warmupS: 15,
    windows: 2,
    afterS: 10,
    recoveryTimeoutS: 30,
    workers: 4,
    probes: 6,
    killNode: 3,
    baseline: 'yes',
    serverRoot: root,
    levelsDir: join(root, 'levels'),
    out: join(root, 'docs/bench/cluster.md'),
  };
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, '').replace(/-([a-z])/g, (_, c) => c.toUpperCase());
    const value = argv[i + 1];
    if (!(key in options) || value === undefined) {
      throw new Error(`unknown or incomplete option ${argv[i]}`);
    }
    const o = /** @type {Record<string, any>} */ (options);
    if (typeof o[key] === 'number') {
      o[key] = Number(value);
      if (!Number.isFinite(o[key]) || o[key] < 0) throw new Error(`${argv[i]}: a number >= 0`);
    } else if (key === 'baseline') o[key] = value;
    else o[key] = resolve(value);
  }
  if (!(options.players >= options.roomSize * NODES)) {
    throw new Error(`--players: at least ${options.roomSize * NODES} (a room per node)`);
  }
  if (!['yes', 'no'].includes(options.baseline)) throw new Error('--baseline: yes or no');
  if (!(options.killNode >= 1 && options.killNode <= NODES)) {
    throw new Error(`--kill-node: 1 to ${NODES}`);
  }
  if (!(options.windows >= 1 && options.workers >= 1)) {
    throw new Error('--windows, --workers: at least 1');
  }
  return options;
}

const sleep = (/** @type {number} */ ms) => new Promise((r) => setTimeout(r, ms));

/**
 * From the end of the ramp-up to the first window: every room has started by the end of the
 * spread (a room starts within `startSpreadS` of filling, and the last filled at the end of
 * the ramp-up), then the warm-up.
 * @param {{ startSpreadS: number, warmupS: number }} options
 */
const warmupMs = ({ startSpreadS, warmupS }) => (startSpreadS + warmupS) * 1000;
const epochMs = () => performance.timeOrigin + performance.now();

/** @param {string} text */
function log(text) {
  process.stderr.write(`[bench:cluster] ${text}\n`);
}

/** Every process started here, stopped whatever happens (they run in sessions of their own). */
/** @type {Array<{ child: import('node:child_process').ChildProcess }>} */
const started = [];
function killAll() {
  for (const { child } of started) {
    if (child.exitCode === null && child.signalCode === null) child.kill('SIGKILL');
  }
}

/** @param {string} url */
async function scrapeMetrics(url) {
  /** @type {Record<string, number>} */
  const values = {};
  try {
    const text = await (await fetch(`${url}/metrics`)).text();
    for (const line of text.split('\n')) {
      if (!line || line.startsWith('#')) continue;
      const space = line.lastIndexOf(' ');
      values[line.slice(0, space)] = Number(line.slice(space + 1));
    }
  } catch {
    // a dead node
  }
  return values;
}

/**
 * The bots, in worker threads, whole rooms each.
 * @param {ReturnType<typeof parseArgs>} options
 * @param {string[]} urls  one per node
 * @param {number} rooms
 * @param {string | null} redisUrl
 */
async function startBots(options, urls, rooms, redisUrl) {
  const count = Math.min(options.workers, rooms);
  let first = 0;
  const workers = Array.from({ length: count }, (_, i) => {
    const share = Math.floor(rooms / count) + (i < rooms % count ? 1 : 0);
    const worker = new Worker(new URL('./cluster-bots.js', import.meta.url), {
      workerData: {
        urls,
        firstRoom: first,
        rooms: share,
        roomSize: options.roomSize,
        intervalS: options.intervalS,
        startSpreadS: options.startSpreadS,
        probesPerNode: Math.ceil(options.probes / count),
        redisUrl,
      },
    });
    first += share;
    worker.on('error', (err) => {
      log(`bot worker failed: ${err.stack ?? err}`);
      killAll();
      process.exit(2);
    });
    return worker;
  });
  /**
   * Sends `msg` (if any) to every worker and resolves with their answers of type `answer`.
   * @param {Record<string, any> | null} msg
   * @param {string} answer
   * @returns {Promise<any[]>}
   */
  const askAll = (msg, answer) =>
    Promise.all(
      workers.map(
        (worker) =>
          new Promise((resolveAnswer) => {
            const onMessage = (/** @type {any} */ reply) => {
              if (reply.type !== answer) return;
              worker.off('message', onMessage);
              resolveAnswer(reply);
            };
            worker.on('message', onMessage);
            if (msg) worker.postMessage(msg);
          }),
      ),
    );
  const rampStart = performance.now();
  const ready = await askAll(null, 'ready');
  return {
    workers,
    askAll,
    connected: ready.reduce((n, r) => n + r.players, 0),
    rampS: (performance.now() - rampStart) / 1000,
    /** @param {Record<string, any>} msg */
    tell(msg) {
      for (const w of workers) w.postMessage(msg);
    },
    async close() {
      await askAll({ type: 'close' }, 'closed');
      await Promise.all(workers.map((w) => w.terminate()));
    },
  };
}

/**
 * Redis's own counters: commands processed so far, memory used.
 * @param {Redis | null} redis
 */
async function redisInfo(redis) {
  if (!redis) return { commands: NaN, usedMemoryBytes: NaN };
  const text = await redis.info();
  const field = (/** @type {string} */ name) =>
    Number(new RegExp(`^${name}:(\\d+)`, 'm').exec(text)?.[1] ?? NaN);
  return { commands: field('total_commands_processed'), usedMemoryBytes: field('used_memory') };
}

/**
 * Samples the live nodes' leases (`node:ID`, keys.js) every `everyMs` until stopped: a node
 * whose lease runs out is taken for dead by the others, which adopt its rooms.
 * @param {Redis} redis
 * @param {string[]} ids
 * @param {number} [everyMs]
 */
function watchLeases(redis, ids, everyMs = 100) {
  const keys = redisKeys();
  const seen = ids.map((id) => ({ id, samples: 0, gone: 0, leastLeftMs: Infinity }));
  let on = true;
  const loop = (async () => {
    while (on) {
      const left = await Promise.all(ids.map((id) => redis.pttl(keys.node(id))));
      left.forEach((ms, i) => {
        seen[i].samples += 1;
        if (ms < 0) seen[i].gone += 1;
        else seen[i].leastLeftMs = Math.min(seen[i].leastLeftMs, ms);
      });
      await sleep(everyMs);
    }
  })();
  return {
    async stop() {
      on = false;
      await loop;
      return seen;
    },
  };
}

/**
 * Garbage-collection pauses so far (nodejs_gc_duration_seconds) of one server.
 * @param {Record<string, number>} m
 */
const gcOf = (m) => ({
  count: m['nodejs_gc_duration_seconds_count'] ?? NaN,
  sumS: m['nodejs_gc_duration_seconds_sum'] ?? NaN,
});

/**
 * Measured windows of steady play, one after the other, each reported on its own: the cores
 * are shared, so a window disturbed by other work shows as such instead of hiding in one
 * average.
 * @param {object} set
 * @param {Awaited<ReturnType<typeof startBots>>} set.bots
 * @param {Array<{ name: string, pid: number, url?: string }>} set.procs  servers (with url)
 *   and Redis (without)
 * @param {Redis | null} set.redis
 * @param {number} count
 * @param {number} seconds  each
 */
async function measureWindows({ bots, procs, redis }, count, seconds) {
  const servers = procs.filter((p) => p.url);
  const windows = [];
  let gcBefore = await Promise.all(
    servers.map(async (s) => gcOf(await scrapeMetrics(s.url ?? ''))),
  );
  for (let w = 0; w < count; w += 1) {
    const loadBefore = loadavg()[0];
    const before = procs.map((p) => processStats(p.pid));
    const infoBefore = await redisInfo(redis);
    const clientBefore = process.cpuUsage();
    const start = performance.now();
    bots.tell({ type: 'measure', on: true });
    await sleep(seconds * 1000);
    bots.tell({ type: 'measure', on: false });
    const windowS = (performance.now() - start) / 1000;
    const after = procs.map((p) => processStats(p.pid));
    const infoAfter = await redisInfo(redis);
    const client = process.cpuUsage(clientBefore);
    await sleep(500); // the last broadcasts of the window arrive
    const metrics = await Promise.all(servers.map((s) => scrapeMetrics(s.url ?? '')));
    const gcNow = metrics.map(gcOf);
    const reports = await bots.askAll({ type: 'report' }, 'report');
    /** @param {(r: any) => number[]} pick */
    const merged = (pick) => reports.flatMap(pick).sort((a, b) => a - b);
    const paths = [0, 1, 2, 3].map((k) => merged((r) => r.latenciesMs[k]));
    const shots = reports.reduce((n, r) => n + r.shots, 0);
    /** @type {Record<string, number>} */
    const errors = {};
    for (const r of reports) {
      for (const [code, n] of Object.entries(r.errors)) errors[code] = (errors[code] ?? 0) + n;
    }
    windows.push({
      seconds: windowS,
      shots,
      shotsPerS: shots / windowS,
      paths, // kept for the totals; dropped before printing
      cpuPct: procs.map((p, i) => (100 * (after[i].cpuS - before[i].cpuS)) / windowS),
      waitPct: procs.map(
        (p, i) => (100 * (after[i].runQueueWaitS - before[i].runQueueWaitS)) / windowS,
      ),
      rssMiB: after.map((s) => s.rssBytes / 2 ** 20),
      clientCpuPct: (100 * (client.user + client.system)) / 1e6 / windowS,
      redisCommandsPerS: (infoAfter.commands - infoBefore.commands) / windowS,
      redisMemoryMiB: infoAfter.usedMemoryBytes / 2 ** 20,
      pings: servers.map((_, i) => summary(merged((r) => r.pingMs[i] ?? []))),
      serverLoopMaxMs: metrics.map(
        (m) => 1000 * (m['nodejs_eventloop_delay_seconds{quantile="1"}'] ?? NaN),
      ),
      botLoopMaxMs: Math.max(...reports.map((r) => r.loopDelayMs.max)),
      gc: gcNow.map((g, i) => ({
        pauses: g.count - gcBefore[i].count,
        totalMs: 1000 * (g.sumS - gcBefore[i].sumS),
      })),
      playersConnected: metrics.reduce((n, m) => n + (m['flagstick_players_connected'] ?? 0), 0),
      socketsHere: metrics.reduce((n, m) => n + (m['flagstick_cluster_players_here'] ?? 0), 0),
      held: reports.reduce((n, r) => n + r.held, 0),
      errors,
      load: [loadBefore, loadavg()[0]],
    });
    gcBefore = gcNow;
    const last = windows.at(-1);
    log(
      `window ${w + 1}: ${last?.shotsPerS.toFixed(1)} shots/s, CPU ${last?.cpuPct
        .map((c) => c.toFixed(1))
        .join(' / ')} %, load ${loadavg()[0].toFixed(2)}`,
    );
  }
  return summarize(windows);
}

/**
 * The windows' totals: latency by path over all of them, mean CPU.
 * @param {any[]} windows
 */
function summarize(windows) {
  const seconds = windows.reduce((n, w) => n + w.seconds, 0);
  const paths = [0, 1, 2, 3].map((k) => windows.flatMap((w) => w.paths[k]).sort((a, b) => a - b));
  // Paths: 2 × (shooter on the owner) + (receiver on the owner).
  const same = [...paths[1], ...paths[3]].sort((a, b) => a - b);
  const cross = [...paths[0], ...paths[2]].sort((a, b) => a - b);
  const all = [...same, ...cross].sort((a, b) => a - b);
  const mean = (/** @type {(w: any) => number} */ pick) =>
    windows.reduce((n, w) => n + pick(w) * w.seconds, 0) / seconds;
  const cpuPct = windows[0].cpuPct.map((_, i) => mean((w) => w.cpuPct[i]));
  /** @type {Record<string, number>} */
  const errors = {};
  for (const w of windows) {
    for (const [code, n] of Object.entries(w.errors)) errors[code] = (errors[code] ?? 0) + n;
  }
  return {
    seconds,
    shotsPerS: windows.reduce((n, w) => n + w.shots, 0) / seconds,
    same: summary(same),
    cross: summary(cross),
    all: summary(all),
    paths: paths.map(summary),
    cpuPct,
    waitPct: windows[0].waitPct.map((_, i) => mean((w) => w.waitPct[i])),
    clientCpuPct: mean((w) => w.clientCpuPct),
    redisCommandsPerS: mean((w) => w.redisCommandsPerS),
    errors,
    windows: windows.map((w) => ({
      ...w,
      paths: undefined,
      same: summary([...w.paths[1], ...w.paths[3]].sort((a, b) => a - b)),
      cross: summary([...w.paths[0], ...w.paths[2]].sort((a, b) => a - b)),
    })),
  };
}

/** Server environment shared by the baseline and the nodes. */
function serverEnv(options, rooms) {
  return {
    // The default level: it logs each room adopted, when it is rebuilt (the recovery's times).
    LOG_LEVEL: 'info',
    LEVELS_DIR: options.levelsDir,
    WS_MAX_PER_IP: '0',
    ROOMS_PER_IP_PER_MIN: '0',
    MAX_ROOMS: String(rooms + 10),
  };
}

/**
 * The single-process baseline: a server without REDIS_URL holding the cluster's load per
 * process.
 * @param {ReturnType<typeof parseArgs>} options
 * @param {number} rooms
 * @param {string} logDir
 */
async function runBaseline(options, rooms, logDir) {
  const server = await startServerProcess({
    root: options.serverRoot,
    env: serverEnv(options, rooms),
    logFile: join(logDir, 'baseline.log'),
  });
  started.push(server);
  log(`baseline: one server (pid ${server.pid}), ${rooms * options.roomSize} players`);
  const bots = await startBots(options, [server.url], rooms, null);
  log(`baseline: ${bots.connected} players connected in ${bots.rampS.toFixed(1)} s`);
  await sleep(warmupMs(options));
  const procs = [{ name: 'server', pid: server.pid, url: server.url }];
  const measured = await measureWindows(
    { bots, procs, redis: null },
    options.windows,
    options.durationS / options.windows,
  );
  const final = await bots.askAll({ type: 'report' }, 'report');
  const metrics = await scrapeMetrics(server.url);
  const memory = processStats(server.pid);
  const serverScheduling = scheduling(server.pid);
  await bots.close();
  const exitCode = await server.stop();
  return {
    players: rooms * options.roomSize,
    rooms,
    rampS: bots.rampS,
    held: final.reduce((n, r) => n + r.held, 0),
    serverHeld: metrics['flagstick_players_connected'] ?? NaN,
    closes: final.reduce((n, r) => n + r.closesBeforeKill, 0),
    peakRssMiB: memory.peakRssBytes / 2 ** 20,
    scheduling: serverScheduling,
    exitCode,
    problems: logProblems(server.logFile),
    ...measured,
  };
}

/**
 * The cluster: Redis, three nodes, the bots; steady windows; the kill and the recovery; a
 * window on the nodes left; the logs checked.
 * @param {ReturnType<typeof parseArgs>} options
 * @param {number} rooms
 * @param {string} logDir
 */
async function runCluster(options, rooms, logDir) {
  const redisServer = await startRedisServer();
  started.push(redisServer);
  const redis = new Redis(redisServer.url);
  const nodes = [];
  for (let i = 0; i < NODES; i += 1) {
    const node = await startServerProcess({
      root: options.serverRoot,
      env: { ...serverEnv(options, rooms), REDIS_URL: redisServer.url, NODE_ID: `node${i + 1}` },
      logFile: join(logDir, `node${i + 1}.log`),
    });
    started.push(node);
    nodes.push(node);
  }
  log(
    `cluster: redis pid ${redisServer.pid}, nodes ${nodes.map((n) => n.pid).join(', ')}; ` +
      `${rooms * options.roomSize} players in ${rooms} rooms`,
  );
  const bots = await startBots(
    options,
    nodes.map((n) => n.url),
    rooms,
    redisServer.url,
  );
  log(`cluster: ${bots.connected} players connected in ${bots.rampS.toFixed(1)} s`);
  await sleep(warmupMs(options));
  const procs = [
    ...nodes.map((n, i) => ({ name: `node${i + 1}`, pid: n.pid, url: n.url })),
    { name: 'redis', pid: redisServer.pid },
  ];
  const schedules = procs.map((p) => `${p.name}: ${scheduling(p.pid)}`);
  const steady = await measureWindows(
    { bots, procs, redis },
    options.windows,
    options.durationS / options.windows,
  );
  const beforeKill = await bots.askAll({ type: 'report' }, 'report');
  const metricsBefore = await Promise.all(nodes.map((n) => scrapeMetrics(n.url)));
  const peakRssMiB = nodes.map((n) => processStats(n.pid).peakRssBytes / 2 ** 20);

  // The kill, under load.
  const dead = options.killNode - 1;
  await bots.askAll({ type: 'kill', node: dead }, 'killReady');
  const live = procs.filter((p) => p.name !== `node${options.killNode}`);
  const liveBefore = live.map((p) => processStats(p.pid));
  const botsBefore = processStats(process.pid);
  const loadAtKill = loadavg()[0];
  const leases = watchLeases(
    redis,
    live.filter((p) => p.url).map((p) => p.name),
  );
  const killAt = epochMs();
  await nodes[dead].kill();
  log(
    `killed node${options.killNode} (SIGKILL) at ${new Date(killAt).toISOString()}; waiting for resumes`,
  );
  let progress = { needed: 0, done: 0 };
  const until = performance.now() + options.recoveryTimeoutS * 1000;
  while (performance.now() < until) {
    await sleep(250);
    const answers = await bots.askAll({ type: 'progress' }, 'progress');
    progress = {
      needed: answers.reduce((n, a) => n + a.needed, 0),
      done: answers.reduce((n, a) => n + a.done, 0),
    };
    if (progress.needed > 0 && progress.done === progress.needed) break;
  }
  const recoveredAfterS = (epochMs() - killAt) / 1000;
  const liveAfter = live.map((p) => processStats(p.pid));
  const botsAfter = processStats(process.pid);
  const leaseSamples = await leases.stop();
  log(
    `${progress.done} of ${progress.needed} players resumed after ${recoveredAfterS.toFixed(1)} s`,
  );
  const recoveryCpuPct = live.map(
    (p, i) => (100 * (liveAfter[i].cpuS - liveBefore[i].cpuS)) / recoveredAfterS,
  );
  // The bots' (this process's threads): thousands of them reconnecting at once.
  const recoveryBotCpuPct = (100 * (botsAfter.cpuS - botsBefore.cpuS)) / recoveredAfterS;

  // The nodes left, with every player, classified by the rooms' new owners.
  await sleep(2000);
  await bots.askAll({ type: 'owners' }, 'owners');
  const after =
    options.afterS > 0
      ? await measureWindows({ bots, procs: live, redis }, 1, options.afterS)
      : null;

  // Shooting stops; the logs are read back and checked.
  await bots.askAll({ type: 'pause', on: true }, 'paused');
  await sleep(1500);
  const checks = await bots.askAll({ type: 'check', killAt }, 'check');
  const final = await bots.askAll({ type: 'report' }, 'report');
  const liveMetrics = await Promise.all(
    live.filter((p) => p.url).map((p) => scrapeMetrics(p.url ?? '')),
  );
  const redisMemory = await redisInfo(redis);
  await bots.close();
  // One node after the other, as a rolling stop would: each drains and hands its rooms over.
  const stopAt = Date.now();
  const exitCodes = [];
  for (const [i, node] of nodes.entries())
    exitCodes.push(i === dead ? 'SIGKILL' : await node.stop());
  await redis.quit();
  await redisServer.stop();

  /** @param {string} name */
  const sum = (name) => checks.reduce((n, c) => n + c[name], 0);
  /** @param {(r: any) => Record<string, number>} pick */
  const counts = (pick) => {
    /** @type {Record<string, number>} */
    const total = {};
    for (const r of final) {
      for (const [k, n] of Object.entries(pick(r))) total[k] = (total[k] ?? 0) + n;
    }
    return total;
  };
  const roomSeconds = checks.flatMap((c) => c.recovery.roomSeconds).sort((a, b) => a - b);
  const toRecover = checks.reduce((n, c) => n + c.recovery.toRecover, 0);
  // When each of the dead node's rooms was rebuilt by a live node: its `room_adopted` line.
  /** @type {Map<string, number>} */
  const adoptedAt = new Map();
  for (const [i, node] of nodes.entries()) {
    if (i === dead) continue;
    for (const line of logEvents(node.logFile, 'room_adopted')) {
      if (line.time >= killAt && !adoptedAt.has(line.room)) adoptedAt.set(line.room, line.time);
    }
  }
  const deadRooms = checks.flatMap((c) => c.recovery.deadRooms);
  const adoptedSeconds = deadRooms
    .map((code) => ((adoptedAt.get(code) ?? Infinity) - killAt) / 1000)
    .sort((a, b) => a - b);
  /** @type {Record<string, Record<string, ReturnType<typeof summary>>>} */
  const phases = {};
  for (const kind of ['deadRoomOnDead', 'deadRoomOnLive', 'liveRoomOnDead']) {
    phases[kind] = {};
    for (const measure of ['back', 'closed', 'reconnect', 'resume', 'sockets', 'reseated']) {
      const values = checks
        .flatMap((c) => c.recovery.phases[kind]?.[measure] ?? [])
        .sort((a, b) => a - b);
      phases[kind][measure] = summary(values);
    }
  }
  log(
    `slowest: ${JSON.stringify(
      checks
        .flatMap((c) => c.recovery.slowest)
        .sort((x, y) => y.backMs - x.backMs)
        .slice(0, 5),
    )}`,
  );
  const adopted = summary(adoptedSeconds);
  log(
    `adopted: first ${adoptedSeconds[0]?.toFixed(2)} s, p50 ${adopted.p50.toFixed(2)} s, max ${adopted.max.toFixed(2)} s after the kill`,
  );
  const otherSeconds = checks.flatMap((c) => c.recovery.otherSeconds).sort((a, b) => a - b);
  return {
    players: rooms * options.roomSize,
    rooms,
    rampS: bots.rampS,
    held: beforeKill.reduce((n, r) => n + r.held, 0),
    serverHeld: metricsBefore.reduce((n, m) => n + (m['flagstick_players_connected'] ?? 0), 0),
    socketsHere: metricsBefore.reduce((n, m) => n + (m['flagstick_cluster_players_here'] ?? 0), 0),
    relayedSockets: metricsBefore.reduce(
      (n, m) => n + (m['flagstick_cluster_relayed_sockets'] ?? 0),
      0,
    ),
    closesBeforeKill: beforeKill.reduce((n, r) => n + r.closesBeforeKill, 0),
    peakRssMiB,
    scheduling: schedules,
    redisVersion: redisServer.version,
    steady,
    kill: {
      node: `node${options.killNode}`,
      loadAtKill,
      toRecover,
      adoptedS: { first: adoptedSeconds[0] ?? NaN, p50: adopted.p50, max: adopted.max },
      adoptedRooms: adoptedSeconds.filter(Number.isFinite).length,
      reseats: liveMetrics.reduce((n, m) => n + (m['flagstick_cluster_reseats_total'] ?? 0), 0),
      phases,
      recovered: checks.reduce((n, c) => n + c.recovery.recovered, 0),
      roomSeconds: summary(roomSeconds),
      otherPlayers: checks.reduce((n, c) => n + c.recovery.otherPlayers, 0),
      otherResumed: checks.reduce((n, c) => n + c.recovery.otherResumed, 0),
      otherSeconds: summary(otherSeconds),
      playersNeeded: progress.needed,
      playersResumed: progress.done,
      waitedS: recoveredAfterS,
      recoveryCpuPct,
      recoveryBotCpuPct,
      leases: leaseSamples,
      roomsLostBetweenLive: nodes.reduce(
        (n, node, i) =>
          i === dead
            ? n
            : n +
              (logProblems(node.logFile, { untilMs: stopAt }).find((x) => x.event === 'room_lost')
                ?.count ?? 0),
        0,
      ),
      liveNames: live.map((p) => p.name),
      notRecovered: checks.flatMap((c) => c.recovery.notRecovered).slice(0, 5),
      slowest: checks
        .flatMap((c) => c.recovery.slowest)
        .sort((x, y) => y.backMs - x.backMs)
        .slice(0, 5),
      takeovers: liveMetrics.reduce((n, m) => n + (m['flagstick_cluster_takeovers_total'] ?? 0), 0),
      resumeErrors: counts((r) => r.resumeErrors),
      closeCodes: counts((r) => r.closeCodes),
    },
    after,
    afterHeld: final.reduce((n, r) => n + r.held, 0),
    check: {
      rooms: sum('rooms'),
      shots: sum('shots'),
      accepted: sum('accepted'),
      lost: sum('lost'),
      twice: sum('twice'),
      strokesChecked: sum('strokesChecked'),
      strokeMismatches: sum('strokeMismatches'),
      roomsWithoutLog: sum('roomsWithoutLog'),
      samples: checks.flatMap((c) => c.samples).slice(0, 5),
    },
    redisMemoryMiB: redisMemory.usedMemoryBytes / 2 ** 20,
    exitCodes,
    problems: nodes.map((n, i) => ({
      node: `node${i + 1}`,
      kinds: logProblems(n.logFile, { untilMs: stopAt }),
    })),
    shutdownProblems: nodes.map((n, i) => ({
      node: `node${i + 1}`,
      kinds: logProblems(n.logFile, { fromMs: stopAt }),
    })),
    holeEnds: final.reduce((n, r) => n + r.holeEnds, 0),
    courseEnds: final.reduce((n, r) => n + r.courseEnds, 0),
  };
}

/**
 * The commit a checkout is at, and whether its server code has changes not committed.
 * @param {string} dir
 */
function checkoutVersion(dir) {
  const git = (/** @type {string[]} */ args) =>
    execFileSync('git', ['-C', dir, ...args], {
      encoding: 'utf8',
      stdio: ['ignore', 'pipe', 'ignore'],
    }).trim();
  try {
    const head = git(['rev-parse', '--short', 'HEAD']);
    const dirty = git(['status', '--porcelain', '--', 'server', 'shared']);
    return dirty
      ? `${head} with uncommitted changes to ${dirty
          .split('\n')
          .map((l) => l.slice(3))
          .join(', ')}`
      : head;
  } catch {
    return dir;
  }
}

async function main() {
  const options = parseArgs(process.argv.slice(2));
  for (const signal of /** @type {const} */ (['SIGINT', 'SIGTERM'])) {
    process.once(signal, () => {
      killAll();
      process.exit(130);
    });
  }
  const startedAt = new Date();
  const loadBefore = loadavg();
  const logDir = mkdtempSync(join(tmpdir(), 'flagstick-bench-cluster-'));
  const rooms = Math.floor(options.players / options.roomSize);
  const baselineRooms = Math.max(1, Math.round(rooms / NODES));
  const t0 = performance.now();
  const baseline =
    options.baseline === 'yes' ? await runBaseline(options, baselineRooms, logDir) : null;
  const cluster = await runCluster(options, rooms, logDir);
  const wallS = (performance.now() - t0) / 1000;
  const command = `node bench/cluster.js ${process.argv.slice(2).join(' ')}`.trim();
  const meta = {
    command,
    date: startedAt,
    wallS,
    loadBefore,
    loadAfter: loadavg(),
    serverVersion: checkoutVersion(options.serverRoot),
    serverNodeArgs: serverNodeArgs(),
    benchScheduling: scheduling('self'),
    logDir,
  };
  const { text, passed } = clusterReport({ cluster, baseline, options, meta, root });
  mkdirSync(dirname(options.out), { recursive: true });
  writeFileSync(options.out, text);
  log(`wrote ${options.out} (${wallS.toFixed(0)} s); node logs in ${logDir}`);
  process.exitCode = passed ? 0 : 1;
}

main().catch((err) => {
  log(err.stack ?? String(err));
  killAll(); // in sessions of their own, they would outlive us
  process.exit(2);
});
