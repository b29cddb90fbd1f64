/**
 * The peers of bench/physics.js: planck.js 1.4.2 (a Box2D port) and matter-js 0.20, each set
 * up to simulate the model of docs/physics.md as well as it can, so that the comparison is
 * with each engine at its best rather than at its defaults:
 *
 * - one dynamic circle (fixed rotation, no friction, no damping) and static walls;
 * - the rolling deceleration applied before every step as a velocity change of a dt towards
 *   rest (neither engine has a constant deceleration; both integrate velocity before position,
 *   symplectic Euler), the ball stopped outright once its speed is at most a dt;
 * - planck: scene units scaled by SCALE (so the ball is 0.1 m and the courses about 10 m, the
 *   sizes Box2D is tuned for), walls as loop chains (ghost vertices, no bumps at joins) or
 *   single edges, the ball a bullet, restitution threshold 0 (Box2D treats slower impacts as
 *   inelastic, 1 m/s by default), and the ball's radius reduced by the edge skin
 *   (polygonRadius) and corrected for Box2D's time-of-impact target, so that contact happens
 *   at the model's distance r (SKIN_CORRECTION_SLOPS);
 * - matter-js: walls as thin static rectangles (matter has no segment shape) with the ball's
 *   radius reduced by half their thickness, the ball a 64-sided polygon (matter's circle),
 *   restitution on the ball (matter takes the larger of the pair) and the resting threshold
 *   lowered from 2 to 0.001 (below it matter treats impacts as resting, without bounce);
 *   matter recommends steps of at most 1/60 s, and runs the 1/30 s step anyway.
 * Only the bench uses these packages (devDependencies).
 */
import planck from 'planck';
import Matter from 'matter-js';

/** Metres per scene unit for planck. */
const SCALE = 0.02;
/**
 * Box2D's time of impact stops a bullet about 3 linear slops inside the skin, and its solver
 * pushes part of that back. Adding 1.5 slops to the skin-reduced radius makes planck bounce
 * at the model's distance r best across the six dts (calibrated on a head-on bounce between
 * parallel walls: errors of 0.2, 0.2, 0, 0, 0 and 0.4 scene units at dt = 1/30 ... 1/960,
 * against 0.9, 0.9, 0, 0.9, 0.75 and 0.4 with the skin alone).
 */
const SKIN_CORRECTION_SLOPS = 1.5;
/** Thickness of matter's wall rectangles, scene units. */
const MATTER_WALL = 0.5;
/** matter's velocities are per 1000/60 ms, whatever the step. */
const MATTER_BASE_S = 1 / 60;

/**
 * Groups a wall's segments into closed loops of consecutive segments (for chains), or null.
 * @param {number[][]} segments
 */
function asLoop(segments) {
  if (segments.length < 3) return null;
  for (let i = 0; i < segments.length; i++) {
    const a = segments[i];
    const b = segments[(i + 1) % segments.length];
    if (a[2] !== b[0] || a[3] !== b[1]) return null;
  }
  return segments.map((s) => [s[0], s[1]]);
}

/**
 * @typedef {{ walls: { segments: number[][] }[], radius: number, restitution: number,
 *   rollDecelPerS2: number }} PeerScene
 * @typedef {{ x: number, y: number, vx: number, vy: number, t: number, atRest: boolean }} PeerResult
 */

/**
 * planck.js: builds the world once per scene and returns a shot runner.
 * @param {PeerScene} scene
 */
