/**
 * The shader files the flag needs, and one loader for them. The text lives only in
 * shaders/; the caller says how to read a file: from disk in Node
 * (`(name) => readFileSync(new URL(`../shaders/${name}`, import.meta.url), 'utf8')`),
 * by `fetch('/shaders/' + name)` in the browser.
 */
import { KERNEL_SHADERS } from './passes.js';

/** The full-screen vertex shader every compute pass uses. */
export const QUAD_VERTEX_SHADER = 'quad.vert';

/** Copies a texture texel for texel (the three.js backend uploads state through it). */
export const COPY_SHADER = 'copy.frag';

/** The flag's drawing shaders: positions and normals from the state textures. */
export const RENDER_SHADERS = Object.freeze({ vertex: 'flag.vert', fragment: 'flag.frag' });

/** What a compute backend needs: the quad and every kernel. */
export const COMPUTE_SHADER_FILES = Object.freeze([
  QUAD_VERTEX_SHADER,
  ...new Set(Object.values(KERNEL_SHADERS)),
]);

/** Every file, each once: compute, upload and drawing. */
export const FLAG_SHADER_FILES = Object.freeze([
  ...COMPUTE_SHADER_FILES,
  COPY_SHADER,
  RENDER_SHADERS.vertex,
  RENDER_SHADERS.fragment,
]);

/**
 * Reads the flag's shaders.
 * @param {(name: string) => string | Promise<string>} readText
 * @param {ReadonlyArray<string>} [files]  which (default: all of them)
 * @returns {Promise<Record<string, string>>}  file name -> GLSL ES 1.00 source
 */
export async function loadFlagShaders(readText, files = FLAG_SHADER_FILES) {
  const entries = await Promise.all(files.map(async (name) => [name, await readText(name)]));
  return Object.fromEntries(entries);
}
