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
   * Movers (groups of the movers layer) in one hole. Every advance of the swept solver near a
   * mover measures the ball's gap to every mover segment (shared/physics/mover-contact.js), so
   * movers are bounded far below walls: a windmill is one mover of 4 to 16 segments.
   */
  maxMovers: 16,
  /** Segments of all movers together (they count towards maxSegments too). */
  maxMoverSegments: 256,
  /**
   * Nesting of brackets, blocks and functions in CSS: a <style> sheet, a style attribute, a
   * presentation attribute (`@media all { rect { fill: rgb(0 0 0) } }` is 3). Inkscape writes
   * 2 at most. Bounds the recursion of the CSS parser and of every walk over its tree, so the
   * answer never depends on a thread's stack size (STYLE_TOO_DEEP).
   */
  maxCssDepth: 32,

  // The render budget of the artwork (docs/levels.md, "Render budget"). Paint times are
  // Chromium's on the reference machine, measured by `npm run bench:render` (docs/bench/
  // levels.md, "Render budget"): "px" are pixels of the page drawn at full size, fitted into a
  // 1920 × 1080 screen (RENDER_COSTS.referenceWidthPx), where the game draws it.
  /**
   * Estimated paint time of the whole artwork at full size, ms (RENDER_COSTS says what each
   * object costs). The estimate is meant as an upper bound, about a quarter above what Chromium
   * takes, but one mix of everything measured 177 ms of CPU against 144 estimated under a
   * budget of 150: at 140, artworks at the budget measure 60 to 165 ms, under the 183 ms of CPU
   * that 200 ms less one frame allows.
   */
  renderBudgetMs: 140,
  /** Primitives of one filter, feMergeNode inputs included (Inkscape's presets use up to 12). */
  maxFilterPrimitives: 16,
  /** Objects drawn with a filter, clones included: each is an offscreen layer (0.25 ms). */
  maxFilteredObjects: 64,
  /**
   * feGaussianBlur and feDropShadow stdDeviation, px at full size. Past about 40 px every 256 px
   * raster tile reads far beyond itself and the cost per pixel triples (RENDER_COSTS).
   */
  maxBlurPx: 128,
  /** feMorphology radius, px at full size: each pixel reads 2r neighbours twice. */
  maxMorphologyPx: 32,
  /** feConvolveMatrix kernel, order x times order y: 13 ns a pixel per entry (5 × 5 here). */
  maxConvolveKernel: 25,
  /**
   * feTurbulence numOctaves kept; more are lowered to this, with a warning. Octave k adds
   * noise of amplitude 2^-k, under one step of an 8-bit colour from the ninth on, so the
   * picture does not change; Chromium stops adding them at about the same count.
   */
  maxTurbulenceOctaves: 10,
  /** feDisplacementMap scale, px at full size (how far a pixel may read from). */
  maxDisplacementPx: 256,
  /** Patterns, masks, clip paths and markers drawn inside one another. */
  maxReferenceDepth: 4,
  /** Gradients and patterns inheriting from one another through href, links in a chain. */
  maxHrefChain: 8,
  /** Clones of clones (a <use> of a <use> ...), links in a chain. */
  maxCloneChain: 32,
  /** Stops of one gradient (each costs every object painted with it 0.25 µs). */
  maxGradientStops: 256,
  /**
   * Pixels of one embedded image, decoded whole before it is drawn: a million (1250 × 800)
   * take 65 ms to decode (RENDER_COSTS.imageDecodeNsPerPx), over half of what the budget
   * leaves beside the page itself.
   */
  maxImagePixels: 1_000_000,
});

/**
 * What painting costs, for the render budget: the CPU time Chromium's renderer, GPU and browser
 * processes spend painting an artwork the first time, on the reference machine at full size
 * (ms, or ns per px), each about a quarter above the larger of two runs of `npm run
 * bench:render` (docs/bench/levels.md, "Render budget"; measured figures in brackets), so the
 * estimate is an upper bound through the noise of a shared machine. Tables are [x, cost]
 * points, read by linear interpolation and held flat past their ends.
 */
