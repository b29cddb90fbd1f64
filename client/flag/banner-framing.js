/**
 * What the game's banner simulates and how its camera frames it: the cloth's grid, the cap
 * on the wind's heading and the camera's field of view and spans. Apart from banner.js, so
 * that the framing test (tests/unit/flag/banner-framing.test.js) runs the same numbers on
 * the CPU cloth without three.js. See docs/flag.md, "The banner".
 */

/** The banner's cloth: coarser than the lab's default, so it costs little beside the game. */
export const BANNER_GRID = Object.freeze({ cols: 24, rows: 16 });

/** The banner flies sideways: its wind's heading at most 45 degrees off the fly (banner-wind.js). */
export const BANNER_HEADING = Object.freeze({ maxHeadingDeg: 45 });

/**
 * The camera's framing: a narrow field of view [deg] and the spans it fits, in cloth
 * widths across and cloth heights up and down. The cloth is never cut off by the canvas's
 * edge: in the strongest wind the banner's cloth holds (windLimitMPerS with gusts of 1),
 * at any heading BANNER_HEADING lets through, no particle gets past 0.95 of the way from
 * the centre to an edge (the framing test measures it). The old framing, 30 degrees and
 * 1.15 x 1.6, took the cloth out of the picture.
 */
export const BANNER_FRAMING = Object.freeze({ fovDeg: 14, span: 1.3, heightSpan: 1.9 });
