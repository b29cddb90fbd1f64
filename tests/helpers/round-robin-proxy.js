/**
 * A plain round-robin TCP load balancer for the tests, as a cluster's balancer is in front
 * of its nodes (docker-compose.cluster.yml runs HAProxy): each new connection goes to the
 * next backend, with no stickiness; a backend that refuses the connection is skipped. It
 * knows nothing of HTTP or WebSockets, so what works through it works through any balancer.
 */
import net from 'node:net';

/**
 * @param {() => number[]} backends  the ports to spread connections over (read each time)
 * @returns {Promise<{ port: number, url: string, close: () => Promise<void> }>}
 */
export async function startRoundRobinProxy(backends) {
  let next = 0;
  /** @type {Set<net.Socket>} */
  const sockets = new Set();
  const server = net.createServer((client) => {
    sockets.add(client);
    client.on('close', () => sockets.delete(client));
    client.on('error', () => client.destroy());
    client.pause();
    const ports = backends();
    const tryFrom = (/** @type {number} */ left) => {
      if (left === 0 || ports.length === 0) {
        client.destroy();
        return;
      }
      const port = ports[next++ % ports.length];
      const upstream = net.connect(port, '127.0.0.1');
      upstream.once('error', () => {
        upstream.destroy();
        if (!client.destroyed) tryFrom(left - 1);
      });
      upstream.once('connect', () => {
        sockets.add(upstream);
        upstream.on('close', () => {
          sockets.delete(upstream);
          client.destroy();
        });
        upstream.on('error', () => upstream.destroy());
        client.on('close', () => upstream.destroy());
        client.pipe(upstream);
        upstream.pipe(client);
        client.resume();
      });
    };
    tryFrom(ports.length);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(undefined)));
  const address = server.address();
  const port = typeof address === 'object' && address ? address.port : 0;
  return {
    port,
    url: `http://127.0.0.1:${port}`,
    close: () =>
      new Promise((resolve) => {
        for (const socket of sockets) socket.destroy();
        server.close(() => resolve(undefined));
      }),
  };
}
