/**
 * The CI soak (issue 3): 10^4 random shots in the closed courses, a tenth of them in the mover
 * holes (issue 16) at random ticks of the hole clock, 0 escapes, 0 NaN, 0 penetrations, and a
 * mover inside the ball at the end only where docs/physics.md allows it; 1,000 fast shots in
 * each kind of element arena (issue 13), never out of its box; and 3,300 from the tees of the
 * Funfair course (every element, slopes included). The 10^6-shot soak is
 * bench/physics-soak.js.
 */
import { readFileSync } from 'node:fs';
import { MOVER_SHARE, runHoleSoak, runSoak } from '../../fixtures/physics/soak.js';
import { COURSES, loadScene, MOVER_COURSES } from '../../fixtures/physics/scenes.js';
import { MOVER_HOLES } from '../../fixtures/physics/level-scenes.js';
import { loadLevel } from '../../../shared/level/index.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { builtinScenes } from '../../fixtures/physics/builtin.js';
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { bumperArena, oneWayArena, teleportArena } from '../../fixtures/physics/arenas.js';
import { rng } from '../../fixtures/random.js';

describe('the soak', () => {
  test('swept: 10^4 random shots at up to 3000 units/s, a tenth in the mover holes: 0 escapes, 0 NaN, 0 penetrations', () => {
    // The three coarser dts and 4 s per shot keep it to about 2 million steps; the bench soak
    // runs all six dts for 8 s each.
    const stats = runSoak({ shots: 10000, seed: 1, dts: [1 / 30, 1 / 60, 1 / 120], maxTimeS: 4 });
    expect(stats.shots).toBe(10000);
    expect(stats.failures).toEqual([]);
    expect(stats).toMatchObject({ nan: 0, escapes: 0, penetrations: 0 });
    expect(Object.keys(stats.byCourse)).toEqual([...COURSES, ...MOVER_COURSES]);
    for (const name of MOVER_COURSES) {
      expect(stats.byCourse[name].shots).toBe((10000 * MOVER_SHARE) / MOVER_COURSES.length);
    }
    // Shots ended at rest, in water and on time, and the work budget was never hit in the
    // walls-only courses; in the mover holes, at most in one step in 50 (the pushed and
    // pinched balls of docs/physics.md; measured 95 of 77,487 steps at the windmill, 563 of
    // 70,791 at the gate, and 1.3% at the gate in the 10^6 soak's longer shots).
    expect(Object.keys(stats.outcomes)).toEqual(
      expect.arrayContaining(['rest', 'timeout', 'water', 'holed']),
    );
    for (const name of COURSES) expect(stats.byCourse[name].limitedSteps).toBe(0);
    for (const name of MOVER_COURSES) {
      const own = stats.byCourse[name];
      expect(own.contacts).toBeGreaterThan(own.shots);
      expect(own.limitedSteps).toBeLessThan(own.steps * 2e-2);
    }
    // A mover ended inside the ball only after a step out of its budget, in a shot that ran
    // to the time limit (the pass-through of docs/physics.md, "Limits"; measured 7 of the
    // 1,000 mover shots), never in one that came to rest.
    expect(stats.unexplainedMoverOverlaps).toBe(0);
    expect(stats.moverOverlaps).toBeLessThan(0.03 * 10000 * MOVER_SHARE);
  });

  test("the mover holes are closed rooms: every edge of the soak's enclosure is a wall of the level", () => {
    for (const name of MOVER_COURSES) {
      const hole = MOVER_HOLES[name];
      const path = new URL(`../../fixtures/levels/movers/${hole.file}`, import.meta.url);
      const level = loadLevel(readFileSync(path, 'utf8'), { parseXml, fileName: hole.file });
      const walls = level.walls.flatMap((w) => w.segments).map((seg) => seg.join(' '));
      const { enclosure } = loadScene(name);
      expect(enclosure).toHaveLength(4);
      enclosure.forEach((p, i) => {
        const q = enclosure[(i + 1) % enclosure.length];
        const edge = [...p, ...q].join(' ');
        const reversed = [...q, ...p].join(' ');
        expect(walls.includes(edge) || walls.includes(reversed)).toBe(true);
      });
      // And the movers stay inside it, so a ball they strike is counted where it ends.
      const { world } = loadScene(name);
      for (const m of world.movers) {
        for (const [x1, y1, x2, y2] of m.segments) {
          for (const [x, y] of [
            [x1, y1],
            [x2, y2],
          ]) {
            expect(x > 10 && x < 590 && y > 10 && y < 190).toBe(true);
          }
        }
      }
    }
  });

  test('discrete: 2,000 shots slower than r per step: 0 escapes, 0 NaN', () => {
    // The seed's algorithm detects a wall only while the ball is within r of it at the end of
    // a step, so it is soaked where it is meant to work (under r = 5 per 1/30 s step); it has
    // no movers, so only the walls-only courses.
    const stats = runSoak({ shots: 2000, seed: 2, solver: 'discrete', maxSpeed: 140 });
    expect(Object.keys(stats.byCourse)).toEqual([...COURSES]);
    expect(stats.nan).toBe(0);
    expect(stats.escapes).toBe(0);
  });
});

