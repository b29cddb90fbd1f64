/**
 * A headless-gl (WebGL 1) context for the GPU suite. A missing module or display
 * is a failure with a message that says how to fix it, never a skip.
 */
import { readFileSync } from 'node:fs';

/**
 * @param {number} width
 * @param {number} height
 */
export async function createHeadlessGl(width = 1, height = 1) {
  let createGl;
  try {
    ({ default: createGl } = await import('gl'));
  } catch (err) {
    throw new Error(
      `headless-gl (npm package "gl") is not installed or did not build: ${err.message}. ` +
        'Run the README test command (sh tools/setup-test.sh installs and builds it).',
      { cause: err },
    );
  }
  const gl = createGl(width, height, { preserveDrawingBuffer: true });
  if (!gl) {
    throw new Error(
      'headless-gl returned no WebGL context: it needs an X server. ' +
        'Run the GPU suite as `npm run test:gpu`, which wraps it in `xvfb-run -a`.',
    );
  }
  return gl;
}

/**
 * Reads a shader source from shaders/.
 * @param {string} name  e.g. "copy.frag"
 */
export function shaderSource(name) {
  return readFileSync(new URL(`../../shaders/${name}`, import.meta.url), 'utf8');
}
