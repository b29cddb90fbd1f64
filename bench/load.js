/**
 * Load benchmark of the game server: `npm run bench:load`.
 *
 * Starts the real server (`node server/index.js`) in its own process on loopback, opens N
 * bot players over real WebSockets in rooms of 4 on the built-in course, and lets each bot
 * shoot about every 8 s (6 to 10 s after its previous shot, whenever its ball is at rest).
 * It measures, over a steady window after the ramp-up:
 *   - players held (bots whose socket is open, and the server's own gauge);
 *   - accepted shots per second;
 *   - shot-to-broadcast latency: from a bot sending `shot` to each player of its room
 *     (itself included) receiving the `shot` broadcast, p50 / p99 / max;
 *   - the baseline in the same run: the `ping` → `pong` round trip of probe sockets, which
 *     costs the same transport and event loops but no game work;
 *   - server CPU (from /proc, as % of one core) and memory (RSS, peak RSS).
 * and writes docs/bench/server.md with the machine, the command and the date.
 *
 *   node bench/load.js [--players 10000] [--duration-s 60] [--warmup-s 15] [--interval-s 8]
 *                      [--workers 4] [--out docs/bench/server.md] [--levels-dir levels]
 *
 * The bots run in `--workers` worker threads of this process (bench/load-bots.js), whole
 * rooms per worker, so that a shooter and its receivers share one clock.
 */
import { spawn } from 'node:child_process';
import { readFileSync, writeFileSync, mkdtempSync, rmSync, mkdirSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir, cpus, totalmem, release, platform, loadavg } from 'node:os';
import { Worker } from 'node:worker_threads';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { performance, monitorEventLoopDelay } from 'node:perf_hooks';

const root = fileURLToPath(new URL('../', import.meta.url));

/** @param {string[]} argv */
function parseArgs(argv) {
  const options = {
    players: 10000,
    roomSize: 4,
    intervalS: 8,
    durationS: 60,
    warmupS: 15,
    probes: 20,
    workers: 4,
    out: join(root, 'docs/bench/server.md'),
    levelsDir: join(root, 'levels'),
  };
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, '').replace(/-([a-z])/g, (_, c) => c.toUpperCase());
    const value = argv[i + 1];
    if (!(key in options) || value === undefined) {
      throw new Error(`unknown or incomplete option ${argv[i]}`);
    }
    options[key] = typeof options[key] === 'number' ? Number(value) : resolve(value);
  }
  if (!(options.players >= options.roomSize)) throw new Error('--players: at least one room');
  return options;
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function freePort() {
  return new Promise((resolvePort) => {
    const s = createServer();
    s.listen(0, '127.0.0.1', () => {
      const { port } = /** @type {import('node:net').AddressInfo} */ (s.address());
      s.close(() => resolvePort(port));
    });
  });
}

/** The server process's CPU seconds and memory, from /proc (Linux). */
function processStats(pid) {
  const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
  const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
  const ticks = Number(fields[11]) + Number(fields[12]); // utime + stime
  const status = readFileSync(`/proc/${pid}/status`, 'utf8');
  const kb = (name) => Number(new RegExp(`^${name}:\\s+(\\d+)`, 'm').exec(status)?.[1] ?? 0);
  return { cpuS: ticks / 100, rssBytes: kb('VmRSS') * 1024, peakRssBytes: kb('VmHWM') * 1024 };
}

/** @param {number[]} sorted */
const pct = (sorted, p) =>
  sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor((p / 100) * sorted.length))] : NaN;

async function startServer(port, env) {
  const dataDir = mkdtempSync(join(tmpdir(), 'flagstick-bench-'));
  const nodeArgs = process.env.BENCH_SERVER_NODE_ARGS?.split(' ').filter(Boolean) ?? [];
  const child = spawn(process.execPath, [...nodeArgs, join(root, 'server/index.js')], {
    env: { ...process.env, PORT: String(port), HOST: '127.0.0.1', DATA_DIR: dataDir, ...env },
    stdio: ['ignore', process.env.BENCH_SERVER_STDOUT ? 'inherit' : 'ignore', 'inherit'],
  });
  const url = `http://127.0.0.1:${port}`;
  for (let i = 0; i < 200; i += 1) {
    if (child.exitCode !== null) throw new Error(`server exited with ${child.exitCode}`);
    try {
      if ((await fetch(`${url}/healthz`)).ok) break;
    } catch {
      // not listening yet
    }
    await sleep(100);
  }
  return {
    child,
    url,
    async stop() {
      const exited = new Promise((r) => child.once('close', r));
      child.kill('SIGTERM');
      const code = await exited;
      rmSync(dataDir, { recursive: true, force: true });
      return code;
    },
  };
}

