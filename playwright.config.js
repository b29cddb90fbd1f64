/**
 * Browser harness: Playwright driving Debian's Chromium (no browser download).
 * Each test file starts the real server on a free port (tests/e2e/fixtures.js).
 * A missing browser is a failure with a clear message, never a skip.
 */
import { defineConfig } from '@playwright/test';
import { existsSync } from 'node:fs';

const executablePath = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
if (!existsSync(executablePath)) {
  throw new Error(
    `Chromium not found at ${executablePath}. Install Debian's chromium ` +
      '(the README test command does it as root) or set CHROMIUM_PATH.',
  );
}

export default defineConfig({
  testDir: 'tests/e2e',
  testMatch: '**/*.spec.js',
  outputDir: 'test-results',
  timeout: 60_000,
  workers: 1,
  forbidOnly: true,
  reporter: [['list']],
  use: {
    browserName: 'chromium',
    launchOptions: {
      executablePath,
      // No --disable-gpu: without it headless Chromium offers WebGL 2 through
      // SwiftShader, with EXT_color_buffer_float, which the flag needs.
      args: [
        '--no-sandbox',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        '--no-first-run',
      ],
    },
  },
});
