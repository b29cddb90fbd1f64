/**
 * A hole of the Classic course as the server plays it, for the replay tests: its HoleDef
 * with the compiled world.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadLevel } from '../../../shared/level/index.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { holePhysics } from '../../../shared/game/world.js';
import { createWorld } from '../../../shared/physics/index.js';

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
