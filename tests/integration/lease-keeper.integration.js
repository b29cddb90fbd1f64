/**
 * A node's leases, kept by a thread of their own (server/cluster/lease-keeper.js), against a
 * real redis-server: they do not run out while the node's event loop is busy for most of a
 * lease at a time (as it is in a reconnect storm), they do run out once it is stuck for
 * longer than a lease, and they go at once when the node leaves. The same thread takes a
 * node whose connections to Redis are gone for dead while the event loop is busy.
 *
 * The lease is watched from another process, whose event loop the blocked one does not hold
 * up: it reads the lease's time left every 20 ms and prints what it saw.
 */
import { spawn } from 'node:child_process';
import { jest } from '@jest/globals';
import { startLeaseKeeper } from '../../server/cluster/lease-keeper.js';
import { useRedis } from '../helpers/use-redis.js';

jest.setTimeout(30_000);

const db = useRedis();
const LEASE_MS = 1000;

/** Keeps the event loop busy (as a long turn does) for `ms`. */
function busy(ms) {
  const until = Date.now() + ms;
  while (Date.now() < until) {
    // a long turn of the event loop
  }
}

/**
 * Watches a key's time left from another process until it is told to stop (stdin closes).
 * @param {string} key
 */
function watch(key) {
  const script = `
    import Redis from 'ioredis';
    const redis = new Redis(${JSON.stringify(db.server.url)});
    let least = Infinity, gone = 0, samples = 0;
    const timer = setInterval(async () => {
      const left = await redis.pttl(${JSON.stringify(key)});
      samples += 1;
      if (left < 0) gone += 1; else least = Math.min(least, left);
    }, 20);
    process.stdout.write('watching\\n');
    process.stdin.on('end', () => {
      clearInterval(timer);
      process.stdout.write(JSON.stringify({ least, gone, samples }) + '\\n');
      redis.disconnect();
    });
    process.stdin.resume();
  `;
  const child = spawn(process.execPath, ['--input-type=module', '-e', script], {
    cwd: process.cwd(),
    stdio: ['pipe', 'pipe', 'inherit'],
  });
  let out = '';
  child.stdout.on('data', (chunk) => (out += chunk));
  const started = new Promise((resolve) => {
    const check = () => (out.includes('watching') ? resolve(undefined) : setTimeout(check, 10));
    check();
  });
  return {
    started,
    /** @returns {Promise<{ least: number, gone: number, samples: number }>} */
    async stop() {
      const exited = new Promise((resolve) => child.once('exit', resolve));
      child.stdin.end();
      await exited;
      return JSON.parse(out.trim().split('\n').at(-1) ?? '{}');
    },
  };
}

let runs = 0;
/**
 * A lease keeper, renewing once it has started.
 * @param {{ nodeId?: string, leaseMs?: number, prefix?: string, named?: boolean }} [options]
 *   named: its connection carries the node's name, as a cluster node's do (presence.js)
 */
async function keeper({ nodeId = 'node-a', leaseMs = LEASE_MS, prefix, named = false } = {}) {
  prefix ??= `lease${(runs += 1)}:`;
  const key = `${prefix}node:${nodeId}`;
  const renewals = [];
  /** @type {string[][]} */
  const dead = [];
  const keeps = startLeaseKeeper({
    url: db.server.url,
    nodeId,
    prefix,
    leaseMs,
    ...(named ? { name: key } : {}),
    log: { info() {}, warn() {}, error() {} },
    onRenewed: (found) => renewals.push(found),
    onDead: (nodes) => dead.push(nodes),
  });
  await keeps.whenReady();
  keeps.hold([]);
  await keeps.started;
  return { keeps, key, renewals, dead };
}

