/**
 * A minimal Prometheus registry: counters (optionally with one label), gauges read when
 * scraped, histograms and summaries, rendered in the text exposition format 0.0.4. Enough for
 * /metrics without a dependency.
 */
import { monitorEventLoopDelay, PerformanceObserver } from 'node:perf_hooks';

/** @param {string} value */
const escape = (value) => value.replace(/\\/g, '\\\\').replace(/\n/g, '\\n').replace(/"/g, '\\"');

/** @param {number} n */
const num = (n) => (Number.isFinite(n) ? String(n) : n > 0 ? '+Inf' : n < 0 ? '-Inf' : 'NaN');

export class Metrics {
  constructor() {
    /** @type {Array<{ render: () => string }>} */
    this.families = [];
  }

  /**
   * @param {string} name
   * @param {string} help
   * @param {string} [label]  one label name; inc(value) then takes its value
   */
  counter(name, help, label) {
    /** @type {Map<string, number>} */
    const values = new Map();
    if (!label) values.set('', 0);
    this.families.push({
      render: () => {
        let out = `# HELP ${name} ${help}\n# TYPE ${name} counter\n`;
        for (const [key, v] of values) {
          out += `${name}${label ? `{${label}="${escape(key)}"}` : ''} ${num(v)}\n`;
        }
        return out;
      },
    });
    return {
      /** @param {string} [labelValue] */
      inc(labelValue = '', by = 1) {
        values.set(labelValue, (values.get(labelValue) ?? 0) + by);
      },
      /** @param {string} [labelValue] */
      value: (labelValue = '') => values.get(labelValue) ?? 0,
    };
  }

  /**
   * @param {string} name
   * @param {string} help
   * @param {() => number} read  called at each scrape
   */
  gauge(name, help, read) {
    this.families.push({
      render: () => `# HELP ${name} ${help}\n# TYPE ${name} gauge\n${name} ${num(read())}\n`,
    });
  }

  /**
   * A counter kept by someone else, read when scraped.
   * @param {string} name
   * @param {string} help
   * @param {() => number} read
   */
  counterFrom(name, help, read) {
    this.families.push({
      render: () => `# HELP ${name} ${help}\n# TYPE ${name} counter\n${name} ${num(read())}\n`,
    });
  }

  /**
   * @param {string} name
   * @param {string} help
   * @param {number[]} buckets  upper bounds, ascending
   */
  histogram(name, help, buckets) {
    const counts = new Array(buckets.length).fill(0);
    let sum = 0;
    let count = 0;
    this.families.push({
      render: () => {
        let out = `# HELP ${name} ${help}\n# TYPE ${name} histogram\n`;
        let cumulative = 0;
        buckets.forEach((le, i) => {
          cumulative += counts[i];
          out += `${name}_bucket{le="${le}"} ${cumulative}\n`;
        });
        out += `${name}_bucket{le="+Inf"} ${count}\n${name}_sum ${num(sum)}\n${name}_count ${count}\n`;
        return out;
      },
    });
    return {
      /** @param {number} value */
      observe(value) {
        const i = buckets.findIndex((le) => value <= le);
        if (i >= 0) counts[i] += 1;
        sum += value;
        count += 1;
      },
      get count() {
        return count;
      },
    };
  }

  /**
   * @param {string} name
   * @param {string} help
   * @param {number[]} quantiles  e.g. [0.5, 0.99, 1]
   * @param {(q: number) => number} read  called at each scrape
   */
  summary(name, help, quantiles, read) {
    this.families.push({
      render: () => {
        let out = `# HELP ${name} ${help}\n# TYPE ${name} summary\n`;
        for (const q of quantiles) out += `${name}{quantile="${q}"} ${num(read(q))}\n`;
        return out;
      },
    });
  }

  render() {
    return this.families.map((f) => f.render()).join('');
  }
}

/**
 * The server's metrics, wired to the registry and the socket server when they exist.
 * @param {{ stats: () => { rooms: number, players: number, connected: number, spectators: number },
 *   connections: () => number,
 *   levelJobs?: () => { workers: number, running: number, queued: number },
 *   cluster?: { relayedHere: number, counts: { relayedIn: number, relayedOut: number,
 *     takeovers: number, reseats: number }, ready: () => boolean, rttMs: () => number | null } }} sources
 */
export function createServerMetrics(sources) {
  const m = new Metrics();
  m.gauge('flagstick_rooms', 'Rooms open.', () => sources.stats().rooms);
  m.gauge(
    'flagstick_players',
    'Players seated (connected or within the reconnect grace).',
    () => sources.stats().players,
  );
  m.gauge(
    'flagstick_players_connected',
    'Players with a live connection.',
    () => sources.stats().connected,
  );
  m.gauge('flagstick_spectators', 'Spectators watching.', () => sources.stats().spectators);
  m.gauge('flagstick_ws_connections', 'Open WebSocket connections.', () => sources.connections());
  const created = m.counter('flagstick_rooms_created_total', 'Rooms created here.');
  const shots = m.counter('flagstick_shots_total', 'Shots accepted and simulated.');
  const rejected = m.counter(
    'flagstick_shots_rejected_total',
    'Shots refused, by error code.',
    'code',
  );
  const simulation = m.histogram(
    'flagstick_simulation_seconds',
    'CPU time simulating one shot to its end.',
    [0.0001, 0.00025, 0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1],
  );
  const mismatches = m.counter(
    'flagstick_replay_mismatches_total',
    'desync reports: a client replay whose final state hash differed from the server.',
  );
  const messages = m.counter('flagstick_ws_messages_total', 'Client messages received.');
  const limited = m.counter(
    'flagstick_ws_closed_total',
    'Connections closed by a limit, by reason.',
    'reason',
  );
  const uploads = m.counter('flagstick_level_uploads_total', 'Level uploads, by result.', 'result');
  const jobs = sources.levelJobs ?? (() => ({ workers: 0, running: 0, queued: 0 }));
  m.gauge('flagstick_level_workers', 'Level worker threads alive.', () => jobs().workers);
  m.gauge(
    'flagstick_level_jobs_running',
    'Level checks running on a worker now.',
    () => jobs().running,
  );
  m.gauge('flagstick_level_jobs_queued', 'Level checks waiting for a worker.', () => jobs().queued);
  const jobResults = m.counter(
    'flagstick_level_jobs_total',
    'Level checks finished, by result (ok, timeout, memory, busy, failed, crashed, closed).',
    'result',
  );
  const cluster = sources.cluster;
  if (cluster) {
    m.gauge('flagstick_cluster_rooms_owned', 'Rooms this node owns.', () => sources.stats().rooms);
    m.gauge(
      'flagstick_cluster_players_here',
      'Player and spectator sockets connected to this node (its rooms or relayed).',
      () => sources.connections(),
    );
    m.gauge(
      'flagstick_cluster_relayed_sockets',
      'Sockets here whose room another node owns.',
      () => cluster.relayedHere,
    );
    m.counterFrom(
      'flagstick_cluster_relayed_messages_total',
      'Items relayed between nodes, sent and received.',
      () => cluster.counts.relayedIn + cluster.counts.relayedOut,
    );
    m.counterFrom(
      'flagstick_cluster_takeovers_total',
      'Rooms this node adopted, rebuilt from their logs.',
      () => cluster.counts.takeovers,
    );
    m.counterFrom(
      'flagstick_cluster_reseats_total',
      'Sockets here whose room moved, taken back to its new owner without a reconnect.',
      () => cluster.counts.reseats,
    );
    m.gauge('flagstick_cluster_redis_up', '1 while Redis answers, else 0.', () =>
      cluster.ready() ? 1 : 0,
    );
    m.gauge(
      'flagstick_cluster_redis_rtt_seconds',
      'Round trip of the last PING to Redis.',
      () => (cluster.rttMs() ?? NaN) / 1000,
    );
  }
  m.gauge(
    'process_resident_memory_bytes',
    'Resident memory size in bytes.',
    () => process.memoryUsage().rss,
  );
  m.gauge('nodejs_heap_used_bytes', 'V8 heap used in bytes.', () => process.memoryUsage().heapUsed);
  // Event-loop delay: how late timers fire, i.e. how long any message may wait to be
  // handled. Percentiles over the current minute (the histogram restarts every 60 s).
  const loopDelay = monitorEventLoopDelay({ resolution: 10 });
  loopDelay.enable();
  setInterval(() => loopDelay.reset(), 60_000).unref();
  m.summary(
    'nodejs_eventloop_delay_seconds',
    'Event-loop delay over the current minute.',
    [0.5, 0.99, 1],
    (q) =>
      loopDelay.count === 0 ? 0 : (q === 1 ? loopDelay.max : loopDelay.percentile(q * 100)) / 1e9,
  );
  // Garbage-collection pauses: the part of the event-loop delay the server itself causes.
  const gc = m.histogram(
    'nodejs_gc_duration_seconds',
    'Garbage-collection pauses of the main thread in seconds.',
    [0.001, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1],
  );
  const gcObserver = new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) gc.observe(entry.duration / 1000);
  });
  gcObserver.observe({ entryTypes: ['gc'] });
  m.gauge('process_cpu_seconds_total', 'User and system CPU time spent in seconds.', () => {
    const { user, system } = process.cpuUsage();
    return (user + system) / 1e6;
  });
  return {
    registry: m,
    room: {
      roomCreated: () => created.inc(),
      shotAccepted: () => shots.inc(),
      /** @param {string} code */
      shotRejected: (code) => rejected.inc(code),
      /** @param {number} seconds */
      simulated: (seconds) => simulation.observe(seconds),
      replayMismatch: () => mismatches.inc(),
    },
    socket: {
      /** @param {string} reason */
      closedForLimit: (reason) => limited.inc(reason),
      message: () => messages.inc(),
    },
    /** @param {string} result */
    upload: (result) => uploads.inc(result),
    /** @param {string} result  'ok' or a JobError reason */
    levelJob: (result) => jobResults.inc(result),
  };
}
