import { mapShared } from './import-map.js';
import { reconnectDelayMs, shouldReconnect } from '../../../client/net/reconnect.js';
import { clockOffsetMs, secondsLeft, formatCountdown } from '../../../client/net/clock.js';
import { SHARE_PATH_PREFIX, IDENTITY_PATTERN } from '../../../shared/protocol.js';

mapShared('protocol.js');
const { parseLocation, roomPath } = await import('../../../client/net/links.js');
const { createSessionStore, newIdentity } = await import('../../../client/net/session.js');
const at = (pathname, search = '', hash = '') => parseLocation({ pathname, search, hash });

describe('links', () => {
  test('a share link names its room, in any case, with or without a trailing slash', () => {
    expect(at('/join/K7M2QX')).toEqual({ code: 'K7M2QX', screen: null });
    expect(at('/join/k7m2qx/')).toEqual({ code: 'K7M2QX', screen: null });
    expect(at('/', '?room=k7m2qx')).toEqual({ code: 'K7M2QX', screen: null });
    expect(at('/', '', '#/join/K7M2QX')).toEqual({ code: 'K7M2QX', screen: null });
  });

  test('a link written with grouping dashes or spaces names the room, as the code field does', () => {
    expect(at('/join/K7M-2QX')).toEqual({ code: 'K7M2QX', screen: null });
    expect(at('/join/K7M%202QX')).toEqual({ code: 'K7M2QX', screen: null });
    expect(at('/', '?room=k7m-2qx')).toEqual({ code: 'K7M2QX', screen: null });
  });

  test('codes outside the alphabet or of the wrong length name no room', () => {
    expect(at('/join/K7M2Q0').code).toBeNull();
    expect(at('/join/K7M2QXX').code).toBeNull();
    expect(at('/join/%E0%A4%A').code).toBeNull();
    expect(at('/').code).toBeNull();
  });

  test('#/upload opens the upload screen, also inside a room', () => {
    expect(at('/', '', '#/upload')).toEqual({ code: null, screen: 'upload' });
    expect(at('/join/K7M2QX', '', '#/upload')).toEqual({ code: 'K7M2QX', screen: 'upload' });
  });

  test('the room path is the share path', () => {
    expect(roomPath('K7M2QX', SHARE_PATH_PREFIX)).toBe('/join/K7M2QX');
  });
});

function memoryStorage() {
  const map = new Map();
  return {
    getItem: (k) => (map.has(k) ? map.get(k) : null),
    setItem: (k, v) => map.set(k, String(v)),
    removeItem: (k) => map.delete(k),
  };
}

describe('the seat kept for reconnects', () => {
  test('saves, loads and clears the session, and remembers the name apart', () => {
    const store = createSessionStore(memoryStorage(), memoryStorage());
    expect(store.load()).toBeNull();
    const session = {
      code: 'K7M2QX',
      token: 'secret',
      playerId: 'p2',
      name: 'Grace',
      spectator: false,
    };
    store.save(session);
    expect(store.load()).toEqual(session);
    store.saveName('Grace');
    store.clear();
    expect(store.load()).toBeNull();
    expect(store.loadName()).toBe('Grace');
  });

  test('a spectator session has no token; a player session without one is discarded', () => {
    const sessions = memoryStorage();
    const store = createSessionStore(sessions, null);
    store.save({ code: 'K7M2QX', token: '', playerId: 's1', name: 'Eve', spectator: true });
    expect(store.load()).toMatchObject({ spectator: true, token: '' });
    store.save({ code: 'K7M2QX', token: '', playerId: 'p1', name: 'Eve', spectator: false });
    expect(store.load()).toBeNull();
    sessions.setItem('flagstick.session', '{not json');
    expect(store.load()).toBeNull();
    expect(store.loadName()).toBe('');
  });

  test('the identity token is made once, kept in localStorage, and remade if damaged', () => {
    const names = memoryStorage();
    const store = createSessionStore(memoryStorage(), names);
    const identity = store.identity();
    expect(identity).toMatch(IDENTITY_PATTERN);
    expect(names.getItem('flagstick.identity')).toBe(identity);
    expect(createSessionStore(memoryStorage(), names).identity()).toBe(identity); // another tab
    names.setItem('flagstick.identity', 'bad token!');
    const fresh = createSessionStore(memoryStorage(), names).identity();
    expect(fresh).toMatch(IDENTITY_PATTERN);
    expect(fresh).not.toBe(identity);
    // 16 random bytes, base64url: 22 characters, never + / or =.
    expect(newIdentity((b) => b.fill(0xfb))).toBe('-_v7-_v7-_v7-_v7-_v7-w');
    // A browser that keeps nothing has one identity for the page.
    const forgetful = createSessionStore(null, null);
    expect(forgetful.identity()).toBe(forgetful.identity());
  });

  test('storage that throws (private mode, quota) never breaks the game', () => {
    const broken = {
      getItem: () => {
        throw new Error('denied');
      },
      setItem: () => {
        throw new Error('quota');
      },
      removeItem: () => {
        throw new Error('denied');
      },
    };
    const store = createSessionStore(broken, broken);
    expect(() =>
      store.save({ code: 'K7M2QX', token: 't', playerId: 'p1', name: 'A', spectator: false }),
    ).not.toThrow();
    expect(store.load()).toBeNull();
    expect(() => store.clear()).not.toThrow();
  });
});

describe('reconnecting', () => {
  test('backs off exponentially from 250 ms to at most 4 s, with bounded jitter', () => {
    expect(reconnectDelayMs(0, 0)).toBe(250);
    expect(reconnectDelayMs(1, 0)).toBe(500);
    expect(reconnectDelayMs(3, 0)).toBe(2000);
    expect(reconnectDelayMs(50, 0)).toBe(4000);
    expect(reconnectDelayMs(50, 0.999)).toBeLessThanOrEqual(4800);
  });

  test('does not reconnect after leaving, a refusal, a replaced seat or a closed room', () => {
    for (const code of [1000, 4003, 4010, 4011]) expect(shouldReconnect(code)).toBe(false);
    for (const code of [1001, 1006, 1009, 4008, 4009]) expect(shouldReconnect(code)).toBe(true);
  });
});

describe('the server clock', () => {
  test('the offset assumes the answer took half the round trip', () => {
    expect(clockOffsetMs(1000, 1100, 5050)).toBe(4000);
    expect(clockOffsetMs(1000, 900, 5000)).toBe(4100); // a clock step backwards counts as rtt 0
  });

  test('countdowns round up and never go negative', () => {
    expect(secondsLeft(10_500, 10_000)).toBe(1);
    expect(secondsLeft(9_000, 10_000)).toBe(0);
    expect(formatCountdown(65)).toBe('1:05');
    expect(formatCountdown(-3)).toBe('0:00');
  });
});
