#!/usr/bin/env node
/**
 * Speed against error of the physics (issue 3): `npm run bench:physics`.
 *
 * Methods: shared/physics' two solvers ("swept", the default, and "discrete", the seed's
 * algorithm) and two peers (planck.js 1.4.2, matter-js 0.20; bench/physics-peers.js), each at
 * dt = 1/30 ... 1/960 s, on the same scenes in the same run, against an exact event-driven
 * reference (bench/physics-reference.js). Measured:
 *   - resting-position error: random shots in the three closed fixture courses (walls,
 *     restitution and rolling deceleration; the peers have no sand, water or cup), distance
 *     from the reference's resting point, relative to the course size;
 *   - bounce-angle error: single bounces off a face and off a free endpoint at many angles,
 *     offsets and two speeds, the outgoing direction against the exact one, radians;
 *   - cost: CPU time (process.cpuUsage, user + system) per simulated second over the
 *     resting-position shots, after an untimed run of the same shots (which also gives the
 *     errors); the machine is shared, so our configurations are timed in 5 interleaved rounds
 *     and the least kept, each round repeating the shots until it has taken at least 25 ms
 *     (one pass at a coarse step takes a few ms, the size of a scheduler tick or of a
 *     background compilation that the process clock also counts), and every claim is a ratio
 *     measured in the same run;
 *   - movers (issue 16): the cost per simulated second of the windmill and sliding-gate holes
 *     (tests/fixtures/levels/movers, loaded through shared/level and holePhysics) against the
 *     same holes with their movers removed (walls only), the same shots from the tee (each at
 *     a random tick of the hole clock) at every dt, the two timed in interleaved rounds. They
 *     run last: once a process has simulated a world with movers, V8 recompiles the swept
 *     step more generally and walls-only worlds cost more (docs/physics.md, Movers, Limits),
 *     so every other measurement here is taken before the first mover shot; the walls-only
 *     twins are timed both then (in the main rounds) and at the end, beside the movers;
 *   - the broadphase: cost per simulated second on pillar fields of 104 to 10,004 segments;
 *   - world build: CPU time of createWorld against the segment count, on the pillar fields
 *     (short walls) and on pages of long crossing walls at r = 0.5 (up to 19,904 segments).
 * Writes docs/bench/physics.md and docs/bench/physics-rest.svg, physics-angle.svg, keeping the
 * soak section that bench/physics-soak.js writes.
 *   node bench/physics.js [--quick]   (--quick: a smoke run with few shots, to a temp dir)
 */
import { cpus, platform, release, totalmem, tmpdir } from 'node:os';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { createWorld, simulateShot } from '../shared/physics/index.js';
import { referenceShot } from './physics-reference.js';
import { matterRunner, planckRunner } from './physics-peers.js';
import { logLogChart } from './physics-svg.js';
import { elementMarkdown, elementTables } from './element-tables.js';
import {
  crossingLines,
  insidePolygon,
  loadScene,
  MOVER_COURSES,
  moverStartTick,
  pillarField,
  randomShots,
  rng,
  worldDefinition,
} from '../tests/fixtures/physics/scenes.js';

const QUICK = process.argv.includes('--quick');
const DTS = [1 / 30, 1 / 60, 1 / 120, 1 / 240, 1 / 480, 1 / 960];
const COURSES = ['box', 'classic', 'arena'];
const SHOTS_PER_COURSE = QUICK ? 6 : 60;
const MAX_SPEED = 600;
const MAX_TIME_S = 30;
const OUR_REPEATS = QUICK ? 1 : 5;
/** Least CPU time of one timed round, microseconds: the shots are repeated until it is reached. */
const MIN_ROUND_US = QUICK ? 0 : 25000;
const OUT_DIR = QUICK
  ? `${tmpdir()}/flagstick-bench/`
  : fileURLToPath(new URL('../docs/bench/', import.meta.url));
const SOAK_BEGIN = '<!-- soak:begin -->';
const SOAK_END = '<!-- soak:end -->';

const dtLabel = (dtS) => `1/${Math.round(1 / dtS)}`;
const cpuUs = () => {
  const u = process.cpuUsage();
  return u.user + u.system;
};