async function scrapeMetrics(url) {
  const text = await (await fetch(`${url}/metrics`)).text();
  /** @type {Record<string, number>} */
  const values = {};
  for (const line of text.split('\n')) {
    if (!line || line.startsWith('#')) continue;
    const space = line.lastIndexOf(' ');
    values[line.slice(0, space)] = Number(line.slice(space + 1));
  }
  return values;
}

async function main() {
  const options = parseArgs(process.argv.slice(2));
  const rooms = Math.floor(options.players / options.roomSize);
  const players = rooms * options.roomSize;
  const port = await freePort();
  const server = await startServer(port, {
    LOG_LEVEL: 'warn',
    LEVELS_DIR: options.levelsDir,
    WS_MAX_PER_IP: '0',
    ROOMS_PER_IP_PER_MIN: '0',
    MAX_ROOMS: String(rooms + 10),
  });
  const startedAt = new Date();
  log(
    `server pid ${server.child.pid} on ${server.url}; opening ${players} players in ${rooms} rooms`,
  );

  const rampStart = performance.now();
  // Whole rooms per worker; the remainder goes to the first workers.
  const workers = Array.from({ length: Math.min(options.workers, rooms) }, (_, i) => {
    const share = Math.floor(rooms / options.workers) + (i < rooms % options.workers ? 1 : 0);
    const worker = new Worker(new URL('./load-bots.js', import.meta.url), {
      workerData: {
        url: server.url,
        rooms: share,
        roomSize: options.roomSize,
        intervalS: options.intervalS,
        probes: Math.ceil(options.probes / options.workers),
      },
    });
    worker.on('error', (err) => {
      log(`worker failed: ${err.stack ?? err}`);
      process.exit(2);
    });
    return worker;
  });
  const ask = (worker, msg, answer) =>
    new Promise((resolveAnswer) => {
      const onMessage = (reply) => {
        if (reply.type !== answer) return;
        worker.off('message', onMessage);
        resolveAnswer(reply);
      };
      worker.on('message', onMessage);
      if (msg) worker.postMessage(msg);
    });
  const ready = await Promise.all(workers.map((w) => ask(w, null, 'ready')));
  const connected = ready.reduce((sum, r) => sum + r.players, 0);
  const rampS = (performance.now() - rampStart) / 1000;
  log(`${connected} players connected in ${rampS.toFixed(1)} s; warming up ${options.warmupS} s`);
  await sleep(options.warmupS * 1000);

  const loadBefore = loadavg();
  const loopDelay = monitorEventLoopDelay({ resolution: 5 });
  loopDelay.enable();
  const before = processStats(server.child.pid);
  const clientCpuBefore = process.cpuUsage();
  const windowStart = performance.now();
  for (const w of workers) w.postMessage({ type: 'measure', on: true });
  await sleep(options.durationS * 1000);
  for (const w of workers) w.postMessage({ type: 'measure', on: false });
  const windowS = (performance.now() - windowStart) / 1000;
  const after = processStats(server.child.pid);
  const clientCpu = process.cpuUsage(clientCpuBefore); // the whole bench process, workers included
  loopDelay.disable();
  const loadAfter = loadavg();
  await sleep(1000); // let the last shots of the window arrive
  const metrics = await scrapeMetrics(server.url);
  const reports = await Promise.all(workers.map((w) => ask(w, { type: 'report' }, 'report')));
  await Promise.all(workers.map((w) => ask(w, { type: 'close' }, 'closed')));
  await Promise.all(workers.map((w) => w.terminate()));
  const exitCode = await server.stop();

  const stats = {
    held: 0,
    shots: 0,
    latenciesMs: [],
    pingMs: [],
    errors: {},
    closes: 0,
    holeEnds: 0,
    courseEnds: 0,
    botLoopP99: 0,
    botLoopMax: 0,
  };
  for (const r of reports) {
    stats.held += r.held;
    stats.shots += r.shots;
    for (const v of r.latenciesMs) stats.latenciesMs.push(v);
    for (const v of r.pingMs) stats.pingMs.push(v);
    for (const [code, n] of Object.entries(r.errors))
      stats.errors[code] = (stats.errors[code] ?? 0) + n;
    stats.closes += r.closes;
    stats.holeEnds += r.holeEnds;
    stats.courseEnds += r.courseEnds;
    stats.botLoopP99 = Math.max(stats.botLoopP99, r.loopDelayMs.p99);
    stats.botLoopMax = Math.max(stats.botLoopMax, r.loopDelayMs.max);
  }
  const held = stats.held;
  const latencies = [...stats.latenciesMs].sort((a, b) => a - b);
  const pings = [...stats.pingMs].sort((a, b) => a - b);
  const simCount = metrics['flagstick_simulation_seconds_count'] ?? 0;
  const result = {
    players,
    rooms,
    held,
    serverHeld: metrics['flagstick_players_connected'] ?? NaN,
    rampS,
    windowS,
    shotsPerS: stats.shots / windowS,
    latency: {
      n: latencies.length,
      p50: pct(latencies, 50),
      p99: pct(latencies, 99),
      max: latencies.at(-1) ?? NaN,
    },
    ping: { n: pings.length, p50: pct(pings, 50), p99: pct(pings, 99) },
    serverCpuPct: (100 * (after.cpuS - before.cpuS)) / windowS,
    clientCpuPct: (100 * (clientCpu.user + clientCpu.system)) / 1e6 / windowS,
    rssMiB: after.rssBytes / 2 ** 20,
    peakRssMiB: after.peakRssBytes / 2 ** 20,
    botLoopDelayMs: { p99: stats.botLoopP99, max: stats.botLoopMax },
    mainLoopDelayMs: { p99: loopDelay.percentile(99) / 1e6, max: loopDelay.max / 1e6 },
    loadavg: { before: loadBefore, after: loadAfter },
    serverLoopDelayMs: {
      p50: 1000 * (metrics['nodejs_eventloop_delay_seconds{quantile="0.5"}'] ?? NaN),
      p99: 1000 * (metrics['nodejs_eventloop_delay_seconds{quantile="0.99"}'] ?? NaN),
      max: 1000 * (metrics['nodejs_eventloop_delay_seconds{quantile="1"}'] ?? NaN),
    },
    simMeanUs: simCount ? (1e6 * metrics['flagstick_simulation_seconds_sum']) / simCount : NaN,
    errors: stats.errors,
    unexpectedCloses: stats.closes,
    holeEnds: stats.holeEnds,
    courseEnds: stats.courseEnds,
    exitCode,
  };
  log(JSON.stringify(result));
  const command = `node bench/load.js ${process.argv.slice(2).join(' ')}`.trim();
  mkdirSync(dirname(options.out), { recursive: true });
  writeFileSync(options.out, report(result, options, command, startedAt));
  log(`wrote ${options.out}`);
  const pass = held === players && result.latency.p99 <= 50;
  process.exitCode = pass ? 0 : 1;
}

