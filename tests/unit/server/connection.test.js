import WebSocket from 'ws';
import { Connection, READ_BYTES } from '../../../server/net/connection.js';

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

  /**
   * A socket as the kernel and the event loop see it: the client's messages (`bytes` each)
   * queue in the kernel as they are sent; each read takes up to READ_BYTES of the queue,
   * and the process may stop before the read's chunk reaches JavaScript, or while it is
   * handled. Returns the admitted count.
   */
  function socketModel(conn, setTime, sent, reads, bytes = 40) {
    let next = 0;
    let carried = 0; // bytes of the queue a full read left behind
    let read = 0; // bytes read so far: a message is whole once its last byte is read
    let admitted = 0;
    for (const { at, arriveMs = 0, handleMs = 0 } of reads) {
      // The kernel read at `at`: everything sent by then, up to READ_BYTES.
      let queued = carried;
      while (next < sent.length && sent[next] <= at) {
        queued += bytes;
        next += 1;
      }
      const chunk = Math.min(queued, READ_BYTES);
      carried = queued - chunk;
      setTime(at + arriveMs);
      conn.chunkRead(chunk);
      setTime(at + arriveMs + handleMs);
      const whole = Math.floor((read + chunk) / bytes) - Math.floor(read / bytes);
      read += chunk;
      for (let i = 0; i < whole; i++) if (conn.admit()) admitted += 1;
      conn.chunkHandled();
    }
    return admitted;
  }

  test('a stall of the server, anywhere in a read, never makes a steady client a flood', () => {
    // 15 a second for 8 s; the server reads every 10 ms, except when it is stopped.
    const sent = Array.from({ length: 120 }, (_, i) => Math.round(i * (1000 / 15)));
    const stalls = [
      // stopped between reads
      { at: 1000, arriveMs: 1500 },
      // stopped between the kernel's read and the chunk reaching JavaScript: the messages
      // sent meanwhile are in the next chunk, and arrived before this one was seen
      { at: 3000, arriveMs: 1500 },
      // stopped while a chunk is handled
      { at: 5500, handleMs: 1500 },
    ];
    for (const stall of stalls) {
      const ws = fakeSocket();
      let t = 0;
      const conn = connection(ws, [], () => t);
      /** @type {Array<{ at: number, arriveMs?: number, handleMs?: number }>} */
      const reads = [];
      for (let at = 10; at <= 8010; at += 10) {
        if (at > stall.at && at < stall.at + 1500) continue; // the process is stopped
        reads.push(at === stall.at ? stall : { at });
      }
      expect([stall, socketModel(conn, (v) => (t = v), sent, reads)]).toEqual([stall, 120]);
      expect(ws.closed).toEqual([]);
    }
  });

  test('a backlog larger than one read is not a flood either; the bound waits for the queue to empty', () => {
    // 15 a second of 15 KB messages (honest, under the frame limit), a 1.5 s stop: the
    // backlog takes several full reads, each still holding messages from the stop.
    const sent = Array.from({ length: 60 }, (_, i) => Math.round(i * (1000 / 15)));
    const ws = fakeSocket();
    let t = 0;
    const conn = connection(ws, [], () => t);
    const reads = [];
    for (let at = 10; at <= 4500; at += 10) if (at <= 1000 || at >= 2500) reads.push({ at });
    expect(socketModel(conn, (v) => (t = v), sent, reads, 15 * 1024)).toBe(60);
    expect(ws.closed).toEqual([]);
  });

  test('a flood is closed whatever the stall before it and however the reads fall', () => {
    for (const stallMs of [0, 400, 1500, 10_000]) {
      // 200 a second from the start; the server stops at 100 ms for stallMs.
      const sent = Array.from({ length: 4000 }, (_, i) => i * 5);
      const ws = fakeSocket();
      let t = 0;
      const conn = connection(ws, [], () => t);
      const reads = [];
      for (let at = 10; at <= 100 + stallMs + 3000; at += 10) {
        if (at <= 100 || at >= 100 + stallMs) reads.push({ at });
      }
      socketModel(conn, (v) => (t = v), sent, reads);
      expect([stallMs, ws.closed]).toEqual([stallMs, [[4008, 'flooding']]]);
    }
  });
});
