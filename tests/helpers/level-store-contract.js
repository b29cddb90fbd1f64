/**
 * The level-store contract (server/store/level-store.js), one suite for every store: the
 * memory and file stores run it as unit tests (tests/unit/server/level-stores.test.js), the
 * Redis store against a real redis-server (tests/integration/level-stores.integration.js).
 *
 * A kind of store is given as:
 *   setup(): a fresh, empty backing (a directory, a Redis database) for one test
 *   open(backing, log): a store on it (called again for a reopen: the same backing)
 *   damage(backing, id): makes the stored metadata of id unreadable, as a bad write would
 *   teardown(backing)
 */

/**
 * @typedef {object} StoreKind
 * @property {() => Promise<any>} setup
 * @property {(backing: any, log: { warn: Function, info: Function }) => Promise<import('../../server/store/level-store.js').LevelStore>} open
 * @property {((backing: any, id: string) => Promise<void>) | null} damage  null: nothing persists
 * @property {(backing: any) => Promise<void>} teardown
 */

/**
 * @param {string} id
 * @param {string} [createdAt]
 */
export const meta = (id, createdAt = '2026-01-01T00:00:00.000Z') => ({
  id,
  sha256: 'ab'.repeat(32),
  name: `Level ${id}`,
  par: 3,
  bytes: 6,
  createdAt,
});

/**
 * @param {string} name
 * @param {StoreKind} kind
 */
export function levelStoreContract(name, kind) {
  describe(`the level-store contract: ${name}`, () => {
    /** @type {any} */
    let backing;
    /** @type {object[]} */
    let warnings;
    const log = { warn: (/** @type {object} */ o) => warnings.push(o), info: () => {} };
    beforeEach(async () => {
      warnings = [];
      backing = await kind.setup();
    });
    afterEach(async () => {
      await kind.teardown(backing);
    });

    test('puts, gets and lists levels, oldest first and ties by id', async () => {
      const store = await kind.open(backing, log);
      expect(await store.size()).toBe(0);
      expect(await store.list()).toEqual([]);
      await store.put(meta('u-c', '2026-01-02T00:00:00.000Z'), Buffer.from('<svg c/>'));
      await store.put(meta('u-b', '2026-01-01T00:00:00.000Z'), Buffer.from('<svg b/>'));
      await store.put(meta('u-a', '2026-01-02T00:00:00.000Z'), Buffer.from('<svg a/>'));
      expect((await store.list()).map((m) => m.id)).toEqual(['u-b', 'u-a', 'u-c']);
      expect(await store.size()).toBe(3);
      expect([await store.has('u-a'), await store.has('u-zz')]).toEqual([true, false]);
      const got = await store.get('u-c');
      expect(Buffer.from(/** @type {any} */ (got).svg).toString()).toBe('<svg c/>');
      expect(got?.meta).toEqual(meta('u-c', '2026-01-02T00:00:00.000Z'));
      expect(await store.get('u-zz')).toBeNull();
    });

    test('a second put of an id is a no-op that keeps the first bytes', async () => {
      const store = await kind.open(backing, log);
      expect(await store.put(meta('u-a'), Buffer.from('first'))).toEqual({ created: true });
      expect(await store.put({ ...meta('u-a'), name: 'Other' }, Buffer.from('second'))).toEqual({
        created: false,
      });
      const got = await store.get('u-a');
      expect([Buffer.from(/** @type {any} */ (got).svg).toString(), got?.meta.name]).toEqual([
        'first',
        'Level u-a',
      ]);
      expect(await store.size()).toBe(1);
    });

    test('of two puts of one id at once, exactly one creates it', async () => {
      const store = await kind.open(backing, log);
      const answers = await Promise.all([
        store.put(meta('u-a'), Buffer.from('one')),
        store.put(meta('u-a'), Buffer.from('two')),
      ]);
      expect(answers.map((a) => a.created).sort()).toEqual([false, true]);
      expect(await store.size()).toBe(1);
    });

    test('keeps every byte: binary, not text', async () => {
      const store = await kind.open(backing, log);
      const bytes = Uint8Array.from({ length: 256 }, (_, k) => k);
      await store.put(meta('u-bin'), bytes);
      expect(Array.from(/** @type {any} */ (await store.get('u-bin')).svg)).toEqual(
        Array.from(bytes),
      );
    });

    test('what it returns is a copy: changing it changes nothing stored', async () => {
      const store = await kind.open(backing, log);
      await store.put(meta('u-a'), Buffer.from('<svg/>'));
      (await store.list())[0].name = 'changed';
      const got = /** @type {any} */ (await store.get('u-a'));
      got.meta.name = 'changed';
      expect((await store.get('u-a'))?.meta.name).toBe('Level u-a');
    });

    test('refuses an id that is not a level id (LEVEL_ID_PATTERN)', async () => {
      const store = await kind.open(backing, log);
      for (const id of ['../evil', 'U-A', '', 'a b']) {
        await expect(store.put(meta(id), Buffer.from('x'))).rejects.toThrow(/bad level id/);
      }
      expect(await store.size()).toBe(0);
    });

    if (kind.damage) {
      const damage = kind.damage;
      test('survives a reopen', async () => {
        const store = await kind.open(backing, log);
        await store.put(meta('u-a'), Buffer.from('<svg/>'));
        const again = await kind.open(backing, log);
        expect(await again.list()).toEqual([meta('u-a')]);
        expect(Buffer.from(/** @type {any} */ (await again.get('u-a')).svg).toString()).toBe(
          '<svg/>',
        );
      });

      test('a damaged entry is skipped and logged; the others are served', async () => {
        const store = await kind.open(backing, log);
        await store.put(meta('u-a'), Buffer.from('<svg a/>'));
        await store.put(meta('u-b'), Buffer.from('<svg b/>'));
        await damage(backing, 'u-a');
        const again = await kind.open(backing, log);
        expect((await again.list()).map((m) => m.id)).toEqual(['u-b']);
        expect(await again.get('u-a')).toBeNull();
        expect(await again.has('u-a')).toBe(false);
        expect(Buffer.from(/** @type {any} */ (await again.get('u-b')).svg).toString()).toBe(
          '<svg b/>',
        );
        expect(warnings.length).toBeGreaterThan(0);
        expect(JSON.stringify(warnings)).toContain('u-a');
      });
    }
  });
}
