/**
 * Load benchmark of the game server: `npm run bench:load`.
 *
 * Starts the real server (`node server/index.js`, with `npm start`'s flags) in its own
 * process on loopback, opens N bot players over real WebSockets in rooms of 4 on the
 * built-in course, and lets each bot shoot about every 8 s (6 to 10 s after its previous
 * shot, whenever its ball is at rest).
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
 *                      [--workers 4] [--windows 3] [--out docs/bench/server.md]
 *                      [--levels-dir levels] [--server-session own|shared]
 *                      [--baseline-node-args "--flag ..."] [--baseline-root DIR]
 *
 * The bots run in `--workers` worker threads of this process (bench/load-bots.js), whole
 * rooms per worker, so that a shooter and its receivers share one clock.
 *
 * Scheduling: everything runs at normal priority (nice 0); nothing is raised. The server is
 * started the way a service runs in production, in its own session (`--server-session own`,
 * the default: `setsid`, as systemd or Docker start a service in its own group): Linux then
 * shares the cores between it, the bots' session and every other session on the machine
 * (sched_autogroup). `--server-session shared` leaves it in the bots' session, so that the
 * bots and the server share one group's share of the cores.
 *
 * The server runs as `npm start` runs it. `--baseline-node-args "--flag ..."` runs the same
 * load again on a server started with those node flags and reports the two side by side
 * (e.g. "--max-semi-space-size=64" for a larger young generation). `--baseline-root DIR`
 * runs it on the server of another checkout instead (e.g. `git worktree add /tmp/before
 * <commit>`, with its node_modules), to compare two versions of the server in one sitting.
 * Diagnostics: BENCH_SERVER_NODE_ARGS (e.g. "--trace-gc") are passed to the server's node
 * in every run, and BENCH_SERVER_STDOUT=1 shows the server's output.
 */
import { execFileSync, spawn } from 'node:child_process';
import { readFileSync, writeFileSync, mkdtempSync, rmSync, mkdirSync } from 'node:fs';
import { tmpdir, cpus, totalmem, release, platform, loadavg } from 'node:os';
import { Worker } from 'node:worker_threads';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { performance } from 'node:perf_hooks';
import { freePort, processStats, scheduling } from './proc-stats.js';
import { serverNodeArgs } from './server-process.js';
import { summary, countAtMost } from './percentiles.js';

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
    windows: 3,
    serverSession: 'own',
    baselineNodeArgs: '',
    baselineRoot: '',
    out: join(root, 'docs/bench/server.md'),
    levelsDir: join(root, 'levels'),
  };
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, '').replace(/-([a-z])/g, (_, c) => c.toUpperCase());
    const value = argv[i + 1];
    if (!(key in options) || value === undefined) {
      throw new Error(`unknown or incomplete option ${argv[i]}`);
    }
    if (typeof options[key] === 'number') options[key] = Number(value);
    else if (key === 'serverSession' || key === 'baselineNodeArgs') options[key] = value;
    else if (key === 'baselineRoot') options[key] = resolve(value);
    else options[key] = resolve(value);
  }
  if (!(options.players >= options.roomSize)) throw new Error('--players: at least one room');
  if (!['own', 'shared'].includes(options.serverSession)) {
    throw new Error('--server-session: own or shared');
  }
  return options;
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** @type {import('node:child_process').ChildProcess | null} */
let serverChild = null;

async function startServer(port, env, ownSession, extraNodeArgs, serverRoot) {
  const dataDir = mkdtempSync(join(tmpdir(), 'flagstick-bench-'));
  const nodeArgs = serverNodeArgs(extraNodeArgs);
  const child = spawn(process.execPath, [...nodeArgs, join(serverRoot, 'server/index.js')], {
    env: { ...process.env, PORT: String(port), HOST: '127.0.0.1', DATA_DIR: dataDir, ...env },
    stdio: ['ignore', process.env.BENCH_SERVER_STDOUT ? 'inherit' : 'ignore', 'inherit'],
    detached: ownSession, // a session of its own (setsid), hence its own scheduling group
  });
  serverChild = child;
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
    nodeArgs,
    async stop() {
      const exited = new Promise((r) => child.once('close', r));
      child.kill('SIGTERM');
      const code = await exited;
      rmSync(dataDir, { recursive: true, force: true });
      return code;
    },
  };
}