/** A runner of our solvers with the peers' interface. */
function ours(solver) {
  return (c) => {
    const world = createWorld({ ...c.definition, solver });
    return (shot, dtS, maxTimeS) => {
      const r = simulateShot(world, shot, { dtS, maxTimeS });
      return { x: r.x, y: r.y, vx: r.vx, vy: r.vy, t: r.t, atRest: r.atRest };
    };
  };
}
const peerScene = (c) => ({
  walls: c.walls,
  radius: c.definition.radius,
  restitution: c.definition.restitution,
  rollDecelPerS2: c.definition.rollDecelPerS2,
});
const METHODS = [
  { name: 'swept', ours: true, make: ours('swept') },
  { name: 'discrete', ours: true, make: ours('discrete') },
  { name: 'planck.js 1.4.2', ours: false, make: (c) => planckRunner(peerScene(c)) },
  { name: 'matter-js 0.20', ours: false, make: (c) => matterRunner(peerScene(c)) },
];

/** The resting-position cases: a course's walls with its restitution and deceleration. */
function courseCases() {
  return COURSES.map((name, i) => {
    const scene = loadScene(name);
    const definition = worldDefinition(scene, { zones: [], cup: null, bounds: null });
    const shots = randomShots(scene, SHOTS_PER_COURSE, 100 + i, MAX_SPEED).map(
      ([x, y, vx, vy]) => ({ x, y, vx, vy }),
    );
    const refs = shots.map((shot) => referenceShot(definition, shot, { maxTimeS: MAX_TIME_S }));
    return {
      name,
      scene,
      definition,
      walls: scene.walls,
      size: Math.max(scene.viewBox[2], scene.viewBox[3]),
      shots,
      refs,
    };
  });
}

/**
 * The bounce cases: a long flat wall hit at angles from 5 to 90 degrees, and the free end of a
 * wall hit at offsets across the ball, each at 300 and 1500 units/s, with k = 0.8 and no
 * deceleration; the exact outgoing direction is v - (1 + k)(v . n) n.
 */
function bounceCases() {
  const r = 5;
  const k = 0.8;
  const face = [[-3000, 0, 3000, 0]];
  const end = [[0, 0, 0, -3000]];
  const mk = (segments) => ({
    definition: { segments, radius: r, restitution: k, rollDecelPerS2: 0 },
    walls: [{ segments }],
  });
  const faceCase = { ...mk(face), name: 'face', shots: [] };
  const endCase = { ...mk(end), name: 'endpoint', shots: [] };
  for (const speed of [300, 1500]) {
    for (const deg of [5, 15, 30, 45, 60, 75, 90]) {
      const th = (deg * Math.PI) / 180;
      const shot = { x: 0, y: -60, vx: speed * Math.cos(th), vy: speed * Math.sin(th) };
      const out = [Math.cos(th), -k * Math.sin(th)];
      faceCase.shots.push({ shot, out, timeS: 55 / (speed * Math.sin(th)) + 0.25 });
    }
    for (const b of [0.25, 1, 2, 3, 4, 4.75]) {
      const cx = Math.sqrt(r * r - b * b);
      const n = [cx / r, b / r];
      const vn = -speed * n[0];
      const out = [-speed - (1 + k) * vn * n[0], -(1 + k) * vn * n[1]];
      endCase.shots.push({
        shot: { x: 60, y: b, vx: -speed, vy: 0 },
        out,
        timeS: (60 - cx) / speed + 0.25,
      });
    }
  }
  return [faceCase, endCase];
}

const angleBetween = (ax, ay, bx, by) => {
  let d = Math.atan2(ay, ax) - Math.atan2(by, bx);
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d < -Math.PI) d += 2 * Math.PI;
  return Math.abs(d);
};
const quantile = (values, q) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] : NaN;
};

/**
 * One untimed run of every shot (the errors, and the warm-up), then the timing: `repeats`
 * timed runs for our solvers (interleaved by the caller), one for the peers.
 */
