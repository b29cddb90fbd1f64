/**
 * The WebSocket endpoint at /ws: accepts connections, applies the edge limits (payload,
 * flood, slow reader, heartbeat, origin, connections per address), checks every message
 * against its schema and hands it to the registry or the connection's room. Errors become
 * `error` messages with stable codes; the connection stays open.
 */
import { WebSocketServer } from 'ws';
import { WS_PATH, LIMITS, ERROR, CLOSE, SERVER, encodeMessage } from '../../shared/protocol.js';
import { GameError } from '../../shared/game/game-error.js';
import { checkClientMessage } from './schema.js';
import { KeyedLimiter } from './rate-limit.js';
import { Connection } from './connection.js';

/**
 * @typedef {object} SocketMetrics
 * @property {(reason: string) => void} closedForLimit   flooding, slow_reader, heartbeat
 * @property {() => void} message
 */

/**
 * @param {object} deps
 * @param {import('node:http').Server} deps.httpServer
 * @param {import('../game/registry.js').Registry} deps.registry
 * @param {{ resolveCourse: (spec: { id?: string, holes?: string[] }) => Promise<any> }} deps.catalog
 * @param {import('../config.js').Config} deps.config
 * @param {import('pino').Logger} deps.logger
 * @param {SocketMetrics} deps.metrics
 * @param {{ now: () => number }} deps.clock
 * @param {Awaited<ReturnType<typeof import('../cluster/cluster-node.js').startClusterNode>>} [deps.cluster]
 *   a cluster node: joins and resumes for rooms elsewhere are relayed to their owner, and
 *   messages relayed here from other nodes run as if from sockets here
 */
