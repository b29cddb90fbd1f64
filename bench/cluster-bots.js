/**
 * The bot players of bench/cluster.js, in a worker thread. Each worker opens whole rooms of
 * `roomSize`, so that a shooter and the players who receive its shot share one clock. Player
 * k of room r connects to node (k + r) % nodes: the creator (k = 0) to node r % nodes, which
 * creates the room and owns it, the others spread over the other nodes, so that with three
 * nodes every room has players on all three and most broadcasts cross processes.
 *
 * A bot plays as bench/load-bots.js does (a shot 6 to 10 s after its previous one, whenever
 * its ball is at rest), and when its socket closes it does what the client does
 * (client/app.js): it reconnects after client/net/reconnect.js's back-off (250 ms doubling
 * to 4 s, 20 % jitter), to a live node picked round-robin (as a load balancer would), sends
 * `resume` with its token, and on `error` SERVICE_UNAVAILABLE sends it again after the
 * same back-off. It keeps the vectors of its own shots that it saw broadcast (accepted) and
 * what its welcome after a resume said, for the checks against the rooms' logs in Redis.
 *
 * workerData: { urls, firstRoom, rooms, roomSize, intervalS, startSpreadS, probesPerNode,
 *   redisUrl } (one url per node; firstRoom: the global number of this worker's first room;
 *   startSpreadS: a room's game starts within it of the room filling; redisUrl null for a
 *   single process)
 * messages in → out:
 *   (start) → ready {players};  measure {on};  report → report (since the last report);
 *   kill {node} → killReady (the node is about to die: reconnect elsewhere);
 *   progress → progress {needed, done} (players that must resume, and have);
 *   owners → owners (rooms' owners read again from Redis); pause {on} → paused;
 *   check {killAt} → check (the streams checked, the recovery by room); close → closed
 */
import { parentPort, workerData } from 'node:worker_threads';
import { performance, monitorEventLoopDelay } from 'node:perf_hooks';
import { createHash } from 'node:crypto';
import WebSocket from 'ws';
import Redis from 'ioredis';
import { redisKeys } from '../server/cluster/keys.js';
import { checkRoomLog } from './stream-check.js';
import { reconnectDelayMs } from '../client/net/reconnect.js';

const {
  urls,
  firstRoom,
  rooms: roomCount,
  roomSize,
  intervalS,
  startSpreadS,
  probesPerNode,
  redisUrl,
} = workerData;
const wsUrls = urls.map((/** @type {string} */ u) => `${u.replace('http', 'ws')}/ws`);
const nodeCount = wsUrls.length;
const keys = redisKeys();

/** Milliseconds since the epoch, to the microsecond; comparable across threads. */
const epochMs = () => performance.timeOrigin + performance.now();
/** How long the ramp-up waits for a create or join to be answered: the run fails after. */
const ASK_TIMEOUT_MS = 30_000;

/** The client's own back-off (250 ms doubling up to 4 s, with up to 20 % jitter). */
const backoffMs = reconnectDelayMs;

/** Latency samples by path: index 2 × (shooter on the owner) + (receiver on the owner). */
const PATHS = 4;

const stats = {
  measuring: false,
  paused: false,
  closing: false,
  /** @type {number | null} the node killed, once it is */
  dead: null,
  shots: 0,
  /** @type {number[][]} */
  latenciesMs: Array.from({ length: PATHS }, () => []),
  /** @type {number[][]} ping round trips by node */
  pingMs: Array.from({ length: nodeCount }, () => []),
  /** @type {Record<string, number>} errors answered to anything but a resume */
  errors: {},
  /** @type {Record<string, number>} errors answered to a resume */
  resumeErrors: {},
  /** @type {Record<string, number>} close codes of sockets we did not close */
  closeCodes: {},
  closesBeforeKill: 0,
  holeEnds: 0,
  courseEnds: 0,
};

/**
 * @typedef {object} Room
 * @property {number} index  global room number
 * @property {string} code
 * @property {number} owner  the node that owns it (its creator's, until a node dies)
 * @property {number} owner0  the node that created it
 * @property {number} maxStrokes
 * @property {Map<string, { t: number, measured: boolean, shooterAtOwner: boolean }>} sentAt
 *   when each player's last shot was sent
 * @property {Bot[]} bots
 */