function measureRest(method, dtS, cases) {
  const runners = cases.map((c) => method.make(c));
  const errors = [];
  let escaped = 0;
  /** Per case, the shots that ended inside the course. */
  const kept = cases.map(() => /** @type {number[]} */ ([]));
  cases.forEach((c, i) => {
    c.shots.forEach((shot, j) => {
      const r = runners[i](shot, dtS, MAX_TIME_S);
      const ref = c.refs[j];
      if (!insidePolygon(c.scene.enclosure, r.x, r.y)) escaped++;
      else kept[i].push(j);
      if (ref.outcome === 'rest') errors.push(Math.hypot(r.x - ref.x, r.y - ref.y) / c.size);
    });
  });
  const time = () => {
    let simulated = 0;
    const t0 = cpuUs();
    do {
      cases.forEach((c, i) => {
        for (const shot of c.shots) simulated += runners[i](shot, dtS, MAX_TIME_S).t;
      });
    } while (cpuUs() - t0 < MIN_ROUND_US);
    return (cpuUs() - t0) / simulated;
  };
  return {
    time,
    kept,
    usPerSimS: method.ours ? Infinity : time(),
    restMedian: quantile(errors, 0.5),
    restMax: Math.max(...errors),
    escaped,
  };
}

function measureBounce(method, dtS, cases) {
  const errors = [];
  for (const c of cases) {
    const run = method.make(c);
    for (const { shot, out, timeS } of c.shots) {
      const r = run(shot, dtS, timeS);
      errors.push(angleBetween(r.vx, r.vy, out[0], out[1]));
    }
  }
  return { angleMedian: quantile(errors, 0.5), angleMax: Math.max(...errors) };
}

/**
 * The mover holes, each against itself without its movers: the same shots from the tee (a
 * random direction, 5 to 100 % of full power, each at its own tick of the hole clock, which
 * the walls-only world ignores). Here only the walls-only twin runs (untimed, at every dt: the
 * warm-up), so the process has still simulated no mover; `warmMovers` runs the movers' worlds
 * once (the warm-up, and how many shots the movers change); the caller times both
 * (`time('walls' | 'movers')`) in its interleaved rounds.
 */
function moverCases() {
  const shotsPerHole = QUICK ? 6 : 60;
  return MOVER_COURSES.flatMap((name, h) => {
    const scene = loadScene(name);
    const definition = worldDefinition(scene);
    const random = rng(300 + h);
    const shots = Array.from({ length: shotsPerHole }, () => {
      const angle = 2 * Math.PI * random();
      const speed = scene.maxShotSpeed * (0.05 + 0.95 * random());
      const shot = {
        x: scene.tee.x,
        y: scene.tee.y,
        vx: speed * Math.cos(angle),
        vy: speed * Math.sin(angle),
      };
      return { shot, startTick: moverStartTick(random) };
    });
    const worlds = {
      movers: createWorld(definition),
      walls: createWorld({ ...definition, movers: undefined }),
    };
    return DTS.map((dtS) => {
      const run = (/** @type {'movers' | 'walls'} */ which) =>
        shots.map(({ shot, startTick }) =>
          simulateShot(worlds[which], shot, { dtS, maxTimeS: MAX_TIME_S, startTick }),
        );
      const wallsOnly = run('walls');
      const time = (/** @type {'movers' | 'walls'} */ which) => {
        let simulated = 0;
        const t0 = cpuUs();
        do {
          for (const { shot, startTick } of shots) {
            simulated += simulateShot(worlds[which], shot, {
              dtS,
              maxTimeS: MAX_TIME_S,
              startTick,
            }).t;
          }
        } while (cpuUs() - t0 < MIN_ROUND_US);
        return (cpuUs() - t0) / simulated;
      };
      return {
        name,
        title: scene.description.match(/\("([^"]*)"\)/)?.[1] ?? name,
        dtS,
        shots: shots.length,
        wallsOnly,
        changed: 0,
        simS: { movers: NaN, walls: sumT(wallsOnly) / shots.length },
        limitedSteps: 0,
        run,
        time,
        /** walls: at the end, beside the movers; wallsFirst: before any mover shot */
        us: { movers: Infinity, walls: Infinity, wallsFirst: Infinity },
      };
    });
  });
}

/**
 * The first mover shots of the process: each case's shots once in its world with movers.
 * @param {ReturnType<typeof moverCases>} movers
 */
function warmMovers(movers) {
  for (const m of movers) {
    const withMovers = m.run('movers');
    m.changed = withMovers.filter((r, i) => r.hash !== m.wallsOnly[i].hash).length;
    m.simS.movers = sumT(withMovers) / m.shots;
    m.limitedSteps = withMovers.reduce((n, r) => n + r.limitedSteps, 0);
  }
}

/** @param {{ t: number }[]} results */
const sumT = (results) => results.reduce((t, r) => t + r.t, 0);

