/**
 * Playwright fixtures: `server` is the real Flagstick server, started on a free
 * port for each test file, and `consoleErrors` collects every console error and
 * uncaught page error so a test can assert there were none.
 */
import { test as base, expect } from '@playwright/test';
import { spawnServer } from '../helpers/spawn-server.js';

export const test = base.extend({
  server: [
    // eslint-disable-next-line no-empty-pattern
    async ({}, use) => {
      const server = await spawnServer();
      await use(server);
      await server.stop();
    },
    { scope: 'worker' },
  ],
  baseURL: async ({ server }, use) => use(server.url),
  consoleErrors: async ({ page }, use) => {
    const errors = [];
    page.on('console', (msg) => msg.type() === 'error' && errors.push(msg.text()));
    page.on('pageerror', (err) => errors.push(err.message));
    await use(errors);
  },
});

export { expect };