export const RENDER_COSTS = Object.freeze({
  /** Full size: the page fitted into this screen, CSS px at a device pixel ratio of 1. */
  referenceWidthPx: 1920,
  referenceHeightPx: 1080,
  /** Any artwork: a minimal hole's, parsed, laid out, rasterized and shown (43 to 79 ms). */
  baseMs: 60,
  /** Every drawn element (shape, group, clone, text, image): parsed, styled, laid out (39 µs). */
  elementMs: 0.05,
  /** A character of path data (d, points), parsed into a path (0.34 µs). */
  pathDataCharMs: 0.00045,
  /** Covering a pixel with a fill or a stroke, ns per px of its box on the page (0.19). */
  areaNsPerPx: 0.25,
  /** A filled outline, ns per px of height each of its edges spans (66, 2000 edges). */
  fillEdgeNsPerPx: 85,
  /**
   * A stroked outline, ns per px of height each side of the stroke spans: 32 with round joins
   * or caps, 8.9 with miter or bevel joins; every stroke is charged as round.
   */
  strokeEdgeNsPerPx: 40,
  /**
   * A dash of a dashed stroke, ms: every dash is its own piece of outline (30 µs on a long
   * zigzag, 2.5 µs along rectangles). Counted up to Skia's own bound, a million dashes a path,
   * past which it draws none.
   */
  dashMs: 0.04,
  maxDashesPerPath: 1_000_000,
  /** The first text of an artwork: fonts looked up (11 ms). */
  textMs: 15,
  /** A character of text, shaped and drawn (1.1 µs alone; lines of text at the budget: 1.6). */
  characterMs: 0.002,
  /**
   * Each distinct character past Latin (U+024F): the default font may lack it, and a font
   * that has it is looked up (fontconfig, in the browser process), and many scripts are shaped
   * by rules of their own: 0.08 to 0.14 ms of CPU each, one character from each of 190 Unicode
   * blocks or 1700 from U+0400 on. Charged twice that: the renderer waits for those lookups,
   * and at 0.15 an artwork of them at the budget took 151 ms of CPU but 272 ms to paint on a
   * quiet machine...
   */
  fallbackCharacterMs: 0.3,
  /**
   * ...but CJK ideographs, kana and Hangul syllables share one font each (1500: 2 ms; yet
   * lines of 8000 distinct ideographs at 0.005 took 100 ms more than a blank page).
   */
  cjkCharacterMs: 0.01,
  /** Glyphs larger than this (px) are drawn as paths each time (64 px and less: no cost)... */
  glyphCachePx: 64,
  /** ...at this cost per px of their size, ns (405 and 882 at 128 px, 150 to 180 above). */
  glyphNsPerFontPx: 1000,
  /** An object painted with a gradient (24 µs), and each stop of that gradient (0.42 µs). */
  gradientMs: 0.03,
  gradientStopMs: 0.00055,
  /** An object painted with a pattern (56 µs; its tile's content is charged too). */
  patternMs: 0.07,
  /** A marker drawn at one vertex (31 µs; its content is charged too). */
  markerMs: 0.04,
  /** A clipped object (38 µs; the clip path's content is charged too). */
  clipMs: 0.05,
  /** The first mask of an artwork (1, 6 and 11 ms in three runs). */
  maskSetupMs: 12,
  /** A masked object (91 µs), and each px of its mask region, ns (3.2); its content too. */
  maskMs: 0.12,
  maskNsPerPx: 4.5,
  /** Each px of a mask drawn inside another mask's content, ns (45, 67): redrawn per tile. */
  nestedMaskNsPerPx: 80,
  /** A group drawn as a layer (opacity, blending): 32 µs, and each px of it, ns (0.69). */
  layerMs: 0.04,
  layerNsPerPx: 0.9,
  /** Decoding an embedded image, ns per image pixel (PNG, 50; JPEG and WebP are faster). */
  imageDecodeNsPerPx: 65,
  /** An object drawn with a filter: its offscreen layer (0.25 ms), and each px of its region. */
  filterMs: 0.32,
  filterNsPerPx: 5,
  /**
   * Filter primitives, ns per px of the filter region on the page (measured over the whole
   * page, less the layer's 5): a number, or a table against what drives the cost (px at full
   * size, or a count).
   */
  primitiveNsPerPx: /** @type {Readonly<Record<string, number | [number, number][]>>} */ ({
    /** Against stdDeviation in px (41, 74, 131, 269, 468): past ~40 px each tile reads far. */
    feGaussianBlur: [
      [0, 50],
      [20, 90],
      [40, 165],
      [80, 340],
      [128, 590],
    ],
    /** Against the radius in px (69, 144, 221, 376, 451 at 1, 5, 10, 20, 32). */
    feMorphology: [
      [0, 60],
      [1, 90],
      [5, 185],
      [10, 285],
      [20, 470],
      [32, 570],
    ],
    /** Against the kernel's entries, order x × order y (213 at 3 × 3, 392 at 5 × 5). */
    feConvolveMatrix: [
      [1, 40],
      [9, 265],
      [25, 490],
    ],
    /** Against numOctaves (35, 57, 78, 102 at 1, 4, 8, 10); baseFrequency changes nothing. */
    feTurbulence: [
      [1, 45],
      [4, 70],
      [10, 130],
    ],
    /** Against the scale in px (41 at 8 px, 74 at 256 px, beside the turbulence). */
    feDisplacementMap: [
      [0, 60],
      [256, 100],
    ],
    /** Against the inputs, feMergeNode children (49 at 10). */
    feMerge: [
      [0, 5],
      [10, 60],
    ],
    /** Beside its blur (100 with an 8 px blur). */
    feDropShadow: 55,
    feDiffuseLighting: 105,
    feSpecularLighting: 120,
    feOffset: 25,
    feFlood: 25,
    feColorMatrix: 35,
    feComponentTransfer: 28,
    feComposite: 65,
    feBlend: 45,
    feTile: 10,
  }),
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
