/**
 * docs/bench/cluster.md from what bench/cluster.js measured: pure, data in and Markdown out,
 * with the targets of the issue and whether each was met.
 */
import { cpus, platform, release, totalmem } from 'node:os';

/** The issue's targets. */
export const TARGETS = Object.freeze({
  players: 15000,
  crossP99Ms: 50,
  recoveryS: 5,
});

/** @param {number} n @param {number} [digits] */
const f = (n, digits = 1) => (Number.isFinite(n) ? n.toFixed(digits) : 'n/a');
/** @param {{ p50: number, p99: number, max: number }} s */
const lat = (s) => `${f(s.p50, 2)} / ${f(s.p99, 2)} / ${f(s.max, 1)}`;
const verdict = (/** @type {boolean} */ ok) => (ok ? 'met' : '**not met**');
/** @param {Record<string, number>} counts */
const codes = (counts) =>
  Object.keys(counts).length
    ? Object.entries(counts)
        .map(([k, n]) => `${k} × ${n}`)
        .join(', ')
    : 'none';

/**
 * The players' return after the kill, by kind (bench/cluster-bots.js `phases`).
 * @param {Record<string, Record<string, { n: number, p50: number, max: number }>>} phases
 * @param {string} dead
 */
function phaseRows(phases, dead) {
  const pm = (/** @type {{ n: number, p50: number, max: number }} */ x) =>
    x?.n ? `${f(x.p50, 2)} / ${f(x.max, 2)}` : '–';
  const kinds = [
    ['deadRoomOnDead', `of ${dead}'s rooms, on ${dead}`],
    ['deadRoomOnLive', `of ${dead}'s rooms, on a live node`],
    ['liveRoomOnDead', `of other rooms, on ${dead}`],
  ];
  const rows = [];
  for (const [kind, label] of kinds) {
    const p = phases[kind];
    if (!p) continue;
    const reseated = p.reseated?.n ?? 0;
    const reconnected = p.closed?.n ?? 0;
    if (reconnected) {
      rows.push(
        `| ${label} | reconnecting | ${reconnected} | ${pm(p.back)} | ${pm(p.closed)} | ${pm(p.reconnect)} | ${pm(p.resume)} |`,
      );
    }
    if (reseated) {
      rows.push(
        `| ${label} | their node's re-seat | ${reseated} | ${pm(p.reseated)} | – | – | – |`,
      );
    }
  }
  return rows.join('\n');
}

/**
 * @param {object} parts
 * @param {any} parts.cluster  runCluster's result
 * @param {any} parts.baseline  runBaseline's result, or null
 * @param {any} parts.options
 * @param {any} parts.meta  command, date, wallS, loadBefore, loadAfter, serverVersion, ...
 * @param {string} parts.root  the repository, to print paths relative to it
 * @returns {{ text: string, passed: boolean }}
 */