export function createSocketServer({
  httpServer,
  registry,
  catalog,
  config,
  logger,
  metrics,
  clock,
  cluster,
}) {
  const wss = new WebSocketServer({
    noServer: true,
    maxPayload: LIMITS.maxPayloadBytes,
    perMessageDeflate: false,
    clientTracking: false,
  });
  /** @type {Set<Connection>} */
  const connections = new Set();
  /** @type {Map<string, number>} */
  const perIp = new Map();
  const now = () => clock.now();
  const roomLimiter = new KeyedLimiter({
    capacity: config.roomsPerIpPerMin,
    refillPerS: config.roomsPerIpPerMin / 60,
    now,
  });
  // Only unknown codes are charged, so joining with the right code costs nothing; a guesser
  // gets joinFailuresPerIpPerMin tries a minute out of 7.3e8 codes. Once an address has used
  // them up, every join from it waits, a right code too: otherwise a hit would still show.
  const guessLimiter = new KeyedLimiter({
    capacity: config.joinFailuresPerIpPerMin,
    refillPerS: config.joinFailuresPerIpPerMin / 60,
    now,
  });
  let shuttingDown = false;
  /** Joins and resumes being looked up again (lookAgain), as opposed to new ones. */
  const lookingAgain = new WeakSet();
  cluster?.serve(
    (conn, msg) => enqueue(/** @type {any} */ (conn), msg),
    (conn, msg) => lookAgain(/** @type {any} */ (conn), msg),
    (conn, msg) => enqueue(/** @type {any} */ (conn), msg),
  );

  httpServer.on('upgrade', (req, socket, head) => {
    const openedAt = now();
    const path = (req.url ?? '').split('?')[0];
    if (path !== WS_PATH || shuttingDown) {
      socket.end(`HTTP/1.1 ${shuttingDown ? '503 Service Unavailable' : '404 Not Found'}\r\n\r\n`);
      return;
    }
    socket.on('error', () => socket.destroy());
    wss.handleUpgrade(req, socket, head, (ws) => accept(ws, req, socket, openedAt));
  });

  /**
   * @param {import('ws').WebSocket} ws
   * @param {import('node:http').IncomingMessage} req
   * @param {import('node:stream').Duplex} socket
   * @param {number} openedAt  before the upgrade was answered
   */
  function accept(ws, req, socket, openedAt) {
    const ip = clientIp(req, config.trustProxy);
    const conn = new Connection(ws, {
      ip,
      origin: shareOrigin(req, config),
      maxMessagesPerS: config.wsMaxMessagesPerS,
      slowReaderBytes: config.wsSlowReaderBytes,
      syncBurst: config.wsSyncBurst,
      syncIntervalMs: config.wsSyncIntervalMs,
      now,
      openedAt,
      onLimit: (c, reason) => {
        metrics.closedForLimit(reason);
        logger.warn({ event: 'ws_limit', reason, ip: c.ip }, `connection closed: ${reason}`);
      },
    });
    const origin = req.headers.origin;
    if (config.allowedOrigins.length > 0 && !config.allowedOrigins.includes(origin ?? '')) {
      conn.close(CLOSE.REFUSED, 'origin not allowed');
      return;
    }
    const count = (perIp.get(ip) ?? 0) + 1;
    if (config.wsMaxPerIp > 0 && count > config.wsMaxPerIp) {
      conn.close(CLOSE.REFUSED, 'too many connections from this address');
      return;
    }
    perIp.set(ip, count);
    connections.add(conn);

    const heartbeat = setInterval(() => {
      if (!conn.heartbeat()) metrics.closedForLimit('heartbeat');
    }, config.wsHeartbeatMs);
    heartbeat.unref();
    ws.on('pong', () => {
      conn.alive = true;
    });
    ws.on('message', (data, isBinary) => onMessage(conn, data, isBinary));
    // The flood limit's lower bounds of arrival (Connection.chunkRead): before ws's listener,
    // which parses a chunk and emits its messages at once, and after it.
    socket.prependListener('data', (chunk) => conn.chunkRead(chunk.length));
    socket.on('data', () => conn.chunkHandled());
    ws.on('error', (err) => logger.debug({ event: 'ws_error', err, ip }, 'socket error'));
    ws.on('close', (code) => {
      clearInterval(heartbeat);
      connections.delete(conn);
      const left = (perIp.get(ip) ?? 1) - 1;
      if (left > 0) perIp.set(ip, left);
      else perIp.delete(ip);
      const room = conn.room;
      conn.room = null;
      if (room) room.disconnect(conn);
      cluster?.gone(conn);
      logger.debug({ event: 'ws_closed', code, ip }, 'connection closed');
    });
  }

  /**
   * @param {Connection} conn
   * @param {import('ws').RawData} data
   * @param {boolean} isBinary
   */
  function onMessage(conn, data, isBinary) {
    if (!conn.admit()) return;
    metrics.message();
    if (isBinary) {
      return sendError(conn, ERROR.BAD_MESSAGE, 'binary frames are not part of the protocol');
    }
    let value;
    try {
      value = JSON.parse(data.toString());
    } catch {
      return sendError(conn, ERROR.BAD_JSON, 'the frame is not valid JSON');
    }
    const checked = checkClientMessage(value);
    if (!checked.ok) {
      return sendError(conn, checked.code, checked.message, { field: checked.field }, checked.ref);
    }
    enqueue(conn, checked.message);
  }

  /**
   * Runs a connection's messages in order: at once when nothing is pending, else after the
   * pending one (only `configure` with a course waits, for the level store).
   * @param {Connection} conn
   * @param {Record<string, any>} msg
   */
  function enqueue(conn, msg) {
    if (conn.pending) {
      track(
        conn,
        conn.pending.then(() => run(conn, msg)),
      );
      return;
    }
    const result = run(conn, msg);
    if (result) track(conn, result);
  }

  /**
   * @param {Connection} conn
   * @param {Promise<void>} promise
   */
  function track(conn, promise) {
    conn.pending = promise;
    promise.then(() => {
      if (conn.pending === promise) conn.pending = null;
    });
  }

  /**
   * @param {Connection} conn
   * @param {Record<string, any>} msg
   * @returns {Promise<void> | undefined}
   */
  function run(conn, msg) {
    try {
      const result = dispatch(conn, msg);
      if (result) return result.catch((err) => fail(conn, err, msg));
    } catch (err) {
      fail(conn, err, msg);
    }
    return undefined;
  }

  /**
   * @param {Connection} conn
   * @param {Record<string, any>} msg
   * @returns {Promise<void> | void}
   */
  function dispatch(conn, msg) {
    const ref = msg.ref;
    if (conn.awaiting === 'reseat' && msg.type !== 'ping' && !cluster?.isReseat(msg)) {
      // This node is taking the socket's seat back where its room went (cluster-node.js): a
      // leave is carried out once it has, anything else is to be sent again then.
      if (msg.type === 'leave') {
        conn.leaveAfterReseat = msg;
        return;
      }
      throw new GameError(
        ERROR.SERVICE_UNAVAILABLE,
        'the room is moving to another server: send it again once welcomed back',
      );
    }
    if (conn.relay && msg.type !== 'ping') return relayed(conn, msg);
    switch (msg.type) {
      case 'ping':
        conn.send(
          encodeMessage({
            type: SERVER.PONG,
            ...(msg.t === undefined ? {} : { t: msg.t }),
            serverTime: now(),
            ...(ref === undefined ? {} : { ref }),
          }),
        );
        return;
      case 'create': {
        notInRoom(conn);
        const allowed = roomLimiter.take(conn.ip);
        if (!allowed.ok) {
          throw new GameError(ERROR.RATE_LIMITED, 'too many rooms created from this address', {
            retryAfterMs: allowed.retryAfterMs,
          });
        }
        const made = registry.create(
          conn,
          { name: msg.name, identity: msg.identity },
          { shareOrigin: conn.origin ?? undefined, ref },
        );
        if (!('then' in made)) {
          conn.room = made.room;
          return;
        }
        return made.then(({ room }) => seated(conn, room));
      }
      case 'join': {
        notInRoom(conn);
        const allowed = conn.remote ? { ok: true } : guessLimiter.check(conn.ip);
        if (!allowed.ok) {
          throw new GameError(ERROR.RATE_LIMITED, 'too many unknown room codes tried', {
            retryAfterMs: allowed.retryAfterMs,
          });
        }
        const code = msg.code; // parsed by the schema (parseJoinCode)
        return seat(
          conn,
          code,
          msg,
          (room) =>
            room.join(
              conn,
              { name: msg.name, spectator: msg.spectator === true, identity: msg.identity },
              ref,
            ),
          () => {
            guessLimiter.take(conn.ip);
            throw new GameError(ERROR.ROOM_NOT_FOUND, `no room has the code ${code}`, {
              field: 'code',
            });
          },
        );
      }
      case 'resume': {
        notInRoom(conn);
        const dot = msg.token.indexOf('.');
        return seat(
          conn,
          dot > 0 ? msg.token.slice(0, dot) : '',
          msg,
          (room) => room.resume(conn, msg.token, ref),
          () => {
            throw new GameError(ERROR.TOKEN_INVALID, 'reconnect token unknown or expired');
          },
        );
      }
      case 'leave': {
        const room = inRoom(conn);
        room.leave(conn, ref);
        conn.room = null;
        const close = () => conn.close(CLOSE.NORMAL, 'left');
        // With a log that answers later (Redis), `left` is sent once the leave is logged.
        if (room.effects.waiting === 0) return close();
        return room.effects.idle().then(close);
      }
      case 'sync': {
        const room = inRoom(conn);
        const waitMs = conn.remote ? 0 : conn.takeSync();
        if (waitMs > 0) {
          throw new GameError(
            ERROR.RATE_LIMITED,
            `sync: at most ${config.wsSyncBurst} at once, then one every ${config.wsSyncIntervalMs} ms`,
            { retryAfterMs: waitMs },
          );
        }
        return room.handle(conn, msg);
      }
      case 'configure': {
        const room = inRoom(conn);
        if (msg.course === undefined) return room.handle(conn, msg);
        // Only the host, and only between courses: checked before any level is loaded.
        room.checkHostAction(conn, 'configure');
        return catalog.resolveCourse(msg.course).then((course) => {
          if (conn.room === room) room.handle(conn, { ...msg, course });
        });
      }
      default:
        return inRoom(conn).handle(conn, msg);
    }
  }

  /**
   * Seats a connection in the room with this code: here, or (in a cluster) on the node that
   * owns it, through the relay; `missing` when there is no such room.
   * @param {Connection} conn
   * @param {string} code
   * @param {Record<string, any>} msg
   * @param {(room: import('../game/room.js').Room) => void} use
   * @param {() => void} missing
   * @returns {Promise<void> | void}
   */
  function seat(conn, code, msg, use, missing) {
    if (!lookingAgain.has(msg)) conn.movedSince = 0; // a join or resume of its own
    const here = registry.get(code);
    if (here || !cluster) {
      if (!here) return missing();
      use(here);
      conn.room = here;
      settled(conn);
      return;
    }
    return cluster.locate(code).then((where) => {
      if (!where) return missing();
      if ('node' in where) {
        if (conn.remote) return cluster.moved(/** @type {any} */ (conn), msg);
        return cluster.forward(conn, { node: where.node, code }, msg);
      }
      use(where);
      settled(conn);
      seated(conn, where);
    });
  }

  /**
   * A join or resume has seated a connection in a room here: nothing more is awaited (a
   * re-seat of this node's is done, the only message let through while it is awaited:
   * cluster-node.js carries out a leave sent meanwhile).
   * @param {Connection} conn
   */
  function settled(conn) {
    const reseat = conn.awaiting === 'reseat';
    conn.awaiting = null;
    if (reseat) cluster?.reseated(conn);
  }

  /**
   * A connection seated after a wait: if it closed meanwhile, its seat is dropped at once.
   * @param {Connection} conn
   * @param {import('../game/room.js').Room} room
   */
  function seated(conn, room) {
    conn.room = room;
    if (conn.closed) {
      conn.room = null;
      room.disconnect(conn);
    }
  }

  /**
   * A message of a socket whose room is on another node (a cluster's edge): limits that are
   * the edge's are applied here, the rest is the owner's.
   * @param {Connection} conn
   * @param {Record<string, any>} msg
   */
  function relayed(conn, msg) {
    const c = /** @type {NonNullable<typeof cluster>} */ (cluster);
    if (msg.type === 'create' || msg.type === 'join' || msg.type === 'resume') {
      throw new GameError(ERROR.ALREADY_IN_ROOM, 'already in a room');
    }
    if (msg.type === 'sync') {
      const waitMs = conn.takeSync();
      if (waitMs > 0) {
        throw new GameError(ERROR.RATE_LIMITED, `sync: at most ${config.wsSyncBurst} at once`, {
          retryAfterMs: waitMs,
        });
      }
    }
    c.forward(conn, /** @type {{ node: string, code: string }} */ (conn.relay), msg);
  }

  /**
   * A join or resume whose room was not on the node it was relayed to (it moved, or that
   * node died and its lease has not run out yet): looked up again every 200 ms, for as long
   * as a dead node's rooms take to be adopted (two leases), then refused.
   * @param {Connection} conn
   * @param {Record<string, any>} msg
   */
  function lookAgain(conn, msg) {
    const c = /** @type {NonNullable<typeof cluster>} */ (cluster);
    lookingAgain.add(msg);
    conn.movedSince ||= now();
    if (now() - conn.movedSince > 2 * c.leaseMs + 1000) {
      conn.movedSince = 0;
      fail(conn, new GameError(ERROR.SERVICE_UNAVAILABLE, 'the room is moving: try again'), msg);
      return;
    }
    setTimeout(() => {
      if (!conn.closed) enqueue(conn, msg);
    }, 200).unref();
  }

  /** @param {Connection} conn */
  function inRoom(conn) {
    if (!conn.room) {
      throw new GameError(ERROR.NOT_IN_ROOM, 'create, join or resume a room first');
    }
    return conn.room;
  }

  /** @param {Connection} conn */
  function notInRoom(conn) {
    if (conn.room) throw new GameError(ERROR.ALREADY_IN_ROOM, `already in room ${conn.room.code}`);
    if (conn.relay) throw new GameError(ERROR.ALREADY_IN_ROOM, 'already in a room');
  }

  /**
   * @param {Connection} conn
   * @param {unknown} err
   * @param {Record<string, any>} msg
   */
  function fail(conn, err, msg) {
    if (cluster?.isReseat(msg)) {
      // This node's own re-seat of the socket was refused: closed, its client resumes and
      // hears why itself.
      conn.awaiting = null;
      conn.close(CLOSE.GOING_AWAY, 'room moving to another server');
      return;
    }
    // A join or resume relayed from another node that seated no one: that node forgets
    // where it sent this socket, so that it may join or resume again.
    if (conn.remote && !conn.room && (msg.type === 'join' || msg.type === 'resume')) {
      queueMicrotask(() => cluster?.unseated(/** @type {any} */ (conn)));
    }
    if (err instanceof GameError) {
      sendError(conn, err.code, err.message, err, msg.ref);
      return;
    }
    logger.error({ event: 'message_failed', err, type: msg.type }, 'message handling failed');
    sendError(conn, ERROR.INTERNAL, 'the server failed to handle this message', {}, msg.ref);
  }

  /**
   * @param {Connection} conn
   * @param {string} code
   * @param {string} message
   * @param {{ field?: string, retryAfterMs?: number }} [details]
   * @param {unknown} [ref]
   */
  function sendError(conn, code, message, details = {}, ref) {
    conn.send(
      encodeMessage({
        type: SERVER.ERROR,
        code,
        message,
        ...(details.field ? { field: details.field } : {}),
        ...(details.retryAfterMs ? { retryAfterMs: details.retryAfterMs } : {}),
        ...(ref === undefined ? {} : { ref }),
      }),
    );
  }

  return {
    get connectionCount() {
      return connections.size;
    },
    /** Closes every connection with 1001 and waits (up to timeoutMs) for them to go. */
    async close(timeoutMs = 2000) {
      shuttingDown = true;
      const closed = [...connections].map(
        (conn) => new Promise((resolve) => conn.ws.once('close', resolve)),
      );
      for (const conn of connections) conn.close(CLOSE.GOING_AWAY, 'server shutting down');
      await Promise.race([
        Promise.all(closed),
        new Promise((resolve) => setTimeout(resolve, timeoutMs).unref()),
      ]);
      for (const conn of connections) conn.ws.terminate();
      wss.close();
    },
  };
}

