/**
 * The edit tokens of the holes this browser uploaded, kept in localStorage, one key per level
 * (`flagstick.edit.<level id>`), so that two tabs uploading at once never overwrite each
 * other's. A token is what lets this browser replace or delete its hole (docs/hosting.md,
 * "The edit token"); without it the upload screen offers no edit controls. Storage is
 * injected, so the rules are testable; a browser that refuses storage uploads still, but
 * cannot edit later.
 */
import { EDIT_TOKEN_PATTERN, LEVEL_ID_PATTERN } from '@shared/protocol.js';

const PREFIX = 'flagstick.edit.';

/**
 * @param {Pick<Storage, 'getItem' | 'setItem' | 'removeItem' | 'key' | 'length'> | null} storage
 */
export function createEditTokens(storage) {
  return {
    /**
     * The token kept for a level, or null.
     * @param {string} levelId
     * @returns {string | null}
     */
    get(levelId) {
      try {
        const token = storage?.getItem(PREFIX + levelId) ?? null;
        return token !== null && EDIT_TOKEN_PATTERN.test(token) ? token : null;
      } catch {
        return null;
      }
    },
    /**
     * @param {string} levelId
     * @param {string} token
     */
    keep(levelId, token) {
      if (!LEVEL_ID_PATTERN.test(levelId) || !EDIT_TOKEN_PATTERN.test(token)) return;
      try {
        storage?.setItem(PREFIX + levelId, token);
      } catch {
        // Storage full or forbidden: the hole is uploaded; this browser cannot edit it later.
      }
    },
    /** @param {string} levelId */
    forget(levelId) {
      try {
        storage?.removeItem(PREFIX + levelId);
      } catch {
        // Nothing kept to forget.
      }
    },
    /**
     * The ids of every level this browser keeps a token for.
     * @returns {string[]}
     */
    levelIds() {
      /** @type {string[]} */
      const ids = [];
      try {
        for (let k = 0; k < (storage?.length ?? 0); k += 1) {
          const key = storage?.key(k);
          if (key?.startsWith(PREFIX)) ids.push(key.slice(PREFIX.length));
        }
      } catch {
        return [];
      }
      return ids.filter((id) => LEVEL_ID_PATTERN.test(id));
    },
  };
}
