/**
 * An event's effects wait for its log (server/game/logged-effects.js): with a log that
 * answers later, as Redis does, nobody hears of an event before it is logged, effects keep
 * the order of their events, and a failed append ends the room without a word of that event.
 */
import { LoggedEffects } from '../../../server/game/logged-effects.js';
import { makeRoom, fakeConnection } from './fake-room-deps.js';

/** A log whose appends are answered by the test, in any order. */
function deferredLog() {
  /** @type {Array<{ event: any, resolve: () => void, reject: (e: Error) => void }>} */
  const pending = [];
  return {
    pending,
    append(/** @type {any} */ event) {
      return new Promise((resolve, reject) => pending.push({ event, resolve, reject }));
    },
    /** Answers every append so far, in order. */
    ackAll() {
      for (const p of pending.splice(0)) p.resolve();
    },
  };
}
const settle = () => new Promise((resolve) => setImmediate(resolve));

describe('LoggedEffects', () => {
  test('runs at once after a synchronous append, and in order behind one still waiting', async () => {
    const ran = [];
    const effects = new LoggedEffects(() => ran.push('lost'));
    effects.after(undefined, () => ran.push(1));
    expect(ran).toEqual([1]);
    let ack;
    effects.after(new Promise((r) => (ack = r)), () => ran.push(2));
    effects.after(undefined, () => ran.push(3)); // synchronous, but behind 2
    effects.after(Promise.resolve(), () => ran.push(4)); // answered first, still after 3
    await settle();
    expect(ran).toEqual([1]);
    ack();
    await effects.idle();
    expect(ran).toEqual([1, 2, 3, 4]);
    effects.after(undefined, () => ran.push(5));
    expect(ran).toEqual([1, 2, 3, 4, 5]);
  });

  test('a failed append is lost once: nothing of it or after it runs', async () => {
    const lost = [];
    const ran = [];
    const effects = new LoggedEffects((err) => lost.push(err.message));
    effects.after(Promise.resolve(), () => ran.push(1));
    effects.after(Promise.reject(new Error('redis went away')), () => ran.push(2));
    effects.after(Promise.resolve(), () => ran.push(3));
    await effects.idle();
    effects.after(undefined, () => ran.push(4));
    expect([ran, lost]).toEqual([[1], ['redis went away']]);
  });

  test('an append that fails while an earlier one still waits, or after the loss, is no unhandled rejection', async () => {
    const unhandled = [];
    const onUnhandled = (/** @type {unknown} */ reason) => unhandled.push(reason);
    process.on('unhandledRejection', onUnhandled);
    try {
      const lost = [];
      const ran = [];
      const effects = new LoggedEffects((err) => lost.push(err.message));
      let ackFirst = () => {};
      effects.after(new Promise((resolve) => (ackFirst = resolve)), () => ran.push(1));
      // Refused at once (Redis: NOTOWNER), while the first append still waits.
      effects.after(Promise.reject(new Error('NOTOWNER')), () => ran.push(2));
      await settle();
      await settle();
      ackFirst();
      await effects.idle();
      // One made once the room is lost: nobody waits for it, its refusal is dropped.
      effects.after(Promise.reject(new Error('NOTOWNER again')), () => ran.push(3));
      await settle();
      await settle();
      expect([ran, lost, unhandled]).toEqual([[1], ['NOTOWNER'], []]);
    } finally {
      process.off('unhandledRejection', onUnhandled);
    }
  });

  test('an effect that throws while queued ends the room too, with no unhandled rejection', async () => {
    const lost = [];
    const effects = new LoggedEffects((err) => lost.push(err.message));
    effects.after(Promise.resolve(), () => {
      throw new Error('broken effect');
    });
    await effects.idle();
    expect(lost).toEqual(['broken effect']);
  });
});

describe('a Room on a log that answers later', () => {
  test('a welcome waits for its join to be logged', async () => {
    const log = deferredLog();
    const { room } = makeRoom({ eventLog: log });
    const a = fakeConnection('a');
    const { id } = room.join(a, { name: 'Ada' });
    expect(id).toBeDefined(); // the state has the seat at once
    expect(a.messages).toEqual([]);
    log.ackAll();
    await room.effects.idle();
    expect(a.messages.map((m) => m.type)).toEqual(['welcome']);
  });

  test('a player who joins while a shot waits hears nothing before the welcome, which holds the shot', async () => {
    const log = deferredLog();
    const { room } = makeRoom({ eventLog: log });
    const a = fakeConnection('a');
    room.join(a, { name: 'Ada' });
    room.handle(a, { type: 'start' });
    room.handle(a, { type: 'shot', vx: 1, vy: 0 });
    const b = fakeConnection('b');
    room.join(b, { name: 'Bob' });
    expect([a.messages, b.messages]).toEqual([[], []]);
    log.ackAll();
    await room.effects.idle();
    expect(b.messages[0].type).toBe('welcome');
    expect(b.of('shot')).toEqual([]);
    expect(a.of('shot')).toHaveLength(1);
    expect(a.messages.map((m) => m.type).indexOf('shot')).toBeLessThan(
      a.messages.map((m) => m.type).indexOf('playerJoined'),
    );
  });

  test('a connection that drops before its join is logged is a disconnect like any other', async () => {
    const log = deferredLog();
    const { room } = makeRoom({ eventLog: log });
    const a = fakeConnection('a');
    const { id } = room.join(a, { name: 'Ada' });
    room.disconnect(a);
    expect(room.state.players.find((p) => p.id === id)?.connected).toBe(false);
    log.ackAll();
    await room.effects.idle();
    expect(a.messages).toEqual([]);
    expect(log.pending).toEqual([]);
  });

  test('a failed append closes the room; nobody hears of that event', async () => {
    const log = deferredLog();
    const errors = [];
    const { room, disposed } = makeRoom({ eventLog: log });
    room.log = { info() {}, warn() {}, debug() {}, error: (o) => errors.push(o) };
    const a = fakeConnection('a');
    room.join(a, { name: 'Ada' });
    log.ackAll();
    await room.effects.idle();
    room.handle(a, { type: 'start' });
    log.pending[0].reject(new Error('connection lost'));
    await room.effects.idle();
    expect(a.of('holeStart')).toEqual([]);
    expect(a.closed?.code).toBe(4011);
    expect(disposed).toEqual([room]);
    expect(errors.map((e) => [e.event, e.room])).toEqual([['room_log_failed', 'ABC234']]);
  });
});
