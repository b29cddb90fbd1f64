/**
 * The client as a whole: one connection, the room state, the seat kept for reconnects,
 * and which screen shows.
 *
 * Screens follow the room, not the address: no room → home; phase lobby → lobby; a hole
 * being played, between holes or the final results → game. `#/upload` shows the upload
 * screen on top of whatever the room is doing, and the address of a room is its share
 * path (/join/CODE), so a reload comes back to it and resumes the seat with the token kept
 * in sessionStorage.
 */
import { byId } from './ui/dom.js';
import { createConnection } from './net/connection.js';
import { createSessionStore } from './net/session.js';
import { createEditTokens } from './net/edit-tokens.js';
import { parseLocation, roomPath } from './net/links.js';
import { reconnectDelayMs, shouldReconnect } from './net/reconnect.js';
import { createRoomState, applyMessage } from './game/room-state.js';
import { createHomeScreen } from './screens/home.js';
import { createLobbyScreen } from './screens/lobby.js';
import { createUploadScreen } from './screens/upload.js';
import { createGameScreen } from './screens/game.js';
import { createAudio } from './audio/audio.js';
import { CLIENT, SERVER, ERROR, PHASE, CLOSE, SHARE_PATH_PREFIX } from '@shared/protocol.js';

export function startApp() {
  const store = createSessionStore(safeStorage('sessionStorage'), safeStorage('localStorage'));
  let state = createRoomState();
  /** @type {ReturnType<typeof createConnection> | null} */
  let conn = null;
  /** What to send as soon as a connection is open: create, join or resume. */
  let intent = /** @type {any} */ (null);
  let intentRef = /** @type {number | null} */ (null);
  let attempts = 0;
  let reconnectTimer = 0;
  let leaving = false;
  /** The host chose "New course" after the final results: show the lobby. */
  let lobbyAfterFinish = false;
  /** A join refused because the room is full, offered as spectating. */
  let fullRoom = /** @type {{ code: string, name: string } | null} */ (null);

  const banner = byId('connection-banner');
  const watchButton = byId('watch-button');
  const screens = {
    home: byId('screen-home'),
    lobby: byId('screen-lobby'),
    upload: byId('screen-upload'),
    game: byId('screen-game'),
  };
  /** @type {keyof typeof screens | null} */
  let current = null;

  const home = createHomeScreen({
    rememberedName: () => store.loadName(),
    onCreate: (name) => {
      store.saveName(name);
      begin({ type: CLIENT.CREATE, name, identity: store.identity() });
    },
    onJoin: (code, name) => {
      store.saveName(name);
      begin({ type: CLIENT.JOIN, code, name, identity: store.identity() });
    },
  });
  const lobby = createLobbyScreen({ getState: () => state, send, onLeave: leave });
  const upload = createUploadScreen({
    onUploaded: () => lobby.refreshLevels(),
    editTokens: createEditTokens(safeStorage('localStorage')),
    onFile: () => {
      if (current !== 'upload') location.hash = '#/upload';
      route();
    },
  });
  // Sound: no AudioContext until the player's first gesture (client/audio/audio.js).
  const audio = createAudio({ storage: safeStorage('localStorage') });
  const game = createGameScreen({
    getState: () => state,
    send,
    audio,
    onLeave: leave,
    onNewCourse: () => {
      lobbyAfterFinish = true;
      route();
    },
  });

  watchButton.addEventListener('click', () => {
    if (!fullRoom) return;
    begin({ type: CLIENT.JOIN, code: fullRoom.code, name: fullRoom.name, spectator: true });
  });
  window.addEventListener('hashchange', route);
  window.addEventListener('popstate', route);
  // Files dropped outside the drop zone would make the browser navigate away from the game.
  window.addEventListener('dragover', (event) => event.preventDefault());
  window.addEventListener('drop', (event) => event.preventDefault());

  /** @param {any} msg */
  function send(msg) {
    return conn?.send(msg) ?? null;
  }

  /**
   * Sends a create/join/resume, opening the connection first if needed.
   * @param {any} next
   */
  function begin(next) {
    intent = next;
    fullRoom = null;
    watchButton.hidden = true;
    home.setBusy(true);
    if (conn?.open) sendIntent();
    else if (!conn) connect();
  }

  function connect() {
    window.clearTimeout(reconnectTimer);
    conn = createConnection({
      onOpen: () => {
        attempts = 0;
        sendIntent();
      },
      onMessage,
      onClose,
      onClock: (offsetMs) => (state.clockOffsetMs = offsetMs),
    });
  }

  function sendIntent() {
    if (intent) intentRef = send(intent);
  }

  /** @param {{ code: number }} event */
  function onClose({ code }) {
    conn = null;
    const session = store.load();
    if (leaving) return finishLeaving();
    if (code === CLOSE.REPLACED) {
      showBanner('This seat is now playing in another tab or window. Reload to play here.');
      return;
    }
    if (code === CLOSE.ROOM_CLOSED) {
      resetRoom();
      home.show({ message: 'The room was closed by the server.' });
      route();
      return;
    }
    if (state.room && session && shouldReconnect(code)) {
      // A drop (or the server's slow-reader and flood closes): take the seat back.
      showBanner('Connection lost. Reconnecting…');
      intent = resumeIntent(session);
      reconnectTimer = window.setTimeout(connect, reconnectDelayMs(attempts++));
      return;
    }
    if (intent) {
      if (intent.type === CLIENT.RESUME && attempts < 6) {
        showBanner('Cannot reach the server. Trying again…');
        reconnectTimer = window.setTimeout(connect, reconnectDelayMs(attempts++));
        return;
      }
      intent = null;
      hideBanner();
      home.show({ message: 'Cannot reach the server. Check your connection and try again.' });
      route();
    }
  }

  /** @param {import('./net/session.js').Session} session */
  function resumeIntent(session) {
    return session.spectator
      ? { type: CLIENT.JOIN, code: session.code, name: session.name, spectator: true }
      : { type: CLIENT.RESUME, token: session.token };
  }

  /** @param {any} msg @param {number} receivedAtMs */
  function onMessage(msg, receivedAtMs) {
    if (msg.type === SERVER.ERROR && intent && msg.ref === intentRef) return intentFailed(msg);
    // Leaving while a cluster moved the room: the seat is taken back, then given up (`left`).
    if (leaving && msg.type === SERVER.WELCOME) return;
    if (msg.type === SERVER.WELCOME) welcomed(msg);
    if (msg.type === SERVER.LEFT) {
      finishLeaving();
      return;
    }
    if (!state.room && msg.type !== SERVER.WELCOME) return;
    if (msg.type === SERVER.ANNOUNCEMENT) {
      (current === 'lobby' ? lobby : game).announce(msg);
      return;
    }
    const phaseBefore = state.room?.phase;
    applyMessage(state, msg, receivedAtMs);
    if (msg.type === SERVER.HOLE_START) lobbyAfterFinish = false;
    if (state.room && state.room.phase !== PHASE.LOBBY) game.handle(msg);
    if (msg.type === SERVER.OPTIONS) lobby.confirmOptions();
    if (msg.type === SERVER.ERROR && current === 'lobby') lobby.showError(msg);
    if (msg.type === SERVER.HOLE_START && current === 'upload') location.hash = '';
    if (phaseBefore !== state.room?.phase || msg.type === SERVER.WELCOME) route();
    else if (current === 'lobby') lobby.render();
  }

  /** @param {any} msg */
  function welcomed(msg) {
    intent = null;
    intentRef = null;
    attempts = 0;
    hideBanner();
    const you = msg.you;
    store.save({
      code: msg.room.code,
      token: you.token ?? '',
      playerId: you.id,
      name: you.name,
      spectator: you.role === 'spectator',
    });
    const path = roomPath(msg.room.code, SHARE_PATH_PREFIX);
    if (location.pathname !== path) history.replaceState(null, '', path + location.hash);
    home.setBusy(false);
  }

  /** @param {any} msg */
  function intentFailed(msg) {
    const failed = intent;
    if (msg.code === ERROR.SERVICE_UNAVAILABLE && state.room && attempts < 12) {
      // The server cannot take the seat back this moment (its cluster's Redis is away, or the
      // room is moving to another server): keep trying, as after a drop.
      showBanner('The game is moving to another server. Reconnecting…');
      reconnectTimer = window.setTimeout(
        () => (conn?.open ? sendIntent() : connect()),
        reconnectDelayMs(attempts++),
      );
      return;
    }
    intent = null;
    intentRef = null;
    hideBanner();
    home.setBusy(false);
    const code = failed.code ?? store.load()?.code ?? null;
    switch (msg.code) {
      case ERROR.TOKEN_INVALID:
        store.clear();
        resetRoom();
        home.show({ code, message: 'Your seat in that room has expired. Join it again.' });
        break;
      case ERROR.ROOM_NOT_FOUND:
        if (store.load()?.code === code) store.clear();
        resetRoom();
        history.replaceState(null, '', '/');
        home.show({
          message: `There is no room ${code ?? ''} on this server (rooms end 5 minutes after everyone left).`,
        });
        break;
      case ERROR.ROOM_FULL:
        home.show({ code, message: `Room ${code} is full.` });
        fullRoom = { code, name: failed.name };
        watchButton.hidden = false;
        break;
      case ERROR.RATE_LIMITED: {
        const wait = msg.retryAfterMs
          ? ` Try again in ${Math.ceil(msg.retryAfterMs / 1000)} s.`
          : '';
        home.show({ code, message: `${msg.message}${wait}` });
        break;
      }
      default:
        home.show({ code, message: msg.message });
    }
    route();
  }

  function leave() {
    if (!conn?.open) return finishLeaving();
    leaving = true;
    send({ type: CLIENT.LEAVE });
    // If the answer never comes, leave anyway.
    window.setTimeout(() => leaving && finishLeaving(), 1500);
  }

  function finishLeaving() {
    leaving = false;
    conn?.close();
    conn = null;
    resetRoom();
    history.replaceState(null, '', '/');
    home.show();
    route();
  }

  function resetRoom() {
    store.clear();
    state = createRoomState();
    lobbyAfterFinish = false;
    game.dispose();
  }

  /** @param {string} text */
  function showBanner(text) {
    banner.textContent = text;
    banner.hidden = false;
  }

  function hideBanner() {
    banner.hidden = true;
  }

  /** Shows the screen the room and the address call for. */
  function route() {
    const wantsUpload = location.hash.replace(/^#\/?/, '') === 'upload';
    const room = state.room;
    /** @type {keyof typeof screens} */
    let next = 'home';
    if (wantsUpload) next = 'upload';
    else if (
      room &&
      (room.phase === PHASE.LOBBY || (room.phase === PHASE.FINISHED && lobbyAfterFinish))
    ) {
      next = 'lobby';
    } else if (room) next = 'game';
    if (next === current) return;
    const previous = current;
    current = next;
    for (const [name, el] of Object.entries(screens)) el.hidden = name !== next;
    document.body.dataset.screen = next;
    if (previous === 'lobby') lobby.hide();
    if (previous === 'game') game.hide();
    byId('upload-back').setAttribute('href', '#/');
    byId('upload-back').textContent = room ? '← Back to the room' : '← Back';
    byId('upload-to-lobby').textContent = room ? 'Back to the lobby' : 'Back to the start';
    switch (next) {
      case 'home':
        document.title = 'Flagstick';
        break;
      case 'lobby':
        document.title = `Flagstick · Room ${room.code}`;
        lobby.show();
        break;
      case 'upload':
        document.title = 'Flagstick · Upload a hole';
        if (previous !== 'upload') upload.reset();
        upload.show();
        break;
      case 'game':
        document.title = `Flagstick · Room ${room.code}`;
        game.show();
        break;
    }
  }

  // Start: back into a seat this tab holds, or into the room a share link names.
  const place = parseLocation(location);
  const session = store.load();
  if (session && (!place.code || place.code === session.code)) {
    if (!place.code)
      history.replaceState(null, '', roomPath(session.code, SHARE_PATH_PREFIX) + location.hash);
    showBanner(`Rejoining room ${session.code}…`);
    begin(resumeIntent(session));
    route();
  } else {
    if (session) store.clear();
    route();
    home.show({ code: place.code });
    const name = store.loadName();
    if (place.code && name) {
      begin({ type: CLIENT.JOIN, code: place.code, name, identity: store.identity() });
    }
  }
  return {
    get state() {
      return state;
    },
  };
}

/** @param {'sessionStorage' | 'localStorage'} which */
function safeStorage(which) {
  try {
    return window[which];
  } catch {
    return null; // Storage disabled: play on without remembering.
  }
}
