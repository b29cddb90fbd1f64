/**
 * The bot players of bench/load.js, run in a worker thread: each worker opens whole rooms
 * (so a shooter and the players who receive its shot share one clock and one event loop)
 * and measures shot-to-broadcast latency and a ping baseline on them. Splitting the bots
 * over several workers keeps each one's heap small, so the measuring side's own garbage
 * collection pauses stay short and touch only its share of the rooms.
 *
 * workerData: { url, rooms, roomSize, intervalS, probes }
 * messages in:  { type: 'measure', on: boolean } | { type: 'report' } | { type: 'close' }
 * messages out: { type: 'ready', players } | { type: 'report', ... } | { type: 'closed' }
 */
import { parentPort, workerData } from 'node:worker_threads';
import { performance, monitorEventLoopDelay } from 'node:perf_hooks';
import WebSocket from 'ws';

const { url, rooms, roomSize, intervalS, probes: probeCount } = workerData;
const wsUrl = `${url.replace('http', 'ws')}/ws`;

const stats = {
  measuring: false,
  shots: 0,
  /** @type {number[]} */
  latenciesMs: [],
  /** @type {number[]} */
  pingMs: [],
  /** @type {Record<string, number>} */
  errors: {},
  closes: 0,
  holeEnds: 0,
  courseEnds: 0,
};

/**
 * One bot: a player that shoots whenever its ball is at rest, 6 to 10 s after its previous
 * shot. `room.sentAt` maps playerId to when that player's shot was sent.
 */
class Bot {
  constructor(room) {
    this.room = room;
    this.me = null;
    this.hole = null;
    this.ball = null;
    this.moving = false;
    this.done = true;
    this.deadline = Infinity;
    this.timer = null;
    this.lastShotAt = 0;
    this.open = false;
    this.ws = new WebSocket(wsUrl, { perMessageDeflate: false });
    this.ws.on('message', (data) => this.onMessage(JSON.parse(data.toString())));
    this.ws.on('close', () => {
      if (this.open) stats.closes += 1;
      this.open = false;
      clearTimeout(this.timer);
    });
    this.ws.on('error', () => {});
    this.welcome = new Promise((resolve) => (this.resolveWelcome = resolve));
    this.opened = new Promise((resolve) => this.ws.once('open', resolve)).then(() => {
      this.open = true;
    });
  }

  send(msg) {
    if (this.ws.readyState === WebSocket.OPEN) this.ws.send(JSON.stringify({ v: 1, ...msg }));
  }

  onMessage(msg) {
    switch (msg.type) {
      case 'welcome':
        this.me = msg.you;
        this.resolveWelcome(msg);
        break;
      case 'holeStart':
        this.hole = msg.hole;
        this.ball = msg.hole.tee;
        this.moving = false;
        this.done = false;
        this.deadline = Infinity;
        // Spread the first shots over the interval, as players would.
        this.schedule(Math.random() * intervalS * 1000);
        break;
      case 'holeTimer':
        this.deadline = msg.deadline; // loopback: one clock with the server
        break;
      case 'shot': {
        const sent = this.room.sentAt.get(msg.shot.playerId);
        if (sent?.measured && stats.measuring) {
          stats.latenciesMs.push(performance.now() - sent.t);
          if (msg.shot.playerId === this.me.id) stats.shots += 1;
        }
        if (msg.shot.playerId === this.me.id) this.moving = true;
        break;
      }
      case 'shotResult':
        if (msg.playerId === this.me.id) {
          this.moving = false;
          this.ball = msg.ball;
          this.done = msg.holeStatus !== null;
          if (!this.done) {
            const next = this.lastShotAt + (6 + 4 * Math.random()) * 1000 - performance.now();
            this.schedule(Math.max(200, next));
          }
        }
        break;
      case 'holeEnd':
        this.done = true;
        clearTimeout(this.timer);
        if (this.room.host === this) stats.holeEnds += 1;
        break;
      case 'courseEnd':
        if (this.room.host === this) {
          stats.courseEnds += 1;
          setTimeout(() => this.send({ type: 'start' }), 1000); // rematch
        }
        break;
      case 'error':
        stats.errors[msg.code] = (stats.errors[msg.code] ?? 0) + 1;
        break;
    }
  }