function measureScaling() {
  const rows = [];
  for (const k of QUICK ? [5, 25] : [5, 12, 25, 50]) {
    const scene = pillarField(k);
    const definition = worldDefinition(scene, { bounds: null });
    const shots = randomShots(scene, QUICK ? 5 : 30, 77, MAX_SPEED).map(([x, y, vx, vy]) => ({
      x,
      y,
      vx,
      vy,
    }));
    const row = { segments: definition.segments.length };
    for (const solver of ['swept', 'discrete']) {
      const world = createWorld({ ...definition, solver });
      for (const shot of shots) simulateShot(world, shot, { dtS: 1 / 120, maxTimeS: 20 });
      let best = Infinity;
      for (let rep = 0; rep < OUR_REPEATS; rep++) {
        let simulated = 0;
        const t0 = cpuUs();
        do {
          for (const shot of shots)
            simulated += simulateShot(world, shot, { dtS: 1 / 120, maxTimeS: 20 }).t;
        } while (cpuUs() - t0 < MIN_ROUND_US);
        best = Math.min(best, (cpuUs() - t0) / simulated);
      }
      row[solver] = best;
    }
    rows.push(row);
  }
  return rows;
}

/**
 * CPU time of createWorld (the least of a few builds), against the segment count: the pillar
 * fields and pages of long crossing walls (scenes.js).
 */
function measureBuild() {
  const rows = [];
  const families = [
    ['pillar field', (QUICK ? [5, 25] : [5, 12, 25, 50]).map((k) => pillarField(k))],
    [
      'crossing lines, r = 0.5',
      (QUICK ? [25, 50] : [25, 50, 100, 142, 200]).map((n) => crossingLines(n)),
    ],
  ];
  for (const [family, scenes] of families) {
    for (const scene of scenes) {
      const definition = worldDefinition(scene, { bounds: null });
      let best = Infinity;
      let world = null;
      for (let rep = 0; rep < (QUICK ? 1 : 2); rep++) {
        const t0 = cpuUs();
        world = createWorld(definition);
        best = Math.min(best, cpuUs() - t0);
      }
      rows.push({
        family,
        segments: world.segmentCount,
        ms: best / 1000,
        usPerSegment: best / world.segmentCount,
        listings: world.wallGrid.cellItems.length,
      });
    }
  }
  return rows;
}

const fmt = (v, digits = 2) =>
  !Number.isFinite(v) ? String(v) : v === 0 ? '0' : v.toExponential(digits).replace('e+', 'e');
const fixed = (v) => (v >= 100 ? v.toFixed(0) : v >= 10 ? v.toFixed(1) : v.toFixed(2));

