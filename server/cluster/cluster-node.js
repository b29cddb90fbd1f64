/**
 * One process of a cluster (REDIS_URL set): its place in the room directory, its rooms'
 * logs in Redis streams, the relay to the other processes, and what it does when one of
 * them dies. docs/hosting.md ("Cluster") tells the story; in short:
 *
 *  - A room lives on the process that created it (its owner), which appends every event to
 *    the room's stream before anyone hears of it (fenced: only the owner can append).
 *  - A player may reach any process (the edge). For a room it does not own, the edge relays
 *    the player's messages to the owner and the owner's messages back (relay.js), so a
 *    round-robin load balancer in front needs no sticky sessions.
 *  - Every `leaseMs / 4` a node's lease thread renews its lease and its rooms' leases
 *    (lease-keeper.js: however long this event loop's turns take, so long as it says which
 *    rooms it holds once a lease), and the node adopts the rooms of dead nodes (the sweep):
 *    a node whose lease is gone, or that has had no connection to Redis for a second (the
 *    lease thread watches for those, presence.js, and the sweep runs as soon as it has
 *    seen one die). It takes them a share at a time and rebuilds each from its stream
 *    (Match `restore`), with the timers it was waiting for; it also rebuilds any room it
 *    owns and does not hold. The clients of a dead node reconnect by themselves and
 *    `resume` at any process. An edge whose owner died, or whose owner hands a room over,
 *    takes its relayed sockets' seats back itself (the re-seat): it sends the seat's
 *    `resume` to wherever the room is now, and the client, whose socket never closed, gets
 *    a fresh `welcome`. Where it cannot (no seat known, or the re-seat refused), it closes the
 *    socket with 1001, and the client resumes by itself.
 *  - A node that stops (SIGTERM) drains: no new rooms, its lease goes, its rooms are handed
 *    over and adopted at once by the others (its own clients told to resume, 1001; the
 *    others' edges re-seat theirs).
 *
 * Relayed items (relay.js): edge to owner ['in', conn, message, ip, origin] and
 * ['gone', conn]; owner to edge ['out', conn, text], ['close', conn, code, reason] and
 * ['moved', conn, message] (the room is not here: the edge looks it up again) and
 * ['unseated', conn] (a relayed join or resume was refused: the socket is in no room).
 */
import { ERROR, CLOSE, SERVER, encodeMessage } from '../../shared/protocol.js';
import { GameError } from '../../shared/game/game-error.js';
import { connectRedis, inOneWrite } from './redis.js';
import { createRoomDirectory, DirectoryError } from './room-directory.js';
import { createStreamEventLogs } from './stream-event-log.js';
import { createAdoption } from './adoption.js';
import { startLeaseKeeper } from './lease-keeper.js';
import { redisKeys } from './keys.js';
import { createRelay } from './relay.js';
import { RemoteConnection } from './remote-connection.js';

/**
 * @typedef {object} EdgeConnection  what the cluster needs of a socket's Connection
 * @property {string} ip
 * @property {string | null} origin
 * @property {{ node: string, id: string, code: string } | null} [relay]  set while its room
 *   (code) is elsewhere (node)
 * @property {Record<string, any> | null} [seat]  what takes its seat back at its room's next
 *   owner: a resume with its token, or a spectator's join (learned from what it relayed)
 * @property {'join' | 'reseat' | null} [awaiting]  the owner's answer it waits for: the
 *   welcome of a relayed join (its token), or of this node's own re-seat
 * @property {Record<string, any> | null} [leaveAfterReseat]  a `leave` its client sent while
 *   the seat was being taken back (or that its dead owner never heard): sent once it is
 * @property {boolean} [closed]
 * @property {(text: string) => void} send
 * @property {(code: number, reason: string) => void} close
 */

/**
 * @param {object} options
 * @param {string} options.url      REDIS_URL
 * @param {string} options.nodeId   NODE_ID
 * @param {number} options.leaseMs  CLUSTER_LEASE_MS
 * @param {string} [options.prefix] keys.js
 * @param {any} options.log
 */