class Bot {
  /**
   * @param {Room} room
   * @param {number} seat
   */
  constructor(room, seat) {
    this.room = room;
    this.seat = seat;
    this.index = room.index * roomSize + seat;
    this.node = (seat + room.index) % nodeCount;
    this.homeNode = this.node;
    /** @type {WebSocket | null} */
    this.ws = null;
    this.open = false;
    this.welcomed = false;
    /** @type {{ id: string, token?: string } | null} */
    this.me = null;
    this.token = '';
    /** @type {any} */
    this.hole = null;
    this.ball = { x: 0, y: 0 };
    this.moving = false;
    this.done = true;
    this.deadline = Infinity;
    /** @type {NodeJS.Timeout | undefined} */
    this.timer = undefined;
    this.lastShotAt = 0;
    /** @type {Array<[number, number]>} */
    this.accepted = [];
    /** Set when the socket closed: the next welcome answers a resume. */
    this.resuming = false;
    this.attempts = 0;
    this.resumeCount = 0;
    /** @type {{ at: number, reseated: boolean, node: number, strokes: number,
     *   holeStatus: string | null, tokenHash: string } | null} the last welcome after a resume
     *   (reseated: on the same socket, the seat taken back by its node) */
    this.resumed = null;
    /**
     * After the kill, when this bot's socket closed, when its last socket opened, when it
     * last sent `resume` and how many sockets it opened (epoch ms): the recovery's phases.
     * @type {{ closedAt: number, openedAt: number, resumeSentAt: number, sockets: number } | null}
     */
    this.phases = null;
    /** @type {string[]} error codes answered while it was resuming */
    this.errorsWhileResuming = [];
    /** @type {(msg: any) => void} */
    this.onWelcome = () => {};
    /** @type {(err: Error) => void} */
    this.onRefused = () => {};
  }

  /**
   * Opens a socket to a node; resolves once it is open, rejects if it closes first.
   * @param {number} node
   */
  connect(node) {
    this.node = node;
    this.welcomed = false;
    const ws = new WebSocket(wsUrls[node], { perMessageDeflate: false });
    this.ws = ws;
    ws.on('message', (data) => {
      if (ws === this.ws) this.onMessage(JSON.parse(data.toString()));
    });
    ws.on('error', () => {});
    return new Promise((resolve, reject) => {
      ws.once('open', () => {
        if (ws === this.ws) this.open = true;
        if (this.phases) {
          this.phases.openedAt = epochMs();
          this.phases.sockets += 1;
        }
        resolve(undefined);
      });
      ws.once('close', (code) => {
        reject(new Error(`socket to node ${node} closed (${code})`));
        if (ws === this.ws) this.onClose(code);
      });
    });
  }

  /** @param {Record<string, any>} msg */
  send(msg) {
    if (this.ws?.readyState === WebSocket.OPEN) this.ws.send(JSON.stringify({ v: 1, ...msg }));
  }

  /**
   * A welcome: the first (create or join) resolves the ramp-up; one after a resume restores
   * what this bot knows of the game from the room snapshot.
   * @param {any} msg
   */
  welcome(msg) {
    // A welcome on a socket already seated: its node took the seat back where the room went
    // (its owner died), with no reconnect (the re-seat, server/cluster/cluster-node.js).
    const reseated = this.welcomed && !this.resuming;
    this.me = msg.you;
    if (msg.you.token) this.token = msg.you.token;
    this.welcomed = true;
    this.attempts = 0;
    if (!this.resuming && !reseated) {
      this.onWelcome(msg);
      return;
    }
    clearTimeout(this.timer);
    this.resuming = false;
    this.resumeCount += 1;
    const room = msg.room;
    const me = room.players.find((/** @type {any} */ p) => p.id === msg.you.id);
    this.resumed = {
      at: epochMs(),
      reseated,
      node: this.node,
      strokes: me.strokes,
      holeStatus: me.holeStatus,
      tokenHash: createHash('sha256').update(this.token).digest('base64url'),
    };
    this.hole = room.hole;
    this.deadline = room.hole?.deadline ?? Infinity;
    this.ball = me.shot ? me.shot.start : me.ball;
    this.moving = me.shot !== null;
    this.done = room.phase !== 'playing' || me.holeStatus !== null;
    if (!this.done && !this.moving) this.schedule(500 + Math.random() * 2000);
  }