export function planckRunner(scene) {
  planck.Settings.velocityThreshold = 0;
  const world = new planck.World({ gravity: planck.Vec2(0, 0) });
  const ground = world.createBody();
  for (const wall of scene.walls) {
    const loop = asLoop(wall.segments);
    if (loop) {
      const vertices = loop.map(([x, y]) => planck.Vec2(x * SCALE, y * SCALE));
      ground.createFixture(new planck.Chain(vertices, true), { friction: 0, restitution: 0 });
    } else {
      for (const [x1, y1, x2, y2] of wall.segments) {
        const edge = new planck.Edge(
          planck.Vec2(x1 * SCALE, y1 * SCALE),
          planck.Vec2(x2 * SCALE, y2 * SCALE),
        );
        ground.createFixture(edge, { friction: 0, restitution: 0 });
      }
    }
  }
  const ball = world.createBody({ type: 'dynamic', bullet: true, fixedRotation: true });
  const skin = planck.Settings.polygonRadius;
  ball.createFixture(
    new planck.Circle(
      scene.radius * SCALE - skin + SKIN_CORRECTION_SLOPS * planck.Settings.linearSlop,
    ),
    {
      density: 1,
      friction: 0,
      restitution: scene.restitution,
    },
  );
  ball.setLinearDamping(0);
  ball.setSleepingAllowed(false);
  const a = scene.rollDecelPerS2 * SCALE;

  /**
   * @param {{ x: number, y: number, vx: number, vy: number }} shot  scene units
   * @param {number} dtS
   * @param {number} maxTimeS
   * @returns {PeerResult}
   */
  return (shot, dtS, maxTimeS) => {
    ball.setTransform(planck.Vec2(shot.x * SCALE, shot.y * SCALE), 0);
    ball.setLinearVelocity(planck.Vec2(shot.vx * SCALE, shot.vy * SCALE));
    ball.setAwake(true);
    const steps = Math.ceil(maxTimeS / dtS - 1e-9);
    let t = 0;
    let atRest = false;
    for (let n = 0; n < steps; n++) {
      const v = ball.getLinearVelocity();
      const speed = Math.hypot(v.x, v.y);
      if (a > 0) {
        if (speed <= a * dtS) {
          ball.setLinearVelocity(planck.Vec2(0, 0));
          atRest = true;
          break;
        }
        const f = 1 - (a * dtS) / speed;
        ball.setLinearVelocity(planck.Vec2(v.x * f, v.y * f));
      }
      world.step(dtS, 8, 3);
      t = (n + 1) * dtS;
    }
    const p = ball.getPosition();
    const v = ball.getLinearVelocity();
    return { x: p.x / SCALE, y: p.y / SCALE, vx: v.x / SCALE, vy: v.y / SCALE, t, atRest };
  };
}

/**
 * matter-js: builds the engine once per scene and returns a shot runner.
 * @param {PeerScene} scene
 */
export function matterRunner(scene) {
  Matter.Resolver._restingThresh = 0.001;
  // matter warns once that steps above 16.667 ms are not recommended; the bench reports it.
  Matter.Common.logLevel = 0;
  const engine = Matter.Engine.create({ enableSleeping: false });
  engine.gravity.x = 0;
  engine.gravity.y = 0;
  engine.gravity.scale = 0;
  const walls = [];
  for (const wall of scene.walls) {
    for (const [x1, y1, x2, y2] of wall.segments) {
      const len = Math.hypot(x2 - x1, y2 - y1);
      walls.push(
        Matter.Bodies.rectangle((x1 + x2) / 2, (y1 + y2) / 2, len, MATTER_WALL, {
          isStatic: true,
          angle: Math.atan2(y2 - y1, x2 - x1),
          friction: 0,
          frictionStatic: 0,
          restitution: 0,
        }),
      );
    }
  }
  const ball = Matter.Bodies.circle(
    0,
    0,
    scene.radius - MATTER_WALL / 2,
    {
      restitution: scene.restitution,
      friction: 0,
      frictionStatic: 0,
      frictionAir: 0,
      inertia: Infinity,
    },
    64,
  );
  Matter.Composite.add(engine.world, [...walls, ball]);
  const a = scene.rollDecelPerS2;

  /**
   * @param {{ x: number, y: number, vx: number, vy: number }} shot
   * @param {number} dtS
   * @param {number} maxTimeS
   * @returns {PeerResult}
   */
  return (shot, dtS, maxTimeS) => {
    Matter.Body.setPosition(ball, { x: shot.x, y: shot.y });
    Matter.Body.setAngle(ball, 0);
    // The first update uses this delta; velocities are given per base delta.
    ball.deltaTime = dtS * 1000;
    Matter.Body.setVelocity(ball, { x: shot.vx * MATTER_BASE_S, y: shot.vy * MATTER_BASE_S });
    const steps = Math.ceil(maxTimeS / dtS - 1e-9);
    let t = 0;
    let atRest = false;
    for (let n = 0; n < steps; n++) {
      const v = Matter.Body.getVelocity(ball);
      const vx = v.x / MATTER_BASE_S;
      const vy = v.y / MATTER_BASE_S;
      const speed = Math.hypot(vx, vy);
      if (a > 0) {
        if (speed <= a * dtS) {
          Matter.Body.setVelocity(ball, { x: 0, y: 0 });
          atRest = true;
          break;
        }
        const f = 1 - (a * dtS) / speed;
        Matter.Body.setVelocity(ball, { x: vx * f * MATTER_BASE_S, y: vy * f * MATTER_BASE_S });
      }
      Matter.Engine.update(engine, dtS * 1000);
      t = (n + 1) * dtS;
    }
    const v = Matter.Body.getVelocity(ball);
    return {
      x: ball.position.x,
      y: ball.position.y,
      vx: v.x / MATTER_BASE_S,
      vy: v.y / MATTER_BASE_S,
      t,
      atRest,
    };
  };
}
