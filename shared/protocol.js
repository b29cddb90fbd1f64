/**
 * The wire vocabulary between a Flagstick client and the server: message types, the
 * protocol version, error codes, close codes, limits, and the schema of every client
 * message. One module for both sides (docs/protocol.md explains each message with an
 * example and the order in which they flow).
 *
 * Transport: a WebSocket at `/ws`, one JSON object per text frame. Every message in both
 * directions carries `v` (PROTOCOL_VERSION) and `type`.
 */

import { ZONE_OUTCOMES } from './zone-kinds.js';

/** Bumped on any incompatible change of a message's fields or meaning. */
export const PROTOCOL_VERSION = 1;

/** The WebSocket path on the server. */
export const WS_PATH = '/ws';

/** Share links: `${origin}${SHARE_PATH_PREFIX}${code}` opens the client and joins the room. */
export const SHARE_PATH_PREFIX = '/join/';

/**
 * Join codes: 6 characters from an alphabet without look-alikes (Crockford's: no 0/O,
 * 1/I/L, and no U), 30^6 = 7.3e8 codes. Input is case-insensitive; the server answers
 * upper case.
 */
export const JOIN_CODE_ALPHABET = '23456789ABCDEFGHJKMNPQRSTVWXYZ';
export const JOIN_CODE_LENGTH = 6;

/** Limits every client must respect (the server enforces each). */
export const LIMITS = Object.freeze({
  /** ws maxPayload: a larger frame closes the connection with 1009 (CLOSE.TOO_BIG). */
  maxPayloadBytes: 16 * 1024,
  /** More messages than this in any one second closes the connection with 4008. */
  maxMessagesPerS: 20,
  /**
   * `sync` asks for a full snapshot, which may carry a large hole: a connection may send
   * syncBurst of them at once, then one per syncIntervalMs; more answer RATE_LIMITED
   * (with retryAfterMs) and the connection stays open. A server may be configured otherwise.
   */
  syncBurst: 3,
  syncIntervalMs: 5000,
  /**
   * Player and spectator names (shared/game/player-name.js): at most nameMaxChars grapheme
   * clusters (what a person counts as characters) and nameMaxUnits UTF-16 code units.
   */
  nameMaxChars: 24,
  nameMaxUnits: 128,
  /** Seats in a room; the server may be configured lower (MAX_PLAYERS). */
  maxPlayers: 8,
  /** Holes in one course. */
  maxHoles: 36,
  /**
   * Players who may take part in one hole, those who left it included: later joiners play
   * from the next hole (this one is "missed"). Seats bound the players at once; this bounds
   * a hole's shots (and its replay) when players keep leaving and joining.
   */
  maxPlayersPerHole: 16,
  /** Options: strokes per hole. */
  maxStrokesMin: 1,
  maxStrokesMax: 20,
  /** Options: hole time limit in seconds; 0 = none. */
  holeTimeLimitSMax: 600,
  /** Options: turn time limit in seconds (turn-based only); 0 = none. */
  turnTimeLimitSMax: 300,
  /** Opaque strings: reconnect tokens, level ids, request refs. */
  tokenMaxChars: 64,
  levelIdMaxChars: 64,
  refMaxChars: 64,
});

/** Client → server message types. */
export const CLIENT = Object.freeze({
  CREATE: 'create',
  JOIN: 'join',
  RESUME: 'resume',
  LEAVE: 'leave',
  CONFIGURE: 'configure',
  START: 'start',
  SHOT: 'shot',
  DESYNC: 'desync',
  SYNC: 'sync',
  PING: 'ping',
});

/** Server → client message types. */
export const SERVER = Object.freeze({
  WELCOME: 'welcome',
  SNAPSHOT: 'snapshot',
  PLAYER_JOINED: 'playerJoined',
  PLAYER_LEFT: 'playerLeft',
  PLAYER_CONNECTION: 'playerConnection',
  SPECTATORS: 'spectators',
  HOST_CHANGED: 'hostChanged',
  OPTIONS: 'options',
  HOLE_START: 'holeStart',
  TURN: 'turn',
  SHOT: 'shot',
  SHOT_RESULT: 'shotResult',
  HOLE_TIMER: 'holeTimer',
  HOLE_END: 'holeEnd',
  COURSE_END: 'courseEnd',
  ANNOUNCEMENT: 'announcement',
  LEFT: 'left',
  ERROR: 'error',
  PONG: 'pong',
});

