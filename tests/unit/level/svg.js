/**
 * Builders for small level files, shared by the level tests. A hole built with
 * no arguments is valid: a 400 × 200 page, a walled rectangle, tee and cup.
 */
import { loadLevel } from '../../../shared/level/index.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';

export const INKSCAPE_NS = 'http://www.inkscape.org/namespaces/inkscape';

/**
 * An Inkscape layer.
 * @param {string} label
 * @param {string} content
 * @param {string} [attrs]  extra attributes
 */
export function layer(label, content, attrs = '') {
  return `<g inkscape:groupmode="layer" inkscape:label="${label}" ${attrs}>${content}</g>`;
}

export const WALLS = '<rect id="border" x="10" y="10" width="380" height="180"/>';
export const TEE = '<circle id="tee" cx="50" cy="100" r="5"/>';
export const CUP = '<circle id="cup" cx="350" cy="100" r="8"/>';

/**
 * @param {{ walls?: string, tee?: string, cup?: string, layers?: string, root?: string,
 *   head?: string, viewBox?: string, title?: string | null }} [parts]
 */
export function hole(parts = {}) {
  const {
    walls = WALLS,
    tee = TEE,
    cup = CUP,
    layers = '',
    root = '',
    head = '',
    viewBox = '0 0 400 200',
    title = 'Test hole',
  } = parts;
  return `<?xml version="1.0" encoding="UTF-8"?>
${head}<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="${INKSCAPE_NS}" xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd" xmlns:xlink="http://www.w3.org/1999/xlink" viewBox="${viewBox}" id="svg1" ${root}>
${title === null ? '' : `<title>${title}</title>`}
${walls === null ? '' : layer('walls', walls, 'id="layer-walls"')}
${tee === null ? '' : layer('tee', tee, 'id="layer-tee"')}
${cup === null ? '' : layer('cup', cup, 'id="layer-cup"')}
${layers}
</svg>`;
}

/**
 * @param {unknown} input
 * @param {object} [options]
 */
export function load(input, options = {}) {
  return loadLevel(input, { parseXml, fileName: 'test.svg', ...options });
}

/** @param {{ errors: { code: string }[] }} level */
export const errorCodes = (level) => level.errors.map((e) => e.code);
/** @param {{ warnings: { code: string }[] }} level */
export const warningCodes = (level) => level.warnings.map((e) => e.code);

/** All wall segments of a level, flattened into one list. */
export const allSegments = (level) => level.walls.flatMap((w) => w.segments);
