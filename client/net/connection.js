/**
 * One WebSocket to the server's /ws: JSON frames with the protocol version stamped on,
 * a `ref` on every message so errors can be matched to what caused them, and a ping now
 * and then to measure the round trip and the server's clock. Reconnecting is the caller's
 * decision (it knows whether to resume a seat), so a closed connection stays closed.
 */
import { WS_PATH, encodeMessage, SERVER, CLIENT } from '@shared/protocol.js';
import { clockOffsetMs } from './clock.js';

/** Pings: one soon after opening, then every 20 s (the protocol asks for "every few seconds at most"). */
const PING_INTERVAL_MS = 20_000;

/**
 * @param {object} options
 * @param {(msg: any, receivedAtMs: number) => void} options.onMessage
 * @param {() => void} options.onOpen
 * @param {(event: { code: number, reason: string }) => void} options.onClose
 * @param {(offsetMs: number, rttMs: number) => void} [options.onClock]
 * @param {string} [options.url]  defaults to this page's origin + WS_PATH
 */
export function createConnection({ onMessage, onOpen, onClose, onClock, url }) {
  const wsUrl =
    url ?? `${location.protocol === 'https:' ? 'wss:' : 'ws:'}//${location.host}${WS_PATH}`;
  const socket = new WebSocket(wsUrl);
  let nextRef = 1;
  let pingTimer = 0;
  let closed = false;
  /** Outstanding pings: ref -> local send time (performance.now()). */
  const pings = new Map();

  socket.addEventListener('open', () => {
    ping();
    pingTimer = window.setInterval(ping, PING_INTERVAL_MS);
    onOpen();
  });
  socket.addEventListener('message', (event) => {
    const receivedAtMs = Date.now();
    if (typeof event.data !== 'string') return;
    let msg;
    try {
      msg = JSON.parse(event.data);
    } catch {
      return; // The server only sends JSON; a broken frame is ignored rather than fatal.
    }
    if (!msg || typeof msg !== 'object') return;
    if (msg.type === SERVER.PONG && pings.has(msg.ref)) {
      const sentAt = pings.get(msg.ref);
      pings.delete(msg.ref);
      const rttMs = performance.now() - sentAt;
      onClock?.(clockOffsetMs(receivedAtMs - rttMs, receivedAtMs, msg.serverTime), rttMs);
      return;
    }
    onMessage(msg, receivedAtMs);
  });
  socket.addEventListener('close', (event) => {
    window.clearInterval(pingTimer);
    if (closed) return;
    closed = true;
    onClose({ code: event.code, reason: event.reason });
  });
  // 'error' is always followed by 'close', which reports it.

  function ping() {
    if (socket.readyState !== WebSocket.OPEN) return;
    const ref = nextRef++;
    pings.set(ref, performance.now());
    if (pings.size > 8) pings.delete(pings.keys().next().value);
    socket.send(encodeMessage({ type: CLIENT.PING, t: performance.now(), ref }));
  }

  return {
    /**
     * Sends a message; returns its ref, or null when the socket is not open.
     * @param {{ type: string } & Record<string, unknown>} msg
     */
    send(msg) {
      if (socket.readyState !== WebSocket.OPEN) return null;
      const ref = nextRef++;
      socket.send(encodeMessage({ ...msg, ref }));
      return ref;
    },
    get open() {
      return socket.readyState === WebSocket.OPEN;
    },
    /** Closes without reporting (the caller knows why). */
    close(code = 1000) {
      closed = true;
      window.clearInterval(pingTimer);
      if (socket.readyState === WebSocket.CONNECTING || socket.readyState === WebSocket.OPEN) {
        socket.close(code);
      }
    },
  };
}
