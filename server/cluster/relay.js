/**
 * Messages between the processes of a cluster, on Redis pub/sub: each node listens on its
 * own channel (keys.js `relay:<ID>`). A process that holds a player's socket but not the
 * player's room (the edge) relays the player's messages to the room's owner, and the owner
 * relays the room's messages back (cluster-node.js says what the items mean).
 *
 * Items for one node are batched until the end of the current task and published as one
 * message; a text sent to several connections on one node (a broadcast) travels once.
 * Published messages arrive in order. An owner's sends made at the moment it appends an event
 * to a room's log are not queued but ride on the append (`capture`, stream-event-log.js):
 * Redis publishes them itself just after storing the event, saving the owner a round trip.
 * Delivery is at most once: a batch that Redis refuses, or that no process hears (its node
 * is dead), is handed to `onUndelivered`, and a subscriber that had to reconnect (it may have
 * missed messages) calls `onResubscribed`; the cluster then makes the clients concerned
 * resume, which sends them the whole state.
 */
import { redisKeys } from './keys.js';
import { inOneWrite } from './redis.js';

/**
 * @typedef {Array<any>} Item  [kind, connection id, ...]; an item sent with a text gets the
 *   text's index in the batch's `t` appended
 */

/**
 * @param {object} options
 * @param {import('ioredis').Redis} options.redis       publishes
 * @param {import('ioredis').Redis} options.subscriber  a connection of its own (subscribe mode)
 * @param {string} options.nodeId
 * @param {string} [options.prefix]
 * @param {(from: string, items: Item[], texts: string[]) => void} options.onItems
 * @param {(node: string, items: Item[], err?: unknown) => void} options.onUndelivered
 * @param {() => void} [options.onResubscribed]
 * @param {{ warn: Function }} [options.log]
 */
export function createRelay({
  redis,
  subscriber,
  nodeId,
  prefix,
  onItems,
  onUndelivered,
  onResubscribed,
  log,
}) {
  const channelOf = redisKeys(prefix).relay;
  const own = channelOf(nodeId);
  /** @type {Map<string, { items: Item[], texts: string[], index: Map<string, number> }>} */
  let outbox = new Map();
  let published = 0;
  let subscribedOnce = false;
  /** While `capture` runs: items go to its boxes, with no flush queued. */
  let capturing = false;

  subscriber.on('message', (channel, text) => {
    if (channel !== own) return;
    let batch;
    try {
      batch = JSON.parse(text);
    } catch (err) {
      log?.warn({ event: 'relay_bad_message', channel, err }, 'relayed message is not JSON');
      return;
    }
    if (!batch || typeof batch.from !== 'string' || !Array.isArray(batch.m)) {
      log?.warn({ event: 'relay_bad_message', channel }, 'relayed message has no items');
      return;
    }
    onItems(batch.from, batch.m, Array.isArray(batch.t) ? batch.t : []);
  });
  subscriber.on('ready', () => {
    if (subscribedOnce) onResubscribed?.();
  });

  function flush() {
    const boxes = outbox;
    outbox = new Map();
    inOneWrite(redis, () => publishAll(boxes));
  }

  /** @param {{ items: Item[], texts: string[] }} box */
  const encode = (box) => JSON.stringify({ from: nodeId, t: box.texts, m: box.items });

  /** @param {typeof outbox} boxes */
  function publishAll(boxes) {
    for (const [node, box] of boxes) {
      published += 1;
      const text = encode(box);
      redis.publish(channelOf(node), text).then(
        (heard) => {
          if (heard === 0) onUndelivered(node, box.items);
        },
        (err) => onUndelivered(node, box.items, err),
      );
    }
  }

  return {
    /** Starts listening on this node's channel. */
    async listen() {
      await subscriber.subscribe(own);
      subscribedOnce = true;
    },

    /**
     * Queues an item for a node (sent at the end of this task).
     * @param {string} node
     * @param {Item} item
     * @param {string} [text]  a text that goes with it, stored once per batch
     */
    send(node, item, text) {
      let box = outbox.get(node);
      if (!box) {
        if (outbox.size === 0 && !capturing) queueMicrotask(flush);
        box = { items: [], texts: [], index: new Map() };
        outbox.set(node, box);
      }
      if (text !== undefined) {
        let at = box.index.get(text);
        if (at === undefined) {
          at = box.texts.push(text) - 1;
          box.index.set(text, at);
        }
        item.push(at);
      }
      box.items.push(item);
    },

    /**
     * Runs `fn`, whose items are not queued but returned, one message a node, for the caller
     * to publish on its append (stream-event-log.js riders). What was queued before goes out
     * first, so that nothing sent earlier arrives after them.
     * @param {() => void} fn
     * @returns {import('./stream-event-log.js').Rider[]}
     */
    capture(fn) {
      if (outbox.size > 0) flush();
      capturing = true;
      let boxes;
      try {
        fn();
      } finally {
        // Taken whatever happens: a throw leaves nothing in the outbox with no flush queued.
        capturing = false;
        boxes = outbox;
        outbox = new Map();
      }
      published += boxes.size;
      return [...boxes].map(([node, box]) => ({
        channel: channelOf(node),
        text: encode(box),
        heard: (/** @type {number} */ heard) => {
          if (heard === 0) onUndelivered(node, box.items);
        },
      }));
    },

    /** Batches published so far (for /metrics). */
    get published() {
      return published;
    },
  };
}