  /** @param {any} msg */
  onMessage(msg) {
    switch (msg.type) {
      case 'welcome':
        this.welcome(msg);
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
        const { playerId, vector } = msg.shot;
        const sent = this.room.sentAt.get(playerId);
        if (sent?.measured && stats.measuring) {
          const path = 2 * Number(sent.shooterAtOwner) + Number(this.node === this.room.owner);
          stats.latenciesMs[path].push(performance.now() - sent.t);
          if (playerId === this.me?.id) stats.shots += 1;
        }
        if (playerId === this.me?.id) {
          this.moving = true;
          this.accepted.push([vector.x, vector.y]);
        }
        break;
      }
      case 'shotResult':
        if (msg.playerId === this.me?.id) {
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
        if (this.seat === 0) stats.holeEnds += 1;
        break;
      case 'courseEnd':
        if (this.seat === 0) {
          stats.courseEnds += 1;
          setTimeout(() => this.send({ type: 'start' }), 1000); // rematch
        }
        break;
      case 'error':
        if (this.resuming && !this.welcomed) {
          stats.resumeErrors[msg.code] = (stats.resumeErrors[msg.code] ?? 0) + 1;
          this.errorsWhileResuming.push(msg.code);
          if (msg.code === 'SERVICE_UNAVAILABLE') {
            const ws = this.ws;
            setTimeout(() => {
              if (ws === this.ws && this.open && !this.welcomed) this.sendResume();
            }, backoffMs(this.attempts++));
          }
        } else {
          stats.errors[msg.code] = (stats.errors[msg.code] ?? 0) + 1;
          if (!this.welcomed) this.onRefused(new Error(`${msg.code}: ${msg.message}`));
        }
        break;
    }
  }

  /** @param {number} code */
  onClose(code) {
    this.open = false;
    this.welcomed = false;
    clearTimeout(this.timer);
    if (stats.closing) return;
    stats.closeCodes[code] = (stats.closeCodes[code] ?? 0) + 1;
    if (stats.dead === null) stats.closesBeforeKill += 1;
    if (!this.token) return; // never seated: nothing to resume
    if (stats.dead !== null && !this.phases) {
      this.phases = { closedAt: epochMs(), openedAt: NaN, resumeSentAt: NaN, sockets: 0 };
    }
    this.resuming = true;
    setTimeout(() => this.reconnect(), backoffMs(this.attempts++));
  }

  /** To a live node, round-robin over them as a load balancer would pick. */
  reconnect() {
    if (stats.closing) return;
    const live = [...wsUrls.keys()].filter((n) => n !== stats.dead);
    const node = live[(this.index + this.attempts) % live.length];
    this.connect(node).then(
      () => this.sendResume(),
      () => {}, // onClose tries again
    );
  }

  sendResume() {
    if (this.phases) this.phases.resumeSentAt = epochMs();
    this.send({ type: 'resume', token: this.token });
  }

  /** @param {number} ms */
  schedule(ms) {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.shoot(), ms);
  }

  /** Aims roughly at the cup, with noise, at a power between 0.3 and 0.9. */
  shoot() {
    if (this.moving || this.done || !this.hole || !this.welcomed || stats.paused) return;
    if (Date.now() >= this.deadline - 50) return; // the hole time limit ran out
    const cup = this.hole.world.cup;
    const angle =
      Math.atan2(cup.y - this.ball.y, cup.x - this.ball.x) + (Math.random() - 0.5) * 1.2;
    const power = 0.3 + 0.6 * Math.random();
    this.lastShotAt = performance.now();
    this.room.sentAt.set(/** @type {any} */ (this.me).id, {
      t: this.lastShotAt,
      measured: stats.measuring,
      shooterAtOwner: this.node === this.room.owner,
    });
    this.moving = true;
    this.send({ type: 'shot', vx: Math.cos(angle) * power, vy: Math.sin(angle) * power });
  }

  /**
   * Resolves with the welcome; rejects if the server refuses first.
   * @param {Record<string, any>} msg
   */
  ask(msg) {
    const answer = new Promise((resolve, reject) => {
      const timer = setTimeout(
        () =>
          reject(
            new Error(
              `no answer to ${msg.type} from node${this.node + 1} in ${ASK_TIMEOUT_MS / 1000} s`,
            ),
          ),
        ASK_TIMEOUT_MS,
      );
      this.onWelcome = (/** @type {any} */ welcome) => {
        clearTimeout(timer);
        resolve(welcome);
      };
      this.onRefused = (/** @type {Error} */ err) => {
        clearTimeout(timer);
        reject(err);
      };
    });
    this.send(msg);
    return answer;
  }

  close() {
    clearTimeout(this.timer);
    this.open = false;
    this.ws?.terminate();
  }
}