  schedule(ms) {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.shoot(), ms);
  }

  /** Aims roughly at the cup, with noise, at a power between 0.3 and 0.9. */
  shoot() {
    if (this.moving || this.done || !this.hole || !this.open) return;
    if (Date.now() >= this.deadline - 50) return; // the hole time limit ran out
    const cup = this.hole.world.cup;
    const angle =
      Math.atan2(cup.y - this.ball.y, cup.x - this.ball.x) + (Math.random() - 0.5) * 1.2;
    const power = 0.3 + 0.6 * Math.random();
    this.lastShotAt = performance.now();
    this.room.sentAt.set(this.me.id, { t: this.lastShotAt, measured: stats.measuring });
    this.moving = true;
    this.send({ type: 'shot', vx: Math.cos(angle) * power, vy: Math.sin(angle) * power });
  }

  close() {
    clearTimeout(this.timer);
    this.open = false;
    this.ws.terminate();
  }
}

/** The first bot creates the room, the others join by code, then the host starts. */
async function openRoom() {
  const room = { sentAt: new Map(), host: null };
  const host = new Bot(room);
  room.host = host;
  await host.opened;
  host.send({ type: 'create', name: 'bot-0' });
  const { room: state } = await host.welcome;
  const guests = Array.from({ length: roomSize - 1 }, () => new Bot(room));
  await Promise.all(
    guests.map(async (bot, i) => {
      await bot.opened;
      bot.send({ type: 'join', code: state.code, name: `bot-${i + 1}` });
      await bot.welcome;
    }),
  );
  host.send({ type: 'start' });
  return [host, ...guests];
}

/** @type {Bot[]} */
const bots = [];
let next = 0;
await Promise.all(
  Array.from({ length: 16 }, async () => {
    while (next < rooms) {
      next += 1;
      bots.push(...(await openRoom()));
    }
  }),
);

// Probes: the same transport and event loops without game work, twice a second each,
// spread over the half second.
const probes = [];
for (let i = 0; i < probeCount; i += 1) {
  const ws = new WebSocket(wsUrl, { perMessageDeflate: false });
  await new Promise((resolve) => ws.once('open', resolve));
  ws.on('message', (data) => {
    const msg = JSON.parse(data.toString());
    if (msg.type === 'pong' && stats.measuring && msg.t >= 0)
      stats.pingMs.push(performance.now() - msg.t);
  });
  probes.push(ws);
}
const probeTimers = probes.map((ws, i) =>
  setTimeout(
    () => {
      const ping = () =>
        ws.send(
          JSON.stringify({ v: 1, type: 'ping', t: stats.measuring ? performance.now() : -1 }),
        );
      probeTimers[i] = setInterval(ping, 500);
    },
    (i * 500) / Math.max(1, probes.length),
  ),
);

const loopDelay = monitorEventLoopDelay({ resolution: 5 });
parentPort?.postMessage({ type: 'ready', players: bots.length });

parentPort?.on('message', (msg) => {
  if (msg.type === 'measure') {
    stats.measuring = msg.on;
    if (msg.on) loopDelay.enable();
    else loopDelay.disable();
  } else if (msg.type === 'report') {
    // A report covers the time since the previous one: the arrays start again.
    const latenciesMs = stats.latenciesMs;
    const pingMs = stats.pingMs;
    const errors = stats.errors;
    const shots = stats.shots;
    stats.latenciesMs = [];
    stats.pingMs = [];
    stats.errors = {};
    stats.shots = 0;
    parentPort?.postMessage({
      type: 'report',
      held: bots.filter((b) => b.open).length,
      shots,
      latenciesMs,
      pingMs,
      errors,
      closes: stats.closes,
      holeEnds: stats.holeEnds,
      courseEnds: stats.courseEnds,
      loopDelayMs: {
        p99: loopDelay.percentile(99) / 1e6,
        max: loopDelay.max / 1e6,
      },
    });
    loopDelay.reset();
  } else if (msg.type === 'close') {
    for (const timer of probeTimers) clearInterval(timer);
    for (const ws of probes) ws.terminate();
    for (const bot of bots) bot.close();
    parentPort?.postMessage({ type: 'closed' });
    parentPort?.close();
  }
});
