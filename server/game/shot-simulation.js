/**
 * A shot the Match has planned (shared/game/match shotPlan: where it starts, its velocity,
 * the hole's step, the hole tick it starts at), simulated to its end in the hole's compiled world. The result is what
 * the `shot` event carries, so everyone who replays the log gets the server's answer.
 */

/**
 * @typedef {{ x: number, y: number, t: number, outcome: string, hash: string | null }} ShotResult
 */

/**
 * @param {(world: unknown, state: { x: number, y: number, vx: number, vy: number },
 *   options: { dtS: number, maxTimeS: number, record: boolean, startTick: number }) => any} simulate
 * @param {import('./course-info.js').HoleDef | undefined} def
 * @param {{ levelId: string, start: { x: number, y: number }, velocity: { vx: number, vy: number },
 *   dtS: number, maxTimeS: number, tick: number }} plan  tick: the hole tick it starts at (the
 *   movers' clock)
 * @returns {{ result: ShotResult, error: unknown }}  on a failure of the physics, the ball
 *   stays where it was (a failure must not take the room down) and `error` says why
 */
export function simulatePlannedShot(simulate, def, plan) {
  try {
    if (!def) throw new Error(`no world for level ${plan.levelId}`);
    const end = simulate(
      def.world,
      { x: plan.start.x, y: plan.start.y, vx: plan.velocity.vx, vy: plan.velocity.vy },
      { dtS: plan.dtS, maxTimeS: plan.maxTimeS, record: false, startTick: plan.tick },
    );
    const result = { x: end.x, y: end.y, t: end.t, outcome: end.outcome, hash: end.hash ?? null };
    return { result, error: null };
  } catch (error) {
    return {
      result: { x: plan.start.x, y: plan.start.y, t: 0, outcome: 'rest', hash: null },
      error,
    };
  }
}
