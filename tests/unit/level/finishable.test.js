/**
 * Every built-in hole can be finished: the planner (planner.js) finds shots
 * that hole out within par + 2 with the game's physics, and replaying them from
 * the tee on a fresh world holes out the same way. Holes of par 3 and more are
 * not aced by a straight putt at the cup.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { Worker } from 'node:worker_threads';
import { shooter } from './planner.js';
import { load } from './svg.js';

const classic = new URL('../../../levels/classic/', import.meta.url);
const course = JSON.parse(readFileSync(new URL('course.json', classic), 'utf8'));

/** @returns {Promise<{ holed: boolean, shots: number[][], simulated: number }>} */
function planInWorker(file, maxStrokes) {
  return new Promise((resolve, reject) => {
    const worker = new Worker(new URL('./planner-worker.js', import.meta.url), {
      workerData: { file: fileURLToPath(new URL(file, classic)), maxStrokes },
    });
    worker.once('message', resolve);
    worker.once('error', reject);
    worker.once('exit', (code) => code !== 0 && reject(new Error(`planner exited with ${code}`)));
  });
}

describe.each(course.holes.map((h) => [h.file, h.par]))('%s (par %d)', (file, par) => {
  const level = load(readFileSync(new URL(file, classic)), { fileName: file });

  test(`holes out within par + 2 with the game's physics`, async () => {
    expect(level.ok).toBe(true);
    const found = await planInWorker(file, par + 2);
    expect(found.holed).toBe(true);
    expect(found.shots.length).toBeLessThanOrEqual(par + 2);

    const { tee, shoot } = shooter(level);
    let at = { ...tee };
    let strokes = 0;
    let last = null;
    for (const shot of found.shots) {
      last = shoot(at, shot);
      const penalty = last.outcome === 'water' || last.outcome === 'out';
      strokes += penalty ? 2 : 1;
      if (!penalty) at = { x: last.x, y: last.y };
    }
    expect(last.outcome).toBe('holed');
    expect(strokes).toBeLessThanOrEqual(par + 2);
  }, 60000);

  if (par >= 3) {
    test('cannot be aced by a straight putt at the cup', () => {
      const { tee, shoot } = shooter(level);
      const dx = level.cup.x - tee.x;
      const dy = level.cup.y - tee.y;
      const d = Math.hypot(dx, dy);
      for (let p = 1; p <= 25; p += 1) {
        expect(shoot(tee, [((dx / d) * p) / 25, ((dy / d) * p) / 25]).outcome).not.toBe('holed');
      }
    });
  }
});
