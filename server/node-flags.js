/**
 * The flags node runs the server with: `npm start` (package.json), the Docker image's
 * command (Dockerfile), and the benches and tests that start servers. One list, here; a unit
 * test holds package.json and the Dockerfile to it (tests/unit/server/node-flags.test.js).
 *
 * `--v8-pool-size=1`: V8's background work (the marking of a major garbage collection, its
 * sweeping, optimising compiles) gets one thread instead of node's four. A server that
 * shares its cores (a small host; the processes of a cluster on one machine) was starved by
 * its own four helpers during each major collection: they are runnable all at once, beside
 * its main thread, for 100 to 200 ms. On the bench machine (3 nodes, Redis and the bots on 2
 * cores) that was most of the cross-process tail: docs/hosting.md, "Garbage collection
 * threads". A node with cores of its own may give V8 more (`node --v8-pool-size=4
 * server/index.js`).
 */
export const SERVER_NODE_FLAGS = Object.freeze(['--v8-pool-size=1']);
