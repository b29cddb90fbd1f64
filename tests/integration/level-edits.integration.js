/**
 * The designer's loop against the real server process (issue 14): a check that stores
 * nothing, the edit token an upload answers, a replace (a new version under the same id)
 * and a delete, refused without the token; a room playing the level keeps its version
 * through both; and a data directory written before levels had versions still loads.
 */
import { cpSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { execFile } from 'node:child_process';
import { promisify } from 'node:util';
import { startGameServer, aimAt } from './helpers/game.js';
import { holeSvg, holeWithoutTee, multipart } from './helpers/svg.js';
import { connect, ask } from './helpers/ws-client.js';
import { uploadLevel as upload, readMetric } from './helpers/http.js';

/** A block across the middle of the green: the second version of the test hole. */
const BLOCK = '<rect id="block" x="180" y="30" width="20" height="140"/>';

/** @type {Awaited<ReturnType<typeof startGameServer>>} */
let server;
beforeAll(async () => {
  server = await startGameServer({ UPLOADS_PER_IP_PER_HOUR: '0', WS_SYNC_INTERVAL_MS: '0' });
});
afterAll(() => server.stop());

/**
 * A PUT or DELETE of /api/levels/:id, with the edit token when given.
 * @param {'PUT' | 'DELETE'} method
 * @param {string} id
 * @param {{ token?: string, body?: string, query?: string, type?: string }} [options]
 */
function edit(method, id, { token, body, query = '', type = 'image/svg+xml' } = {}) {
  /** @type {Record<string, string>} */
  const headers = { 'content-type': type };
  if (token !== undefined) headers.authorization = `Bearer ${token}`;
  return fetch(`${server.url}/api/levels/${id}${query}`, { method, headers, body });
}

/**
 * A room of one playing the uploaded level as its only hole.
 * @param {string} versionId
 */
async function playing(versionId) {
  const host = await connect(server.url);
  await ask(host, { type: 'create', name: 'Ada' }, 'welcome');
  await ask(host, { type: 'configure', course: { holes: [versionId] } }, 'options');
  const start = await ask(host, { type: 'start' }, 'holeStart');
  return { host, start };
}

/**
 * A firm shot straight along the middle of the green: in version 1 it rolls past where
 * version 2's block stands (x 180 to 200), in version 2 it would stop at the block.
 */
async function throughTheMiddle(host) {
  const shot = await ask(host, { type: 'shot', vx: 0.6, vy: 0 }, 'shot');
  return host.next('shotResult', (m) => m.shotId === shot.shot.shotId, 15_000);
}

const list = async () => (await (await fetch(`${server.url}/api/levels`)).json()).levels;
const files = () => readdirSync(join(server.dataDir, 'levels')).sort();

describe('check only', () => {
  test('runs the checks and answers like an upload, and stores nothing', async () => {
    await upload(server.url, holeSvg({ title: 'Draft' })); // something stored to keep as it is
    const before = { levels: await list(), files: files() };
    const checked = await fetch(`${server.url}/api/levels?check=1`, {
      method: 'POST',
      headers: { 'content-type': 'image/svg+xml' },
      body: holeSvg({ title: 'Draft two', par: 2 }),
    });
    expect(checked.status).toBe(200);
    // (and the hole's analysis, when the check makes one: docs/levels.md)
    expect(await checked.json()).toMatchObject({
      checked: true,
      name: 'Draft two',
      par: 2,
      warnings: expect.any(Array),
      duplicateOf: null,
    });
    // The check added no level and no file.
    expect(await list()).toEqual(before.levels);
    expect(files()).toEqual(before.files);
    expect(await readMetric(server.url, 'flagstick_level_uploads_total{result="checked"}')).toBe(1);
  });

  test('refuses what an upload refuses, with the same answer; a form works too', async () => {
    const bad = await fetch(`${server.url}/api/levels?check=true`, {
      method: 'POST',
      headers: { 'content-type': 'image/svg+xml' },
      body: holeWithoutTee(),
    });
    expect(bad.status).toBe(400);
    const body = await bad.json();
    expect(body.error.message).toMatch(/tee/i);
    expect(body.errors.length).toBeGreaterThan(0);
    const { body: form, contentType } = multipart(holeSvg({ title: 'Form draft' }));
    const res = await fetch(`${server.url}/api/levels?check=1`, {
      method: 'POST',
      headers: { 'content-type': contentType },
      body: form,
    });
    expect((await res.json()).name).toBe('Form draft');
    expect((await list()).some((l) => l.name === 'Form draft')).toBe(false);
  });

  test('a check flag that is neither 1 nor 0 is 400 BAD_REQUEST naming it; the same bytes as a level are named', async () => {
    const res = await fetch(`${server.url}/api/levels?check=maybe`, {
      method: 'POST',
      headers: { 'content-type': 'image/svg+xml' },
      body: holeSvg(),
    });
    expect(res.status).toBe(400);
    expect((await res.json()).error).toEqual({
      code: 'BAD_REQUEST',
      message: 'check: 1 (check the level and store nothing) or 0, not "maybe"',
      element: null,
    });
    const svg = holeSvg({ title: 'Known' });
    const { id } = await (await upload(server.url, svg)).json();
    const again = await fetch(`${server.url}/api/levels?check=1`, {
      method: 'POST',
      headers: { 'content-type': 'image/svg+xml' },
      body: svg,
    });
    expect((await again.json()).duplicateOf).toBe(id);
  });
});

describe('replace and delete', () => {
  test('an upload answers its edit token once; a duplicate does not', async () => {
    const svg = holeSvg({ title: 'Tokened' });
    const first = await (await upload(server.url, svg)).json();
    expect(first).toMatchObject({
      version: 1,
      versionId: first.id,
      duplicate: false,
      editToken: expect.stringMatching(/^[A-Za-z0-9_-]{43}$/),
      createdAt: expect.any(String),
      updatedAt: first.createdAt,
    });
    const again = await (await upload(server.url, svg)).json();
    expect(again).toMatchObject({ id: first.id, duplicate: true });
    expect(again).not.toHaveProperty('editToken');
    // Only the hash is on disk.
    const stored = readFileSync(join(server.dataDir, 'levels', `${first.id}.json`), 'utf8');
    expect(stored).not.toContain(first.editToken);
    expect(JSON.parse(stored).editTokenHash).toMatch(/^[0-9a-f]{64}$/);
  });

  test('without the token, or with another, neither is possible: 403 with a stable code', async () => {
    const mine = await (await upload(server.url, holeSvg({ title: 'Guarded' }))).json();
    const other = await (await upload(server.url, holeSvg({ title: 'Other' }))).json();
    const changed = holeSvg({ title: 'Hijacked' });
    const answers = [
      await edit('PUT', mine.id, { body: changed }),
      await edit('PUT', mine.id, { body: changed, token: other.editToken }),
      await edit('PUT', mine.id, { body: changed, token: 'guess' }),
      await edit('PUT', mine.id, { body: changed, token: other.editToken, query: '?check=1' }),
      await edit('DELETE', mine.id),
      await edit('DELETE', mine.id, { token: other.editToken }),
    ];
    const seen = [];
    for (const res of answers) seen.push([res.status, (await res.json()).error.code]);
    expect(seen).toEqual([
      [403, 'EDIT_TOKEN_MISSING'],
      [403, 'EDIT_TOKEN_WRONG'],
      [403, 'EDIT_TOKEN_WRONG'],
      [403, 'EDIT_TOKEN_WRONG'],
      [403, 'EDIT_TOKEN_MISSING'],
      [403, 'EDIT_TOKEN_WRONG'],
    ]);
    expect((await list()).find((l) => l.id === mine.id)).toMatchObject({
      name: 'Guarded',
      version: 1,
    });
    // A built-in hole is the operator's; an unknown or malformed id is not found.
    const builtin = await edit('DELETE', 'fixture-straight', { token: mine.editToken });
    expect([builtin.status, (await builtin.json()).error.code]).toEqual([
      403,
      'LEVEL_NOT_EDITABLE',
    ]);
    for (const id of ['u-0000000000000000', 'UPPER', `${mine.id}-v2`]) {
      const res = await edit('PUT', id, { token: mine.editToken, body: changed });
      expect([id, res.status, (await res.json()).error.code]).toEqual([id, 404, 'LEVEL_NOT_FOUND']);
    }
  });

  test('a replace is a new version under the same id; every version stays addressable', async () => {
    const first = await (await upload(server.url, holeSvg({ title: 'Evolving' }))).json();
    const checked = await edit('PUT', first.id, {
      token: first.editToken,
      body: holeSvg({ title: 'Evolving', extraWalls: BLOCK }),
      query: '?check=1',
    });
    expect(await checked.json()).toMatchObject({ checked: true, name: 'Evolving' });
    expect(files().filter((f) => f.startsWith(first.id))).toEqual([
      `${first.id}.json`,
      `${first.id}.svg`,
    ]);
    const res = await edit('PUT', first.id, {
      token: first.editToken,
      body: holeSvg({ title: 'Evolved', par: 4, extraWalls: BLOCK }),
    });
    expect(res.status).toBe(200);
    const second = await res.json();
    expect(second).toMatchObject({
      id: first.id,
      version: 2,
      versionId: `${first.id}-v2`,
      name: 'Evolved',
      par: 4,
      duplicate: false,
      createdAt: first.createdAt,
    });
    expect(second).not.toHaveProperty('editToken');
    expect(Date.parse(second.updatedAt)).toBeGreaterThanOrEqual(Date.parse(first.createdAt));
    const entry = (await list()).filter((l) => l.id === first.id);
    expect(entry).toMatchObject([
      {
        id: first.id,
        name: 'Evolved',
        par: 4,
        builtin: false,
        course: null,
        version: 2,
        versionId: `${first.id}-v2`,
        createdAt: first.createdAt,
        updatedAt: second.updatedAt,
      },
    ]);
    // Each address names its own content, for good.
    const v1 = await (await fetch(`${server.url}/api/levels/${first.id}`)).json();
    const v2 = await (await fetch(`${server.url}/api/levels/${second.versionId}`)).json();
    expect([v1.name, v1.walls.length, v2.name, v2.walls.length]).toEqual([
      'Evolving',
      1,
      'Evolved',
      2,
    ]);
    expect((await fetch(`${server.url}/api/levels/${second.versionId}/svg`)).status).toBe(200);
    expect((await fetch(`${server.url}/api/levels/${first.id}-v3`)).status).toBe(404);
    expect(files().filter((f) => f.startsWith(first.id))).toEqual([
      `${first.id}-v2.svg`,
      `${first.id}.json`,
      `${first.id}.svg`,
    ]);
    // The same file as the latest version again changes nothing.
    const same = await edit('PUT', first.id, {
      token: first.editToken,
      body: holeSvg({ title: 'Evolved', par: 4, extraWalls: BLOCK }),
    });
    expect(await same.json()).toMatchObject({ version: 2, duplicate: true });
  });

  test('a delete takes the level out of the list and of new courses, and keeps its files', async () => {
    const mine = await (await upload(server.url, holeSvg({ title: 'Doomed' }))).json();
    const res = await edit('DELETE', mine.id, { token: mine.editToken });
    expect([res.status, await res.json()]).toEqual([200, { id: mine.id, deleted: true }]);
    expect((await list()).some((l) => l.id === mine.id)).toBe(false);
    expect(files()).toEqual(expect.arrayContaining([`${mine.id}.json`, `${mine.id}.svg`]));
    const host = await connect(server.url);
    await ask(host, { type: 'create', name: 'Ada' }, 'welcome');
    const refused = await ask(host, { type: 'configure', course: { holes: [mine.id] } }, 'options');
    expect(refused).toMatchObject({ code: 'UNKNOWN_LEVEL', field: 'course.holes[0]' });
    await host.close();
    const again = await edit('DELETE', mine.id, { token: mine.editToken });
    expect([again.status, (await again.json()).error.code]).toEqual([404, 'LEVEL_NOT_FOUND']);
    const replace = await edit('PUT', mine.id, { token: mine.editToken, body: holeSvg() });
    expect(replace.status).toBe(404);
  });
});

describe('a room playing a level', () => {
  test('keeps the version it started with when the level is replaced mid-game', async () => {
    const first = await (await upload(server.url, holeSvg({ title: 'Midgame' }))).json();
    const { host, start } = await playing(first.versionId);
    expect(start.hole).toMatchObject({ levelId: first.id, name: 'Midgame' });
    const segments = start.hole.world.segments.length;
    const replaced = await edit('PUT', first.id, {
      token: first.editToken,
      body: holeSvg({ title: 'Midgame blocked', extraWalls: BLOCK }),
    });
    expect((await replaced.json()).version).toBe(2);
    // The running room's hole is still version 1: in its snapshot, and in its physics.
    const { room } = await ask(host, { type: 'sync' }, 'snapshot');
    expect([room.hole.levelId, room.hole.name, room.hole.world.segments.length]).toEqual([
      first.id,
      'Midgame',
      segments,
    ]);
    const result = await throughTheMiddle(host);
    expect(result.outcome === 'holed' || result.end.x > 200).toBe(true);
    // A new room gets version 2, with its block.
    const next = await playing(`${first.id}-v2`);
    expect(next.start.hole.world.segments.length).toBeGreaterThan(segments);
    // where the same shot stops at the block: the first room's shot was played in version 1.
    expect((await throughTheMiddle(next.host)).end.x).toBeLessThan(180);
    await host.close();
    await next.host.close();
  });

  test('plays on when the level is deleted mid-game, artwork and all', async () => {
    const mine = await (await upload(server.url, holeSvg({ title: 'Vanishing' }))).json();
    const { host, start } = await playing(mine.versionId);
    const del = await edit('DELETE', mine.id, { token: mine.editToken });
    expect(del.status).toBe(200);
    const result = await throughTheMiddle(host);
    expect(typeof result.outcome).toBe('string');
    // A player who reloads still gets the hole's artwork and geometry.
    expect((await fetch(`${server.url}/api/levels/${start.hole.levelId}/svg`)).status).toBe(200);
    expect((await fetch(`${server.url}/api/levels/${start.hole.levelId}`)).status).toBe(200);
    await host.close();
  });
});

describe('records and replays', () => {
  test('are per version: a new version starts with no records; the old keeps its own, and its replays verify', async () => {
    const first = await (await upload(server.url, holeSvg({ title: 'Recorded' }))).json();
    /** @param {string} versionId */
    const holeOut = async (versionId) => {
      const { host, start } = await playing(versionId);
      await ask(host, { type: 'shot', ...aimAt(start.hole.tee, start.hole) }, 'shot');
      const end = await host.next('holeEnd', () => true, 15_000);
      await host.close();
      return end;
    };
    /** @param {string} address */
    const allTime = async (address) =>
      (await (await fetch(`${server.url}/api/levels/${address}/records`)).json()).allTime.map(
        (/** @type {any} */ e) => e.replayId,
      );
    const one = await holeOut(first.versionId);
    expect(one.records).toMatchObject([{ record: 'allTime' }]);
    const post = '<rect id="post" x="200" y="20" width="10" height="10"/>';
    const res = await edit('PUT', first.id, {
      token: first.editToken,
      body: holeSvg({ title: 'Recorded again', extraWalls: post }),
    });
    const second = await res.json();
    expect(await allTime(second.versionId)).toEqual([]);
    const two = await holeOut(second.versionId);
    expect(two.records).toMatchObject([{ record: 'allTime' }]);
    expect([await allTime(first.id), await allTime(second.versionId)]).toEqual([
      [one.replayId],
      [two.replayId],
    ]);
    // Each replay names its version, and verifies against it (as the replay page does).
    const replays = [];
    for (const id of [one.replayId, two.replayId]) {
      replays.push(await (await fetch(`${server.url}/api/replays/${id}`)).json());
    }
    expect(replays.map((r) => r.levelId)).toEqual([first.id, second.versionId]);
    expect(replays[0].levelHash).not.toBe(replays[1].levelHash);
    const tool = fileURLToPath(new URL('../../tools/verify-replay.js', import.meta.url));
    for (const replay of replays) {
      const file = join(server.dataDir, `${replay.id}.json`);
      writeFileSync(file, JSON.stringify(replay));
      const { stdout } = await promisify(execFile)(process.execPath, [tool, file, '--json'], {
        env: { ...process.env, DATA_DIR: server.dataDir },
      });
      expect(JSON.parse(stdout)).toMatchObject({ ok: true, levelHash: replay.levelHash });
    }
  });
});

describe('across a restart', () => {
  test('versions, tokens and deletes are kept', async () => {
    const dataDir = mkdtempSync(join(tmpdir(), 'flagstick-edits-'));
    try {
      const before = await startGameServer({}, { dataDir });
      const kept = await (await upload(before.url, holeSvg({ title: 'Kept' }))).json();
      const gone = await (await upload(before.url, holeSvg({ title: 'Gone' }))).json();
      const put = (url, id, token, body) =>
        fetch(`${url}/api/levels/${id}`, {
          method: 'PUT',
          headers: { 'content-type': 'image/svg+xml', authorization: `Bearer ${token}` },
          body,
        });
      await put(
        before.url,
        kept.id,
        kept.editToken,
        holeSvg({ title: 'Kept 2', extraWalls: BLOCK }),
      );
      await fetch(`${before.url}/api/levels/${gone.id}`, {
        method: 'DELETE',
        headers: { authorization: `Bearer ${gone.editToken}` },
      });
      expect(await before.stop()).toBe(0);
      const after = await startGameServer({}, { dataDir });
      try {
        const levels = (await (await fetch(`${after.url}/api/levels`)).json()).levels;
        expect(levels.filter((l) => !l.builtin).map((l) => [l.id, l.version, l.name])).toEqual([
          [kept.id, 2, 'Kept 2'],
        ]);
        // The token still works after the restart; the deleted level's versions still load.
        const third = await put(after.url, kept.id, kept.editToken, holeSvg({ title: 'Kept 3' }));
        expect((await third.json()).version).toBe(3);
        expect((await fetch(`${after.url}/api/levels/${gone.id}`)).status).toBe(200);
      } finally {
        await after.stop();
      }
    } finally {
      rmSync(dataDir, { recursive: true, force: true });
    }
  });

  test('a data directory written before levels had versions loads, and its levels play', async () => {
    const dataDir = mkdtempSync(join(tmpdir(), 'flagstick-old-'));
    try {
      cpSync(fileURLToPath(new URL('../fixtures/data-dir-v0', import.meta.url)), dataDir, {
        recursive: true,
      });
      const old = await startGameServer({}, { dataDir });
      try {
        const levels = (await (await fetch(`${old.url}/api/levels`)).json()).levels;
        expect(levels.filter((l) => !l.builtin)).toEqual([
          expect.objectContaining({ id: 'u-479b31c786c888c2', name: 'Old First', version: 1 }),
          expect.objectContaining({ id: 'u-c2e04908eead24a4', name: 'Old Second', version: 1 }),
        ]);
        const host = await connect(old.url);
        await ask(host, { type: 'create', name: 'Ada' }, 'welcome');
        const holes = ['u-479b31c786c888c2', 'u-c2e04908eead24a4'];
        await ask(host, { type: 'configure', course: { holes } }, 'options');
        const start = await ask(host, { type: 'start' }, 'holeStart');
        expect(start.hole).toMatchObject({ levelId: holes[0], name: 'Old First', par: 2 });
        await host.close();
        // Uploaded before edit tokens: nobody can change them.
        const res = await fetch(`${old.url}/api/levels/${holes[0]}`, {
          method: 'DELETE',
          headers: { authorization: `Bearer ${'x'.repeat(43)}` },
        });
        expect([res.status, (await res.json()).error.code]).toEqual([403, 'EDIT_TOKEN_WRONG']);
      } finally {
        await old.stop();
      }
    } finally {
      rmSync(dataDir, { recursive: true, force: true });
    }
  });
});
