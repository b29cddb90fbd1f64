import { test, expect } from './fixtures.js';

test('the home page loads from the real server and reports it healthy', async ({
  page,
  consoleErrors,
}) => {
  await page.goto('/');
  await expect(page).toHaveTitle('Flagstick');
  const status = page.getByTestId('server-status');
  await expect(status).toHaveText(/Server ok, version \d+\.\d+\.\d+/);
  // The page's modules import shared/ through the import map (allowed by its CSP hash).
  await expect(status).toHaveAttribute('data-protocol', /^\d+$/);
  await expect(page.getByTestId('player-name')).toBeVisible();
  await expect(page.getByTestId('create-room')).toBeVisible();
  await expect(page.getByTestId('join-code')).toBeVisible();
  await expect(page.getByTestId('join-button')).toBeVisible();
  expect(consoleErrors).toEqual([]);
});

test('the import map resolves three and shared/ in the page', async ({ page, consoleErrors }) => {
  await page.goto('/');
  const resolved = await page.evaluate(async () => {
    const three = await import('three');
    const gpu = await import('@shared/gpu/gl-compute.js');
    const protocol = await import('@shared/protocol.js');
    return { three: three.REVISION, gpu: gpu.GlComputeError.name, ws: protocol.WS_PATH };
  });
  expect(resolved).toEqual({
    three: expect.stringMatching(/^\d+$/),
    gpu: 'GlComputeError',
    ws: '/ws',
  });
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

test('the home form says what is wrong with a missing name or a bad code', async ({
  page,
  consoleErrors,
}) => {
  await page.goto('/');
  await page.getByTestId('create-room').click();
  await expect(page.locator('#home-error')).toHaveText(/Enter your name/);
  await page.getByTestId('player-name').fill('Ada');
  await page.getByTestId('join-code').fill('abc');
  await page.getByTestId('join-button').click();
  await expect(page.locator('#home-error')).toHaveText(/6 letters and digits/);
  expect(consoleErrors).toEqual([]);
});