function main() {
  const started = new Date();
  const cases = courseCases();
  const bounces = bounceCases();
  const table = [];
  for (const method of METHODS) {
    for (const dtS of DTS) {
      const rest = measureRest(method, dtS, cases);
      const bounce = measureBounce(method, dtS, bounces);
      table.push({ method: method.name, ours: method.ours, dtS, ...rest, ...bounce });
    }
  }
  // Our configurations, timed in interleaved rounds (all warm), the least of each kept. Also
  // both solvers on only the shots the discrete solver kept inside the course: where it lets
  // balls tunnel out, they fly free and cheaply, which flatters its cost.
  const subsets = DTS.map((dtS) => {
    const kept = table.find((r) => r.method === 'discrete' && r.dtS === dtS).kept;
    const subset = cases.map((c, i) => ({ ...c, shots: kept[i].map((j) => c.shots[j]) }));
    return {
      dtS,
      shots: kept.reduce((n, k) => n + k.length, 0),
      swept: measureRest(METHODS[0], dtS, subset),
      discrete: measureRest(METHODS[1], dtS, subset),
    };
  });
  const movers = moverCases();
  for (let round = 0; round < OUR_REPEATS; round++) {
    for (const r of table) if (r.ours) r.usPerSimS = Math.min(r.usPerSimS, r.time());
    for (const s of subsets) {
      s.swept.usPerSimS = Math.min(s.swept.usPerSimS, s.swept.time());
      s.discrete.usPerSimS = Math.min(s.discrete.usPerSimS, s.discrete.time());
    }
    // The mover holes' walls-only twins, before the process has simulated any mover.
    for (const m of movers) m.us.wallsFirst = Math.min(m.us.wallsFirst, m.time('walls'));
  }
  for (const r of table) {
    console.log(
      `${r.method.padEnd(16)} dt=${dtLabel(r.dtS).padEnd(6)} ${fixed(r.usPerSimS).padStart(8)} us/sim-s` +
        `  rest ${fmt(r.restMedian)} / ${fmt(r.restMax)}  angle ${fmt(r.angleMedian)} / ${fmt(r.angleMax)}` +
        `  escaped ${r.escaped}`,
    );
  }
  for (const s of subsets) {
    console.log(
      `kept by discrete at ${dtLabel(s.dtS)}: ${s.shots} shots, swept ${fixed(s.swept.usPerSimS)}, ` +
        `discrete ${fixed(s.discrete.usPerSimS)} us/sim-s`,
    );
  }
  const scaling = measureScaling();
  for (const row of scaling)
    console.log(
      `pillars ${row.segments} segments: swept ${fixed(row.swept)}, discrete ${fixed(row.discrete)} us/sim-s`,
    );
  const build = measureBuild();
  for (const row of build)
    console.log(
      `build ${row.family} ${row.segments} segments: ${fixed(row.ms)} ms, ${fixed(row.usPerSegment)} us/segment`,
    );
  // The course elements and slopes, next to the walls-only table (bench/element-tables.js).
  const elements = elementTables({ arenas: QUICK ? 10 : 200, rounds: OUR_REPEATS });
  for (const t of elements) {
    for (const r of t.rows) {
      console.log(
        `${t.label.padEnd(16)} dt=${dtLabel(r.dtS).padEnd(6)} ${fixed(r.usPerS).padStart(8)} us/sim-s  error ${fmt(r.error)}`,
      );
    }
  }
  // Last, the movers (see the header): each mover hole and its walls-only twin one after the
  // other in every round.
  warmMovers(movers);
  for (let round = 0; round < OUR_REPEATS; round++) {
    for (const m of movers) {
      m.us.movers = Math.min(m.us.movers, m.time('movers'));
      m.us.walls = Math.min(m.us.walls, m.time('walls'));
    }
  }
  for (const m of movers) {
    console.log(
      `${m.name.padEnd(20)} dt=${dtLabel(m.dtS).padEnd(6)} movers ${fixed(m.us.movers).padStart(7)}, ` +
        `walls only ${fixed(m.us.walls).padStart(7)} us/sim-s: x${(m.us.movers / m.us.walls).toFixed(2)}` +
        `  (${m.changed} of ${m.shots} shots changed; walls only before any mover shot ${fixed(m.us.wallsFirst)})`,
    );
  }
  const finished = new Date();
  writeReport({
    started,
    finished,
    table,
    subsets,
    scaling,
    build,
    cases,
    bounces,
    elements,
    movers,
  });
}

/**
 * The section of the mover holes against themselves without their movers.
 * @param {ReturnType<typeof moverCases>} movers
 */