/** Room phases, in the order a game goes through them. */
export const PHASE = Object.freeze({
  LOBBY: 'lobby',
  PLAYING: 'playing',
  BETWEEN: 'between',
  FINISHED: 'finished',
});

export const ROLE = Object.freeze({ PLAYER: 'player', SPECTATOR: 'spectator' });

/** How a player's hole is going: null while still playing it. */
export const HOLE_STATUS = Object.freeze({
  HOLED: 'holed',
  CAPPED: 'capped',
  TIMEOUT: 'timeout',
  MISSED: 'missed',
  ABSENT: 'absent',
});

/** The shot outcomes of shared/physics, as carried by shotResult (the zones' from their table). */
export const OUTCOMES = Object.freeze(['rest', 'holed', ...ZONE_OUTCOMES, 'out', 'timeout']);

/** Why a player left the room (playerLeft.reason). */
export const LEAVE_REASON = Object.freeze({ LEFT: 'left', EXPIRED: 'expired' });

/**
 * Stable error codes of `error` messages. The connection stays open after every one of
 * them; only the close codes below end a connection.
 */
export const ERROR = Object.freeze({
  BAD_JSON: 'BAD_JSON',
  BAD_MESSAGE: 'BAD_MESSAGE',
  UNKNOWN_TYPE: 'UNKNOWN_TYPE',
  UNSUPPORTED_VERSION: 'UNSUPPORTED_VERSION',
  RATE_LIMITED: 'RATE_LIMITED',
  NOT_IN_ROOM: 'NOT_IN_ROOM',
  ALREADY_IN_ROOM: 'ALREADY_IN_ROOM',
  ROOM_NOT_FOUND: 'ROOM_NOT_FOUND',
  ROOM_FULL: 'ROOM_FULL',
  SPECTATORS_FULL: 'SPECTATORS_FULL',
  SERVER_FULL: 'SERVER_FULL',
  TOKEN_INVALID: 'TOKEN_INVALID',
  NOT_HOST: 'NOT_HOST',
  NOT_A_PLAYER: 'NOT_A_PLAYER',
  WRONG_PHASE: 'WRONG_PHASE',
  BAD_OPTIONS: 'BAD_OPTIONS',
  UNKNOWN_COURSE: 'UNKNOWN_COURSE',
  UNKNOWN_LEVEL: 'UNKNOWN_LEVEL',
  LEVEL_TOO_COMPLEX: 'LEVEL_TOO_COMPLEX',
  SERVER_BUSY: 'SERVER_BUSY',
  NO_COURSE: 'NO_COURSE',
  NOT_PLAYING: 'NOT_PLAYING',
  HOLE_DONE: 'HOLE_DONE',
  TIME_UP: 'TIME_UP',
  NOT_YOUR_TURN: 'NOT_YOUR_TURN',
  BALL_MOVING: 'BALL_MOVING',
  SHOT_NOT_FINITE: 'SHOT_NOT_FINITE',
  SHOT_OUT_OF_RANGE: 'SHOT_OUT_OF_RANGE',
  SHOT_ZERO: 'SHOT_ZERO',
  UNKNOWN_SHOT: 'UNKNOWN_SHOT',
  SERVICE_UNAVAILABLE: 'SERVICE_UNAVAILABLE',
  INTERNAL: 'INTERNAL',
});

/**
 * Stable error codes of the HTTP API (`{ error: { code, message, element } }`, docs/hosting.md
 * "Levels API"), beside the level loader's own problem codes (shared/level/problems.js).
 * The HTTP status of each is mapped in one place (server/http/http-status.js).
 */