export async function startClusterNode({ url, nodeId, leaseMs, prefix, log }) {
  // Every connection is named after this node's lease key: presence.js.
  const nameOf = redisKeys(prefix).node;
  const name = nameOf(nodeId);
  const main = connectRedis(url, { log, name });
  const sub = connectRedis(url, { log, pingEveryMs: 0, name });
  // The leases have a thread and a connection of their own: Redis answers a connection's
  // commands in order, and a renewal queued behind a thousand rooms' logs being read for an
  // adoption (megabytes) came back after the leases had run out; and renewals made by this
  // event loop waited for its turns, which take seconds in a reconnect storm.
  const leases = startLeaseKeeper({
    url,
    nodeId,
    prefix,
    leaseMs,
    name,
    log,
    onRenewed: renewed,
    onDead: () => sweepNow(),
  });
  const redis = main.redis;
  const directory = createRoomDirectory({ redis, nodeId, prefix, leaseMs });
  const logs = createStreamEventLogs({ redis, prefix, owner: { nodeId, leaseMs } });

  /** @type {import('../game/registry.js').Registry | null} */
  let registry = null;
  /** @type {{ resolveCourse: (spec: any) => Promise<any> } | null} */
  let catalog = null;
  /** @type {(conn: RemoteConnection, msg: Record<string, any>) => void} */
  let handleRelayed = () => {};
  /** @type {(conn: EdgeConnection, msg: Record<string, any>) => void} */
  let onMoved = () => {};

  /** Sockets here whose room is elsewhere, by relay id. */
  /** @type {Map<string, EdgeConnection>} */
  const relayed = new Map();
  /** The same sockets by their room's code: re-seated here once this node adopts the room. */
  /** @type {Map<string, Set<EdgeConnection>>} */
  const relayedByRoom = new Map();
  /** Members of rooms here whose sockets are elsewhere, by relay id. */
  /** @type {Map<string, RemoteConnection>} */
  const remotes = new Map();
  const counts = { relayedIn: 0, relayedOut: 0, takeovers: 0, reseats: 0 };
  const { adopt, adoptFrom, rebuild, adopting } = createAdoption({
    directory,
    logs,
    log,
    parts: () => ({ registry, catalog }),
    adopted: (code) => {
      counts.takeovers += 1;
      reseatHere(code);
    },
  });
  let sequence = 0;
  let draining = false;
  /**
   * Codes whose claim is on its way: not held (a renewal that reached Redis first would find
   * the room nobody's and call it lost), nor rebuilt by the sweep.
   */
  const claiming = new Set();
  /** Codes whose release is on its way: held here, though not in the registry. */
  const releasing = new Set();
  /** @type {(conn: EdgeConnection, msg: Record<string, any>) => void} */
  let resubmit = () => {};
  /** The re-seat messages this node sends for its sockets (not its clients'). */
  const reseats = new WeakSet();

  const relay = createRelay({
    redis,
    subscriber: sub.redis,
    nodeId,
    prefix,
    log,
    onItems: received,
    onUndelivered: undelivered,
    onResubscribed: resubscribed,
  });

  const connections = [main, sub, leases];
  const ready = () => connections.every((c) => c.ready());
  // After an outage every lease may have run out: a node waits one lease before it takes
  // any other node for dead, so that every live node has renewed its own by then.
  const stable = () =>
    ready() && Date.now() - Math.max(...connections.map((c) => c.readySince())) >= leaseMs;

  /**
   * @param {string} from
   * @param {any[][]} items
   * @param {string[]} texts
   */
  function received(from, items, texts) {
    counts.relayedIn += items.length;
    // The appends of the batch's shots (and the rest) go out in one write.
    inOneWrite(redis, () => receivedAll(from, items, texts));
  }

  /**
   * @param {string} from
   * @param {any[][]} items
   * @param {string[]} texts
   */
  function receivedAll(from, items, texts) {
    for (const item of items) {
      const [kind, id] = item;
      if (kind === 'in') {
        let conn = remotes.get(id);
        const seats = item[2]?.type === 'join' || item[2]?.type === 'resume';
        if (!conn && !seats) {
          // A socket relayed to this node's previous life (restarted under its NODE_ID):
          // its client resumes, and finds its room wherever it is now.
          sendRelayed(from, ['close', id, CLOSE.GOING_AWAY, 'room moving to another server']);
          continue;
        }
        if (!conn) {
          conn = new RemoteConnection({
            edge: from,
            id,
            ip: String(item[3] ?? 'unknown'),
            origin: typeof item[4] === 'string' ? item[4] : null,
            send: sendRelayed,
            onClose: (c) => remotes.delete(c.id),
          });
          remotes.set(id, conn);
        }
        handleRelayed(conn, item[2]);
      } else if (kind === 'gone') remotes.get(id)?.gone();
      else {
        const conn = relayed.get(id);
        if (!conn) continue;
        if (kind === 'out') {
          const text = texts[item[2]];
          const reseating = conn.awaiting === 'reseat';
          if (!conn.awaiting || passOn(conn, text)) conn.send(text);
          if (reseating && !conn.awaiting) reseated(conn);
        } else if (kind === 'close') {
          unrelay(conn);
          // The room is moving (its owner stops, or lost touch with this node): re-seated.
          if (item[2] === CLOSE.GOING_AWAY) reseat(conn);
          else conn.close(item[2], String(item[3] ?? ''));
        } else if (kind === 'moved') {
          unrelay(conn);
          if (conn.awaiting === 'reseat') reseats.add(item[2]);
          onMoved(conn, item[2]);
        } else if (kind === 'unseated') {
          // A join or resume refused: the socket holds no seat (a re-seat's refusal closes it,
          // and the client's own resume tells it why).
          unrelay(conn);
          conn.seat = null;
          if (conn.awaiting === 'reseat') goAway(conn);
          conn.awaiting = null;
        }
      }
    }
  }

  /**
   * @param {string} node
   * @param {any[]} item
   * @param {string} [text]
   */
  function sendRelayed(node, item, text) {
    counts.relayedOut += 1;
    relay.send(node, item, text);
  }

  /**
   * The owner's answer to a relayed join or re-seat: a welcome tells the seat's token (what
   * a re-seat sends), and ends the wait. False for what the client must not see: the error
   * refusing this node's own re-seat (the socket is closed next, and the client's own resume
   * says why).
   * @param {EdgeConnection} conn
   * @param {string} text
   */
  function passOn(conn, text) {
    let msg;
    try {
      msg = JSON.parse(text);
    } catch {
      return true;
    }
    if (msg?.type === SERVER.WELCOME) {
      if (conn.awaiting === 'join' && typeof msg.you?.token === 'string') {
        conn.seat = { type: 'resume', token: msg.you.token };
      }
      conn.awaiting = null;
      return true;
    }
    return !(msg?.type === SERVER.ERROR && conn.awaiting === 'reseat');
  }

  /**
   * Takes a relayed socket's seat back wherever its room is now (its owner died or handed it
   * over): the seat's resume, sent as if the client had sent it again. A socket whose seat
   * this node does not know, or whose last re-seat has not been answered, is closed (1001),
   * and its client resumes by itself.
   * @param {EdgeConnection} conn
   */
  function reseat(conn) {
    if (!conn.seat || conn.awaiting === 'reseat' || conn.closed || draining) {
      goAway(conn);
      return;
    }
    const msg = { ...conn.seat };
    reseats.add(msg);
    conn.awaiting = 'reseat';
    counts.reseats += 1;
    resubmit(conn, msg);
  }

  /**
   * A socket's seat is taken back (its re-seat welcomed, here or at another node): a leave
   * its client sent meanwhile is carried out now, at the room's new owner.
   * @param {EdgeConnection} conn
   */
  function reseated(conn) {
    const leave = conn.leaveAfterReseat;
    if (!leave) return;
    conn.leaveAfterReseat = null;
    queueMicrotask(() => resubmit(conn, leave));
  }

  /** @param {EdgeConnection} conn */
  function goAway(conn) {
    conn.awaiting = null;
    conn.close(CLOSE.GOING_AWAY, 'room moving to another server');
  }

  /** @param {EdgeConnection} conn */
  function unrelay(conn) {
    if (conn.relay) {
      relayed.delete(conn.relay.id);
      const room = relayedByRoom.get(conn.relay.code);
      room?.delete(conn);
      if (room?.size === 0) relayedByRoom.delete(conn.relay.code);
    }
    conn.relay = null;
  }

  /**
   * A room this node has just adopted (its owner died, or handed it over): the sockets here
   * that were relayed to its old owner take their seats back here at once, not after every
   * room of a dead node has been adopted (checkOwners).
   * @param {string} code
   */
  function reseatHere(code) {
    for (const conn of [...(relayedByRoom.get(code) ?? [])]) {
      unrelay(conn);
      reseat(conn);
    }
  }

  /**
   * What takes a socket's seat back, from the join or resume its client sends: a resume's
   * token, a spectator's join, or (a player's join) the token its welcome will carry.
   * @param {EdgeConnection} conn
   * @param {Record<string, any>} msg
   */
  function learnSeat(conn, msg) {
    if (msg.type === 'resume') {
      conn.seat = { type: 'resume', token: msg.token };
      conn.awaiting = null;
    } else if (msg.type === 'join') {
      const { code, name, identity } = msg;
      conn.seat = msg.spectator === true ? { type: 'join', code, name, spectator: true } : null;
      if (conn.seat && identity !== undefined) conn.seat.identity = identity;
      conn.awaiting = msg.spectator === true ? null : 'join';
    }
  }

  /**
   * A batch nobody heard (its node is dead) or Redis refused.
   * @param {string} node
   * @param {any[][]} items
   */
  function undelivered(node, items) {
    for (const item of items) {
      const [kind, id] = item;
      if (kind === 'in') {
        const conn = relayed.get(id);
        if (!conn || conn.relay?.node !== node) continue;
        const msg = item[2];
        unrelay(conn);
        if (msg.type === 'join' || msg.type === 'resume') {
          onMoved(conn, msg); // looked up again: its owner died, the room will be adopted
          continue;
        }
        if (msg.type === 'leave') {
          // The seat is given up where the room goes, once it is taken back there.
          conn.leaveAfterReseat = msg;
          if (conn.awaiting !== 'reseat') reseat(conn);
          continue;
        }
        conn.send(
          encodeMessage({
            type: SERVER.ERROR,
            code: ERROR.SERVICE_UNAVAILABLE,
            message: 'the server holding this room went away: send it again once welcomed back',
            ...(msg.ref === undefined ? {} : { ref: msg.ref }),
          }),
        );
        if (conn.awaiting === 'reseat') continue; // the re-seat under way answers
        reseat(conn);
      } else if (kind === 'out' || kind === 'close') remotes.get(id)?.gone();
    }
  }

  /** This node's subscriber reconnected: relayed messages may have been lost both ways. */
  function resubscribed() {
    log.warn({ event: 'relay_resubscribed' }, 'relay reconnected: relayed clients resume');
    for (const conn of [...relayed.values()]) {
      unrelay(conn);
      conn.close(CLOSE.GOING_AWAY, 'connection to the room lost');
    }
    for (const conn of [...remotes.values()]) {
      conn.close(CLOSE.GOING_AWAY, 'connection to the room lost');
      conn.gone();
    }
  }

  /**
   * Where a room is: here (a Room, adopted if its owner died), on another node, or nowhere.
   * Waits while its owner is dead and not yet replaced (at most two leases).
   * @param {string} code
   * @returns {Promise<import('../game/room.js').Room | { node: string } | null>}
   */
  async function locate(code) {
    const until = Date.now() + 2 * leaseMs + 1000;
    for (;;) {
      const here = registry?.get(code) ?? (await adopting.get(code));
      if (here) return here;
      if (!ready()) throw unavailable();
      let where;
      try {
        where = await directory.locate(code, stable());
      } catch (err) {
        if (!(err instanceof DirectoryError)) throw unavailable();
        log.error({ event: 'room_unrecoverable', room: code, key: err.key, err }, err.message);
        await directory.forget(code).catch(() => {});
        return null;
      }
      if (where.status === 'none') return null;
      if (where.status === 'remote') return { node: where.owner };
      if (where.status !== 'orphan') return adopt(code, where.createdAt);
      if (Date.now() > until) throw unavailable();
      await new Promise((resolve) => setTimeout(resolve, 200));
    }
  }

  const unavailable = () =>
    new GameError(ERROR.SERVICE_UNAVAILABLE, 'the cluster cannot reach Redis: try again shortly');

  // Two loops on one period: the beat (this node says which rooms it holds, and its lease
  // thread renews their leases and its own: lease-keeper.js) and the sweep (adopting, and
  // relayed sockets of dead owners), which never runs twice at once.
  /** @type {Promise<void> | null} */
  let sweeping = null;
  /** A sweep is asked for while one runs (a node just taken for dead): another follows it. */
  let sweepAgain = false;
  /** Rooms the last renewal found this node owns and does not hold: the sweep rebuilds them. */
  /** @type {import('./room-directory.js').Claimed[]} */
  let unheld = [];

  function beat() {
    if (draining || !registry || !ready()) return;
    // Rooms being rebuilt or released are this node's too (their entries in Redis say so);
    // a room being claimed is held from the first beat after its claim is answered.
    leases.hold([...new Set([...registry.codes(), ...adopting.keys(), ...releasing])]);
  }

  /**
   * What the lease thread's last renewal found.
   * @param {{ lost: string[], unheld: import('./room-directory.js').Claimed[] }} found
   */
  function renewed({ lost, unheld: mine }) {
    if (draining || !registry) return;
    for (const code of lost) {
      const room = registry.get(code);
      if (!room) continue;
      log.warn({ event: 'room_lost', room: code }, 'another node owns this room now');
      room.dispose('handover');
    }
    unheld = mine;
  }

  function sweep() {
    if (sweeping || draining || !registry || !ready()) return;
    sweeping = (async () => {
      // Rooms this node owns and does not hold: a room claimed in bulk whose answer came
      // late, one whose rebuild or log failed, or (started again under the same NODE_ID,
      // as a container restarts) the rooms of its previous life.
      const mine = unheld.filter(({ code }) => !claiming.has(code) && !releasing.has(code));
      unheld = [];
      if (mine.length > 0) await rebuild(mine);
      const dead = stable() ? await directory.deadNodes() : new Map();
      // First the rooms, a share at a time, so that the live nodes share them out: each
      // takes what it reaches (a re-seat would adopt its room on the spot, and one node's
      // relayed sockets reach every room of a dead node). Then the relayed sockets of dead
      // owners, re-seated wherever their rooms went.
      await Promise.all([...dead].map(([node, rooms]) => adoptFrom(node, rooms)));
      await checkOwners(new Set(dead.keys()));
    })()
      .catch((err) => log.warn({ event: 'cluster_sweep_failed', err }, 'cluster sweep failed'))
      .finally(() => {
        sweeping = null;
        if (sweepAgain) {
          sweepAgain = false;
          sweep();
        }
      });
  }

  /** A node was just taken for dead (the lease thread saw it go): its rooms are adopted now. */
  function sweepNow() {
    if (sweeping) sweepAgain = true;
    else sweep();
  }

  /**
   * Relayed sockets whose owner has died: re-seated, at whoever adopts.
   * @param {Set<string>} dead  nodes known to be dead
   */
  async function checkOwners(dead) {
    const owners = new Set([...relayed.values()].map((c) => c.relay?.node));
    for (const node of owners) {
      if (!node || (!dead.has(node) && (await directory.alive(node)))) continue;
      for (const conn of [...relayed.values()]) {
        if (conn.relay?.node !== node) continue;
        unrelay(conn);
        reseat(conn);
      }
    }
  }

  await Promise.all(connections.map((c) => c.whenReady()));
  await relay.listen();
  // This node's lease, before it claims any room: another node takes a room whose owner has
  // no lease for dead.
  leases.hold([]);
  await leases.started;
  const timer = setInterval(
    () => {
      beat();
      sweep();
    },
    Math.max(50, Math.floor(leaseMs / 4)),
  );
  timer.unref();

  return {
    nodeId,
    leaseMs,
    directory,
    /** The command connection, for the level store. */
    redis,
    /** Whether Redis answers (every connection). */
    ready,
    get draining() {
      return draining;
    },
    rttMs: main.rttMs,
    counts,
    get relayedHere() {
      return relayed.size;
    },

    /**
     * @param {object} parts
     * @param {import('../game/registry.js').Registry} parts.registry
     * @param {{ resolveCourse: (spec: any) => Promise<any> }} parts.catalog
     */
    attach(parts) {
      registry = parts.registry;
      catalog = parts.catalog;
    },

    /**
     * @param {(conn: RemoteConnection, msg: Record<string, any>) => void} relayedHandler
     *   runs a message relayed from an edge, as if from a socket here
     * @param {(conn: EdgeConnection, msg: Record<string, any>) => void} movedHandler
     *   runs again a join or resume whose room was not where it was looked up
     * @param {(conn: EdgeConnection, msg: Record<string, any>) => void} resubmitHandler
     *   runs a re-seat's resume (or spectator's join) for a socket here, as if it sent it
     */
    serve(relayedHandler, movedHandler, resubmitHandler) {
      handleRelayed = relayedHandler;
      onMoved = movedHandler;
      resubmit = resubmitHandler;
    },

    /**
     * Whether a message is this node's re-seat of one of its sockets (not the client's): it
     * is refused by closing the socket, so that the client resumes by itself.
     * @param {Record<string, any>} msg
     */
    isReseat(msg) {
      return reseats.has(msg);
    },

    /**
     * This node's re-seat of a socket here was welcomed by a room this node holds.
     * @param {EdgeConnection} conn
     */
    reseated,

    /**
     * A new room's code, unique in the cluster: true once claimed.
     * @param {string} code
     * @param {number} createdAt
     */
    async claim(code, createdAt) {
      if (draining) throw new GameError(ERROR.SERVICE_UNAVAILABLE, 'this server is restarting');
      if (!ready()) throw unavailable();
      claiming.add(code);
      try {
        return await directory.claim(code, createdAt);
      } catch {
        throw unavailable();
      } finally {
        // The registry holds the room before any reply from Redis is read again.
        claiming.delete(code);
      }
    },

    /**
     * @param {string} code
     * @param {number} createdAt
     */
    openLog(code, createdAt) {
      const roomLog = logs.open(code, createdAt);
      return {
        ...roomLog,
        rebuildable: true,
        /**
         * The sends to sockets on other processes ride on the append (relay.js `capture`):
         * Redis publishes them once the event is stored; the sends here wait for it.
         * @param {Record<string, any>} event
         * @param {import('../game/event-log.js').Send[]} sends
         */
        appendSending(event, sends) {
          /** @type {import('../game/event-log.js').Send[]} */
          const later = [];
          const riders = relay.capture(() => {
            for (const [conn, text] of sends) {
              if (conn instanceof RemoteConnection) conn.send(text);
              else later.push([conn, text]);
            }
          });
          return { logged: roomLog.append(event, riders), later };
        },
      };
    },

    /**
     * A room here has ended: its code is free and its log goes.
     * @param {string} code
     * @param {number} createdAt
     */
    ended(code, createdAt) {
      releasing.add(code);
      directory
        .release(code)
        .finally(() => releasing.delete(code))
        .then(() => logs.remove(code, createdAt))
        .catch((err) => log.warn({ event: 'room_release_failed', room: code, err }, 'release'));
    },

    locate,

    /**
     * The edge relays a message of a socket here to its room's owner.
     * @param {EdgeConnection} conn
     * @param {{ node: string, code: string }} room  where its room is (node), and which
     * @param {Record<string, any>} msg
     */
    forward(conn, { node, code }, msg) {
      if (!ready()) throw unavailable();
      // A socket that closed while its room was looked up: nothing to seat (nobody would
      // ever tell the owner that it went).
      if (conn.closed && !conn.relay) return;
      if (!conn.relay) {
        conn.relay = { node, id: `${nodeId}#${(sequence += 1)}`, code };
        relayed.set(conn.relay.id, conn);
        const room = relayedByRoom.get(code) ?? new Set();
        relayedByRoom.set(code, room.add(conn));
      }
      if (!reseats.has(msg)) learnSeat(conn, msg);
      sendRelayed(conn.relay.node, ['in', conn.relay.id, msg, conn.ip, conn.origin]);
    },

    /**
     * A relayed socket closed: its owner hears it as a dropped connection.
     * @param {EdgeConnection} conn
     */
    gone(conn) {
      if (!conn.relay) return;
      sendRelayed(conn.relay.node, ['gone', conn.relay.id]);
      unrelay(conn);
    },

    /**
     * A join or resume relayed here for a room this node does not hold: the edge looks again.
     * @param {RemoteConnection} conn
     * @param {Record<string, any>} msg
     */
    moved(conn, msg) {
      remotes.delete(conn.id);
      conn.closed = true;
      sendRelayed(conn.edge, ['moved', conn.id, msg]);
    },

    /**
     * A join or resume relayed here seated no one (refused: the error is on its way): the
     * edge may send this socket's next join or resume anywhere.
     * @param {RemoteConnection} conn
     */
    unseated(conn) {
      if (conn.room || !remotes.has(conn.id)) return;
      remotes.delete(conn.id);
      conn.closed = true;
      sendRelayed(conn.edge, ['unseated', conn.id]);
    },

    /**
     * SIGTERM: stop taking rooms, give this node's lease up, and hand every room over (their
     * events are all in their logs; their clients are told to resume elsewhere).
     */
    async drain() {
      if (draining) return;
      draining = true;
      clearInterval(timer);
      await sweeping; // rooms being adopted are here before the hand-over
      await Promise.all([...adopting.values()].map((p) => p.catch(() => null)));
      const reg = /** @type {any} */ (registry);
      const rooms = reg ? reg.codes().map((/** @type {string} */ c) => reg.get(c)) : [];
      await Promise.all(rooms.map((/** @type {any} */ room) => room?.effects.idle()));
      await leases.leave().catch(() => {});
      for (const room of rooms) room?.dispose('handover');
      log.info({ event: 'drained', rooms: rooms.length }, 'rooms handed over');
      await new Promise((resolve) => setTimeout(resolve, 50)); // the last relayed batches
    },

    async close() {
      clearInterval(timer);
      await Promise.all(connections.map((c) => c.close()));
    },
  };
}
