/**
 * shared/level: one Inkscape SVG file to a physics scene, and its artwork to a
 * safe display SVG. DOM-agnostic: pass the XML parser for the platform,
 *   Node:    import { parseXml } from './xml-xmldom.js';
 *   browser: import { parseXml } from './xml-dom.js';
 * The format is documented for designers in docs/levels.md.
 */
export { loadLevel } from './load.js';
export { sanitizeSvg, sanitizeDocument, LevelSanitizeError } from './sanitize.js';
export { CODES } from './problems.js';
export { ANIMATED_LAYERS } from './parse.js';
export { LIMITS, FLATTEN_TOLERANCE_RADII } from './limits.js';
export { SETTING_RANGES } from './settings.js';
