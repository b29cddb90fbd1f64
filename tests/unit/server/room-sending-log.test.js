/**
 * A room on a log that sends (event-log.js `appendSending`, a cluster's): an event's sends
 * are handed to its append when nothing waits before it; those that ride on it (here, to
 * connections marked `remote`) go out as the event is stored, the rest once it is; an event
 * behind another, or one with a replay to store first, takes the plain path. Every
 * connection hears what it hears with no log at all, in the same order.
 */
import { makeRoom, fakeConnection } from './fake-room-deps.js';

const FULL = { type: 'shot', vx: 1, vy: 0 };
const TAP = { type: 'shot', vx: 0.2, vy: 0 };

const settle = () => new Promise((resolve) => setImmediate(resolve));

/**
 * A log whose appends are stored when the test says; a ride is sent at that moment (as
 * Redis publishes it), before the append settles.
 */
function sendingLog() {
  /** @type {Array<{ event: any, riders: any[], resolve: Function, reject: Function }>} */
  const pending = [];
  /** @type {Array<[string, string]>} */
  const calls = [];
  const wait = (/** @type {any} */ event, /** @type {any[]} */ riders) =>
    new Promise((resolve, reject) => pending.push({ event, riders, resolve, reject }));
  return {
    rebuildable: true,
    calls,
    pending,
    append(/** @type {any} */ event) {
      calls.push(['append', event.type]);
      return wait(event, []);
    },
    appendSending(/** @type {any} */ event, /** @type {Array<[any, string]>} */ sends) {
      calls.push(['appendSending', event.type]);
      const riders = sends.filter(([conn]) => conn.remote);
      return { logged: wait(event, riders), later: sends.filter(([conn]) => !conn.remote) };
    },
    /** Stores every append waiting, in order. */
    async store() {
      while (pending.length > 0) {
        const { riders, resolve } = /** @type {any} */ (pending.shift());
        for (const [conn, text] of riders) conn.send(text);
        resolve('1-0');
        await settle();
      }
    },
    async fail() {
      /** @type {any} */ (pending.shift()).reject(new Error('Redis went away'));
      await settle();
    },
  };
}

/**
 * A connection that also notes, in `heard`, each message as it arrives.
 * @param {string} label
 * @param {string[]} heard
 * @param {boolean} [remote]
 */
function listening(label, heard, remote = false) {
  const conn = /** @type {any} */ (fakeConnection(label));
  const send = conn.send;
  conn.send = (/** @type {string} */ text) => {
    send(text);
    heard.push(`${label}:${JSON.parse(text).type}`);
  };
  if (remote) conn.remote = true;
  return conn;
}

/** Three players: Ada and Cy here, Bob on another process. */
async function seated() {
  /** @type {string[]} */
  const heard = [];
  const log = sendingLog();
  const made = makeRoom({ eventLog: log });
  const [a, b, c] = [listening('a', heard), listening('b', heard, true), listening('c', heard)];
  await log.store(); // the create
  for (const [conn, name] of [
    [a, 'Ada'],
    [b, 'Bob'],
    [c, 'Cy'],
  ]) {
    made.room.join(conn, { name });
    await log.store();
  }
  heard.length = 0;
  log.calls.length = 0;
  return { ...made, log, heard, a, b, c };
}

describe('Room on a log that sends', () => {
  test("an event's sends wait for its append: the ride first, as it is stored, then the rest", async () => {
    const { room, log, heard, a } = await seated();
    room.handle(a, { type: 'start' });
    expect(log.calls).toEqual([['appendSending', 'start']]);
    expect(heard).toEqual([]); // nothing before the event is stored
    await log.store();
    expect(heard).toEqual(['b:holeStart', 'a:holeStart', 'c:holeStart']);
  });

  test('an event behind one still waiting takes the plain path; all arrive in event order', async () => {
    const { room, log, heard, a, c, clock } = await seated();
    room.handle(a, { type: 'start' });
    await log.store();
    heard.length = 0;
    log.calls.length = 0;
    room.handle(a, TAP);
    room.handle(c, FULL);
    expect(log.calls).toEqual([
      ['appendSending', 'shot'],
      ['append', 'shot'],
    ]);
    await log.store();
    expect(heard).toEqual(['b:shot', 'a:shot', 'c:shot', 'a:shot', 'b:shot', 'c:shot']);
    const shooters = (/** @type {any} */ conn) => conn.of('shot').map((m) => m.shot.playerId);
    expect(shooters(a)).toEqual(shooters(c));
    // The shots' ends were set as timers at once: each fires when due, and is logged.
    heard.length = 0;
    clock.advance(1000);
    expect(log.calls.slice(2).map(([, type]) => type)).toEqual(['shotEnd']);
    await log.store();
    expect(heard.filter((h) => h.endsWith('shotResult'))).toHaveLength(3);
  });

  test('an event whose hole ends (a replay to store first) takes the plain path', async () => {
    /** @type {string[]} */
    const heard = [];
    const log = sendingLog();
    const kept = [];
    const { room, clock } = makeRoom({
      eventLog: log,
      onReplay: (/** @type {any} */ replay) => {
        kept.push(replay);
        return { replayId: 'r1', records: [] };
      },
    });
    const a = listening('a', heard, true);
    await log.store();
    room.join(a, { name: 'Ada' });
    await log.store();
    room.handle(a, { type: 'start' });
    await log.store();
    room.handle(a, FULL);
    await log.store();
    log.calls.length = 0;
    clock.advance(2000); // the ball drops: the hole ends
    expect(log.calls[0]).toEqual(['append', 'shotEnd']);
    await log.store();
    expect(kept).toHaveLength(1);
    expect(a.last('holeEnd').replayId).toBe('r1');
  });

  test('an append that fails sends nothing of its event, and the room is handed over', async () => {
    const { room, log, heard, a, disposed } = await seated();
    room.handle(a, { type: 'start' });
    await log.fail();
    await settle();
    expect(heard).toEqual([]);
    expect(disposed).toHaveLength(1);
    expect(room.disposed).toBe(true);
  });

  test('every connection hears what it hears with no log, in the same order', async () => {
    /** @param {boolean} withLog */
    async function play(withLog) {
      /** @type {string[]} */
      const heard = [];
      const log = sendingLog();
      const { room, clock } = makeRoom({ eventLog: withLog ? log : null });
      const conns = [listening('a', heard), listening('b', heard, true), listening('c', heard)];
      const step = async (/** @type {() => void} */ act) => {
        act();
        await log.store();
      };
      await log.store();
      for (const [k, conn] of conns.entries()) await step(() => room.join(conn, { name: `P${k}` }));
      await step(() => room.handle(conns[0], { type: 'start' }));
      await step(() => {
        room.handle(conns[0], TAP);
        room.handle(conns[1], TAP);
      });
      await step(() => room.handle(conns[2], FULL));
      for (let t = 0; t < 12; t += 1) await step(() => clock.advance(500));
      await step(() => room.handle(conns[0], FULL));
      await step(() => room.handle(conns[1], FULL));
      for (let t = 0; t < 20; t += 1) await step(() => clock.advance(500));
      return conns.map((conn) => conn.messages);
    }
    const [plain, logged] = [await play(false), await play(true)];
    expect(plain[0].some((/** @type {any} */ m) => m.type === 'holeEnd')).toBe(true);
    expect(logged).toEqual(plain);
  });
});