function moverMarkdown(movers) {
  const lines = [
    '## Movers: a windmill and a sliding gate against the same holes without them',
    '',
  ];
  const names = [...new Set(movers.map((m) => m.name))];
  lines.push(
    `The mover holes of issue 16 (${names.map((n) => `\`${n}\``).join(', ')}: ` +
      '`tests/fixtures/levels/movers`, loaded through `shared/level` and `holePhysics` as the ' +
      `server would), ${movers[0].shots} shots each from the tee (random directions, 5 to 100 % ` +
      'of full power, each at its own random tick of the hole clock), against the same holes ' +
      'with their movers removed (walls only), the same shots, the two timed one after the ' +
      'other in 5 rounds (the least kept) at the end of the run, after every other ' +
      'measurement: once a process has simulated a world with movers, V8 recompiles the swept ' +
      'step more generally and a walls-only world costs more (docs/physics.md, Movers, ' +
      'Limits). The last column is the walls-only twin timed in the main rounds, before the ' +
      'first mover shot. Cost is CPU us per simulated second; "changed" counts the shots whose ' +
      'end the movers change.',
  );
  lines.push('');
  lines.push(
    '| hole | dt (s) | with movers | walls only | ratio | simulated s per shot (with / without) | changed | steps out of work budget | walls only, before any mover shot |',
  );
  lines.push('| --- | --- | ---: | ---: | ---: | --- | ---: | ---: | ---: |');
  for (const m of movers) {
    lines.push(
      `| ${m.title} | ${dtLabel(m.dtS)} | ${fixed(m.us.movers)} | ${fixed(m.us.walls)} | ` +
        `${(m.us.movers / m.us.walls).toFixed(2)}x | ${m.simS.movers.toFixed(2)} / ${m.simS.walls.toFixed(2)} | ` +
        `${m.changed} of ${m.shots} | ${m.limitedSteps} | ${fixed(m.us.wallsFirst)} |`,
    );
  }
  lines.push('');
  for (const name of names) {
    const rows = movers.filter((m) => m.name === name);
    const ratios = rows.map((m) => m.us.movers / m.us.walls);
    const game = rows.find((m) => Math.round(1 / m.dtS) === 120);
    lines.push(
      `- ${rows[0].title}: ${ratios.map((q, i) => `${dtLabel(rows[i].dtS)} ${q.toFixed(2)}x`).join(', ')}` +
        (game
          ? `; at the game's dt of 1/120 s, ${fixed(game.us.movers)} against ${fixed(game.us.walls)} us per simulated second (${(game.us.movers / game.us.walls).toFixed(2)}x).`
          : '.'),
    );
  }
  const late = movers.map((m) => m.us.walls / m.us.wallsFirst);
  lines.push(
    `- The walls-only twins after the first mover shots against before them: ` +
      `x${Math.min(...late).toFixed(2)} to x${Math.max(...late).toFixed(2)} ` +
      `(${movers.map((m, i) => `${m.title} ${dtLabel(m.dtS)} x${late[i].toFixed(2)}`).join(', ')}).`,
  );
  lines.push('');
  return lines;
}

