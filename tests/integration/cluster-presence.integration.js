/**
 * A dead node known by its connections (server/cluster/presence.js), on real processes and a
 * real redis-server: a node killed with SIGKILL loses its connections to Redis at once, and
 * the others adopt its rooms well before its lease would have run out; a node whose
 * connections are cut and come straight back is not taken for dead.
 *
 * The cluster runs with a long lease (12 s, renewed every 3 s, and the nodes sweep for dead
 * ones as often), so that a room adopted in less than 3 s after the kill was adopted before
 * the killed node's lease ran out (9 to 12 s after the kill), and before two sweeps could
 * have noticed its connections gone: a node's lease thread watches for that every quarter
 * of a second, and its sweep runs as soon as it has fenced the dead node.
 */
import { jest } from '@jest/globals';
import Redis from 'ioredis';
import { connect, ask } from './helpers/ws-client.js';
import { startCluster, until } from '../helpers/cluster.js';

jest.setTimeout(60_000);

const LEASE_MS = 12_000;

/** @type {Awaited<ReturnType<typeof startCluster>>} */
let cluster;
/** @type {Redis} */
let redis;
/** When the cluster was up. */
let upAt = 0;
beforeEach(async () => {
  cluster = await startCluster({ nodes: 2, env: { CLUSTER_LEASE_MS: String(LEASE_MS) } });
  redis = new Redis(cluster.redis.url);
  upAt = Date.now();
});
afterEach(async () => {
  redis?.disconnect();
  await cluster?.close();
});

/** The names of Redis's clients, one per connection. */
async function clientNames() {
  const list = /** @type {string} */ (await redis.client('LIST'));
  return list
    .split('\n')
    .map((line) => / name=(\S*)/.exec(line)?.[1])
    .filter(Boolean);
}

/**
 * A room created on this node, with its creator.
 * @param {{ url: string }} node
 */
async function roomOn(node) {
  const ada = await connect(node.url);
  const made = await ask(ada, { type: 'create', name: 'Ada' }, 'welcome');
  return { code: made.room.code, ada, token: made.you.token };
}

test("every connection of a node carries its name; a killed node's rooms are adopted before its lease runs out", async () => {
  const [n1, n2] = cluster.nodes;
  // Commands, subscriber and lease thread: three connections a node.
  const names = await clientNames();
  expect(names.filter((n) => n === 'flagstick:node:node1')).toHaveLength(3);
  expect(names.filter((n) => n === 'flagstick:node:node2')).toHaveLength(3);
  const { code, token } = await roomOn(n1);
  expect(await redis.get(`flagstick:room:${code}`)).toBe('node1');
  expect(await redis.pttl('flagstick:node:node1')).toBeGreaterThan(LEASE_MS / 2);
  // A node takes no other for dead until it has been connected for a lease (after an
  // outage, every node must have had the time to come back).
  await new Promise((resolve) => setTimeout(resolve, Math.max(0, upAt + LEASE_MS - Date.now())));

  n1.child.kill('SIGKILL');
  const killedAt = Date.now();
  await until(
    'adopted',
    async () => (await redis.get(`flagstick:room:${code}`)) === 'node2',
    LEASE_MS,
  );
  const adoptedMs = Date.now() - killedAt;
  // A second without connections (presence.js GRACE_MS), then the sweep: well within one
  // sweep period.
  expect(adoptedMs).toBeLessThan(LEASE_MS / 4);
  expect(await redis.exists('flagstick:node:node1')).toBe(0);
  // The room plays on at node2, from its log.
  const back = await connect(n2.url);
  const welcome = await ask(back, { type: 'resume', token }, 'welcome');
  expect([welcome.type, welcome.you?.id, welcome.room.code]).toEqual(['welcome', 'p1', code]);
  expect(n2.logs.some((entry) => /** @type {any} */ (entry).event === 'node_disconnected')).toBe(
    true,
  );
});

test('a node whose connections are cut and come straight back keeps its rooms', async () => {
  const [n1] = cluster.nodes;
  const { code, ada } = await roomOn(n1);
  await new Promise((resolve) => setTimeout(resolve, Math.max(0, upAt + LEASE_MS - Date.now())));
  // Redis drops every connection of node1 at once (as it drops a client over its output
  // limits); each comes back within a fraction of a second.
  const list = /** @type {string} */ (await redis.client('LIST'));
  const ids = list
    .split('\n')
    .filter((line) => line.includes(' name=flagstick:node:node1 '))
    .map((line) => /^id=(\d+)/.exec(line)?.[1]);
  expect(ids).toHaveLength(3);
  const kill = redis.multi();
  for (const id of ids) kill.client('KILL', 'ID', String(id));
  expect((await kill.exec())?.map(([err, n]) => [err, n])).toEqual([
    [null, 1],
    [null, 1],
    [null, 1],
  ]);
  await until('node1 reconnected', async () =>
    (await clientNames()).filter((n) => n === 'flagstick:node:node1').length === 3 ? true : null,
  );
  // Three sweeps later (3 s each), node1 still owns its room and still has its lease.
  await new Promise((resolve) => setTimeout(resolve, 3 * (LEASE_MS / 4)));
  expect(await redis.get(`flagstick:room:${code}`)).toBe('node1');
  expect(await redis.exists('flagstick:node:node1')).toBe(1);
  const state = await ask(ada, { type: 'sync' }, 'snapshot');
  expect(state.room.code).toBe(code);
});
