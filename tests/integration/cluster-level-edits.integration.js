/**
 * Replacing and deleting an uploaded level in a cluster (issue 14), on real processes and a
 * real redis-server: what one node changes, every node lists at once, with the edit token
 * checked wherever it arrives; and a room whose owner dies after its level was replaced and
 * deleted is adopted by another node with the version it was playing, and plays on.
 */
import { jest } from '@jest/globals';
import { connect, ask } from './helpers/ws-client.js';
import { uploadLevel } from './helpers/http.js';
import { holeSvg } from './helpers/svg.js';
import { startCluster, until } from '../helpers/cluster.js';

jest.setTimeout(60_000);

/** A block across the middle of the green: the second version of the test hole. */
const BLOCK = '<rect id="block" x="180" y="30" width="20" height="140"/>';

/** @type {Awaited<ReturnType<typeof startCluster>>} */
let cluster;
beforeAll(async () => {
  cluster = await startCluster({ nodes: 2, env: { WS_SYNC_INTERVAL_MS: '0' } });
});
afterAll(async () => {
  await cluster?.close();
});

/**
 * @param {string} url
 * @param {'PUT' | 'DELETE'} method
 * @param {string} id
 * @param {string | null} token
 * @param {string} [body]
 */
const edit = (url, method, id, token, body) =>
  fetch(`${url}/api/levels/${id}`, {
    method,
    headers: {
      'content-type': 'image/svg+xml',
      ...(token === null ? {} : { authorization: `Bearer ${token}` }),
    },
    body,
  });

/** @param {string} url */
const uploads = async (url) =>
  (await (await fetch(`${url}/api/levels`)).json()).levels.filter((l) => !l.builtin);

test("a replace and a delete on one node are every node's, and the token is checked on each", async () => {
  const [n0, n1] = cluster.nodes;
  const level = await (await uploadLevel(n0.url, holeSvg({ title: 'Shared' }))).json();
  const refused = await edit(n1.url, 'PUT', level.id, null, holeSvg({ title: 'Not yours' }));
  expect([refused.status, (await refused.json()).error.code]).toEqual([403, 'EDIT_TOKEN_MISSING']);
  const res = await edit(n1.url, 'PUT', level.id, level.editToken, holeSvg({ title: 'Shared 2' }));
  expect((await res.json()).version).toBe(2);
  expect((await uploads(n0.url)).map((l) => [l.id, l.version, l.name])).toEqual([
    [level.id, 2, 'Shared 2'],
  ]);
  expect((await edit(n0.url, 'DELETE', level.id, level.editToken)).status).toBe(200);
  expect(await uploads(n1.url)).toEqual([]);
  const twice = await edit(n1.url, 'DELETE', level.id, level.editToken);
  expect([twice.status, (await twice.json()).error.code]).toEqual([404, 'LEVEL_NOT_FOUND']);
});

test('a room adopted after its level was replaced and deleted plays on in the version it had', async () => {
  const [n0, n1] = cluster.nodes;
  const level = await (await uploadLevel(n1.url, holeSvg({ title: 'Adopted' }))).json();
  const ada = await connect(n0.url);
  const made = await ask(ada, { type: 'create', name: 'Ada' }, 'welcome');
  const code = made.room.code;
  await ask(ada, { type: 'configure', course: { holes: [level.versionId] } }, 'options');
  const start = await ask(ada, { type: 'start' }, 'holeStart');
  const segments = start.hole.world.segments.length;
  const body = holeSvg({ title: 'Adopted blocked', extraWalls: BLOCK });
  expect((await edit(n1.url, 'PUT', level.id, level.editToken, body)).status).toBe(200);
  expect((await edit(n1.url, 'DELETE', level.id, level.editToken)).status).toBe(200);

  n0.child.kill('SIGKILL'); // it owns the room
  expect((await ada.closed).code).toBe(1006);
  const again = await until('adopted', async () => {
    const client = await connect(n1.url);
    const welcome = await ask(client, { type: 'resume', token: made.you.token }, 'welcome');
    if (welcome.type === 'welcome') return { client, welcome };
    await client.close();
    return null;
  });
  const { room } = again.welcome;
  expect([room.code, room.hole.levelId, room.hole.name, room.hole.world.segments.length]).toEqual([
    code,
    level.id,
    'Adopted',
    segments,
  ]);
  // Straight through where version 2's block would stand.
  const shot = await ask(again.client, { type: 'shot', vx: 0.6, vy: 0 }, 'shot');
  const result = await again.client.next(
    'shotResult',
    (m) => m.shotId === shot.shot.shotId,
    15_000,
  );
  expect(result.outcome === 'holed' || result.end.x > 200).toBe(true);
  await again.client.close();
});