describe('the soak of the Funfair course', () => {
  test('3,300 shots from its eleven tees at up to 3000 units/s, the movers at random ticks: 0 escapes, 0 NaN, 0 penetrations', () => {
    const scenes = builtinScenes()
      .filter((h) => h.course === 'funfair')
      .map((h) => h.name);
    expect(scenes).toHaveLength(11);
    const stats = runHoleSoak({
      scenes,
      shots: 3300,
      seed: 3,
      dts: [1 / 30, 1 / 60, 1 / 120],
      maxTimeS: 4,
    });
    expect(stats.shots).toBe(3300);
    expect(stats.failures).toEqual([]);
    expect(stats).toMatchObject({ nan: 0, escapes: 0, penetrations: 0 });
    expect(stats.contacts).toBeGreaterThan(3300);
    expect(stats.limitedSteps).toBeLessThan(stats.steps * 1e-3);
  });
});

describe('the soak of the course elements', () => {
  // The element arenas (tests/fixtures/physics/arenas.js) at up to 3000 units/s, every
  // solver step of issue 3 in turn: the ball never leaves the 400 × 300 box, never comes
  // within r of its walls, and no number is ever NaN, whatever the bumpers (k up to 2, kicks),
  // teleporters and one-way walls do.
  const arenas = { bumpers: bumperArena, teleporters: teleportArena, 'one-way walls': oneWayArena };
  test.each(Object.keys(arenas))(
    '%s: 1,000 shots, never out of the box or within r of its walls, 0 NaN',
    (name) => {
      const random = rng(77);
      const dts = [1 / 30, 1 / 60, 1 / 120, 1 / 240, 1 / 480, 1 / 960];
      const bad = [];
      for (let i = 0; i < 1000; i++) {
        const { def, shot } = arenas[name](20000 + i);
        const angle = random() * 2 * Math.PI;
        const speed = random() * 3000;
        const fast = { ...shot, vx: speed * Math.cos(angle), vy: speed * Math.sin(angle) };
        const result = simulateShot(createWorld(def), fast, { dtS: dts[i % 6], maxTimeS: 3 });
        const numbers = [result.x, result.y, result.vx, result.vy, result.t];
        for (const c of result.contacts) numbers.push(c.t, c.x, c.y);
        const points = [result, ...result.contacts];
        const inside = points.every(
          (p) => p.x >= 5 - 1e-9 && p.x <= 395 + 1e-9 && p.y >= 5 - 1e-9 && p.y <= 295 + 1e-9,
        );
        if (!numbers.every(Number.isFinite) || !inside || result.outcome === 'out') {
          bad.push({ i, outcome: result.outcome, x: result.x, y: result.y });
        }
      }
      expect(bad).toEqual([]);
    },
  );
});
