/**
 * The zone kinds: one row each, the one home of what a kind of zone is, for the level
 * loader, the physics, the game rules and the protocol alike. Adding a hazard is a row here
 * and its behaviour in the physics (shared/physics/events.js and the solvers); nothing else
 * names a zone kind.
 *
 * A zone is a shape drawn in the layer named `layer`; the ball's centre is in it or not.
 * Where zones overlap, one that ends the shot wins; otherwise any that slows the ball does.
 */

/**
 * @typedef {object} ZoneKind
 * @property {string} name         the kind, as levels and worlds carry it (`zones[i].kind`)
 * @property {string} layer        the Inkscape layer its shapes are drawn in
 * @property {readonly string[]} misspellings  layer names that suggest this one (a warning)
 * @property {number} code         the physics' code of the kind (shared/physics/events.js)
 * @property {boolean} slows       it multiplies the rolling deceleration: by the shape's own
 *   `data-decel-multiplier` (shared/level/settings.js), else the world's sandDecelMultiplier
 * @property {string | null} outcome  the shot ends, with this outcome, when the centre enters
 * @property {number} penalty      strokes added when it ends the shot (the ball goes back to
 *   where the shot started)
 * @property {boolean} keepClear   the tee and the cup may not be inside it (validate.js)
 * @property {boolean} blocksRoute the route checks treat it as the end of a route (reach.js)
 * @property {boolean} pulls       it carries an acceleration g (a slope; docs/physics.md)
 */

/** @type {Readonly<Record<string, Readonly<ZoneKind>>>} */
export const ZONE_KIND = Object.freeze({
  sand: Object.freeze({
    name: 'sand',
    layer: 'sand',
    misspellings: Object.freeze(['bunker']),
    code: 1,
    slows: true,
    outcome: null,
    penalty: 0,
    keepClear: false,
    blocksRoute: false,
    pulls: false,
  }),
  water: Object.freeze({
    name: 'water',
    layer: 'water',
    misspellings: Object.freeze(['pond']),
    code: 2,
    slows: false,
    outcome: 'water',
    penalty: 1,
    keepClear: true,
    blocksRoute: true,
    pulls: false,
  }),
  slope: Object.freeze({
    name: 'slope',
    layer: 'slopes',
    misspellings: Object.freeze(['slope', 'hills', 'ramps']),
    code: 3,
    slows: true,
    outcome: null,
    penalty: 0,
    keepClear: false,
    blocksRoute: false,
    pulls: true,
  }),
});

/** The kinds, in the order levels list their layers. */
export const ZONE_KINDS = Object.freeze(Object.keys(ZONE_KIND));

/** The shot outcomes that zones give (the physics adds rest, holed, out and timeout). */
export const ZONE_OUTCOMES = Object.freeze(
  Object.values(ZONE_KIND).flatMap((k) => (k.outcome === null ? [] : [k.outcome])),
);

/**
 * @param {string} name
 * @returns {Readonly<ZoneKind> | null}
 */
export function zoneKind(name) {
  return Object.hasOwn(ZONE_KIND, name) ? ZONE_KIND[name] : null;
}
