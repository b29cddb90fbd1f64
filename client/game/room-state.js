/**
 * The client's copy of the room, kept by applying server messages in order to the room
 * snapshot (docs/protocol.md, "Room snapshot"). A pure reducer: no DOM, no sockets, no
 * timers, so every message's effect is unit-tested. `welcome` and `snapshot` replace the
 * whole state, so a reconnect or a `sync` always repairs whatever was missed.
 *
 * The state is mutated in place (it is one screen's model, never shared) and returned.
 */
import { SERVER, ERROR, PHASE } from '@shared/protocol.js';
import { shotRefusal } from '@shared/game/shootability.js';

/**
 * @typedef {object} RoomState
 * @property {{ id: string, role: string, name: string, token?: string } | null} you
 * @property {any} room  the room snapshot, kept current; during a course also `departed`:
 *   the players who left it since the last snapshot, as scoreboard rows (the snapshot's own
 *   scoreboard carries the earlier ones, marked `left`)
 * @property {number} clockOffsetMs  server time minus local time (Date.now())
 */

/**
 * @typedef {{ index: number, name: string, replayId: string,
 *   records: Array<{ playerId: string, name: string, record: string | null,
 *     personalBest: boolean }> }} HoleKept
 */

/** @returns {RoomState} */
export function createRoomState() {
  return { you: null, room: null, clockOffsetMs: 0 };
}

/**
 * @param {RoomState} state
 * @param {string} playerId
 */
export function findPlayer(state, playerId) {
  return state.room?.players.find((p) => p.id === playerId) ?? null;
}

/** @param {RoomState} state */
export function me(state) {
  return state.you ? findPlayer(state, state.you.id) : null;
}

/**
 * Applies one server message. Returns the state; unknown types leave it unchanged.
 * @param {RoomState} state
 * @param {any} msg
 * @param {number} [localNowMs]  Date.now() when it arrived (for the clock offset)
 * @returns {RoomState}
 */
export function applyMessage(state, msg, localNowMs = Date.now()) {
  switch (msg.type) {
    case SERVER.WELCOME:
      state.you = { ...msg.you };
      state.room = structuredClone(msg.room);
      if (typeof msg.serverTime === 'number') state.clockOffsetMs = msg.serverTime - localNowMs;
      break;
    case SERVER.SNAPSHOT:
      state.room = structuredClone(msg.room);
      if (typeof msg.room?.serverTime === 'number') {
        state.clockOffsetMs = msg.room.serverTime - localNowMs;
      }
      break;
  }
  const room = state.room;
  if (!room) return state;
  switch (msg.type) {
    case SERVER.PLAYER_JOINED: {
      room.players = room.players.filter((p) => p.id !== msg.player.id);
      room.players.push(structuredClone(msg.player));
      room.players.sort((a, b) => a.seat - b.seat);
      break;
    }
    case SERVER.PLAYER_LEFT: {
      const gone = findPlayer(state, msg.playerId);
      room.players = room.players.filter((p) => p.id !== msg.playerId);
      // During a course, and on its results, a player who left keeps a row, marked left
      // (docs/protocol.md, "Scoreboard"); in the lobby they are simply gone.
      if (!gone || room.phase === PHASE.LOBBY || !room.hole) break;
      const row = room.scoreboard?.rows.find((r) => r.playerId === gone.id);
      if (row) row.left = true;
      room.departed = [
        ...(room.departed ?? []).filter((d) => d.playerId !== gone.id),
        {
          playerId: gone.id,
          name: gone.name,
          color: gone.color,
          scores: [...(row?.scores ?? gone.scores ?? [])],
          statuses: [...(row?.statuses ?? [])],
          reason: msg.reason ?? 'left',
        },
      ];
      break;
    }
    case SERVER.PLAYER_CONNECTION: {
      const player = findPlayer(state, msg.playerId);
      if (player) {
        player.connected = msg.connected;
        player.expiresAt = msg.expiresAt ?? null;
      }
      break;
    }
    case SERVER.SPECTATORS:
      room.spectators = msg.count;
      break;
    case SERVER.HOST_CHANGED:
      room.hostId = msg.hostId;
      for (const p of room.players) p.host = p.id === msg.hostId;
      break;
    case SERVER.OPTIONS:
      room.options = { ...msg.options };
      if ('course' in msg) room.course = msg.course ? structuredClone(msg.course) : null;
      break;
    case SERVER.HOLE_START:
      room.phase = PHASE.PLAYING;
      room.hole = structuredClone(msg.hole);
      room.players = structuredClone(msg.players).sort((a, b) => a.seat - b.seat);
      room.turn = msg.turn ? { ...msg.turn } : null;
      room.nextHoleAt = null;
      // A new course starts without the players who left the last one, and its own replays.
      if (msg.hole.index === 0) {
        room.replays = [];
        room.scoreboard = null;
        room.departed = [];
      }
      break;
    case SERVER.TURN:
      room.turn = { playerId: msg.playerId, deadline: msg.deadline ?? null };
      break;
    case SERVER.SHOT: {
      const player = findPlayer(state, msg.shot.playerId);
      if (player) {
        player.shot = { ...msg.shot };
        player.ball = { ...msg.shot.start };
        player.strokes = msg.shot.strokes;
      }
      break;
    }
    case SERVER.SHOT_RESULT: {
      const player = findPlayer(state, msg.playerId);
      if (player) {
        if (!player.shot || player.shot.shotId === msg.shotId) player.shot = null;
        player.ball = { ...msg.ball };
        player.strokes = msg.strokes;
        player.holeStatus = msg.holeStatus ?? null;
      }
      break;
    }
    case SERVER.HOLE_TIMER:
      if (room.hole) room.hole.deadline = msg.deadline;
      break;
    case SERVER.HOLE_END: {
      if (typeof msg.replayId === 'string') {
        // As the snapshot's `replays` has it (the room remembers it too: `holeKept`).
        const kept = { index: msg.index, replayId: msg.replayId, records: msg.records ?? [] };
        const others = (room.replays ?? []).filter((/** @type {any} */ k) => k.index !== msg.index);
        room.replays = [...others, kept].sort((a, b) => a.index - b.index);
      }
      room.phase = PHASE.BETWEEN;
      room.scoreboard = structuredClone(msg.scoreboard);
      room.nextHoleAt = msg.nextHoleAt ?? null;
      room.turn = null;
      syncScores(room);
      for (const result of msg.results ?? []) {
        const player = room.players.find((p) => p.id === result.playerId);
        if (player) {
          player.strokes = result.strokes;
          player.holeStatus = result.status;
          player.shot = null;
        }
      }
      break;
    }
    case SERVER.COURSE_END:
      room.phase = PHASE.FINISHED;
      room.scoreboard = structuredClone(msg.scoreboard);
      room.nextHoleAt = null;
      room.turn = null;
      syncScores(room);
      break;
  }
  return state;
}