/**
 * The client's address: the socket's, or with TRUST_PROXY the first X-Forwarded-For hop.
 * @param {import('node:http').IncomingMessage} req
 * @param {boolean} trustProxy
 */
export function clientIp(req, trustProxy) {
  if (trustProxy) {
    const forwarded = req.headers['x-forwarded-for'];
    const first = (Array.isArray(forwarded) ? forwarded[0] : forwarded)?.split(',')[0]?.trim();
    if (first) return first;
  }
  return req.socket.remoteAddress ?? 'unknown';
}

/**
 * The origin to build share links on: PUBLIC_URL, else the Host the client used (checked,
 * so a forged header cannot inject markup into a link). Null when neither is usable.
 * @param {import('node:http').IncomingMessage} req
 * @param {import('../config.js').Config} config
 */
function shareOrigin(req, config) {
  if (config.publicUrl) return config.publicUrl;
  const host = req.headers.host;
  if (!host || !/^[A-Za-z0-9.-]+(:\d{1,5})?$|^\[[0-9A-Fa-f:.]+\](:\d{1,5})?$/.test(host))
    return null;
  const forwardedProto = config.trustProxy ? req.headers['x-forwarded-proto'] : undefined;
  const proto = forwardedProto === 'https' ? 'https' : 'http';
  return `${proto}://${host}`;
}