export function clusterReport({ cluster: c, baseline: b, options, meta, root }) {
  const s = c.steady;
  const nodeCpu = s.cpuPct.slice(0, -1);
  const nodeCpuSum = nodeCpu.reduce((n, x) => n + x, 0);
  const redisCpu = s.cpuPct.at(-1);
  const perThousand = (1000 * nodeCpuSum) / c.held;
  const basePerThousand = b ? (1000 * b.cpuPct[0]) / b.held : NaN;
  const k = c.kill;
  const ck = c.check;

  const heldAll = c.held === c.players && c.players >= TARGETS.players;
  const crossOk = s.cross.p99 <= TARGETS.crossP99Ms;
  const recoveredAll = k.toRecover > 0 && k.recovered === k.toRecover;
  // The issue's fault list: within 5 s another process owns each room, rebuilt from its log.
  const recoveryOk = recoveredAll && k.adoptedS.max <= TARGETS.recoveryS;
  const othersOk = k.otherResumed === k.otherPlayers;
  const nothingLost =
    ck.lost === 0 && ck.twice === 0 && ck.strokeMismatches === 0 && ck.roomsWithoutLog === 0;
  const passed = heldAll && crossOk && recoveryOk && othersOk && nothingLost;

  const cpu = cpus();
  const load = (/** @type {number[]} */ l) => l.map((x) => f(x, 2)).join(' / ');
  const rel = (/** @type {string} */ p) => p.replace(root, '') || '.';
  const names = ['node1', 'node2', 'node3'];

  const windowRows = (/** @type {any} */ run, /** @type {string} */ label) =>
    run.windows
      .map(
        (/** @type {any} */ w, /** @type {number} */ i) =>
          `| ${label} ${i + 1} | ${f(w.seconds)} | ${f(w.shotsPerS)} | ${lat(w.same)} | ` +
          `${w.cross.n ? lat(w.cross) : '–'} | ${w.pings.map((p) => f(p.p99, 1)).join(' / ')} | ` +
          `${w.cpuPct.map((x) => f(x)).join(' / ')} | ${w.waitPct.map((x) => f(x)).join(' / ')} | ${w.serverLoopMaxMs.map((x) => f(x, 0)).join(' / ')} / ${f(w.botLoopMaxMs, 0)} | ` +
          `${w.gc.map((g) => `${g.pauses}/${f(g.totalMs, 0)}`).join(' ')} | ${f(w.load[0], 2)} / ${f(w.load[1], 2)} |`,
      )
      .join('\n');

  /** @param {Array<{ node: string, kinds: any[] }>} list */
  const problemRows = (list) =>
    list
      .flatMap((p) =>
        p.kinds.map(
          (/** @type {any} */ kind) =>
            `| ${p.node} | ${kind.event} | ${kind.level} | ${kind.count} | \`${kind.first
              .replace(/\|/g, '\\|')
              .slice(0, 300)}\` |`,
        ),
      )
      .join('\n') || '| – | none | | | |';

  const a = c.after;
  const afterSection = a
    ? `## After the recovery: the two nodes left

One window of ${f(a.seconds)} s on ${k.liveNames.slice(0, -1).join(' and ')}, ${c.afterHeld} players
held, latency classified by the rooms' owners after the adoption (read from \`room:CODE\`).

| measure | value |
| ------- | ----- |
| shots accepted per second | ${f(a.shotsPerS)} |
| shot-to-broadcast p50 / p99 / max, receiver on the owner | ${lat(a.same)} ms |
| shot-to-broadcast p50 / p99 / max, receiver on the other node | ${lat(a.cross)} ms |
| CPU, % of one core (${k.liveNames.join(' / ')}) | ${a.cpuPct.map((x) => f(x)).join(' / ')} |
| Redis commands per second | ${f(a.redisCommandsPerS, 0)} |
| load average before / after | ${f(a.windows[0].load[0], 2)} / ${f(a.windows[0].load[1], 2)} |

`
    : '';

  const text = `# Cluster benchmark

Generated by \`npm run bench:cluster\` (\`bench/cluster.js\`); do not edit by hand.

- **Date:** ${meta.date.toISOString()}
- **Command:** \`${meta.command}\` (${f(meta.wallS, 0)} s in all)
- **Machine:** ${cpu.length} × ${cpu[0]?.model ?? 'unknown CPU'}, ${f(totalmem() / 2 ** 30)} GiB RAM,
  ${platform()} ${release()}, Node.js ${process.version}, Redis ${c.redisVersion}. Load average
  (1 / 5 / 15 min) ${load(meta.loadBefore)} before the run and ${load(meta.loadAfter)} after
  it. The cores are shared with other work, and everything below runs on the same
  ${cpu.length} cores: the three nodes, Redis and the bots. Each window carries the machine's
  load average, and "waiting for a CPU" is how long each process's main thread was ready to
  run with no core free.
- **Server:** \`${meta.serverVersion}\` (${
    options.serverRoot === root ? 'this checkout' : options.serverRoot
  }), \`${['node', ...meta.serverNodeArgs, 'server/index.js'].join(' ')}\` (the flags of
  server/node-flags.js, as \`npm start\` has them, then any \`BENCH_SERVER_NODE_ARGS\`)
  with \`LOG_LEVEL=warn WS_MAX_PER_IP=0 ROOMS_PER_IP_PER_MIN=0 MAX_ROOMS=${c.rooms + 10}\` and
  the default \`CLUSTER_LEASE_MS\` (3000), on the built-in course (\`${rel(options.levelsDir)}\`).
- **Set-up:** one redis-server (append-only file, \`appendfsync everysec\`, as
  docker-compose.cluster.yml runs it) and three nodes (\`REDIS_URL=… NODE_ID=node1…3\`),
  each in a session of its own as a service runs, on 127.0.0.1. The bots run in this
  process, in ${options.workers} worker threads (whole rooms per thread, so that a shooter
  and its receivers share one clock): ${c.players} players in ${c.rooms} rooms of
  ${options.roomSize}, simultaneous mode, each shooting 6 to 10 s (mean ${options.intervalS} s)
  after its previous shot whenever its ball is at rest. Player k of room r connects to node
  (k + r) mod 3, so the room's creator is on the node that creates and owns it, one more
  player is on that node, and one player is on each of the two others: every room spans
  the three processes. ${
    options.startSpreadS > 0
      ? `Each room's host starts its game at a moment drawn at random within
  ${options.startSpreadS} s of the room filling, about one hole's length, as the hosts of a
  real population start theirs whenever they like: in the windows, rooms are at every point of
  their holes (playing, ending one, starting the next), not all in step.`
      : `Each room's host starts its game as soon as the room is full (\`--start-spread-s 0\`): the
  rooms play their holes in step, all ending them within a few seconds.`
  } Ramp-up ${f(c.rampS)} s, then the ${options.startSpreadS} s over which the rooms start,
  a warm-up of ${options.warmupS} s, then ${s.windows.length} windows, ${f(s.seconds)} s in all.
- **Baseline, same run:** ${
    b
      ? `before the cluster, one server without \`REDIS_URL\` (same settings) holding
  ${b.players} players in ${b.rooms} rooms, the cluster's load per process, with the same bots,
  ramp-up ${f(b.rampS)} s, the same start spread, warm-up and windows.`
      : 'not run (`--baseline no`).'
  }
