/**
 * The built-in hole snapshots that the golden hashes run on (tests/fixtures/physics/
 * builtin-*.scene.json) must be the holes of levels/classic and levels/funfair as shared/level
 * loads them today,
 * with the game's physics: a change of a level file, the loader or the game's physics
 * defaults that the snapshots do not follow fails here, naming the hole, instead of leaving
 * the golden test guarding a course nobody plays. To follow it:
 * `node tests/fixtures/physics/snapshot-builtin.js`, then re-record the built-in golden cases.
 */
import { readdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { builtinScenes } from '../../fixtures/physics/builtin.js';
import { loadGolden } from '../../fixtures/physics/golden.js';
import { loadScene } from '../../fixtures/physics/scenes.js';

const fixtureDir = fileURLToPath(new URL('../../fixtures/physics/', import.meta.url));
const current = builtinScenes();

describe('the built-in hole snapshots', () => {
  test('there is one for every hole of levels/classic and levels/funfair, and no other', () => {
    const snapshots = readdirSync(fixtureDir)
      .filter((f) => /^builtin-.*\.scene\.json$/.test(f))
      .map((f) => f.replace(/\.scene\.json$/, ''))
      .sort();
    expect(snapshots).toEqual(current.map((h) => h.name).sort());
    expect(current.filter((h) => h.course === 'classic')).toHaveLength(9);
    expect(current.filter((h) => h.course === 'funfair')).toHaveLength(11);
  });

  test.each(current.map((h) => [h.file, h]))(
    '%s: the snapshot is what shared/level and the game make of it now',
    (_file, hole) => {
      // Through JSON, as the snapshot was written.
      expect(loadScene(hole.name)).toEqual(JSON.parse(JSON.stringify(hole.scene)));
    },
  );

  test('each built-in hole has a golden case for each solver that plays it', () => {
    // The discrete solver has no slopes (docs/physics.md), so Funfair is golden for the
    // swept solver, the game's.
    const golden = loadGolden();
    for (const { name, course } of current) {
      for (const solver of course === 'classic' ? ['swept', 'discrete'] : ['swept']) {
        expect(golden.cases.filter((c) => c.scene === name && c.solver === solver)).toHaveLength(1);
      }
    }
  });
});
