import { test, expect } from './fixtures.js';

test('the home page loads from the real server and reports it healthy', async ({
  page,
  consoleErrors,
}) => {
  await page.goto('/');
  await expect(page).toHaveTitle('Flagstick');
  const status = page.getByTestId('server-status');
  await expect(status).toHaveText(/Server ok, version \d+\.\d+\.\d+/);
  // The import map (allowed by its CSP hash) resolved both bare specifiers.
  await expect(status).toHaveAttribute('data-three', /^\d+$/);
  await expect(status).toHaveAttribute('data-shared', 'GlComputeError');
  expect(consoleErrors).toEqual([]);
});

test('the browser offers WebGL 2 with float render targets', async ({ page }) => {
  await page.goto('/');
  const caps = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    return {
      webgl2: !!gl,
      colorBufferFloat: !!gl?.getExtension('EXT_color_buffer_float'),
    };
  });
  expect(caps).toEqual({ webgl2: true, colorBufferFloat: true });
});

test('svg-path-parser loads in the browser as the same API Node sees', async ({ page }) => {
  await page.goto('/');
  const parsed = await page.evaluate(async () => {
    const { default: pathParser } = await import('svg-path-parser');
    return pathParser.parseSVG('M0 0l10 10z');
  });
  expect(parsed.map((c) => c.code)).toEqual(['M', 'l', 'Z']);
  expect(parsed[1]).toMatchObject({ relative: true, x: 10, y: 10 });
});
