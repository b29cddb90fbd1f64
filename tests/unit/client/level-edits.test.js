/**
 * What the browser keeps and shows for the holes it uploaded: the edit tokens, one
 * localStorage key per level, and the "v2 · 22 Dec 2026" label of a listed upload.
 */
import { mapShared } from './import-map.js';
import { versionLabel } from '../../../client/ui/level-label.js';

mapShared('protocol.js');
const { createEditTokens } = await import('../../../client/net/edit-tokens.js');

/** A Storage of plain memory, with the key/length walk localStorage has. */
function memoryStorage() {
  const map = new Map();
  return {
    getItem: (k) => (map.has(k) ? map.get(k) : null),
    setItem: (k, v) => void map.set(k, String(v)),
    removeItem: (k) => void map.delete(k),
    key: (i) => [...map.keys()][i] ?? null,
    get length() {
      return map.size;
    },
    map,
  };
}

const TOKEN = 'A'.repeat(21) + '_-' + 'z'.repeat(20);

describe('edit tokens', () => {
  test('are kept per level, listed, and forgotten', () => {
    const storage = memoryStorage();
    storage.setItem('flagstick.name', 'Ada'); // not a token
    const tokens = createEditTokens(storage);
    tokens.keep('u-0123456789abcdef', TOKEN);
    tokens.keep('u-fedcba9876543210', TOKEN.replace('A', 'B'));
    expect(storage.getItem('flagstick.edit.u-0123456789abcdef')).toBe(TOKEN);
    expect(tokens.get('u-0123456789abcdef')).toBe(TOKEN);
    expect(tokens.levelIds().sort()).toEqual(['u-0123456789abcdef', 'u-fedcba9876543210']);
    tokens.forget('u-0123456789abcdef');
    expect([tokens.get('u-0123456789abcdef'), tokens.levelIds()]).toEqual([
      null,
      ['u-fedcba9876543210'],
    ]);
  });

  test('nothing that is not a token or not a level id is kept or given back', () => {
    const storage = memoryStorage();
    const tokens = createEditTokens(storage);
    tokens.keep('u-a', 'short');
    tokens.keep('../x', TOKEN);
    expect(storage.map.size).toBe(0);
    storage.setItem('flagstick.edit.u-b', 'tampered');
    storage.setItem('flagstick.edit.NOT AN ID', TOKEN);
    expect([tokens.get('u-b'), tokens.levelIds()]).toEqual([null, ['u-b']]);
  });

  test('a browser that refuses storage loses nothing but the tokens', () => {
    const throwing = {
      getItem: () => {
        throw new Error('denied');
      },
      setItem: () => {
        throw new Error('quota');
      },
      removeItem: () => {
        throw new Error('denied');
      },
      key: () => {
        throw new Error('denied');
      },
      length: 1,
    };
    for (const storage of [throwing, null]) {
      const tokens = createEditTokens(storage);
      expect(() => tokens.keep('u-a', TOKEN)).not.toThrow();
      expect([tokens.get('u-a'), tokens.levelIds()]).toEqual([null, []]);
      expect(() => tokens.forget('u-a')).not.toThrow();
    }
  });
});

describe('the version label', () => {
  test('is the version and the day of its upload, in the local time zone', () => {
    const at = new Date(2026, 11, 22, 9, 41).toISOString();
    expect(versionLabel({ version: 2, updatedAt: at })).toBe('v2 · 22 Dec 2026');
    expect(versionLabel({ version: 1, updatedAt: new Date(2027, 0, 3).toISOString() })).toBe(
      'v1 · 3 Jan 2027',
    );
  });

  test('is empty for a built-in hole and the version alone without a readable date', () => {
    expect(versionLabel({})).toBe('');
    expect(versionLabel({ version: 3, updatedAt: 'yesterday' })).toBe('v3');
  });
});
