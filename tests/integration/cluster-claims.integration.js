/**
 * A new room's claim in Redis, against a real redis-server and a real node whose connections
 * to Redis pass a proxy (tests/helpers/holding-proxy.js) that holds some of their traffic
 * back: the node's lease thread renews on a connection of its own, so a renewal may reach
 * Redis before a claim sent earlier on the node's main connection. The room is not lost
 * for that (it was, and the node then took it back from its own log).
 */
import { jest } from '@jest/globals';
import { connect, ask } from './helpers/ws-client.js';
import { spawnServer } from '../helpers/spawn-server.js';
import { startHoldingProxy } from '../helpers/holding-proxy.js';
import { useRedis } from '../helpers/use-redis.js';
import { JOIN_CODE_ALPHABET, JOIN_CODE_LENGTH } from '../../shared/protocol.js';

jest.setTimeout(30_000);

const db = useRedis();
const LEASE_MS = 2000; // a beat and a renewal every 500 ms
const CLAIM_HELD_MS = 1500; // three beats while the room is being claimed
/** A room's directory entry in a command (`flagstick:room:<CODE>`): the claim's key. */
const ROOM_KEY = new RegExp(`room:([${JOIN_CODE_ALPHABET}]{${JOIN_CODE_LENGTH}})\\r\\n`);

test('a renewal that reaches Redis before the room it renews was claimed does not lose the room', async () => {
  /** The claim held back: its code and when it goes on to Redis. */
  let claim = /** @type {{ code: string, passesAt: number } | null} */ (null);
  const proxy = await startHoldingProxy({
    port: db.server.port,
    up(chunk, link) {
      const text = chunk.toString('latin1');
      const key = ROOM_KEY.exec(text);
      if (key && !claim) {
        claim = { code: key[1], passesAt: Date.now() + CLAIM_HELD_MS };
        return CLAIM_HELD_MS;
      }
      // A renewal naming the room (on the lease thread's connection) while its claim is
      // held: it reaches Redis first, and its answer is heard after the claim's.
      if (claim && Date.now() < claim.passesAt && text.includes(`\r\n${claim.code}\r\n`)) {
        link.marks.answerAfter = claim.passesAt + 300;
      }
      return 0;
    },
    down(chunk, link) {
      const after = link.marks.answerAfter;
      if (!after) return 0;
      delete link.marks.answerAfter;
      return Math.max(0, after - Date.now());
    },
  });
  const node = await spawnServer({
    REDIS_URL: proxy.url,
    NODE_ID: 'node1',
    CLUSTER_LEASE_MS: String(LEASE_MS),
  });
  try {
    const ada = await connect(node.url);
    const made = await ask(ada, { type: 'create', name: 'Ada' }, 'welcome');
    const code = made.room.code;
    expect(code).toBe(claim?.code);
    // Any renewal's answer held back (that nobody owned the room when it ran) is heard, and
    // the node has renewed (and beaten) since.
    await new Promise((resolve) => setTimeout(resolve, 300 + LEASE_MS));
    expect(node.logs.filter((l) => ['room_lost', 'room_adopted'].includes(l.event))).toEqual([]);
    // Ada's room is the one she made, on the socket she made it on: welcomed once.
    expect(ada.messages.filter((m) => m.type === 'welcome')).toHaveLength(1);
    const bob = await connect(node.url);
    const joined = await ask(bob, { type: 'join', code, name: 'Bob' }, 'welcome');
    expect(joined.room.players.map((/** @type {any} */ p) => p.name)).toEqual(['Ada', 'Bob']);
    expect(ada.messages.filter((m) => m.type === 'error')).toEqual([]);
    ada.ws.close();
    bob.ws.close();
  } finally {
    await node.stop('SIGKILL');
    await proxy.close();
  }
});