- **Scheduling:** normal priority, nothing raised. ${c.scheduling.join('; ')}${
    b ? `; baseline server: ${b.scheduling}` : ''
  }; bots: ${meta.benchScheduling}.

## Steady play

| measure | cluster: 3 nodes + Redis | baseline: 1 process |
| ------- | ------------------------ | ------------------- |
| players held (bots welcomed / servers' \`flagstick_players_connected\`) | ${c.held} / ${c.serverHeld} of ${c.players} | ${b ? `${b.held} / ${b.serverHeld} of ${b.players}` : '–'} |
| shots accepted per second | ${f(s.shotsPerS)} | ${b ? f(b.shotsPerS) : '–'} |
| shot-to-broadcast p50 / p99 / max, receiver on the room's owner | ${lat(s.same)} ms | ${b ? `${lat(b.same)} ms` : '–'} |
| shot-to-broadcast p50 / p99 / max, receiver on another process | ${lat(s.cross)} ms | – |
| shot-to-broadcast p50 / p99 / max, every receiver | ${lat(s.all)} ms | ${b ? `${lat(b.all)} ms` : '–'} |
| latency samples (shot × receiver): owner's / other process | ${s.same.n} / ${s.cross.n} | ${b ? b.same.n : '–'} |
| node CPU, % of one core (${names.join(' / ')}) | ${nodeCpu.map((x) => f(x)).join(' / ')} | ${b ? f(b.cpuPct[0]) : '–'} |
| node CPU in all, % of one core | ${f(nodeCpuSum)} | ${b ? f(b.cpuPct[0]) : '–'} |
| **node CPU per 1,000 players held**, % of one core | **${f(perThousand, 2)}** | **${f(basePerThousand, 2)}** (cluster ÷ baseline: ${f(perThousand / basePerThousand, 2)}) |
| **Redis CPU**, % of one core | **${f(redisCpu)}** | – |
| Redis commands per second / memory used at the end | ${f(s.redisCommandsPerS, 0)} / ${f(c.redisMemoryMiB)} MiB | – |
| main threads waiting for a CPU, % of the time (${names.join(' / ')} / Redis) | ${s.waitPct.map((x) => f(x)).join(' / ')} | ${b ? f(b.waitPct[0]) : '–'} |
| bot process CPU, all threads, % of one core | ${f(s.clientCpuPct)} | ${b ? f(b.clientCpuPct) : '–'} |
| peak RSS per node, MiB | ${c.peakRssMiB.map((x) => f(x)).join(' / ')} | ${b ? f(b.peakRssMiB) : '–'} |
| sockets on the nodes / relayed to another node (metrics) | ${c.socketsHere} / ${c.relayedSockets} | – |
| refused shots and other errors in the windows | ${codes(s.errors)} | ${b ? codes(b.errors) : '–'} |
| connections lost before the kill | ${c.closesBeforeKill} | ${b ? b.closes : '–'} |

Latency is measured from the moment a bot sends \`shot\` to the moment each player of its
room (the shooter included) has received and parsed the \`shot\` broadcast, so it includes the
bots' own event-loop delay. By path (shooter's process, receiver's process, relative to the
room's owner), p50 / p99 / max in ms and samples:

| shooter \\ receiver | on the owner | on another process |
| ------------------- | ------------ | ------------------ |
| on the owner (no relay in) | ${lat(s.paths[3])} (${s.paths[3].n}) | ${lat(s.paths[2])} (${s.paths[2].n}) |
| on another process (relayed in) | ${lat(s.paths[1])} (${s.paths[1].n}) | ${lat(s.paths[0])} (${s.paths[0].n}) |

A shot from a player on another process crosses Redis pub/sub to the owner, which appends it
to the room's stream; the broadcast to receivers on other processes rides on the append (the
script that stores the shot publishes it), and the owner sends its own receivers theirs once
Redis has answered. So every shot touches Redis once on the owner, for the append, and once
more on the way in when its shooter is on another process.

## Window by window

Ping p99 is the round trip of probe sockets answered by each node itself (no game work, no
relay). CPU is % of one core (nodes, then Redis); GC is pauses / ms in all per node. A
node's loop delay max is its \`/metrics\` figure, over the node's current minute: it may reach
back before the window (into the ramp-up); the bots' is the window's own.

| window | s | shots/s | owner's receivers p50 / p99 / max ms | other process p50 / p99 / max ms | ping p99 ms by node | CPU % | waiting for a CPU % | loop delay max ms (nodes / bots) | GC | load avg before / after |
| ------ | - | ------- | ------------------------------------ | -------------------------------- | ------------------- | ----- | ------------------- | -------------------------------- | -- | ----------------------- |
${windowRows(s, 'cluster')}
${b ? windowRows(b, 'baseline') : ''}

## Kill: SIGKILL of ${k.node} under load

${k.node} was killed with SIGKILL during play (load average ${f(k.loadAtKill, 2)}). Its own
players' sockets died with it (close ${codes(k.closeCodes)} over the run), and every such bot
did what the client does: reconnect to a live node (round-robin) after the client's back-off
and \`resume\` with its token, again after \`SERVICE_UNAVAILABLE\`. The players of its rooms
whose sockets were on the live nodes (relayed) were taken back by those nodes once they saw it
dead: their node sent their seats' \`resume\` wherever the room went, and they got a fresh
\`welcome\` on the sockets they had (${k.reseats} re-seats, \`flagstick_cluster_reseats_total\`).
The bench waited until every player concerned was welcomed again (${k.playersResumed} of
${k.playersNeeded}, after ${f(k.waitedS)} s; at most ${options.recoveryTimeoutS} s).

A room is recovered when a live node owns it again, rebuilt from its log (the issue's fault
list: "within 5 s, another process owns each of its rooms"). Its players are back when each
of them has been welcomed again, which also takes their reconnection: that is reported apart.
When a room was rebuilt is read from the live nodes' logs: the time (pino's, epoch ms on this
machine's clock, as the kill's) of its \`room_adopted\` line, which a node writes once the room
is rebuilt and in its registry. The first room was rebuilt ${f(k.adoptedS.first, 2)} s after the
kill. A killed node's connections to Redis close with it, and the live nodes take it for dead
once it has had none for 1 s (server/cluster/presence.js: each node's lease thread lists
Redis's clients every 250 ms, and the node's sweep adopts as soon as it has fenced the dead
node), or when its lease runs out (the default 3000 ms, renewed every 750 ms: 2.25 to 3 s
after the kill), whichever comes first.

| measure | value | target |
| ------- | ----- | ------ |
| rooms to recover (owned by ${k.node}) | ${k.toRecover} | |
| rooms recovered (\`room:CODE\` owned by a live node, every player resumed) | ${k.recovered} of ${k.toRecover} | all: ${verdict(recoveredAll)} |
| **seconds to recover**, by room (kill → a live node owns it, rebuilt from its log): p50 / max | **${f(k.adoptedS.p50, 2)} / ${f(k.adoptedS.max, 2)}** | ≤ ${TARGETS.recoveryS} s: ${verdict(recoveryOk)} |
| seconds until its players are back, by room (kill → the room's last player welcomed): p50 / max | ${f(k.roomSeconds.p50, 2)} / ${f(k.roomSeconds.max, 2)} | |
| players of other rooms who were on ${k.node}: resumed | ${k.otherResumed} of ${k.otherPlayers} | all: ${verdict(othersOk)} |
| their seconds from the kill to the welcome: p50 / max | ${f(k.otherSeconds.p50, 2)} / ${f(k.otherSeconds.max, 2)} | |
| rooms adopted (\`flagstick_cluster_takeovers_total\` of the live nodes; of the dead node's, with a \`room_adopted\` line) | ${k.takeovers}; ${k.adoptedRooms} | ${k.toRecover} |
| rooms a live node lost to the other (\`room_lost\` in their logs) | ${k.roomsLostBetweenLive} | 0 |
| live nodes' leases (\`node:ID\`, ${k.leases[0]?.samples ?? 0} samples each from the kill to the last welcome): least time left, samples with none | ${k.leases
    .map(
      (/** @type {any} */ l) =>
        `${l.id}: ${l.gone ? `**gone in ${l.gone}**` : `${f(l.leastLeftMs, 0)} ms, none gone`}`,
    )
    .join('; ')} | never gone |
| resume answers other than \`welcome\` | ${codes(k.resumeErrors)} | |
| CPU from the kill to the last welcome, % of one core (${k.liveNames.join(' / ')} / bots) | ${[...k.recoveryCpuPct, k.recoveryBotCpuPct].map((/** @type {number} */ x) => f(x)).join(' / ')} | |
| shots accepted over the whole run (seen broadcast by their shooter) | ${ck.accepted} | |
| shots in the rooms' streams | ${ck.shots} | |
| **shots lost** (accepted, missing from the room's stream) | **${ck.lost}** | 0: ${verdict(ck.lost === 0)} |
| **shots applied twice**: a shot twice in a stream | **${ck.twice}** | 0: ${verdict(ck.twice === 0)} |
| **shots applied twice**: resumed welcomes whose strokes differ from the stream's | **${ck.strokeMismatches}** of ${ck.strokesChecked} | 0: ${verdict(ck.strokeMismatches === 0)} |
| rooms whose stream was missing or empty | ${ck.roomsWithoutLog} of ${ck.rooms} | 0 |

${
  k.roomsLostBetweenLive > 0 || k.leases.some((/** @type {any} */ l) => l.gone > 0)
    ? `Live nodes lost rooms to each other during the recovery${
        k.leases.some((/** @type {any} */ l) => l.gone > 0)
          ? ': the lease of a live node ran out (table above), so the other took it for dead and adopted its rooms too'
          : ''
      }. Those rooms' players had to resume as well, and more rooms were adopted than ${k.node} owned. A live node must never lose its lease: this run shows a defect of the cluster, not a limit of the machine.

`
    : ''
}How the players came back, seconds (p50 / max), from the bots' clocks:

| players | came back by | n | kill → welcome | kill → socket closed | close → new socket open | resume → welcome |
| ------- | ------------ | - | -------------- | -------------------- | ----------------------- | ---------------- |
${phaseRows(k.phases, k.node)}

The time to open a socket is the live nodes' and the bots' event loops accepting thousands of
connections at once on the same two cores, after the client's back-off (250 to 300 ms): the
bots' own CPU over the recovery is in the table above.
The slowest players back, in ms after the kill (home: the node the player first joined on;
node: the one it came back through; errors: answers to its resumes other than a welcome):

\`\`\`json
${JSON.stringify(k.slowest ?? [], null, 1)}
\`\`\`

The streams are read back with \`XRANGE\` after the shooting stopped, every room's, not only
the recovered ones. A shot is identified by its player and its vector (random doubles, so no
two shots share one). A resumed welcome's strokes are compared with the strokes the stream
holds at that player's \`resume\` event, counted by the game rules (each accepted shot 1, its
penalty at its \`shotEnd\`, the cap for a player timed out), independently of the Match the
server rebuilds a room with.
${
  k.notRecovered.length
    ? `\nRooms not recovered (first ${k.notRecovered.length}; home is the node a player first joined on):\n\n\`\`\`json\n${JSON.stringify(k.notRecovered, null, 1)}\n\`\`\`\n`
    : ''
}${
    ck.samples.length
      ? `\nFirst problems found in the streams:\n\n\`\`\`json\n${JSON.stringify(ck.samples, null, 1)}\n\`\`\`\n`
      : ''
  }
