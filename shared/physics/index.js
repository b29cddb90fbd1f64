/**
 * shared/physics: one ball against static walls, deterministic, in the level's own units.
 * The server (authority) and the client (replay) use only this module. See docs/physics.md.
 *
 *   const world = createWorld({ segments, radius, restitution, rollDecelPerS2, captureSpeed,
 *                               cup, zones, sandDecelMultiplier, bounds, solver, movers });
 *   const result = simulateShot(world, { x, y, vx, vy }, { dtS, maxTimeS, record, startTick });
 *   result.hash === hashState(result);
 */
export { createWorld } from './world.js';
export { simulateShot, MAX_STEPS } from './shot.js';
export { hashState } from './hash.js';
export { PhysicsDefinitionError } from './errors.js';
export { DEFAULTS, SOLVERS, ZONE_KINDS } from './definition.js';
export { MAX_CONTACTS, OUTCOMES } from './state.js';
// The movers at a hole time, for drawing: moverSegmentsAt(world.movers, tS) (rows of
// segments), moverPosesAt(world.movers, tS) (each mover's rotation and translation).
export { moverPosesAt, moverSegmentsAt, POSE_STRIDE } from './movers.js';
