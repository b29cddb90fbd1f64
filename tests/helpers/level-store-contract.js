/**
 * The level-store contract (server/store/level-store.js), one suite for every store: the
 * memory and file stores run it as unit tests (tests/unit/server/level-stores.test.js), the
 * Redis store against a real redis-server (tests/integration/level-stores.integration.js).
 *
 * A kind of store is given as:
 *   setup(): a fresh, empty backing (a directory, a Redis database) for one test
 *   open(backing, log): a store on it (called again for a reopen: the same backing)
 *   damage(backing, id): makes the stored metadata of id unreadable, as a bad write would
 *   writeOldLayout(backing, meta, svg): stores a level as the store wrote it before levels
 *     had versions (one metadata object and one SVG, no edit token)
 *   teardown(backing)
 */

/**
 * @typedef {object} StoreKind
 * @property {() => Promise<any>} setup
 * @property {(backing: any, log: { warn: Function, info: Function }) => Promise<import('../../server/store/level-store.js').LevelStore>} open
 * @property {((backing: any, id: string) => Promise<void>) | null} damage  null: nothing persists
 * @property {((backing: any, meta: object, svg: Buffer) => Promise<void>) | null} writeOldLayout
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
 * What a store answers for a level put as `m` and not changed since: its version 1.
 * @param {ReturnType<typeof meta> & { editTokenHash?: string }} m
 */
export const stored = (m) => ({
  editTokenHash: null,
  analysis: null,
  ...m,
  version: 1,
  updatedAt: m.createdAt,
  deleted: false,
});

/**
 * A version's content, as `replace` takes it.
 * @param {string} name
 * @param {string} [createdAt]
 */
export const content = (name, createdAt = '2026-03-01T00:00:00.000Z') => ({
  sha256: 'cd'.repeat(32),
  name,
  par: 4,
  bytes: 9,
  createdAt,
});

