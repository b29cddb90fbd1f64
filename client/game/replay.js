/**
 * The local replay of a hole's shots with the same deterministic physics the server
 * runs (shared/physics), built from the hole's `world` exactly as the server sent it
 * (docs/protocol.md: "Replaying a shot").
 *
 * A teleporter moves the ball within a step, so the trajectory recorded per step would draw
 * it sliding across the course between the step before and the step after; the jump is
 * written into the trajectory instead (`withJumps`): the ball reaches the entry, and is at the
 * exit at the same instant.
 */

/**
 * @typedef {((start: { x: number, y: number }, velocity: { vx: number, vy: number },
 *   startTick?: number) => any) & { movers: MoverPoses | null }} HoleReplay  one shot from
 *   its hole tick (startTick, default 0: the movers' clock); movers: null on a hole without
 *   any
 * @typedef {{ posesAt: (holeS: number) => Float64Array, stride: number }} MoverPoses  every
 *   mover's pose at a hole time, for drawing (course-view.js setMoverPoses), from the
 *   physics' own pose function (shared/physics moverPosesAt, POSE_STRIDE numbers a mover)
 */

/**
 * @param {{ world: object, dtS: number, maxTimeS: number }} hole  the protocol's Hole object
 * @returns {Promise<HoleReplay>}
 */
export async function createHoleReplay(hole) {
  // Loaded on first use: the lobby and upload screens never need the physics.
  const { createWorld, simulateShot, moverPosesAt, POSE_STRIDE } =
    await import('@shared/physics/index.js');
  const world = createWorld(hole.world);
  const jumps = /** @type {any} */ (hole.world).teleports?.length > 0;
  // The events (contacts, teleports, zone crossings) also say what the shot sounds like
  // (client/audio/sounds.js); they change nothing in the motion.
  const options = { dtS: hole.dtS, maxTimeS: hole.maxTimeS, record: true, events: true };
  const mv = world.movers;
  /** @type {MoverPoses | null} */
  const movers = mv ? { posesAt: (holeS) => moverPosesAt(mv, holeS), stride: POSE_STRIDE } : null;
  /** @type {(start: { x: number, y: number }, velocity: { vx: number, vy: number }, startTick?: number) => any} */
  const simulate = (start, velocity, startTick = 0) => {
    const result = simulateShot(
      world,
      { x: start.x, y: start.y, vx: velocity.vx, vy: velocity.vy },
      { ...options, startTick },
    );
    if (!jumps) return result;
    const teleports = result.events.filter((/** @type {any} */ e) => e.kind === 'teleport');
    return teleports.length === 0
      ? result
      : { ...result, trajectory: withJumps(result.trajectory, teleports) };
  };
  return Object.assign(simulate, { movers });
}

/**
 * A recorded trajectory ([t, x, y] per step) with each teleport written in as two points at
 * its time: the entry (where the ball was heading, from the step before, at the speed it
 * comes out with) and the exit. Pure.
 * @param {Float64Array | number[]} trajectory
 * @param {Array<{ t: number, x: number, y: number }>} teleports  in time order
 * @returns {number[]}
 */
export function withJumps(trajectory, teleports) {
  const out = Array.from(trajectory);
  let from = 0;
  for (const { t, x, y } of teleports) {
    // The first recorded step at or after the jump: the ball is past the exit there.
    let k = from;
    while (k < out.length / 3 && out[3 * k] < t) k++;
    if (k === 0 || k >= out.length / 3) continue;
    const [t0, x0, y0] = out.slice(3 * (k - 1), 3 * k);
    const [t1, x1, y1] = out.slice(3 * k, 3 * k + 3);
    // The velocity after the exit, which is the velocity before the entry.
    const after = t1 - t;
    const vx = after > 0 ? (x1 - x) / after : 0;
    const vy = after > 0 ? (y1 - y) / after : 0;
    const entry = [t, x0 + vx * (t - t0), y0 + vy * (t - t0)];
    out.splice(3 * k, 0, ...entry, t, x, y);
    from = k + 2;
  }
  return out;
}