/** @param {string} text */
function log(text) {
  process.stderr.write(`[bench:load] ${text}\n`);
}

function report(r, options, command, date) {
  const f = (n, digits = 1) => (Number.isFinite(n) ? n.toFixed(digits) : 'n/a');
  const cpu = cpus();
  const verdict = (ok) => (ok ? 'met' : '**not met**');
  return `# Server load benchmark

Generated by \`npm run bench:load\` (\`bench/load.js\`); do not edit by hand.

- **Date:** ${date.toISOString()}
- **Command:** \`${command}\`
- **Machine:** ${cpu.length} × ${cpu[0]?.model ?? 'unknown CPU'}, ${f(totalmem() / 2 ** 30)} GiB RAM,
  ${platform()} ${release()}, Node.js ${process.version}. The cores are shared with other
  work, so absolute numbers vary from run to run; the ping baseline below is measured in the
  same run, on the same sockets and event loops, for comparison.
- **Set-up:** the real server (\`node server/index.js\`) in its own process on 127.0.0.1, on
  the built-in course (\`${options.levelsDir.replace(root, '')}\`); the bots in a second
  process, in ${options.workers} worker threads (whole rooms per thread, so a shooter and its
  receivers share one clock): ${r.players} players in ${r.rooms} rooms of ${options.roomSize}, simultaneous mode,
  each shooting 6 to 10 s (mean ${options.intervalS} s) after its previous shot whenever its
  ball is at rest, aimed roughly at the cup. Ramp-up ${f(r.rampS)} s, warm-up
  ${options.warmupS} s, then a measured window of ${f(r.windowS)} s.

## Results

| measure                                     | value |
| ------------------------------------------- | ----- |
| players held to the end (bots / server)     | ${r.held} / ${r.serverHeld} of ${r.players} |
| shots accepted per second                   | ${f(r.shotsPerS)} |
| shot-to-broadcast latency p50               | ${f(r.latency.p50, 2)} ms |
| shot-to-broadcast latency p99               | ${f(r.latency.p99, 2)} ms |
| shot-to-broadcast latency max               | ${f(r.latency.max, 2)} ms |
| latency samples (shot × receiver)           | ${r.latency.n} |
| baseline: ping round trip p50 / p99         | ${f(r.ping.p50, 2)} / ${f(r.ping.p99, 2)} ms (${r.ping.n} pings) |
| p99 shot latency ÷ p99 ping round trip      | ${f(r.latency.p99 / r.ping.p99, 2)} |
| server event-loop delay p99 / max (last minute) | ${f(r.serverLoopDelayMs.p99)} / ${f(r.serverLoopDelayMs.max)} ms |
| bot threads' event-loop delay p99 / max     | ${f(r.botLoopDelayMs.p99)} / ${f(r.botLoopDelayMs.max)} ms |
| machine load average (1 min) before / after | ${f(r.loadavg.before[0], 2)} / ${f(r.loadavg.after[0], 2)} on ${cpus().length} cores |
| server CPU (share of one core)              | ${f(r.serverCpuPct)} % |
| bot process CPU, all threads (share of one core) | ${f(r.clientCpuPct)} % |
| server memory: RSS / peak RSS               | ${f(r.rssMiB)} / ${f(r.peakRssMiB)} MiB |
| server memory per player                    | ${f((r.rssMiB * 1024) / r.players)} KiB |
| mean simulation time per shot               | ${f(r.simMeanUs)} µs |
| holes finished / courses finished           | ${r.holeEnds} / ${r.courseEnds} |
| refused shots and other errors              | ${JSON.stringify(r.errors)} |
| connections lost                            | ${r.unexpectedCloses} |
| server exit code after SIGTERM              | ${r.exitCode} |

Latency is measured from the moment a bot sends \`shot\` to the moment each player of its room
(the shooter included) has received and parsed the \`shot\` broadcast, on one clock (a room's
bots share one thread). It therefore includes the bots' own event-loop delay, exactly as the
ping baseline does; the event-loop delays show which side a slow sample came from.

## Targets

- at least 10,000 connected players on one server process: ${verdict(r.players >= 10000 && r.held === r.players)}
  (${r.held} held);
- shot-to-broadcast p99 at most 50 ms: ${verdict(r.latency.p99 <= 50)} (${f(r.latency.p99, 2)} ms).

For scale: Colyseus documents about 1,000 to 2,000 CCU per vCPU for its state-synchronised
rooms. Here a ball at rest costs nothing: the server's work is one simulation and two
broadcasts per shot, so ${r.players} players at one shot every ${options.intervalS} s each used
${f(r.serverCpuPct)} % of one core.
`;
}

main().catch((err) => {
  log(err.stack ?? String(err));
  process.exit(2);
});
