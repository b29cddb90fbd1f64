/**
 * Helpers for game tests against the real server: start it on the fixture course, aim a
 * shot at the cup, and check every shot's replay against the server's result.
 */
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { spawnServer } from '../../helpers/spawn-server.js';
import { createWorld, simulateShot } from '../../../shared/physics/index.js';

export const FIXTURE_LEVELS = fileURLToPath(new URL('../fixtures/levels/', import.meta.url));

/**
 * The real server (`node server/index.js`) on the fixture course (2 short holes with a
 * fast-stopping green, data-roll-decel 120: "Straight",
 * then "Pond" with water above the line from tee to cup), with a fresh data directory.
 * @param {Record<string, string>} [env]
 * @param {{ dataDir?: string }} [options]  reuse a data directory (restarts)
 */
export async function startGameServer(env = {}, { dataDir } = {}) {
  const dir = dataDir ?? mkdtempSync(join(tmpdir(), 'flagstick-data-'));
  const server = await spawnServer({
    DATA_DIR: dir,
    LEVELS_DIR: FIXTURE_LEVELS,
    BETWEEN_HOLES_MS: '150',
    WS_MAX_PER_IP: '0',
    ROOMS_PER_IP_PER_MIN: '0',
    ...env,
  });
  return {
    ...server,
    dataDir: dir,
    async stop(signal) {
      const code = await server.stop(signal);
      if (!dataDir) rmSync(dir, { recursive: true, force: true });
      return code;
    },
  };
}

/**
 * The shot vector that rolls from `ball` straight into the cup, arriving at half the
 * capture speed: v0² = v_entry² + 2 a d (constant deceleration a over the distance d to
 * the cup's edge). Only for holes with nothing between ball and cup.
 * @param {{ x: number, y: number }} ball
 * @param {any} hole  a Hole object of the protocol
 */
export function aimAt(ball, hole) {
  const { cup, rollDecelPerS2, captureSpeed } = hole.world;
  const dx = cup.x - ball.x;
  const dy = cup.y - ball.y;
  const distance = Math.sqrt(dx * dx + dy * dy);
  const entry = captureSpeed / 2;
  const v0 = Math.sqrt(entry * entry + 2 * rollDecelPerS2 * Math.max(0, distance - cup.r));
  const scale = v0 / hole.maxShotSpeed / distance;
  return { vx: dx * scale, vy: dy * scale };
}

/**
 * The shot vector straight at the cup from `ball` that stops a third of the way there, on a
 * green with nothing in between: v0² = 2 a d / 3.
 * @param {{ x: number, y: number }} ball
 * @param {any} hole  a Hole object of the protocol
 */
export function shortOf(ball, hole) {
  const { cup, rollDecelPerS2 } = hole.world;
  const dx = cup.x - ball.x;
  const dy = cup.y - ball.y;
  const distance = Math.sqrt(dx * dx + dy * dy);
  const scale = Math.sqrt((2 * rollDecelPerS2 * distance) / 3) / hole.maxShotSpeed / distance;
  return { vx: dx * scale, vy: dy * scale };
}

/** A short putt that stops well short of the cup, for straight holes. */
export const SHORT = { vx: 0.2, vy: 0 };

/** Into the pond of the "Pond" hole, from the tee. */
export const INTO_POND = { vx: 0.6, vy: -0.4 };

/**
 * Replays every `shot` a client receives with shared/physics, the way a browser does, and
 * records whether the server's `shotResult` agreed.
 * @param {Awaited<ReturnType<typeof import('./ws-client.js').connect>>} client
 */
export function replayChecker(client) {
  let hole = null;
  let world = null;
  const predicted = new Map();
  const checks = [];
  client.ws.on('message', (data) => {
    const msg = JSON.parse(data.toString());
    if (msg.type === 'welcome' || msg.type === 'snapshot') hole = msg.room.hole;
    if (msg.type === 'holeStart') hole = msg.hole;
    if ((msg.type === 'welcome' || msg.type === 'holeStart' || msg.type === 'snapshot') && hole) {
      world = createWorld(hole.world);
    }
    if (msg.type === 'shot' && world) {
      const { start, velocity } = msg.shot;
      const result = simulateShot(
        world,
        { x: start.x, y: start.y, vx: velocity.vx, vy: velocity.vy },
        { dtS: hole.dtS, maxTimeS: hole.maxTimeS, record: false },
      );
      predicted.set(msg.shot.shotId, result);
    }
    if (msg.type === 'shotResult' && predicted.has(msg.shotId)) {
      const mine = predicted.get(msg.shotId);
      checks.push({
        shotId: msg.shotId,
        agrees: mine.hash === msg.hash && mine.outcome === msg.outcome,
      });
    }
  });
  return checks;
}