/**
 * The first bot creates the room on its node, the others join by code on theirs, then
 * the host starts, at a moment drawn at random within `startSpreadS` (as hosts of a real
 * population start their games whenever they like: the rooms' holes then start and end at
 * every moment, not all together).
 * @param {number} index  global room number
 */
async function openRoom(index) {
  /** @type {Room} */
  const room = {
    index,
    code: '',
    owner: index % nodeCount,
    owner0: index % nodeCount,
    maxStrokes: 10,
    sentAt: new Map(),
    bots: [],
  };
  room.bots = Array.from({ length: roomSize }, (_, seat) => new Bot(room, seat));
  const [host, ...guests] = room.bots;
  await host.connect(host.node);
  const made = await host.ask({ type: 'create', name: 'bot-0' });
  room.code = made.room.code;
  room.maxStrokes = made.room.options.maxStrokes;
  await Promise.all(
    guests.map(async (bot) => {
      await bot.connect(bot.node);
      await bot.ask({ type: 'join', code: room.code, name: `bot-${bot.seat}` });
    }),
  );
  setTimeout(() => host.send({ type: 'start' }), Math.random() * startSpreadS * 1000);
  return room;
}

/** @type {Room[]} */
const rooms = [];
let next = 0;
await Promise.all(
  Array.from({ length: 16 }, async () => {
    while (next < roomCount) {
      next += 1;
      rooms.push(await openRoom(firstRoom + next - 1));
    }
  }),
);
const bots = rooms.flatMap((r) => r.bots);

// Probes: the same transport and event loops without game work (a ping is answered by the
// node the socket is on), twice a second each, spread over the half second.
/** @type {Array<{ ws: WebSocket, node: number }>} */
const probes = [];
for (let node = 0; node < nodeCount; node += 1) {
  for (let i = 0; i < probesPerNode; i += 1) {
    const ws = new WebSocket(wsUrls[node], { perMessageDeflate: false });
    await new Promise((resolve) => ws.once('open', resolve));
    ws.on('error', () => {});
    ws.on('message', (data) => {
      const msg = JSON.parse(data.toString());
      if (msg.type === 'pong' && stats.measuring && msg.t >= 0)
        stats.pingMs[node].push(performance.now() - msg.t);
    });
    probes.push({ ws, node });
  }
}
/** @type {NodeJS.Timeout[]} */
const probeTimers = [];
probes.forEach(({ ws }, i) => {
  probeTimers[i] = setTimeout(
    () => {
      const ping = () => {
        if (ws.readyState !== WebSocket.OPEN) return;
        ws.send(
          JSON.stringify({ v: 1, type: 'ping', t: stats.measuring ? performance.now() : -1 }),
        );
      };
      probeTimers[i] = setInterval(ping, 500);
    },
    (i * 500) / Math.max(1, probes.length),
  );
});

const loopDelay = monitorEventLoopDelay({ resolution: 5 });
/** @type {Redis | null} */
let redis = null;
const redisClient = () => (redis ??= new Redis(/** @type {string} */ (redisUrl)));
const nodeIndex = (/** @type {string | null} */ id) =>
  id && /^node\d+$/.test(id) ? Number(id.slice(4)) - 1 : -1;

/** Each room's owner now, from the room directory (`room:CODE`). */
async function readOwners() {
  const pipe = redisClient().pipeline();
  for (const room of rooms) pipe.get(keys.room(room.code));
  const answers = /** @type {Array<[Error | null, string | null]>} */ (await pipe.exec());
  return answers.map(([, owner]) => owner);
}

/** The bots that must take their seat back after the kill, and how many have. */
function progress() {
  let needed = 0;
  let done = 0;
  for (const bot of bots) {
    if (!mustResume(bot)) continue;
    needed += 1;
    if (bot.resumed && bot.welcomed) done += 1;
  }
  return { needed, done };
}

/** @param {Bot} bot */
const mustResume = (bot) =>
  stats.dead !== null &&
  (bot.room.owner0 === stats.dead || bot.homeNode === stats.dead || bot.resuming);

/**
 * Reads every room's log back and checks it against what the bots saw (stream-check.js);
 * for the rooms the dead node owned, whether a live node owns them now and every player has
 * resumed, and how long after the kill the last of them did.
 * @param {number} killAt  epoch ms of the SIGKILL
 */