export const API_ERROR = Object.freeze({
  NOT_FOUND: 'NOT_FOUND',
  BAD_REQUEST: 'BAD_REQUEST',
  LEVEL_NOT_FOUND: 'LEVEL_NOT_FOUND',
  REPLAY_NOT_FOUND: 'REPLAY_NOT_FOUND',
  UPLOADS_DISABLED: 'UPLOADS_DISABLED',
  RATE_LIMITED: 'RATE_LIMITED',
  UNSUPPORTED_MEDIA_TYPE: 'UNSUPPORTED_MEDIA_TYPE',
  MULTIPART_INVALID: 'MULTIPART_INVALID',
  NO_FILE: 'NO_FILE',
  LEVEL_INVALID: 'LEVEL_INVALID',
  LEVEL_UNREADABLE: 'LEVEL_UNREADABLE',
  LEVEL_TOO_COMPLEX: 'LEVEL_TOO_COMPLEX',
  STORE_FULL: 'STORE_FULL',
  SERVER_BUSY: 'SERVER_BUSY',
  INTERNAL: 'INTERNAL',
  /** A replace or delete without `Authorization: Bearer <edit token>`. */
  EDIT_TOKEN_MISSING: 'EDIT_TOKEN_MISSING',
  /** A replace or delete whose edit token is not the level's (or the level has none). */
  EDIT_TOKEN_WRONG: 'EDIT_TOKEN_WRONG',
  /** A replace or delete of a built-in hole: those are the operator's files. */
  LEVEL_NOT_EDITABLE: 'LEVEL_NOT_EDITABLE',
});

/** WebSocket close codes the server uses. */
export const CLOSE = Object.freeze({
  /** `leave` answered, or the client closed. */
  NORMAL: 1000,
  /**
   * Server shutting down (a lone server's rooms end with it), or a cluster's room moving to
   * another node: reconnect and resume.
   */
  GOING_AWAY: 1001,
  /** A text frame that is not valid UTF-8 (sent by the ws library). */
  INVALID_UTF8: 1007,
  /** A frame above LIMITS.maxPayloadBytes (sent by the ws library). */
  TOO_BIG: 1009,
  /** Origin not allowed, or too many connections from one address. */
  REFUSED: 4003,
  /** More than LIMITS.maxMessagesPerS messages in one second. */
  FLOODING: 4008,
  /** The client read too slowly and the server's send buffer overflowed; resume to resync. */
  SLOW_READER: 4009,
  /** The same seat was resumed on another connection. */
  REPLACED: 4010,
  /** The room was disposed (server-side). */
  ROOM_CLOSED: 4011,
});

/** Level ids: lower-case letters, digits and dashes, starting with a letter or digit. */
export const LEVEL_ID_PATTERN = /^[a-z0-9][a-z0-9-]{0,63}$/;

/**
 * An uploaded level keeps its id, the content address of its first upload, when its
 * designer replaces it; each version's content has an address of its own that never
 * changes: version 1's is the level id itself (so rooms, replays and records made before
 * levels had versions still name the right content), version N from 2 on `<level id>-vN`.
 * Everything that plays or shows a hole names a version's address; editing names the level.
 */
const VERSION_ADDRESS = /^(u-[a-z0-9-]+?)-v([2-9]|[1-9][0-9]{1,5})$/;

/** The largest version number an address can carry. */
export const MAX_LEVEL_VERSION = 999_999;

/**
 * The address of a level's version.
 * @param {string} levelId
 * @param {number} version  from 1
 */
export function versionAddress(levelId, version) {
  return version === 1 ? levelId : `${levelId}-v${version}`;
}

/**
 * The level and version an address names (any other id is its own level's version 1).
 * @param {string} address
 * @returns {{ levelId: string, version: number }}
 */
export function parseVersionAddress(address) {
  const match = VERSION_ADDRESS.exec(address);
  return match
    ? { levelId: match[1], version: Number(match[2]) }
    : { levelId: address, version: 1 };
}

/**
 * An edit token: 32 random bytes, base64url, given once by an upload; the uploading browser
 * keeps it (localStorage) and sends it to replace or delete that level. The server keeps
 * only its SHA-256.
 */
export const EDIT_TOKEN_PATTERN = /^[A-Za-z0-9_-]{43}$/;

/**
 * A device's identity token: a random string the client makes once and keeps (localStorage)
 * to be known again for its personal bests. Only its hash is kept on the server.
 */
