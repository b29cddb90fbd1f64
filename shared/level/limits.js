/**
 * Limits on what one level file may contain. They bound the work the loader
 * does on hostile input (every check is linear in the file size) and are far
 * above what a hand-drawn hole needs: the built-in holes use under 5 % of each.
 */
export const LIMITS = Object.freeze({
  /** Raw file size, bytes (512 KiB), checked before anything is decoded or parsed. */
  maxBytes: 512 * 1024,
  /** Element nesting depth (the root <svg> is depth 1). */
  maxDepth: 64,
  /** Elements in the whole file. */
  maxElements: 20000,
  /**
   * Attributes of one element (Inkscape writes at most a few dozen). Bounds the DOM work per
   * element: in Chromium, walking an element's attributes is quadratic in their number.
   */
  maxAttributes: 256,
  /**
   * Pieces the gameplay outlines flatten to, all objects together (one per point: so it also
   * bounds wall segments plus zone vertices). Claimed before each curve's points are computed,
   * so it bounds the flattening work too.
   */
  maxSegments: 20000,
  /**
   * Characters of path data (`d`) in the gameplay layers, all paths together.
   * svg-path-parser reads about 3 µs per character, so this bounds tokenizing to
   * a fraction of a second; decoration paths are never tokenized.
   */
  maxPathChars: 65536,
  /** Absolute value of every coordinate, in root user units, after transforms. */
  maxCoordinate: 1e6,
  /**
   * Segments one curve or arc may flatten into; one that needs more to stay within the
   * tolerance is an error (CURVE_TOO_FINE), never a coarser outline.
   */
  maxSegmentsPerCurve: 4096,
  /**
   * Nesting of brackets, blocks and functions in CSS: a <style> sheet, a style attribute, a
   * presentation attribute (`@media all { rect { fill: rgb(0 0 0) } }` is 3). Inkscape writes
   * 2 at most. Bounds the recursion of the CSS parser and of every walk over its tree, so the
   * answer never depends on a thread's stack size (STYLE_TOO_DEEP).
   */
  maxCssDepth: 32,
});

/** Curves and arcs are flattened to within this many ball radii (the issue asks for r/20 or less). */
export const FLATTEN_TOLERANCE_RADII = 1 / 20;

/**
 * @param {Partial<typeof LIMITS>} [overrides]
 * @returns {typeof LIMITS}
 */
export function resolveLimits(overrides) {
  if (!overrides) return LIMITS;
  const merged = { ...LIMITS };
  for (const [key, value] of Object.entries(overrides)) {
    if (!(key in LIMITS)) throw new TypeError(`unknown level limit "${key}"`);
    if (typeof value !== 'number' || !(value > 0)) {
      throw new TypeError(`level limit "${key}" must be a positive number`);
    }
    /** @type {Record<string, number>} */ (merged)[key] = value;
  }
  return Object.freeze(merged);
}