const HASH = 'ef'.repeat(32);
/** @param {any} got */
const text = (got) => Buffer.from(got.svg).toString();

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
      expect(got?.meta).toEqual(stored(meta('u-c', '2026-01-02T00:00:00.000Z')));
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
      // The last reads as version 2 of u-a: no level may hold another's version address.
      for (const id of ['../evil', 'U-A', '', 'a b', 'u-a-v2']) {
        await expect(store.put(meta(id), Buffer.from('x'))).rejects.toThrow(/bad level id/);
      }
      expect(await store.size()).toBe(0);
    });

    test('keeps the edit token hash it is given, and none when given none', async () => {
      const store = await kind.open(backing, log);
      await store.put({ ...meta('u-a'), editTokenHash: HASH }, Buffer.from('<svg/>'));
      await store.put(meta('u-b'), Buffer.from('<svg/>'));
      expect((await store.list()).map((m) => m.editTokenHash)).toEqual([HASH, null]);
    });

    test('a replace adds the next version under the same id; every version stays readable', async () => {
      const store = await kind.open(backing, log);
      await store.put({ ...meta('u-a'), editTokenHash: HASH }, Buffer.from('<svg one/>'));
      expect(await store.replace('u-a', content('Two'), Buffer.from('<svg two/>'))).toEqual({
        version: 2,
      });
      const third = content('Three', '2026-04-01T00:00:00.000Z');
      expect(await store.replace('u-a', third, Buffer.from('<svg three/>'))).toEqual({
        version: 3,
      });
      const latest = /** @type {any} */ (await store.get('u-a'));
      expect(latest.meta).toEqual({
        id: 'u-a',
        version: 3,
        sha256: third.sha256,
        name: 'Three',
        par: 4,
        bytes: 9,
        createdAt: '2026-01-01T00:00:00.000Z',
        updatedAt: '2026-04-01T00:00:00.000Z',
        editTokenHash: HASH,
        deleted: false,
        analysis: null,
      });
      expect(text(latest)).toBe('<svg three/>');
      const first = /** @type {any} */ (await store.get('u-a', 1));
      expect([first.meta.name, first.meta.version, text(first)]).toEqual([
        'Level u-a',
        1,
        '<svg one/>',
      ]);
      expect(text(await store.get('u-a', 2))).toBe('<svg two/>');
      expect(await store.get('u-a', 4)).toBeNull();
      expect(await store.get('u-a', 0)).toBeNull();
      expect(await store.size()).toBe(1);
    });

    test('keeps each version’s hole analysis with it, and none where none was given', async () => {
      const store = await kind.open(backing, log);
      const one = { solvable: 'yes', suggestedPar: 2, difficulty: 1 };
      const three = { solvable: 'unknown', suggestedPar: null, difficulty: null };
      await store.put({ ...meta('u-a'), analysis: one }, Buffer.from('<svg one/>'));
      await store.replace('u-a', content('Two'), Buffer.from('<svg two/>'));
      await store.replace('u-a', { ...content('Three'), analysis: three }, Buffer.from('3'));
      const analyses = [];
      for (const v of [1, 2, 3]) analyses.push((await store.get('u-a', v))?.meta.analysis);
      expect(analyses).toEqual([one, null, three]);
      expect((await store.list())[0].analysis).toEqual(three);
      const reopened = await kind.open(backing, log);
      expect((await reopened.get('u-a', 1))?.meta.analysis).toEqual(one);
    });

    test('list keeps its order: a replaced level stays where its first upload put it', async () => {
      const store = await kind.open(backing, log);
      await store.put(meta('u-b', '2026-01-01T00:00:00.000Z'), Buffer.from('<svg b/>'));
      await store.put(meta('u-a', '2026-01-02T00:00:00.000Z'), Buffer.from('<svg a/>'));
      await store.replace('u-b', content('B two', '2026-05-01T00:00:00.000Z'), Buffer.from('b2'));
      const list = await store.list();
      expect(list.map((m) => [m.id, m.version, m.name])).toEqual([
        ['u-b', 2, 'B two'],
        ['u-a', 1, 'Level u-a'],
      ]);
    });

    test('a replace of a level that is not there is refused, and stores nothing', async () => {
      const store = await kind.open(backing, log);
      expect(await store.replace('u-zz', content('Nope'), Buffer.from('x'))).toBeNull();
      expect([await store.size(), await store.get('u-zz')]).toEqual([0, null]);
    });

    test('a remove takes the level out of list, has and size; its versions stay readable', async () => {
      const store = await kind.open(backing, log);
      await store.put(meta('u-a'), Buffer.from('<svg one/>'));
      await store.replace('u-a', content('Two'), Buffer.from('<svg two/>'));
      await store.put(meta('u-b'), Buffer.from('<svg b/>'));
      expect(await store.remove('u-a', '2026-06-01T00:00:00.000Z')).toBe(true);
      expect((await store.list()).map((m) => m.id)).toEqual(['u-b']);
      expect([await store.has('u-a'), await store.size()]).toEqual([false, 1]);
      // A room playing it, or a replay of it, still reads each version.
      const latest = /** @type {any} */ (await store.get('u-a'));
      expect([latest.meta.version, latest.meta.deleted, text(latest)]).toEqual([
        2,
        true,
        '<svg two/>',
      ]);
      expect(text(await store.get('u-a', 1))).toBe('<svg one/>');
      // Removed once: not again, and not a level that never was.
      expect(await store.remove('u-a')).toBe(false);
      expect(await store.remove('u-zz')).toBe(false);
    });

    test('a deleted level is not replaced, nor put again; a revive takes it back', async () => {
      const store = await kind.open(backing, log);
      await store.put({ ...meta('u-a'), editTokenHash: HASH }, Buffer.from('<svg one/>'));
      await store.remove('u-a');
      expect(await store.replace('u-a', content('Two'), Buffer.from('two'))).toBeNull();
      expect(await store.put(meta('u-a'), Buffer.from('again'))).toEqual({ created: false });
      expect([await store.size(), text(await store.get('u-a'))]).toEqual([0, '<svg one/>']);
      const other = 'ab'.repeat(32);
      expect(
        await store.replace('u-a', content('Back'), Buffer.from('<svg one/>'), {
          editTokenHash: other,
          revive: true,
        }),
      ).toEqual({ version: 2 });
      expect((await store.list()).map((m) => [m.id, m.version, m.editTokenHash])).toEqual([
        ['u-a', 2, other],
      ]);
      expect([await store.has('u-a'), await store.size()]).toEqual([true, 1]);
    });

    test('of two replaces at once, each gets its own version', async () => {
      const store = await kind.open(backing, log);
      await store.put(meta('u-a'), Buffer.from('<svg one/>'));
      const answers = await Promise.all([
        store.replace('u-a', content('X'), Buffer.from('x')),
        store.replace('u-a', content('Y'), Buffer.from('y')),
      ]);
      expect(answers.map((a) => a?.version).sort()).toEqual([2, 3]);
      const byVersion = [
        /** @type {any} */ (await store.get('u-a', 2)),
        /** @type {any} */ (await store.get('u-a', 3)),
      ];
      // Each version's name goes with its own bytes.
      expect(byVersion.map((got) => `${got.meta.name}:${text(got)}`).sort()).toEqual([
        'X:x',
        'Y:y',
      ]);
    });

    test('a replace and a remove at once leave the level deleted, with any version written whole', async () => {
      const store = await kind.open(backing, log);
      await store.put(meta('u-a'), Buffer.from('<svg one/>'));
      const [replaced, removed] = await Promise.all([
        store.replace('u-a', content('Two'), Buffer.from('<svg two/>')),
        store.remove('u-a'),
      ]);
      expect(removed).toBe(true);
      const latest = /** @type {any} */ (await store.get('u-a'));
      expect(latest.meta).toMatchObject({ deleted: true, version: replaced ? 2 : 1 });
      expect(text(latest)).toBe(replaced ? '<svg two/>' : '<svg one/>');
      expect(await store.list()).toEqual([]);
    });

    if (kind.damage) {
      const damage = kind.damage;
      test('survives a reopen', async () => {
        const store = await kind.open(backing, log);
        await store.put(meta('u-a'), Buffer.from('<svg/>'));
        const again = await kind.open(backing, log);
        expect(await again.list()).toEqual([stored(meta('u-a'))]);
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

      test('versions, edit token hashes and deletes survive a reopen', async () => {
        const store = await kind.open(backing, log);
        await store.put({ ...meta('u-a'), editTokenHash: HASH }, Buffer.from('<svg one/>'));
        await store.replace('u-a', content('Two'), Buffer.from('<svg two/>'));
        await store.put(meta('u-b'), Buffer.from('<svg b/>'));
        await store.remove('u-b', '2026-06-01T00:00:00.000Z');
        const again = await kind.open(backing, log);
        expect((await again.list()).map((m) => [m.id, m.version, m.editTokenHash])).toEqual([
          ['u-a', 2, HASH],
        ]);
        expect(text(await again.get('u-a', 1))).toBe('<svg one/>');
        expect(text(await again.get('u-a', 2))).toBe('<svg two/>');
        expect((await again.get('u-b'))?.meta.deleted).toBe(true);
        expect(await again.replace('u-a', content('Three'), Buffer.from('3'))).toEqual({
          version: 3,
        });
        expect(warnings).toEqual([]);
      });
    }
    if (kind.writeOldLayout) {
      const writeOldLayout = kind.writeOldLayout;
      test('a level stored before levels had versions reads as version 1, with no edit token', async () => {
        await writeOldLayout(
          backing,
          meta('u-old', '2025-12-01T00:00:00.000Z'),
          Buffer.from('<svg old/>'),
        );
        const store = await kind.open(backing, log);
        await store.put(meta('u-new'), Buffer.from('<svg new/>'));
        expect(await store.list()).toEqual([
          stored(meta('u-old', '2025-12-01T00:00:00.000Z')),
          stored(meta('u-new')),
        ]);
        const old = /** @type {any} */ (await store.get('u-old', 1));
        expect([old.meta.version, old.meta.editTokenHash, text(old)]).toEqual([
          1,
          null,
          '<svg old/>',
        ]);
        // Its next version is written in the new layout, its first kept as it was.
        expect(await store.replace('u-old', content('Newer'), Buffer.from('<svg 2/>'))).toEqual({
          version: 2,
        });
        const again = await kind.open(backing, log);
        expect(text(await again.get('u-old', 1))).toBe('<svg old/>');
        expect((await again.get('u-old'))?.meta).toMatchObject({ version: 2, name: 'Newer' });
        expect(warnings).toEqual([]);
      });
    }
  });
}
