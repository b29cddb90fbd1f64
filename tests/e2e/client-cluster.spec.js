/**
 * End to end on a cluster (issue 12): two players in Chromium reach a cluster of two real
 * server processes through a plain round-robin balancer (no sticky sessions), so their
 * page loads and sockets land on either node. Mid-hole the node that owns the room is
 * killed with SIGKILL: the page whose socket was on it reconnects by itself and resumes its
 * seat; the page whose socket is on the other node (relayed) is taken back by that node
 * without a reconnect (a fresh welcome on the same socket, no banner). Both keep their strokes,
 * and the hole is played on.
 */
import Redis from 'ioredis';
import {
  test as base,
  expect,
  uploadFixture,
  shortPutt,
  dragShot,
  createRoom,
  pickHoles,
  openPlayer,
  saveScreenshot,
} from './client-fixtures.js';
import { startCluster } from '../helpers/cluster.js';
import { startRoundRobinProxy } from '../helpers/round-robin-proxy.js';

const test = base.extend({
  cluster: [
    // eslint-disable-next-line no-empty-pattern
    async ({}, use) => {
      const cluster = await startCluster({
        nodes: 2,
        env: { ROOMS_PER_IP_PER_MIN: '200', UPLOADS_PER_IP_PER_HOUR: '500' },
      });
      const alive = () =>
        cluster.all.filter((n) => n.child.exitCode === null && n.child.signalCode === null);
      const proxy = await startRoundRobinProxy(() => alive().map((n) => n.port));
      await use({ cluster, proxy });
      await proxy.close();
      await cluster.close();
    },
    { scope: 'worker' },
  ],
  baseURL: async ({ cluster }, use) => use(cluster.proxy.url),
});

test('two players behind a round-robin balancer play on after the node owning their room is killed', async ({
  browser,
  cluster,
}) => {
  const { proxy } = cluster;
  const id = await uploadFixture(proxy.url, 'e2e-straight.svg');
  const putt = shortPutt('e2e-straight.svg');
  const ada = await openPlayer(browser);
  const bob = await openPlayer(browser);
  const code = await createRoom(ada.page, 'Ada');
  // Ada's socket is on the node that created the room (its owner); Bob's page is on the
  // other node, so that his messages are relayed to the owner.
  const redis = new Redis(cluster.cluster.redis.url);
  const owner = await redis.get(`flagstick:room:${code}`);
  const node = cluster.cluster.all.find((n) => n.logs.some((l) => l.node === owner));
  const other = cluster.cluster.all.find((n) => n !== node);
  expect([node, other].every(Boolean)).toBe(true);
  const bobSockets = { opened: 0, closed: 0, welcomes: 0 };
  bob.page.on('websocket', (ws) => {
    bobSockets.opened += 1;
    ws.on('close', () => (bobSockets.closed += 1));
    ws.on('framereceived', ({ payload }) => {
      if (String(payload).includes('"type":"welcome"')) bobSockets.welcomes += 1;
    });
  });
  await bob.page.goto(`${other?.url}/join/${code}`);
  await bob.page.getByTestId('player-name').fill('Bob');
  await bob.page.getByTestId('player-name').press('Enter');
  await expect(bob.page.getByTestId('room-code')).toHaveText(code);
  await expect(ada.page.getByTestId('player-list').locator('li')).toHaveCount(2);
  await pickHoles(ada.page, [id]);
  await ada.page.getByTestId('start-game').click();
  await dragShot(ada.page, putt);
  await expect(ada.page.getByTestId('stroke-count')).toHaveText('1');

  // The reconnect banner shows for as long as the page has no server: it may come and go
  // on one page while the other is looked at, so each page notes that it was shown.
  for (const player of [ada, bob]) {
    await player.page.evaluate(() => {
      const banner = /** @type {HTMLElement} */ (document.getElementById('connection-banner'));
      const w = /** @type {any} */ (window);
      w.sawReconnecting = false;
      new MutationObserver(() => {
        if (!banner.hidden && /Reconnecting/.test(banner.textContent ?? ''))
          w.sawReconnecting = true;
      }).observe(banner, { attributes: true, childList: true, characterData: true, subtree: true });
    });
  }
  const welcomesBefore = bobSockets.welcomes;
  node?.child.kill('SIGKILL');

  // Ada's page notices, reconnects through the balancer to the node left, and resumes.
  await expect
    .poll(() => ada.page.evaluate(() => /** @type {any} */ (window).sawReconnecting), {
      timeout: 15_000,
    })
    .toBe(true);
  await expect(ada.page.locator('#connection-banner')).toBeHidden({ timeout: 20_000 });
  // Bob's node takes his seat back where the room went: a new welcome on the same socket,
  // and nothing for him to wait through.
  await expect.poll(() => bobSockets.welcomes, { timeout: 15_000 }).toBe(welcomesBefore + 1);
  expect([bobSockets.opened, bobSockets.closed]).toEqual([1, 0]);
  expect(await bob.page.evaluate(() => /** @type {any} */ (window).sawReconnecting)).toBe(false);
  await expect(bob.page.locator('#connection-banner')).toBeHidden();
  await expect(ada.page.getByTestId('stroke-count')).toHaveText('1');
  await dragShot(bob.page, putt);
  await expect(bob.page.getByTestId('stroke-count')).toHaveText('1');
  const adopter = await redis.get(`flagstick:room:${code}`);
  expect(adopter).not.toBe(owner);
  redis.disconnect();
  await saveScreenshot(bob.page, 'cluster-after-failover');
  expect([...ada.errors, ...bob.errors].filter((e) => !/WebSocket|ERR_CONNECTION/.test(e))).toEqual(
    [],
  );
  await ada.context.close();
  await bob.context.close();
});