${afterSection}## Server logs

Warnings and errors (pino level 40 and above) the servers logged, by event, with the first
line of each (the full logs were in \`${meta.logDir}\`). During the run, up to the end of
the checks (the baseline's and each node's):

| process | event | level | count | first line |
| ------- | ----- | ----- | ----- | ---------- |
${problemRows([...(b ? [{ node: 'baseline', kinds: b.problems }] : []), ...c.problems])}

At the end, while the live nodes were stopped with SIGTERM one after the other (each drains
and hands its rooms to the others):

| process | event | level | count | first line |
| ------- | ----- | ----- | ----- | ---------- |
${problemRows(c.shutdownProblems)}

Nodes' exit codes after SIGTERM at the end: ${c.exitCodes.join(' / ')}${
    b ? `; baseline: ${b.exitCode}` : ''
  }. Holes finished / courses finished by the cluster's rooms: ${c.holeEnds} / ${c.courseEnds}.

## Targets

- ${TARGETS.players.toLocaleString('en')} players on three processes with cross-process
  p99 at most ${TARGETS.crossP99Ms} ms: ${verdict(heldAll && crossOk)} (${c.held} of
  ${c.players} held; cross-process p99 ${f(s.cross.p99, 2)} ms, best window
  ${f(Math.min(...s.windows.map((/** @type {any} */ w) => w.cross.p99)), 2)} ms);
- recovery within ${TARGETS.recoveryS} s of a SIGKILL: ${verdict(recoveryOk)} (${k.recovered}
  of ${k.toRecover} rooms recovered, every player back; the last room rebuilt by a live node
  ${f(k.adoptedS.max, 2)} s after the kill, p50 ${f(k.adoptedS.p50, 2)} s; the last room's
  players all back after ${f(k.roomSeconds.max, 2)} s, p50 ${f(k.roomSeconds.p50, 2)} s);
- nothing lost: ${verdict(nothingLost)} (${ck.lost} shots lost, ${ck.twice} in a stream twice,
  ${ck.strokeMismatches} resumed welcomes with strokes other than the stream's, of
  ${ck.strokesChecked}).

On one ${cpu.length}-core machine the three nodes, Redis and the bots share the same cores, so
this measures what clustering costs (node CPU per player against the baseline's, Redis's
CPU, the relay's latency) and whether recovery works under load, not what three machines
would hold: in production each node has cores of its own.
`;
  return { text, passed };
}
