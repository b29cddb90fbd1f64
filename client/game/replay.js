/**
 * The local replay of a hole's shots with the same deterministic physics the server
 * runs (shared/physics), built from the hole's `world` exactly as the server sent it
 * (docs/protocol.md: "Replaying a shot").
 */

/**
 * @param {{ world: object, dtS: number, maxTimeS: number }} hole  the protocol's Hole object
 * @returns {Promise<(start: { x: number, y: number }, velocity: { vx: number, vy: number }) => any>}
 */
export async function createHoleReplay(hole) {
  // Loaded on first use: the lobby and upload screens never need the physics.
  const { createWorld, simulateShot } = await import('@shared/physics/index.js');
  const world = createWorld(hole.world);
  const options = { dtS: hole.dtS, maxTimeS: hole.maxTimeS, record: true };
  return (start, velocity) =>
    simulateShot(world, { x: start.x, y: start.y, vx: velocity.vx, vy: velocity.vy }, options);
}