function writeReport({
  started,
  finished,
  table,
  subsets,
  scaling,
  build,
  cases,
  bounces,
  elements,
  movers,
}) {
  if (!existsSync(OUT_DIR)) mkdirSync(OUT_DIR, { recursive: true });
  const row = (method, dtS) => table.find((r) => r.method === method && r.dtS === dtS);
  const swept = DTS.map((dtS) => row('swept', dtS));
  const discrete = DTS.map((dtS) => row('discrete', dtS));
  const planck = DTS.map((dtS) => row('planck.js 1.4.2', dtS));
  const cheapestSwept = swept.reduce((a, b) => (b.usPerSimS < a.usPerSimS ? b : a));
  const worstSweptRest = Math.max(...swept.map((r) => r.restMax));

  const lines = [];
  lines.push('# Physics: speed against error');
  lines.push('');
  lines.push(
    'Generated by `npm run bench:physics` (`node bench/physics.js`); do not edit by hand. ' +
      'Method and definitions: the header of `bench/physics.js` and [docs/physics.md](../physics.md).',
  );
  lines.push('');
  lines.push(
    `- Date: ${started.toISOString()} (took ${((finished - started) / 1000).toFixed(0)} s)`,
  );
  lines.push(
    `- Machine: ${cpus()[0]?.model ?? 'unknown CPU'}, ${cpus().length} logical cores, ${(totalmem() / 2 ** 30).toFixed(0)} GiB, ${platform()} ${release()}, Node ${process.version}`,
  );
  lines.push(`- Command: \`npm run bench:physics\`${QUICK ? ' (--quick)' : ''}`);
  lines.push(
    `- Resting-position shots: ${cases.map((c) => `${c.shots.length} in ${c.name}`).join(', ')} ` +
      `(random starts and directions, up to ${MAX_SPEED} units/s, walls only); bounce shots: ` +
      `${bounces.map((b) => `${b.shots.length} off the ${b.name}`).join(', ')}.`,
  );
  lines.push(
    '- Cost is CPU microseconds per simulated second, timed after an untimed run of the same ' +
      `shots; our solvers in ${OUR_REPEATS} interleaved rounds of at least ${MIN_ROUND_US / 1000} ms ` +
      '(the shots repeated as often as needed) with the least kept, the peers once ' +
      '(they are 10 to 1000 times slower, well beyond the noise of a shared machine).',
  );
  lines.push('');
  lines.push('## Targets (issue 3)');
  lines.push('');
  const errOk = worstSweptRest <= 1e-9;
  lines.push(
    `- **Swept error at most 1e-9 of the course size at every dt: ${errOk ? 'met' : 'NOT met'}.** ` +
      `Largest resting-position error over all dts: ${fmt(worstSweptRest)} ` +
      `(per dt: ${swept.map((r) => `${dtLabel(r.dtS)} ${fmt(r.restMax)}`).join(', ')}); ` +
      `largest bounce-angle error ${fmt(Math.max(...swept.map((r) => r.angleMax)))} rad.`,
  );
  const ratios = DTS.map((_, i) => swept[i].usPerSimS / discrete[i].usPerSimS);
  const keptRatios = subsets.map((s) => s.swept.usPerSimS / s.discrete.usPerSimS);
  const ratioOk = ratios.every((q) => q <= 2);
  lines.push(
    `- **Swept cost at most 2x discrete at the same dt: ${ratioOk ? 'met' : 'NOT met'}.** ` +
      `Swept / discrete over all the shots: ${DTS.map((d, i) => `${dtLabel(d)} ${ratios[i].toFixed(2)}x`).join(', ')}. ` +
      'Over only the shots the discrete solver keeps inside the course (at coarse steps it lets ' +
      'balls tunnel out, and a ball flying free outside costs it almost nothing): ' +
      `${subsets.map((s, i) => `${dtLabel(s.dtS)} ${keptRatios[i].toFixed(2)}x (${s.shots} shots)`).join(', ')}.`,
  );
  const vsPlanck = planck.map((p) => p.usPerSimS / cheapestSwept.usPerSimS);
  const sameDt = planck.map((p, i) => p.usPerSimS / swept[i].usPerSimS);
  const planckBetter = planck.filter((p) => p.restMax < cheapestSwept.restMax);
  const planckOk = vsPlanck.every((q) => q >= 10) && planckBetter.length === 0;
  lines.push(
    `- **At least 10x cheaper than planck.js per simulated second at equal or better accuracy: ` +
      `${planckOk ? 'met' : 'NOT met'}.** Swept at ${dtLabel(cheapestSwept.dtS)} ` +
      `(${fixed(cheapestSwept.usPerSimS)} us per simulated s, resting error at most ` +
      `${fmt(cheapestSwept.restMax)}) is more accurate than planck.js at any dt ` +
      `(its resting error is at least ${fmt(Math.min(...planck.map((p) => p.restMedian)))} in the median), ` +
      `and cheaper by ${planck.map((p, i) => `${vsPlanck[i].toFixed(0)}x (planck at ${dtLabel(p.dtS)})`).join(', ')}. ` +
      `At the same dt: ${planck.map((p, i) => `${dtLabel(p.dtS)} ${sameDt[i].toFixed(0)}x`).join(', ')}.`,
  );
  lines.push('');
  lines.push('## All methods');
  lines.push('');
  lines.push(
    'Errors are the median / the largest over the shots. Resting-position error is relative to ' +
      'the course size; "escaped" counts shots that ended outside the course walls (tunnelling).',
  );
  lines.push('');
  lines.push(
    '| method | dt (s) | CPU us per simulated s | vs discrete, same dt | resting-position error | bounce-angle error (rad) | escaped |',
  );
  lines.push('| --- | --- | ---: | ---: | --- | --- | ---: |');
  for (const r of table) {
    const d = row('discrete', r.dtS);
    lines.push(
      `| ${r.method} | ${dtLabel(r.dtS)} | ${fixed(r.usPerSimS)} | ${(r.usPerSimS / d.usPerSimS).toFixed(2)}x | ` +
        `${fmt(r.restMedian)} / ${fmt(r.restMax)} | ${fmt(r.angleMedian)} / ${fmt(r.angleMax)} | ${r.escaped} |`,
    );
  }
  lines.push('');
  lines.push('![Resting-position error against cost](physics-rest.svg)');
  lines.push('');
  lines.push('![Bounce-angle error against cost](physics-angle.svg)');
  lines.push('');
  lines.push('## Slopes and course elements: cost and error against dt');
  lines.push('');
  lines.push(
    'The swept solver on the random arenas of each element (docs/physics.md: slopes, bumpers, ' +
      'one-way walls, teleporters), against its independent reference, beside the walls-only ' +
      'cost of the table above at the same dt (different scenes: the ratio says what an arena ' +
      'of the element costs per simulated second, not what the element adds; that is ' +
      '[elements.md](elements.md)).',
  );
  lines.push('');
  const wallsOnly = new Map(swept.map((r) => [r.dtS, r.usPerSimS]));
  for (const t of elements) {
    lines.push(`### ${t.label[0].toUpperCase()}${t.label.slice(1)}`, '');
    lines.push(...elementMarkdown(t, wallsOnly));
  }
  lines.push(...moverMarkdown(movers));
  lines.push('## Broadphase: cost against segment count');
  lines.push('');
  lines.push(
    'Pillar fields of k x k square pillars at a constant density (so the local density the ball ' +
      'sees is the same and only the total grows), dt = 1/120, CPU us per simulated second.',
  );
  lines.push('');
  lines.push('| segments | swept | discrete |');
  lines.push('| ---: | ---: | ---: |');
  for (const s of scaling)
    lines.push(`| ${s.segments} | ${fixed(s.swept)} | ${fixed(s.discrete)} |`);
  const first = scaling[0];
  const last = scaling.at(-1);
  lines.push('');
  lines.push(
    `From ${first.segments} to ${last.segments} segments the swept cost changes by a factor ` +
      `${(last.swept / first.swept).toFixed(2)} and the discrete by ${(last.discrete / first.discrete).toFixed(2)}.`,
  );
  lines.push('');
  lines.push('## World build: time against segment count');
  lines.push('');
  lines.push(
    'CPU time of `createWorld` (the least of 2 builds): the pillar fields above, and pages of ' +
      'n (n - 1) / 2 long crossing walls (every pair of n random points on a 1000 x 1414 page, ' +
      'in a frame) at r = 0.5, where each wall crosses hundreds of ball-sized cells. The grids ' +
      'keep their cell listings within a budget linear in the segment count, and the exact ' +
      'free-space pass within one linear in the cell count (docs/physics.md), so the time per ' +
      'segment stays bounded.',
  );
  lines.push('');
  lines.push('| walls | segments | build (ms) | us per segment | grid listings per segment |');
  lines.push('| --- | ---: | ---: | ---: | ---: |');
  for (const b of build) {
    lines.push(
      `| ${b.family} | ${b.segments} | ${fixed(b.ms)} | ${fixed(b.usPerSegment)} | ${fixed(b.listings / b.segments)} |`,
    );
  }
  for (const family of [...new Set(build.map((b) => b.family))]) {
    const rowsOf = build.filter((b) => b.family === family);
    const a = rowsOf[0];
    const z = rowsOf.at(-1);
    lines.push('');
    lines.push(
      `${family}: from ${a.segments} to ${z.segments} segments (x${(z.segments / a.segments).toFixed(0)}) ` +
        `the build time grows x${(z.ms / a.ms).toFixed(1)}; per segment x${(z.usPerSegment / a.usPerSegment).toFixed(2)}.`,
    );
  }
  lines.push('');
  const mdPath = `${OUT_DIR}physics.md`;
  const previous = existsSync(mdPath) ? readFileSync(mdPath, 'utf8') : '';
  const begin = previous.indexOf(SOAK_BEGIN);
  const end = previous.indexOf(SOAK_END);
  const soak =
    begin >= 0 && end > begin
      ? previous.slice(begin, end + SOAK_END.length)
      : `${SOAK_BEGIN}\n## Soak\n\nNot run yet: \`node bench/physics-soak.js\` writes this section.\n${SOAK_END}`;
  lines.push(soak);
  lines.push('');
  writeFileSync(mdPath, lines.join('\n'), 'utf8');

  const series = (key) =>
    METHODS.map((m) => ({
      name: m.name,
      points: table
        .filter((r) => r.method === m.name)
        .map((r) => ({ x: r.usPerSimS, y: r[key], label: dtLabel(r.dtS) })),
    }));
  writeFileSync(
    `${OUT_DIR}physics-rest.svg`,
    logLogChart({
      title: 'Resting-position error (median, relative to course size) against cost',
      xLabel: 'CPU microseconds per simulated second (log)',
      yLabel: 'resting-position error (log; 0 drawn at 1e-16)',
      series: series('restMedian'),
    }),
  );
  writeFileSync(
    `${OUT_DIR}physics-angle.svg`,
    logLogChart({
      title: 'Bounce-angle error (largest, radians) against cost',
      xLabel: 'CPU microseconds per simulated second (log)',
      yLabel: 'bounce-angle error, rad (log; 0 drawn at 1e-16)',
      series: series('angleMax'),
    }),
  );
  console.log(`wrote ${mdPath}, physics-rest.svg and physics-angle.svg`);
}

main();