export const IDENTITY_PATTERN = /^[A-Za-z0-9_-]{16,64}$/;

/** A replay's id: `r-` and 16 hex digits of its content's SHA-256 (server/replays/). */
export const REPLAY_ID_PATTERN = /^r-[0-9a-f]{16}$/;

/*
 * Schemas of the client messages, as data. Each field is
 *   { type: 'string' | 'number' | 'integer' | 'boolean' | 'object' | 'array',
 *     required?, maxLength?, finite?, pattern?, format?, items?, fields? }
 * The schema checks shapes only: types, a length that bounds the work, and the syntax of
 * ids. Values are the game's to judge (shared/game: options, course size, shot vectors),
 * so the same rule always answers with the same code. `format` names a shared rule that
 * checks and normalizes a string: 'playerName' (shared/game/player-name.js) or 'joinCode'
 * (parseJoinCode below).
 * 'number' accepts any JSON number (including 1e999, which parses to Infinity: shot
 * vectors are checked by the game, which names the problem precisely) unless `finite`.
 * Unknown fields are rejected so that typos fail loudly. `v`, `type` and the optional `ref`
 * (echoed in an error answering the message) are common to all.
 */
const code = { type: 'string', required: true, maxLength: 32, format: 'joinCode' };
const name = { type: 'string', required: true, maxLength: 256, format: 'playerName' };
const levelId = { type: 'string', maxLength: LIMITS.levelIdMaxChars, pattern: LEVEL_ID_PATTERN };
const identity = { type: 'string', maxLength: LIMITS.tokenMaxChars, pattern: IDENTITY_PATTERN };

export const CLIENT_SCHEMAS = Object.freeze({
  [CLIENT.CREATE]: { name, identity },
  [CLIENT.JOIN]: { code, name, spectator: { type: 'boolean' }, identity },
  [CLIENT.RESUME]: { token: { type: 'string', required: true, maxLength: LIMITS.tokenMaxChars } },
  [CLIENT.LEAVE]: {},
  [CLIENT.CONFIGURE]: {
    mode: { type: 'string', maxLength: 32 },
    maxStrokes: { type: 'integer' },
    holeTimeLimitS: { type: 'integer' },
    turnTimeLimitS: { type: 'integer' },
    maxPlayers: { type: 'integer' },
    raceRecord: { type: 'boolean' },
    course: {
      type: 'object',
      fields: {
        id: levelId,
        // Bounded by the frame size; how many holes a course may have is the game's rule.
        holes: { type: 'array', items: { ...levelId, required: true } },
      },
    },
  },
  [CLIENT.START]: {},
  [CLIENT.SHOT]: {
    vx: { type: 'number', required: true },
    vy: { type: 'number', required: true },
    // The hole tick the player shot at; which tick is played is the game's rule
    // (shared/game/hole-clock.js).
    tick: { type: 'integer', min: 0 },
  },
  [CLIENT.DESYNC]: {
    shotId: { type: 'integer', required: true, min: 1 },
    hash: { type: 'string', required: true, maxLength: 64 },
    x: { type: 'number' },
    y: { type: 'number' },
  },
  [CLIENT.SYNC]: {},
  [CLIENT.PING]: { t: { type: 'number', finite: true } },
});

/**
 * The one encoder: a message object with its version, as the text of one frame.
 * @param {{ type: string } & Record<string, unknown>} message
 * @returns {string}
 */
export function encodeMessage(message) {
  return JSON.stringify({ v: PROTOCOL_VERSION, ...message });
}

/**
 * A join code as a person types it or a link carries it: any case, with spaces and dashes
 * in it (`k7m-2qx`); null when it cannot be a join code. The one parser of codes, for the
 * server's `join`, the client's code field and share links.
 * @param {string} text
 * @returns {string | null}  the code in upper case
 */
export function parseJoinCode(text) {
  const code = text.replace(/[\s-]/g, '').toUpperCase();
  if (code.length !== JOIN_CODE_LENGTH) return null;
  for (const ch of code) if (!JOIN_CODE_ALPHABET.includes(ch)) return null;
  return code;
}
