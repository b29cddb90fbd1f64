import WebSocket from 'ws';
import { Connection } from '../../../server/net/connection.js';

/** A stand-in for a ws socket: records what is sent and how it is closed. */
function fakeSocket() {
  return {
    readyState: WebSocket.OPEN,
    bufferedAmount: 0,
    /** @type {Array<{ text: string, binary: boolean }>} */
    sent: [],
    /** @type {Array<[number, string]>} */
    closed: [],
    send(data, options) {
      this.sent.push({ text: Buffer.from(data).toString('utf8'), binary: options?.binary ?? true });
    },
    close(code, reason) {
      this.closed.push([code, reason]);
      this.readyState = WebSocket.CLOSING;
    },
    terminate() {},
    once() {},
  };
}

/** @param {ReturnType<typeof fakeSocket>} ws */
function connection(ws, limits = [], now = () => 0) {
  return new Connection(/** @type {any} */ (ws), {
    ip: '127.0.0.1',
    origin: null,
    maxMessagesPerS: 20,
    slowReaderBytes: 1024,
    syncBurst: 3,
    syncIntervalMs: 5000,
    now,
    onLimit: (_conn, reason) => limits.push(reason),
  });
}

describe('Connection.send', () => {
  test('sends each text as a text frame, byte for byte, however texts alternate between sockets', () => {
    const [a, b] = [fakeSocket(), fakeSocket()];
    const [ca, cb] = [connection(a), connection(b)];
    const broadcast = JSON.stringify({ type: 'shot', name: 'Zoë ⛳' });
    ca.send(broadcast);
    cb.send(broadcast);
    ca.send('{"type":"pong"}');
    cb.send(broadcast);
    ca.send(broadcast);
    expect(a.sent).toEqual([
      { text: broadcast, binary: false },
      { text: '{"type":"pong"}', binary: false },
      { text: broadcast, binary: false },
    ]);
    expect(b.sent).toEqual([
      { text: broadcast, binary: false },
      { text: broadcast, binary: false },
    ]);
  });

  test('closes a slow reader with 4009 instead of queueing more', () => {
    const ws = fakeSocket();
    const limits = [];
    const conn = connection(ws, limits);
    ws.bufferedAmount = 2048;
    conn.send('{"type":"shot"}');
    expect(ws.sent).toEqual([]);
    expect(ws.closed).toEqual([[4009, 'slow reader: resume to resync']]);
    expect(limits).toEqual(['slow_reader']);
  });
});

describe('Connection.admit', () => {
  test('closes with 4008 at the 21st message within one second, even split over two bursts', () => {
    const ws = fakeSocket();
    const limits = [];
    let t = 0;
    const conn = connection(ws, limits, () => t);
    for (let i = 0; i < 20; i++) expect(conn.admit()).toBe(true);
    t = 900;
    expect(conn.admit()).toBe(false);
    expect(ws.closed).toEqual([[4008, 'flooding']]);
    expect(limits).toEqual(['flooding']);
  });

  test('keeps a client that sends its 20 per second, second after second', () => {
    const ws = fakeSocket();
    let t = 0;
    const conn = connection(ws, [], () => t);
    for (let second = 0; second < 5; second++) {
      for (let i = 0; i < 20; i++) {
        t = second * 1000 + i * 50;
        expect(conn.admit()).toBe(true);
      }
    }
    expect(ws.closed).toEqual([]);
  });

  test('counts a message from when the socket was last read, so a stall is not a flood', () => {
    const ws = fakeSocket();
    let t = 0;
    const conn = connection(ws, [], () => t);
    /** One chunk read at `at` holding `count` messages, handled `handleMs` later. */
    const chunk = (at, count, handleMs = 0) => {
      t = at;
      conn.chunkRead();
      t = at + handleMs;
      for (let i = 0; i < count; i++) expect([at, conn.admit()]).toEqual([at, true]);
      conn.chunkHandled();
    };
    for (let i = 0; i < 15; i++) chunk(i * 66, 1);
    // The server stalls for 1.5 s: the client's next 22 messages are read at once.
    chunk(924 + 1500, 22);
    // It stalls again while it handles a chunk: the 22 messages that came meanwhile were read
    // after it, and arrived after it was read, not after it was handled.
    chunk(2500, 1, 1500);
    chunk(4000, 22);
    expect(ws.closed).toEqual([]);
  });
});