async function check(killAt) {
  const r = redisClient();
  const owners = await readOwners();
  const createdAts = await r.hmget(keys.rooms, ...rooms.map((room) => room.code));
  const totals = {
    rooms: rooms.length,
    shots: 0,
    accepted: 0,
    lost: 0,
    twice: 0,
    strokesChecked: 0,
    strokeMismatches: 0,
    roomsWithoutLog: 0,
    /** @type {any[]} */
    samples: [],
  };
  const recovery = {
    toRecover: 0,
    /** @type {string[]} the codes of the dead node's rooms */
    deadRooms: [],
    recovered: 0,
    /** @type {number[]} seconds from the kill to the last player's welcome, by room */
    roomSeconds: [],
    /** @type {number[]} the same for the players of other rooms who were on the dead node */
    otherSeconds: [],
    otherPlayers: 0,
    otherResumed: 0,
    /** @type {any[]} */
    notRecovered: [],
    /** @type {any[]} the slowest players back, with what they went through */
    slowest: [],
    /**
     * The phases of every resumed player's recovery, in seconds, by kind of player: of a
     * dead node's room and on it (`deadRoomOnDead`), of a dead node's room on a live node
     * (`deadRoomOnLive`: its edge closed the socket), of another room on the dead node
     * (`liveRoomOnDead`). back: kill to the welcome of a player who reconnected; closed:
     * kill to the socket's close;
     * reconnect: close to the last socket's open; resume: the last resume sent to the
     * welcome; sockets: opened; reseated: kill to the welcome of a player whose node took its
     * seat back (its socket never closed).
     * @type {Record<string, { back: number[], closed: number[], reconnect: number[],
     *   resume: number[], sockets: number[], reseated: number[] }>}
     */
    phases: {},
  };
  /**
   * @param {string} kind
   * @param {Bot} b
   */
  const phase = (kind, b) => {
    if (!b.resumed) return;
    const into = (recovery.phases[kind] ??= {
      back: [],
      closed: [],
      reconnect: [],
      resume: [],
      sockets: [],
      reseated: [],
    });
    if (b.resumed.reseated && !b.phases) {
      into.reseated.push((b.resumed.at - killAt) / 1000);
      return;
    }
    const p = b.phases;
    if (!p) return;
    into.back.push((b.resumed.at - killAt) / 1000);
    const rel = (/** @type {number} */ t) => Math.round(t - killAt);
    recovery.slowest.push({
      kind,
      backMs: rel(b.resumed.at),
      home: b.homeNode,
      node: b.node,
      sockets: p.sockets,
      closedMs: rel(p.closedAt),
      openedMs: rel(p.openedAt),
      resumeSentMs: rel(p.resumeSentAt),
      resumes: b.resumeCount,
      errors: b.errorsWhileResuming,
    });
    recovery.slowest.sort((x, y) => y.backMs - x.backMs);
    recovery.slowest.length = Math.min(recovery.slowest.length, 5);
    into.closed.push((p.closedAt - killAt) / 1000);
    into.reconnect.push((p.openedAt - p.closedAt) / 1000);
    into.resume.push((b.resumed.at - p.resumeSentAt) / 1000);
    into.sockets.push(p.sockets);
  };
  const CHUNK = 50;
  for (let k = 0; k < rooms.length; k += CHUNK) {
    const chunk = rooms.slice(k, k + CHUNK);
    const pipe = r.pipeline();
    chunk.forEach((room, j) => {
      const createdAt = createdAts[k + j];
      pipe.xrange(
        createdAt ? keys.log(room.code, Number(createdAt)) : `${keys.rooms}:none`,
        '-',
        '+',
      );
    });
    const answers = /** @type {Array<[Error | null, Array<[string, string[]]>]>} */ (
      await pipe.exec()
    );
    chunk.forEach((room, j) => {
      const entries = answers[j][1] ?? [];
      if (!createdAts[k + j] || entries.length === 0) totals.roomsWithoutLog += 1;
      const events = entries.map(([, fields]) => JSON.parse(fields[fields.indexOf('e') + 1]));
      const result = checkRoomLog(
        events,
        room.bots.map((b) => ({
          id: /** @type {any} */ (b.me).id,
          accepted: b.accepted,
          resumed: b.resumed,
        })),
        room.maxStrokes,
      );
      totals.shots += result.shots;
      totals.accepted += result.accepted;
      totals.lost += result.lost.length;
      totals.twice += result.twice.length;
      totals.strokesChecked += result.strokesChecked;
      totals.strokeMismatches += result.strokeMismatches.length;
      if (
        (result.lost.length || result.twice.length || result.strokeMismatches.length) &&
        totals.samples.length < 5
      ) {
        totals.samples.push({
          room: room.code,
          lost: result.lost.slice(0, 3),
          twice: result.twice.slice(0, 3),
          strokes: result.strokeMismatches.slice(0, 3),
        });
      }
      const owner = owners[k + j];
      if (room.owner0 === stats.dead) {
        recovery.toRecover += 1;
        recovery.deadRooms.push(room.code);
        const resumedAll = room.bots.every((b) => b.resumed && b.welcomed);
        const ownedLive = owner !== null && nodeIndex(owner) !== stats.dead;
        for (const b of room.bots) {
          phase(b.homeNode === stats.dead ? 'deadRoomOnDead' : 'deadRoomOnLive', b);
        }
        if (resumedAll && ownedLive) {
          recovery.recovered += 1;
          const last = Math.max(...room.bots.map((b) => /** @type {any} */ (b.resumed).at));
          recovery.roomSeconds.push((last - killAt) / 1000);
        } else if (recovery.notRecovered.length < 5) {
          recovery.notRecovered.push({
            room: room.code,
            owner,
            players: room.bots.map((b) => ({
              home: b.homeNode,
              node: b.node,
              resumed: b.resumed !== null,
              open: b.welcomed,
              attempts: b.attempts,
            })),
          });
        }
      } else {
        for (const b of room.bots) {
          if (b.homeNode !== stats.dead) continue;
          recovery.otherPlayers += 1;
          phase('liveRoomOnDead', b);
          if (b.resumed && b.welcomed) {
            recovery.otherResumed += 1;
            recovery.otherSeconds.push((b.resumed.at - killAt) / 1000);
          }
        }
      }
    });
  }
  return { ...totals, recovery };
}