/**
 * A kept hole (the snapshot's `replays`, a `holeEnd`) with the names it is shown with: the
 * hole's, and each player's (seated, or a scoreboard row of one who left).
 * @param {any} room
 * @param {{ index: number, replayId: string, records: any[] }} kept
 * @returns {HoleKept}
 */
function namedKept(room, kept) {
  const names = new Map();
  for (const row of room.scoreboard?.rows ?? []) names.set(row.playerId, row.name);
  for (const p of room.players ?? []) names.set(p.id, p.name);
  // The scoreboard's holes are the course played (room.course may be the next one).
  const hole =
    room.scoreboard?.holes?.[kept.index] ?? (room.hole?.index === kept.index ? room.hole : null);
  return {
    index: kept.index,
    name: hole?.name ?? `Hole ${kept.index + 1}`,
    replayId: kept.replayId,
    records: kept.records.map((n) => ({ ...n, name: names.get(n.playerId) ?? 'Someone' })),
  };
}

/**
 * The holes of the course played whose replay is kept (the room's `replays`), named.
 * @param {any} room
 * @returns {HoleKept[]}
 */
export function keptHoles(room) {
  return (room?.replays ?? []).map((/** @type {any} */ k) => namedKept(room, k));
}

/** Copies the scoreboard's per-hole scores onto the players. */
function syncScores(room) {
  for (const row of room.scoreboard?.rows ?? []) {
    const player = room.players.find((p) => p.id === row.playerId);
    if (player) {
      player.scores = [...row.scores];
      player.total = row.total;
    }
  }
}

/**
 * Whether the local player may shoot now, and if not, why (for the HUD).
 * @param {RoomState} state
 * @param {{ moving?: boolean }} [local]  the local animation still rolling the ball
 * @returns {{ ok: boolean, reason: string }}
 */
export function shootability(state, local = {}) {
  const player = me(state);
  if (!state.room || !player) return { ok: false, reason: 'spectating' };
  const refusal = refusalNow(state, local);
  if (!refusal) return { ok: true, reason: 'ready' };
  if (refusal.code === ERROR.HOLE_DONE) return { ok: false, reason: player.holeStatus };
  return { ok: false, reason: REASONS[refusal.code] ?? refusal.code };
}

/**
 * The server's refusal of a shot by the local player now, with its code and message
 * (shared/game/shootability.js), on the snapshot: a local animation still rolling counts
 * as moving. Null when the player may shoot, or is no player here.
 * @param {RoomState} state
 * @param {{ moving?: boolean }} [local]
 * @returns {import('@shared/game/shootability.js').Refusal | null}
 */
export function refusalNow(state, local = {}) {
  const room = state.room;
  const player = me(state);
  if (!room || !player) return null;
  return shotRefusal(
    room,
    { ...player, shot: player.shot || local.moving ? true : null },
    serverNow(state),
  );
}

/** The HUD's words for the shared rule's refusals. */
const REASONS = {
  [ERROR.NOT_PLAYING]: 'not-playing',
  [ERROR.TIME_UP]: 'time-up',
  [ERROR.BALL_MOVING]: 'moving',
  [ERROR.NOT_YOUR_TURN]: 'not-your-turn',
};

/**
 * The server's clock now, from the local clock and the last measured offset.
 * @param {RoomState} state
 * @param {number} [localNowMs]
 */
export function serverNow(state, localNowMs = Date.now()) {
  return localNowMs + state.clockOffsetMs;
}

/**
 * Whether leaving now gives something up, so the client asks first: a player's seat in a
 * course being played (a hole in play, or the pause between two holes) is gone for good,
 * and the rest of the course scores nothing. In the lobby and on the final results nothing
 * is lost, and a spectator has no seat.
 * @param {RoomState} state
 */
export function leaveNeedsConfirm(state) {
  const phase = state.room?.phase;
  return me(state) !== null && (phase === PHASE.PLAYING || phase === PHASE.BETWEEN);
}
