/**
 * The seat this tab holds, kept in sessionStorage so a reload (or a network drop) resumes
 * it with the secret token; and, in localStorage, the player's name, so a share link opened
 * later joins without asking again, and the device's identity token, which the server knows
 * the player's personal bests by (docs/protocol.md, `create`). Storage is injected so the
 * rules are testable; a browser that refuses storage (private mode quotas) still plays,
 * without resume, and with an identity for this page only.
 */
import { IDENTITY_PATTERN } from '@shared/protocol.js';

const SESSION_KEY = 'flagstick.session';
const NAME_KEY = 'flagstick.name';
const IDENTITY_KEY = 'flagstick.identity';

/**
 * A new identity token: 16 random bytes, base64url (22 characters).
 * @param {(bytes: Uint8Array) => Uint8Array} [random]
 */
export function newIdentity(random = (bytes) => crypto.getRandomValues(bytes)) {
  const bytes = random(new Uint8Array(16));
  return btoa(String.fromCharCode(...bytes))
    .replace(/\+/g, '-')
    .replace(/\//g, '_')
    .replace(/=+$/, '');
}

/**
 * @typedef {{ code: string, token: string, playerId: string, name: string, spectator: boolean }} Session
 *   a spectator has no token: coming back, it joins again by code and name
 */

/**
 * @param {Pick<Storage, 'getItem' | 'setItem' | 'removeItem'> | null} sessionStore
 * @param {Pick<Storage, 'getItem' | 'setItem' | 'removeItem'> | null} nameStore
 */
export function createSessionStore(sessionStore, nameStore) {
  const read = (store, key) => {
    try {
      return store ? store.getItem(key) : null;
    } catch {
      return null;
    }
  };
  const write = (store, key, value) => {
    try {
      if (!store) return;
      if (value === null) store.removeItem(key);
      else store.setItem(key, value);
    } catch {
      // Storage full or forbidden: the game goes on, only a reload will not resume.
    }
  };
  /** The identity of a browser that keeps nothing: this page's own. */
  let unkept = '';
  return {
    /**
     * The device's identity token, made on first use.
     * @returns {string}
     */
    identity() {
      const kept = read(nameStore, IDENTITY_KEY);
      if (kept && IDENTITY_PATTERN.test(kept)) return kept;
      unkept ||= newIdentity();
      write(nameStore, IDENTITY_KEY, unkept);
      return unkept;
    },
    /** @returns {Session | null} */
    load() {
      const text = read(sessionStore, SESSION_KEY);
      if (!text) return null;
      try {
        const s = JSON.parse(text);
        if (!s || typeof s.code !== 'string' || !s.code || typeof s.token !== 'string') return null;
        const spectator = s.spectator === true;
        if (!spectator && s.token.length === 0) return null;
        return {
          code: s.code,
          token: s.token,
          playerId: String(s.playerId ?? ''),
          name: String(s.name ?? ''),
          spectator,
        };
      } catch {
        return null;
      }
    },
    /** @param {Session} session */
    save(session) {
      write(sessionStore, SESSION_KEY, JSON.stringify(session));
    },
    clear() {
      write(sessionStore, SESSION_KEY, null);
    },
    /** @returns {string} */
    loadName() {
      return read(nameStore, NAME_KEY) ?? '';
    },
    /** @param {string} name */
    saveName(name) {
      write(nameStore, NAME_KEY, name);
    },
  };
}