test("a busy event loop keeps its node's lease: the lease thread renews it", async () => {
  const { keeps, key, renewals } = await keeper();
  const watcher = watch(key);
  await watcher.started;
  // Turns of nine tenths of a lease, saying what it holds between them: renewals made by
  // this event loop would leave the lease with next to nothing left, or none.
  for (let turn = 0; turn < 6; turn += 1) {
    keeps.hold(['AAAAAA']);
    busy(0.9 * LEASE_MS);
    await new Promise((resolve) => setImmediate(resolve));
  }
  const seen = await watcher.stop();
  expect(seen.samples).toBeGreaterThan(50);
  expect(seen.gone).toBe(0);
  expect(seen.least).toBeGreaterThan(LEASE_MS / 2);
  // It heard back what each renewal found: the room it said it holds, never claimed, lost.
  await new Promise((resolve) => setTimeout(resolve, 2 * LEASE_MS));
  expect(renewals.at(-1)).toEqual({ lost: ['AAAAAA'], unheld: [] });
  await keeps.close();
});

test('a stuck event loop lets its lease go; leaving ends it at once', async () => {
  const { keeps, key } = await keeper();
  const watcher = watch(key);
  await watcher.started;
  busy(3 * LEASE_MS); // stuck: nothing said for three leases
  await new Promise((resolve) => setTimeout(resolve, 100));
  const seen = await watcher.stop();
  expect(seen.gone).toBeGreaterThan(0);
  // Back, it says what it holds again: the lease is renewed.
  keeps.hold([]);
  await new Promise((resolve) => setTimeout(resolve, LEASE_MS / 2));
  expect(await db.redis.pttl(key)).toBeGreaterThan(0);
  await keeps.leave();
  expect(await db.redis.exists(key)).toBe(0);
  await keeps.close();
  // With the thread gone, leaving waits for nothing (a drain must not hang on it).
  await keeps.leave();
});

test('a busy event loop still hears of a dead node at once: one lease thread fences it, and every live node hears', async () => {
  // A long lease, so that a lease fenced is told from one run out: renewed every 2 s, it
  // lasts 8 s after the last renewal.
  const leaseMs = 8000;
  const prefix = `presence${(runs += 1)}:`;
  const startedAt = Date.now();
  const a = await keeper({ nodeId: 'node-a', leaseMs, prefix, named: true });
  const b = await keeper({ nodeId: 'node-b', leaseMs, prefix, named: true });
  const c = await keeper({ nodeId: 'node-c', leaseMs, prefix, named: true });
  // node-b renews for most of a lease, then its connection closes (as a killed node's do):
  // its lease has 6 to 8 s left. No node is taken for dead before the watching node's own
  // connection has been up for a lease.
  while (Date.now() - startedAt < 0.85 * leaseMs) {
    for (const k of [a, b, c]) k.keeps.hold([]);
    await new Promise((resolve) => setTimeout(resolve, leaseMs / 8));
  }
  await b.keeps.close();
  const closedAt = Date.now();
  const leftMs = await db.redis.pttl(b.key);
  expect(leftMs).toBeGreaterThan(leaseMs / 2);
  expect([a.dead, c.dead]).toEqual([[], []]);
  // The event loop (node-a's and node-c's) is busy for half a lease, saying what it holds
  // before: a lease thread fences node-b a second after its connection closed (give or take
  // a watch), long before its lease would have run out, and the other sees its lease gone.
  a.keeps.hold([]);
  c.keeps.hold([]);
  busy(Math.max(0, startedAt + 1.45 * leaseMs - Date.now()));
  expect(Date.now() - closedAt).toBeLessThan(leftMs); // it would not have run out yet
  expect(await db.redis.exists(b.key)).toBe(0);
  expect(await db.redis.exists(a.key)).toBe(1);
  expect(await db.redis.exists(c.key)).toBe(1);
  // Each live node hears of it as soon as its event loop is free, once.
  await new Promise((resolve) => setTimeout(resolve, 50));
  expect([a.dead, c.dead]).toEqual([[['node-b']], [['node-b']]]);
  await new Promise((resolve) => setTimeout(resolve, 1000));
  expect([a.dead, c.dead]).toEqual([[['node-b']], [['node-b']]]);
  await a.keeps.close();
  await c.keeps.close();
});
