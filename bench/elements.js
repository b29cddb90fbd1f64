#!/usr/bin/env node
/**
 * The course elements of issue 13 measured: `npm run bench:elements` writes
 * docs/bench/elements.md.
 *
 * 1. What a hole without them pays: the swept solver's CPU time on the three walls-only
 *    fixture courses, this checkout against the commit before the elements (`--before REF`,
 *    default 8f4153c), whose shared/physics is loaded side by side from a temporary git
 *    worktree. Both run the same shots in interleaved rounds (process.cpuUsage, each round at
 *    least 25 ms), the least of each kept; the claim is their ratio, measured in one run, and
 *    the two must give the same results bit for bit.
 * 2. Each element's cost and error against dt: the random arenas of
 *    tests/fixtures/physics/arenas.js (bumpers, teleporters, one-way walls), the swept solver
 *    at dt = 1/30 ... 1/960: CPU microseconds per simulated second, and the largest distance
 *    from the independent reference's end (bench/physics-reference.js) over the shots all of
 *    whose contacts two exact solvers can be held to (arenas.js comparableContacts: none on a
 *    wall's end, at most 20) and that the reference finished, relative to the arena's size.
 *
 *   node bench/elements.js [--before REF] [--quick]
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { cpus, platform, release, tmpdir, totalmem } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import * as current from '../shared/physics/index.js';
import { referenceShot } from './physics-reference.js';
import {
  COURSES,
  loadScene,
  randomShots,
  worldDefinition,
} from '../tests/fixtures/physics/scenes.js';
import {
  ARENA_SIZE,
  bumperArena,
  comparableContacts,
  oneWayArena,
  teleportArena,
} from '../tests/fixtures/physics/arenas.js';

const root = fileURLToPath(new URL('../', import.meta.url));
const args = process.argv.slice(2);
const QUICK = args.includes('--quick');
const before = args.includes('--before') ? args[args.indexOf('--before') + 1] : '8f4153c';
const DTS = [1 / 30, 1 / 60, 1 / 120, 1 / 240, 1 / 480, 1 / 960];
const ROUNDS = QUICK ? 2 : 5;
const ARENAS = QUICK ? 20 : 200;

/** CPU milliseconds of `fn`, repeated until a round has taken at least 25 ms, per repeat. */
function cpuMs(fn) {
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

/** The walls-only shots of the fixture courses. */
function wallsOnly() {
  return COURSES.map((name) => {
    const scene = loadScene(name);
    const def = worldDefinition(scene, { zones: [], cup: null, bounds: null });
    return { name, def, shots: randomShots(scene, QUICK ? 30 : 200, 77, 900) };
  });
}

/**
 * @param {typeof current} lib
 * @param {ReturnType<typeof wallsOnly>} cases
 */
function runAll(lib, cases) {
  const hashes = [];
  for (const { def, shots } of cases) {
    const world = lib.createWorld(def);
    for (const [x, y, vx, vy] of shots) {
      hashes.push(lib.simulateShot(world, { x, y, vx, vy }, { dtS: 1 / 120, maxTimeS: 20 }).hash);
    }
  }
  return hashes;
}

async function baselineCost() {
  const dir = mkdtempSync(join(tmpdir(), 'flagstick-before-'));
  execFileSync('git', ['worktree', 'add', '--detach', dir, before], { cwd: root, stdio: 'pipe' });
  try {
    const old = await import(pathToFileURL(join(dir, 'shared/physics/index.js')).href);
    const cases = wallsOnly();
    const same = runAll(old, cases).join() === runAll(current, cases).join();
    const times = { before: Infinity, after: Infinity };
    for (let round = 0; round < ROUNDS; round++) {
      times.before = Math.min(
        times.before,
        cpuMs(() => runAll(old, cases)),
      );
      times.after = Math.min(
        times.after,
        cpuMs(() => runAll(current, cases)),
      );
    }
    return { ...times, same, shots: cases.reduce((n, c) => n + c.shots.length, 0) };
  } finally {
    execFileSync('git', ['worktree', 'remove', '--force', dir], { cwd: root, stdio: 'pipe' });
    rmSync(dir, { recursive: true, force: true });
  }
}

/**
 * @param {string} label
 * @param {(seed: number) => { def: any, shot: any }} make
 * @param {number} seed0
 * @param {number} maxTimeS
 */
function element(label, make, seed0, maxTimeS) {
  const cases = Array.from({ length: ARENAS }, (_, i) => make(seed0 + i));
  const refs = cases.map(({ def, shot }) => referenceShot(def, shot, { maxTimeS }));
  // Compared to their end: shots of at most 20 contacts, none on a wall's end, that the
  // reference finished (one gaining energy between bumpers may run it out of events, where the
  // solver's elastic budget per step makes later contacts inelastic: docs/physics.md).
  const whole = refs.map(
    (ref) => ref.outcome !== 'events' && comparableContacts(ref, 20) === ref.contacts.length,
  );
  // Every configuration run once untimed first, so that no row pays the compilation.
  const measure = () =>
    DTS.map((dtS) => {
      let error = 0;
      let simulated = 0;
      const worlds = cases.map(({ def }) => current.createWorld(def));
      const run = () => {
        simulated = 0;
        cases.forEach(({ shot }, i) => {
          const r = current.simulateShot(worlds[i], shot, { dtS, maxTimeS });
          simulated += r.t;
          if (whole[i]) {
            error = Math.max(error, Math.hypot(r.x - refs[i].x, r.y - refs[i].y) / ARENA_SIZE);
          }
        });
      };
      run();
      let ms = Infinity;
      for (let round = 0; round < ROUNDS; round++) ms = Math.min(ms, cpuMs(run));
      return { dtS, usPerS: (ms * 1000) / simulated, error };
    });
  measure();
  const rows = measure();
  return { label, rows, compared: whole.filter(Boolean).length };
}

const started = new Date();
const cost = await baselineCost();
const elements = [
  element('bumpers', bumperArena, 1000, 2),
  element('teleporters', teleportArena, 5000, 6),
  element('one-way walls', oneWayArena, 9000, 4),
];
const seconds = Math.round((Date.now() - started.getTime()) / 1000);

const lines = [
  '# Course elements: what they cost, and how exact they are',
  '',
  'Generated by `npm run bench:elements` (`node bench/elements.js`); do not edit by hand. Method: the header of `bench/elements.js`; the model: [docs/physics.md](../physics.md).',
  '',
  `- Date: ${started.toISOString()} (took ${seconds} s)`,
  `- Machine: ${cpus()[0]?.model ?? 'unknown CPU'}, ${cpus().length} logical cores, ${(totalmem() / 2 ** 30).toFixed(0)} GiB, ${platform()} ${release()}, Node ${process.version}`,
  `- Command: \`npm run bench:elements\`${QUICK ? ' (--quick)' : ''}, against \`${before}\``,
  '',
  '## A hole without them pays nothing (target: within 5 %)',
  '',
  `The swept solver on the three walls-only fixture courses (${cost.shots} shots at dt = 1/120), this checkout against \`${before}\` (before the elements), side by side in one process, least of ${ROUNDS} interleaved rounds.`,
  '',
  '| before (ms) | now (ms) | now / before | same results |',
  '| ----------- | -------- | ------------ | ------------ |',
  `| ${cost.before.toFixed(2)} | ${cost.after.toFixed(2)} | ${(cost.after / cost.before).toFixed(3)} | ${cost.same ? 'yes, bit for bit' : '**no**'} |`,
  '',
];
for (const { label, rows, compared } of elements) {
  lines.push(
    `## ${label[0].toUpperCase()}${label.slice(1)}`,
    '',
    `${ARENAS} random arenas (tests/fixtures/physics/arenas.js); the error is over the ${compared} shots compared to their end (at most 20 contacts, none on a wall's end, finished by the reference).`,
    '',
    '| dt (s) | CPU µs per simulated s | largest error / arena size |',
    '| ------ | ---------------------- | -------------------------- |',
    ...rows.map(
      (r) =>
        `| 1/${Math.round(1 / r.dtS)} | ${r.usPerS.toFixed(1)} | ${r.error.toExponential(1)} |`,
    ),
    '',
  );
}
const out = QUICK ? join(tmpdir(), 'elements.md') : join(root, 'docs/bench/elements.md');
writeFileSync(out, `${lines.join('\n')}\n`);
console.log(`wrote ${out}`);
