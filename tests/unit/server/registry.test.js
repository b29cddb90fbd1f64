import { Registry } from '../../../server/game/registry.js';
import { memoryEventLog } from '../../../server/game/event-log.js';
import { createManualClock } from './manual-clock.js';
import { fakeConnection, limits, twoHoleCourse, scriptedSimulate } from './fake-room-deps.js';

function registry({ codes = [], maxRooms = 10 } = {}) {
  const clock = createManualClock();
  let n = 0;
  const r = new Registry({
    clock,
    limits,
    maxRooms,
    simulate: scriptedSimulate,
    defaultCourse: twoHoleCourse,
    newCode: () => codes[n++] ?? `CODE${String(n).padStart(2, '2')}`,
    newSecret: () => `s${n}`,
  });
  return { r, clock };
}

describe('Registry', () => {
  test('creates rooms with unique codes even when the generator repeats itself', () => {
    const { r } = registry({ codes: ['AAAAAA', 'AAAAAA', 'BBBBBB'] });
    const a = r.create(fakeConnection(), { name: 'A' });
    const b = r.create(fakeConnection(), { name: 'B' });
    expect([a.room.code, b.room.code]).toEqual(['AAAAAA', 'BBBBBB']);
    expect(r.get('BBBBBB')).toBe(b.room);
    expect(a.you.token.startsWith('AAAAAA.')).toBe(true);
    expect(r.roomForToken(a.you.token)).toBe(a.room);
    expect(r.roomForToken('nodot')).toBeUndefined();
  });

  test('gives the creator the host seat and a share link on the given origin', () => {
    const { r } = registry({ codes: ['K7M2QX'] });
    const conn = fakeConnection();
    const { room } = r.create(conn, { name: 'Ada' }, { shareOrigin: 'https://golf.example.org' });
    expect(conn.last('welcome').room).toMatchObject({
      hostId: 'p1',
      shareUrl: 'https://golf.example.org/join/K7M2QX',
      sharePath: '/join/K7M2QX',
    });
    expect(room.stats).toEqual({ players: 1, connected: 1, spectators: 0 });
  });

  test('refuses rooms beyond the maximum with SERVER_FULL', () => {
    const { r } = registry({ maxRooms: 1 });
    r.create(fakeConnection(), { name: 'A' });
    expect(() => r.create(fakeConnection(), { name: 'B' })).toThrow(
      expect.objectContaining({
        code: 'SERVER_FULL',
        message: 'this server holds its maximum of 1 room',
      }),
    );
  });

  test('in a cluster, a code claimed for a room the server no longer has room for is released', async () => {
    const claimed = [];
    const ended = [];
    const r = new Registry({
      clock: createManualClock(),
      limits,
      maxRooms: 1,
      simulate: scriptedSimulate,
      defaultCourse: twoHoleCourse,
      newCode: () => (claimed.length === 0 ? 'AAAAAA' : 'BBBBBB'),
      cluster: {
        claim: async (code) => {
          claimed.push(code);
          await Promise.resolve();
          return true;
        },
        openLog: () => memoryEventLog(),
        ended: (code) => ended.push(code),
      },
    });
    // Both pass the check before their claims are answered; the second is one room too many.
    const first = r.create(fakeConnection(), { name: 'A' });
    const second = r.create(fakeConnection(), { name: 'B' });
    expect((await first).room.code).toBe('AAAAAA');
    await expect(second).rejects.toMatchObject({ code: 'SERVER_FULL' });
    expect(claimed).toEqual(['AAAAAA', 'BBBBBB']);
    expect(ended).toEqual(['BBBBBB']);
    expect(r.get('BBBBBB')).toBeUndefined();
  });

  test('forgets a room once it is disposed, and sums stats over rooms', () => {
    const { r, clock } = registry();
    const conn = fakeConnection();
    const { room } = r.create(conn, { name: 'A' });
    r.create(fakeConnection(), { name: 'B' });
    expect(r.stats()).toEqual({ rooms: 2, players: 2, connected: 2, spectators: 0 });
    room.leave(conn);
    clock.advance(limits.emptyTtlMs);
    expect(r.get(room.code)).toBeUndefined();
    expect(r.size).toBe(1);
    r.disposeAll();
    expect(r.size).toBe(0);
  });
});
