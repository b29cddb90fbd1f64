import { test, expect } from './fixtures.js';

test('the home page loads from the real server, reports it healthy and resolves its import map', async ({
  page,
  consoleErrors,
}) => {
  await page.goto('/');
  await expect(page).toHaveTitle('Flagstick');
  const status = page.getByTestId('server-status');
  await expect(status).toHaveText(/Server ok, version \d+\.\d+\.\d+/);
  // The page's own modules import shared/ through the import map (allowed by its CSP hash).
  await expect(status).toHaveAttribute('data-protocol', /^\d+$/);
  // Every control has an accessible name.
  await expect(page.getByLabel('Your name')).toHaveAttribute('data-testid', 'player-name');
  await expect(page.getByLabel('Room code')).toHaveAttribute('data-testid', 'join-code');
  await expect(page.getByRole('button', { name: 'Create room' })).toHaveAttribute(
    'data-testid',
    'create-room',
  );
  await expect(page.getByRole('button', { name: 'Join' })).toHaveAttribute(
    'data-testid',
    'join-button',
  );

  // The bare specifiers resolve in the page: three, shared/, svg-path-parser with the
  // same API Node sees, and the CSS parser (whose parser imports its tokenizer by name).
  const resolved = await page.evaluate(async () => {
    const three = await import('three');
    const gpu = await import('@shared/gpu/gl-compute.js');
    const protocol = await import('@shared/protocol.js');
    const { default: pathParser } = await import('svg-path-parser');
    const { tokenize } = await import('@csstools/css-tokenizer');
    const { parseListOfComponentValues } = await import('@csstools/css-parser-algorithms');
    return {
      three: three.REVISION,
      gpu: gpu.GlComputeError.name,
      ws: protocol.WS_PATH,
      path: pathParser.parseSVG('M0 0l10 10z'),
      css: parseListOfComponentValues(tokenize({ css: 'a{b:c}' })).length,
    };
  });
  expect(resolved).toMatchObject({
    three: expect.stringMatching(/^\d+$/),
    gpu: 'GlComputeError',
    ws: '/ws',
    css: 2,
  });
  expect(resolved.path.map((c) => c.code)).toEqual(['M', 'l', 'Z']);
  expect(resolved.path[1]).toMatchObject({ relative: true, x: 10, y: 10 });

  // The form says what is wrong, in words, before anything is sent.
  await page.getByTestId('create-room').click();
  await expect(page.locator('#home-error')).toHaveText(/Enter your name/);
  await page.getByTestId('player-name').fill('Ada');
  await page.getByTestId('join-code').fill('abc');
  await page.getByTestId('join-button').click();
  await expect(page.locator('#home-error')).toHaveText(/6 letters and digits/);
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
