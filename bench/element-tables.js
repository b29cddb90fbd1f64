/**
 * The tables of the course elements' cost and error against dt, shared by
 * `npm run bench:elements` (bench/elements.js) and `npm run bench:physics` (bench/physics.js):
 * a kind of random arena (tests/fixtures/physics/arenas.js), its reference solution, and the
 * swept solver at dt = 1/30 ... 1/960: CPU microseconds per simulated second (least of
 * `rounds` rounds, each at least 25 ms, after an untimed run) and the largest distance from the
 * reference's end over the shots that can be compared to their end, relative to the arena.
 */
import { createWorld, simulateShot } from '../shared/physics/index.js';
import { referenceShot } from './physics-reference.js';
import { slopeReferenceShot } from './slope-reference.js';
import {
  ARENA_SIZE,
  bumperArena,
  comparableContacts,
  oneWayArena,
  slopeArena,
  teleportArena,
} from '../tests/fixtures/physics/arenas.js';

export const DTS = [1 / 30, 1 / 60, 1 / 120, 1 / 240, 1 / 480, 1 / 960];

/** CPU milliseconds of `fn`, repeated until a round has taken at least 25 ms, per repeat. */
export function cpuMs(fn) {
  const start = process.cpuUsage();
  let repeats = 0;
  let used;
  do {
    fn();
    repeats += 1;
    const u = process.cpuUsage(start);
    used = (u.user + u.system) / 1000;
  } while (used < 25);
  return used / repeats;
}

/**
 * Each element's table: bumpers, teleporters and one-way walls against the event-driven
 * reference (shots of at most 20 contacts, none on a wall's end, that it finished), slopes
 * against the ODE reference (every shot it solves; it refuses a crease).
 * @param {{ arenas: number, rounds: number }} options
 */
export function elementTables({ arenas, rounds }) {
  /** @param {any} ref */
  const flat = (ref) =>
    ref.outcome !== 'events' && comparableContacts(ref, 20) === ref.contacts.length;
  return [
    table('bumpers', bumperArena, 1000, 2, referenceShot, flat, { arenas, rounds }),
    table('teleporters', teleportArena, 5000, 6, referenceShot, flat, { arenas, rounds }),
    table('one-way walls', oneWayArena, 9000, 4, referenceShot, flat, { arenas, rounds }),
    table('slopes', slopeArena, 20000, 20, slopeReferenceShot, () => true, { arenas, rounds }),
  ];
}

/**
 * @param {string} label
 * @param {(seed: number) => { def: any, shot: any }} make
 * @param {number} seed0
 * @param {number} maxTimeS
 * @param {(def: any, shot: any, options: { maxTimeS: number }) => any} reference
 * @param {(ref: any) => boolean} comparable  whether a shot is compared to its end
 * @param {{ arenas: number, rounds: number }} options
 */
function table(label, make, seed0, maxTimeS, reference, comparable, { arenas, rounds }) {
  const cases = [];
  const refs = [];
  for (let seed = seed0; cases.length < arenas; seed++) {
    const c = make(seed);
    let ref;
    try {
      ref = reference(c.def, c.shot, { maxTimeS });
    } catch {
      continue;
    }
    cases.push(c);
    refs.push(ref);
  }
  const whole = refs.map(comparable);
  // Every configuration run once untimed first, so that no row pays the compilation.
  const measure = () =>
    DTS.map((dtS) => {
      let error = 0;
      let simulated = 0;
      const worlds = cases.map(({ def }) => createWorld(def));
      const run = () => {
        simulated = 0;
        cases.forEach(({ shot }, i) => {
          const r = simulateShot(worlds[i], shot, { dtS, maxTimeS });
          simulated += r.t;
          if (whole[i]) {
            error = Math.max(error, Math.hypot(r.x - refs[i].x, r.y - refs[i].y) / ARENA_SIZE);
          }
        });
      };
      run();
      let ms = Infinity;
      for (let round = 0; round < rounds; round++) ms = Math.min(ms, cpuMs(run));
      return { dtS, usPerS: (ms * 1000) / simulated, error };
    });
  measure();
  const rows = measure();
  return { label, rows, arenas: cases.length, compared: whole.filter(Boolean).length };
}

/**
 * The Markdown of one element's table.
 * @param {ReturnType<typeof table>} t
 * @param {Map<number, number>} [wallsOnly]  the walls-only swept cost per dt, for the ratio
 */
export function elementMarkdown({ label, rows, arenas, compared }, wallsOnly) {
  const what =
    label === 'slopes'
      ? `the error is over the ${compared} shots the ODE reference (bench/slope-reference.js) solved`
      : `the error is over the ${compared} shots compared to their end (at most 20 contacts, none on a wall's end, finished by the reference)`;
  const ratio = wallsOnly !== undefined;
  return [
    `${arenas} random arenas (tests/fixtures/physics/arenas.js); ${what}.`,
    '',
    ratio
      ? '| dt (s) | CPU µs per simulated s | walls-only µs per simulated s | ratio | largest error / arena size |'
      : '| dt (s) | CPU µs per simulated s | largest error / arena size |',
    ratio
      ? '| ------ | ---------------------- | ----------------------------- | ----- | -------------------------- |'
      : '| ------ | ---------------------- | -------------------------- |',
    ...rows.map((r) => {
      const dt = `1/${Math.round(1 / r.dtS)}`;
      const err = r.error.toExponential(1);
      if (!ratio) return `| ${dt} | ${r.usPerS.toFixed(1)} | ${err} |`;
      const base = /** @type {number} */ (wallsOnly.get(r.dtS));
      return `| ${dt} | ${r.usPerS.toFixed(1)} | ${base.toFixed(1)} | ${(r.usPerS / base).toFixed(1)} | ${err} |`;
    }),
    '',
  ];
}
