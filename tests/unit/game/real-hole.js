/**
 * A hole of the Classic course as the server plays it, for the replay tests: its HoleDef
 * with the compiled world, and a room (tests/unit/server/fake-room-deps.js) that plays it with
 * the real physics and keeps nowhere the replays it makes, only collects them.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadLevel } from '../../../shared/level/index.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { holePhysics } from '../../../shared/game/world.js';
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { makeRoom } from '../server/fake-room-deps.js';

export const CLASSIC = fileURLToPath(new URL('../../../levels/classic/', import.meta.url));

/** @param {string} name  a file of levels/classic/ */
export const classicFile = (name) => join(CLASSIC, name);

/** @param {string} name  a file of levels/classic/ */
export function realHole(name) {
  const level = loadLevel(readFileSync(classicFile(name)), { parseXml, fileName: name });
  const physics = holePhysics(level);
  return {
    levelId: `classic-${name}`,
    name: level.name,
    par: level.par,
    physics,
    world: createWorld(physics.world),
  };
}

/**
 * A room whose course is that one hole, simulated with the real physics; every hole's end
 * gives its replay to `replays` and keeps it nowhere (the hole's end names no replay).
 * @param {string} name  a file of levels/classic/
 */
export function roomOnRealHole(name) {
  const def = realHole(name);
  /** @type {any[]} */
  const replays = [];
  const { room, clock } = makeRoom({
    course: { id: null, name: 'Real', holes: [def] },
    simulate: simulateShot,
    onReplay: (/** @type {any} */ replay) => {
      replays.push(replay);
      return null;
    },
  });
  return { def, room, clock, replays };
}