/**
 * The server's garbage-collection pauses so far (nodejs_gc_duration_seconds).
 * @param {Record<string, number>} metrics
 */
function gcStats(metrics) {
  const count = metrics['nodejs_gc_duration_seconds_count'] ?? NaN;
  return {
    count,
    sumS: metrics['nodejs_gc_duration_seconds_sum'] ?? NaN,
    over50ms: count - (metrics['nodejs_gc_duration_seconds_bucket{le="0.05"}'] ?? NaN),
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
  const startedAt = new Date();
  for (const signal of /** @type {const} */ (['SIGINT', 'SIGTERM'])) {
    process.once(signal, () => {
      serverChild?.kill('SIGTERM');
      process.exit(130);
    });
  }
  const result = await measure(options, [], root);
  const baselineArgs = options.baselineNodeArgs.split(' ').filter(Boolean);
  let baseline = null;
  if (baselineArgs.length > 0 || options.baselineRoot) {
    const where = options.baselineRoot || root;
    log(`baseline: the same load on the server in ${where} ${baselineArgs.join(' ')}`);
    baseline = await measure(options, baselineArgs, where);
  }
  const command = `node bench/load.js ${process.argv.slice(2).join(' ')}`.trim();
  mkdirSync(dirname(options.out), { recursive: true });
  writeFileSync(
    options.out,
    report(result, baseline, options, command, startedAt) + keptSection(options.out),
  );
  log(`wrote ${options.out}`);
  process.exitCode = result.held === result.players && result.latency.p99 <= 50 ? 0 : 1;
}

/**
 * One run: a fresh server, the bots, the windows.
 * @param {ReturnType<typeof parseArgs>} options
 * @param {string[]} extraNodeArgs  added to the server's node flags (later flags win)
 * @param {string} serverRoot  the checkout whose server/index.js runs
 */
async function measure(options, extraNodeArgs, serverRoot) {
  const rooms = Math.floor(options.players / options.roomSize);
  const players = rooms * options.roomSize;
  const port = await freePort();
  const server = await startServer(
    port,
    {
      LOG_LEVEL: 'warn',
      LEVELS_DIR: options.levelsDir,
      WS_MAX_PER_IP: '0',
      ROOMS_PER_IP_PER_MIN: '0',
      MAX_ROOMS: String(rooms + 10),
    },
    options.serverSession === 'own',
    extraNodeArgs,
    serverRoot,
  );
  const serverScheduling = scheduling(/** @type {number} */ (server.child.pid));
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

  // Several consecutive windows, each reported on its own: the cores are shared, so a
  // window disturbed by other work shows as such (load average, event-loop delays) instead of
  // hiding in one average.
  const windows = [];
  let gcBefore = gcStats(await scrapeMetrics(server.url));
  const totals = { latenciesMs: [], pingMs: [], shots: 0, seconds: 0, cpuS: 0, clientCpuS: 0 };
  const errors = {};
  for (let w = 0; w < options.windows; w += 1) {
    const loadBefore = loadavg()[0];
    const before = processStats(server.child.pid);
    const clientCpuBefore = process.cpuUsage();
    const start = performance.now();
    for (const worker of workers) worker.postMessage({ type: 'measure', on: true });
    await sleep((options.durationS * 1000) / options.windows);
    for (const worker of workers) worker.postMessage({ type: 'measure', on: false });
    const seconds = (performance.now() - start) / 1000;
    const after = processStats(server.child.pid);
    const clientCpu = process.cpuUsage(clientCpuBefore);
    await sleep(500); // the last shots of the window arrive
    const metrics = await scrapeMetrics(server.url);
    const gcNow = gcStats(metrics);
    const gc = {
      pauses: gcNow.count - gcBefore.count,
      totalMs: 1000 * (gcNow.sumS - gcBefore.sumS),
      over50ms: gcNow.over50ms - gcBefore.over50ms,
    };
    gcBefore = gcNow;
    const reports = await Promise.all(workers.map((wk) => ask(wk, { type: 'report' }, 'report')));
    const latencies = reports.flatMap((r) => r.latenciesMs).sort((x, y) => x - y);
    const pings = reports.flatMap((r) => r.pingMs).sort((x, y) => x - y);
    const shots = reports.reduce((sum, r) => sum + r.shots, 0);
    for (const r of reports) {
      for (const [code, n] of Object.entries(r.errors)) errors[code] = (errors[code] ?? 0) + n;
    }
    windows.push({
      seconds,
      shotsPerS: shots / seconds,
      latency: summary(latencies),
      ping: summary(pings),
      serverCpuPct: (100 * (after.cpuS - before.cpuS)) / seconds,
      serverWaitPct: (100 * (after.runQueueWaitS - before.runQueueWaitS)) / seconds,
      clientCpuPct: (100 * (clientCpu.user + clientCpu.system)) / 1e6 / seconds,
      serverLoopMaxMs: 1000 * (metrics['nodejs_eventloop_delay_seconds{quantile="1"}'] ?? NaN),
      botLoopMaxMs: Math.max(...reports.map((r) => r.loopDelayMs.max)),
      load: [loadBefore, loadavg()[0]],
      rssMiB: after.rssBytes / 2 ** 20,
      gc,
    });
    for (const v of latencies) totals.latenciesMs.push(v);
    for (const v of pings) totals.pingMs.push(v);
    totals.shots += shots;
    totals.seconds += seconds;
    totals.cpuS += after.cpuS - before.cpuS;
    totals.clientCpuS += (clientCpu.user + clientCpu.system) / 1e6;
    log(`window ${w + 1}: ${JSON.stringify(windows.at(-1))}`);
  }
  const metrics = await scrapeMetrics(server.url);
  const final = await Promise.all(workers.map((wk) => ask(wk, { type: 'report' }, 'report')));
  const memory = processStats(server.child.pid);
  await Promise.all(workers.map((wk) => ask(wk, { type: 'close' }, 'closed')));
  await Promise.all(workers.map((wk) => wk.terminate()));
  const exitCode = await server.stop();

  totals.latenciesMs.sort((x, y) => x - y);
  totals.pingMs.sort((x, y) => x - y);
  const simCount = metrics['flagstick_simulation_seconds_count'] ?? 0;
  const result = {
    players,
    rooms,
    held: final.reduce((sum, r) => sum + r.held, 0),
    serverHeld: metrics['flagstick_players_connected'] ?? NaN,
    rampS,
    windowS: totals.seconds,
    shotsPerS: totals.shots / totals.seconds,
    latency: summary(totals.latenciesMs),
    over150: totals.latenciesMs.length - countAtMost(totals.latenciesMs, 150),
    ping: summary(totals.pingMs),
    bestWindowP99: Math.min(...windows.map((w) => w.latency.p99)),
    serverCpuPct: (100 * totals.cpuS) / totals.seconds,
    clientCpuPct: (100 * totals.clientCpuS) / totals.seconds,
    rssMiB: memory.rssBytes / 2 ** 20,
    peakRssMiB: memory.peakRssBytes / 2 ** 20,
    simMeanUs: simCount ? (1e6 * metrics['flagstick_simulation_seconds_sum']) / simCount : NaN,
    errors,
    unexpectedCloses: final.reduce((sum, r) => sum + r.closes, 0),
    holeEnds: final.reduce((sum, r) => sum + r.holeEnds, 0),
    courseEnds: final.reduce((sum, r) => sum + r.courseEnds, 0),
    exitCode,
    windows,
    scheduling: { server: serverScheduling, bots: scheduling('self') },
    serverNodeArgs: server.nodeArgs,
    extraNodeArgs,
    serverVersion: checkoutVersion(serverRoot),
  };
  log(JSON.stringify({ ...result, windows: undefined }));
  return result;
}

/**
 * The same load on V8's default young generation, measured right after the main run.
 * @param {any} r
 * @param {any} b
 * @param {(n: number, digits?: number) => string} f
 */
function baselineSection(r, b, f) {
  const gc = (x) =>
    x.windows.reduce(
      (t, w) => ({
        pauses: t.pauses + w.gc.pauses,
        totalMs: t.totalMs + w.gc.totalMs,
        over50ms: t.over50ms + w.gc.over50ms,
      }),
      { pauses: 0, totalMs: 0, over50ms: 0 },
    );
  const wait = (x) => x.windows.reduce((t, w) => t + w.serverWaitPct, 0) / x.windows.length;
  const [gr, gb] = [gc(r), gc(b)];
  const row = (name, a, c, digits = 1) =>
    `| ${name} | ${f(a, digits)} | ${f(c, digits)} | ${f(c / a, 2)} |`;
  const what =
    b.serverVersion !== r.serverVersion
      ? `the server at ${b.serverVersion}`
      : `a server run with \`${b.extraNodeArgs.join(' ')}\` after \`npm start\`'s flags`;
  const perThousand = (x) => (1000 * x.serverCpuPct) / x.held;
  return `## Baseline: the same load on ${what}

Measured right after the run above, on a fresh server (\`--baseline-node-args\`,
\`--baseline-root\`). Runs one after the other share the machine's load only roughly:
compare with the window tables' load averages and "waiting for a CPU" in mind.

| measure | ${r.serverVersion} (above) | baseline | baseline ÷ above |
| ------- | -------------- | ------- | ---------------- |
${row('server CPU per 1,000 players held, % of one core', perThousand(r), perThousand(b), 2)}
${row('shot-to-broadcast p50, ms', r.latency.p50, b.latency.p50, 2)}
${row('shot-to-broadcast p99, ms', r.latency.p99, b.latency.p99, 2)}
${row('ping round trip p99, ms', r.ping.p99, b.ping.p99, 2)}
${row('server GC pauses', gr.pauses, gb.pauses, 0)}
${row('server GC pause time in all, ms', gr.totalMs, gb.totalMs, 0)}
| server GC pauses over 50 ms | ${gr.over50ms} | ${gb.over50ms} | |
${row('server waiting for a CPU, % of the time', wait(r), wait(b))}
${row('server CPU, % of one core', r.serverCpuPct, b.serverCpuPct)}
${row('server peak RSS, MiB', r.peakRssMiB, b.peakRssMiB)}
| players held | ${r.held} | ${b.held} | |

`;
}

/**
 * The report's part that bench/load-heavy.js writes (from its marker to the end), kept as it
 * is: each benchmark rewrites only its own section.
 * @param {string} path
 */
function keptSection(path) {
  let current;
  try {
    current = readFileSync(path, 'utf8');
  } catch {
    return ''; // no report yet
  }
  const at = current.indexOf('<!-- bench/load-heavy.js:');
  return at >= 0 ? `\n${current.slice(at)}` : '';
}

/** @param {string} text */
function log(text) {
  process.stderr.write(`[bench:load] ${text}\n`);
}

function report(r, baseline, options, command, date) {
  const f = (n, digits = 1) => (Number.isFinite(n) ? n.toFixed(digits) : 'n/a');
  const schedText =
    `normal priority, nothing raised. Server: ${r.scheduling.server}` +
    (options.serverSession === 'own'
      ? ' (`--server-session own`: its own session, as a service runs)'
      : " (`--server-session shared`: in the bots' session)") +
    `; bots: ${r.scheduling.bots}. Other sessions on the machine share the cores with both`;
  const cpu = cpus();
  const verdict = (ok) => (ok ? 'met' : '**not met**');
  const rows = r.windows
    .map(
      (w, i) =>
        `| ${i + 1} | ${f(w.seconds)} | ${f(w.shotsPerS)} | ${f(w.latency.p50, 2)} | ${f(w.latency.p99, 2)} | ` +
        `${f(w.latency.max)} | ${f(w.ping.p50, 2)} / ${f(w.ping.p99, 2)} | ${f(w.serverCpuPct)} | ` +
        `${f(w.serverWaitPct)} | ` +
        `${f(w.serverLoopMaxMs)} / ${f(w.botLoopMaxMs)} | ` +
        `${w.gc.pauses} / ${f(w.gc.totalMs, 0)} / ${w.gc.over50ms} | ${f(w.load[0], 2)} / ${f(w.load[1], 2)} |`,
    )
    .join('\n');
  return `# Server load benchmark

Generated by \`npm run bench:load\` (\`bench/load.js\`); do not edit by hand.

- **Date:** ${date.toISOString()}
- **Command:** \`${command}\`
- **Machine:** ${cpu.length} × ${cpu[0]?.model ?? 'unknown CPU'}, ${f(totalmem() / 2 ** 30)} GiB RAM,
  ${platform()} ${release()}, Node.js ${process.version}. The cores are shared with other
  work, so numbers vary from run to run: each window below carries the machine's load
  average, and the ping baseline is measured in the same window, on the same sockets and
  event loops.
- **Set-up:** the real server (\`${['node', ...r.serverNodeArgs, 'server/index.js'].join(' ')}\`) in its own process on 127.0.0.1, on
  the built-in course (\`${options.levelsDir.replace(root, '')}\`). The bots run in a second
  process, in ${options.workers} worker threads (whole rooms per thread, so a shooter and its
  receivers share one clock): ${r.players} players in ${r.rooms} rooms of ${options.roomSize},
  simultaneous mode, each shooting 6 to 10 s (mean ${options.intervalS} s) after its previous
  shot whenever its ball is at rest, aimed roughly at the cup. Ramp-up ${f(r.rampS)} s,
  warm-up ${options.warmupS} s, then ${r.windows.length} measured windows, ${f(r.windowS)} s in all.
- **Scheduling:** ${schedText}.

## Results over all windows

| measure                                          | value |
| ------------------------------------------------ | ----- |
| players held to the end (bots / server)          | ${r.held} / ${r.serverHeld} of ${r.players} |
| shots accepted per second                        | ${f(r.shotsPerS)} |
| shot-to-broadcast latency p50                    | ${f(r.latency.p50, 2)} ms |
| shot-to-broadcast latency p99                    | ${f(r.latency.p99, 2)} ms |
| shot-to-broadcast latency max                    | ${f(r.latency.max, 2)} ms |
| latency samples (shot × receiver)                | ${r.latency.n} |
| baseline: ping round trip p50 / p99              | ${f(r.ping.p50, 2)} / ${f(r.ping.p99, 2)} ms (${r.ping.n} pings) |
| p50 shot latency ÷ p50 ping round trip           | ${f(r.latency.p50 / r.ping.p50, 2)} |
| server CPU (share of one core)                   | ${f(r.serverCpuPct)} % |
| bot process CPU, all threads (share of one core) | ${f(r.clientCpuPct)} % |
| server memory: RSS / peak RSS                    | ${f(r.rssMiB)} / ${f(r.peakRssMiB)} MiB |
| server memory per player                         | ${f((r.rssMiB * 1024) / r.players)} KiB |
| mean simulation time per shot                    | ${f(r.simMeanUs)} µs |
| holes finished / courses finished                | ${r.holeEnds} / ${r.courseEnds} |
| refused shots and other errors                   | ${JSON.stringify(r.errors)} |
| connections lost                                 | ${r.unexpectedCloses} |
| server exit code after SIGTERM                   | ${r.exitCode} |

${baseline ? baselineSection(r, baseline, f) : ''}## Window by window

| window | s | shots/s | p50 ms | p99 ms | max ms | ping p50 / p99 ms | server CPU % | server waiting for a CPU % | loop delay max ms (server / bots) | server GC pauses / ms in all / over 50 ms | load avg before / after |
| ------ | - | ------- | ------ | ------ | ------ | ----------------- | ------------ | -------------------------- | --------------------------------- | ----------------------------------------- | ----------------------- |
${rows}

Latency is measured from the moment a bot sends \`shot\` to the moment each player of its room
(the shooter included) has received and parsed the \`shot\` broadcast. It therefore includes
the bots' own event-loop delay, exactly as the ping baseline does; the event-loop delays show
which side a slow sample came from (the server's is over its current minute), and "server
waiting for a CPU" is the share of the window the server's main thread was ready to run but
had no core (\`/proc/PID/task/PID/schedstat\`): time the machine's other work took from it.

On a shared machine p99 is decided by scheduling, not by game work: the ping baseline, which
goes through the same sockets and event loops but does no game work, has about the same p99
as the shots in each window, and a window's p99 rises with the share of it the server spent
waiting for a CPU. A CPU profile of the server under this load
(\`BENCH_SERVER_NODE_ARGS="--cpu-prof --cpu-prof-dir=/tmp/prof" node bench/load.js --duration-s 20 --windows 1\`,
15 s of steady play on 2026-12-14) put about 60 % of its busy time in the \`writev\` system call
of the broadcasts (on loopback, the kernel's TCP path of the receiving side too), and about a
fifth in JavaScript: parsing and checking messages, the simulations, encoding each message
once per broadcast (and, since then, its UTF-8 bytes once per broadcast rather than per
recipient) and garbage collection. A server that shares one scheduling group with its bots
(\`node bench/load.js --server-session shared\`) measured a p99 of 285 ms, against 24.7 ms
for \`node bench/load.js\` run just before it, under the same machine load (about 5.6 on two
cores) on 2026-12-14.

Garbage collection is not what limits p99 here either: with a young generation four times
V8's default (\`--baseline-node-args --max-semi-space-size=64\`) the server paused for it 4.2
times less often (17 against 72 pauses in 60 s) but only 1.2 times less in all (499 against
583 ms), and over two back-to-back pairs p99 followed the machine's load, not the flag
(587 ms with the default then 31.6 ms with the flag; 634 ms with the flag then 10.9 ms with
the default; 2026-12-14). The server therefore keeps V8's heap sizes. It does run with one V8
background thread instead of node's four (\`--v8-pool-size=1\`, server/node-flags.js): a
major collection's four helpers starve a server that shares its cores (docs/hosting.md,
"Garbage collection threads"); \`node bench/load.js --baseline-node-args --v8-pool-size=4\`
compares the two. The GC column of the window table shows, run by run, what collection costs
the server.

## Targets

- at least 10,000 connected players on one server process: ${verdict(r.players >= 10000 && r.held === r.players)}
  (${r.held} held);
- shot-to-broadcast p99 at most 50 ms: ${verdict(r.latency.p99 <= 50)} over all windows
  (${f(r.latency.p99, 2)} ms; best window ${f(r.bestWindowP99, 2)} ms);
- on loopback, the others see the ball move within 150 ms of the shot (their replay starts
  when the \`shot\` broadcast arrives): ${verdict(r.latency.p99 <= 150)} at p99
  (${f(r.latency.p99, 2)} ms; ${f((100 * r.over150) / r.latency.n, 3)} % of the deliveries
  took longer, the slowest ${f(r.latency.max, 1)} ms).

For scale: Colyseus documents about 1,000 to 2,000 CCU per vCPU for its state-synchronised
rooms. Here a ball at rest costs nothing: the server's work is one simulation and two
broadcasts per shot, so ${r.players} players at one shot every ${options.intervalS} s each used
${f(r.serverCpuPct)} % of one core.
`;
}

main().catch((err) => {
  log(err.stack ?? String(err));
  serverChild?.kill('SIGTERM'); // in its own session, it would outlive us
  process.exit(2);
});

/**
 * The commit a checkout is at, for the report ("abc1234", or the directory when git cannot
 * say).
 * @param {string} dir
 */
function checkoutVersion(dir) {
  try {
    const head = execFileSync('git', ['-C', dir, 'rev-parse', '--short', 'HEAD'], {
      encoding: 'utf8',
      stdio: ['ignore', 'pipe', 'ignore'],
    });
    return head.trim();
  } catch {
    return dir;
  }
}