parentPort?.postMessage({ type: 'ready', players: bots.length });

parentPort?.on('message', async (msg) => {
  if (msg.type === 'measure') {
    stats.measuring = msg.on;
    if (msg.on) loopDelay.enable();
    else loopDelay.disable();
  } else if (msg.type === 'report') {
    // A report covers the time since the previous one: the arrays start again.
    const reply = {
      type: 'report',
      held: bots.filter((b) => b.welcomed).length,
      shots: stats.shots,
      latenciesMs: stats.latenciesMs,
      pingMs: stats.pingMs,
      errors: stats.errors,
      resumeErrors: stats.resumeErrors,
      closeCodes: stats.closeCodes,
      closesBeforeKill: stats.closesBeforeKill,
      holeEnds: stats.holeEnds,
      courseEnds: stats.courseEnds,
      loopDelayMs: { p99: loopDelay.percentile(99) / 1e6, max: loopDelay.max / 1e6 },
    };
    stats.latenciesMs = Array.from({ length: PATHS }, () => []);
    stats.pingMs = Array.from({ length: nodeCount }, () => []);
    stats.errors = {};
    stats.shots = 0;
    loopDelay.reset();
    parentPort?.postMessage(reply);
  } else if (msg.type === 'kill') {
    stats.dead = msg.node;
    parentPort?.postMessage({ type: 'killReady' });
  } else if (msg.type === 'progress') {
    parentPort?.postMessage({ type: 'progress', ...progress() });
  } else if (msg.type === 'owners') {
    // After the kill: latency is classified by the rooms' new owners.
    const owners = await readOwners();
    rooms.forEach((room, i) => (room.owner = nodeIndex(owners[i])));
    parentPort?.postMessage({ type: 'owners' });
  } else if (msg.type === 'pause') {
    stats.paused = msg.on;
    parentPort?.postMessage({ type: 'paused' });
  } else if (msg.type === 'check') {
    parentPort?.postMessage({ type: 'check', ...(await check(msg.killAt)) });
  } else if (msg.type === 'close') {
    stats.closing = true;
    for (const timer of probeTimers) clearInterval(timer);
    for (const { ws } of probes) ws.terminate();
    for (const bot of bots) bot.close();
    await redis?.quit().catch(() => {});
    parentPort?.postMessage({ type: 'closed' });
    parentPort?.close();
  }
});
