#!/usr/bin/env node
/**
 * The hole analysis measured (issue 14): `npm run bench:analysis` writes docs/bench/analysis.md.
 *
 * For every built-in hole: the analysis (shared/analysis analyzeHole) with its default budget,
 * on one core (it is single-threaded): the least CPU time of ROUNDS runs (process.cpuUsage),
 * the shots it simulated and its results beside the designer's par. The target is at most
 * 3 s per hole. The baseline, measured in the same run and interleaved with the analyses: the
 * plain cost of the game's shots on that hole (simulateShot from the tee over a fan of aims),
 * so the report can say what the analysis pays per shot on top of the physics.
 *
 *   node bench/analysis.js [--quick]
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { cpus, platform, release, totalmem } from 'node:os';
import { fileURLToPath } from 'node:url';
import { analyzeHole } from '../shared/analysis/index.js';
import { holePhysics } from '../shared/game/index.js';
import { loadLevel } from '../shared/level/index.js';
import { parseXml } from '../shared/level/xml-xmldom.js';
import { createWorld, simulateShot } from '../shared/physics/index.js';
import { builtinCourses } from '../server/levels/builtin-courses.js';
import { aimGrid } from '../shared/analysis/aim.js';
import { EXPLORE_DT_S } from '../shared/analysis/shooter.js';

const QUICK = process.argv.includes('--quick');
const ROUNDS = QUICK ? 1 : 3;
const TARGET_MS = 3000;
const levelsDir = fileURLToPath(new URL('../levels/', import.meta.url));
const MD = fileURLToPath(new URL('../docs/bench/analysis.md', import.meta.url));

/** CPU milliseconds of fn (user + system), and its value. */
function cpu(/** @type {() => any} */ fn) {
  const start = process.cpuUsage();
  const value = fn();
  const used = process.cpuUsage(start);
  return { ms: (used.user + used.system) / 1000, value };
}

/** The plain physics: 720 shots from the tee (72 directions, 10 powers), µs per shot. */
function physicsBaseline(/** @type {any} */ level) {
  const hole = holePhysics(level);
  const world = createWorld(hole.world);
  const options = { dtS: hole.dtS, maxTimeS: hole.maxTimeS };
  const { ms } = cpu(() => {
    for (let d = 0; d < 72; d += 1) {
      for (let p = 1; p <= 10; p += 1) {
        const a = (2 * Math.PI * d) / 72;
        const s = (p / 10) * hole.maxShotSpeed;
        simulateShot(world, { ...hole.tee, vx: Math.cos(a) * s, vy: Math.sin(a) * s }, options);
      }
    }
  });
  return (1000 * ms) / 720;
}

/**
 * The analysis explores at EXPLORE_DT_S and confirms its proofs at the game's step: on a fan
 * of 1,080 shots from the tee (90 directions, 12 powers), how many outcomes the two steps
 * give differently, and the largest distance between their ends where they agree, over the
 * course's size.
 * @param {any} level
 */
function exploreAgainstGame(level) {
  const hole = holePhysics(level);
  const world = createWorld(hole.world);
  const aims = aimGrid(90, 12);
  const size = Math.max(level.viewBox[2], level.viewBox[3]);
  let differing = 0;
  let furthest = 0;
  for (let i = 0; 2 * i < aims.length; i += 1) {
    const shot = {
      ...hole.tee,
      vx: aims[2 * i] * hole.maxShotSpeed,
      vy: aims[2 * i + 1] * hole.maxShotSpeed,
    };
    const game = simulateShot(world, shot, { dtS: hole.dtS, maxTimeS: hole.maxTimeS });
    const coarse = simulateShot(world, shot, { dtS: EXPLORE_DT_S, maxTimeS: hole.maxTimeS });
    if (game.outcome !== coarse.outcome) differing += 1;
    else furthest = Math.max(furthest, Math.hypot(game.x - coarse.x, game.y - coarse.y) / size);
  }
  return { shots: aims.length / 2, differing, furthest };
}

const started = new Date();
const rows = [];
for (const course of await builtinCourses(levelsDir)) {
  for (const hole of course.holes) {
    const level = loadLevel(readFileSync(hole.path), { parseXml, fileName: hole.fileName });
    let best = Infinity;
    let baseline = Infinity;
    let result = null;
    for (let round = 0; round < ROUNDS; round += 1) {
      baseline = Math.min(baseline, physicsBaseline(level));
      const run = cpu(() => analyzeHole(level));
      best = Math.min(best, run.ms);
      result = run.value;
    }
    const a = result.analysis;
    const agreement = exploreAgainstGame(level);
    const row = {
      agreement,
      name: `${course.name} ${hole.fileName.replace(/\.svg$/, '')}`,
      par: level.par,
      a,
      tier: result.stats.tier,
      ms: best,
      baseline,
      perShotUs: (1000 * best) / a.budget.shotsSimulated,
    };
    rows.push(row);
    console.log(
      `${row.name}: ${best.toFixed(0)} ms, ${a.budget.shotsSimulated} shots, tier ${row.tier}, ` +
        `par ${row.par} suggested ${a.suggestedPar}`,
    );
  }
}

const f = (/** @type {number | null} */ v, d = 2) => (v === null ? '–' : v.toFixed(d));
const worst = Math.max(...rows.map((r) => r.ms));
const table = rows.map((r) => {
  const e = r.a.expectedStrokes;
  const ace = r.a.holeInOne;
  return (
    `| ${r.name} | ${r.ms.toFixed(0)} | ${r.a.budget.shotsSimulated.toLocaleString('en-US')} | ${r.tier} | ` +
    `${r.perShotUs.toFixed(1)} | ${r.baseline.toFixed(1)} | ${(r.perShotUs / r.baseline).toFixed(2)} | ` +
    `${ace.possible === true ? `${(100 * ace.fraction).toFixed(2)} %` : ace.possible === false ? 'impossible' : 'none found'} | ` +
    `${r.a.minStrokes.strokes ?? '–'} | ${f(e.mean)} (${f(e.low)}–${f(e.high)}) | ${r.par ?? '–'} | ` +
    `${r.a.suggestedPar ?? '–'} | ${r.a.difficulty ?? '–'} |`
  );
});
const compared = rows.reduce((n, r) => n + r.agreement.shots, 0);
const differing = rows.reduce((n, r) => n + r.agreement.differing, 0);
const furthest = Math.max(...rows.map((r) => r.agreement.furthest));
const agreementTable = rows.map(
  (r) =>
    `| ${r.name} | ${r.agreement.shots} | ${r.agreement.differing} | ${r.agreement.furthest.toExponential(1)} |`,
);
const md = `# Hole analysis

Written by \`npm run bench:analysis\` (bench/analysis.js) on ${started.toISOString().slice(0, 10)}:
${cpus()[0]?.model ?? 'unknown CPU'} (${cpus().length} cores, ${Math.round(totalmem() / 2 ** 30)} GiB),
${platform()} ${release()}, Node ${process.version}${QUICK ? ', --quick' : ''}.

Each built-in hole analysed with the default budget (shared/analysis/index.js \`ANALYSIS\`), on
one core: the least CPU time of ${ROUNDS} run${ROUNDS === 1 ? '' : 's'}. The target is at most ${TARGET_MS / 1000} s a hole;
the slowest took **${(worst / 1000).toFixed(2)} s** (${((100 * worst) / TARGET_MS).toFixed(0)} % of the target).
The baseline is the game's physics alone on the same hole in the same run (720 shots from the
tee, a fan of 72 directions and 10 powers): the analysis's cost per shot over it is what the
search adds (the shots of the analysis are of every power, from every resting place). The tier
is the grid size the hole's cost chose (0 finest, index.js \`TIERS\`): holes with slopes cost
many times a flat hole per shot and are analysed on coarser grids.

| hole | ms | shots | tier | µs/shot | physics µs/shot | ratio | hole in one | fewest | expected (95 %) | par | suggested | difficulty |
| --- | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: | --- | ---: | ---: | ---: |
${table.join('\n')}

## Exploring at 1/30 s, confirming at the game's step

The analysis plays its shots at a step of ${(1 / EXPLORE_DT_S).toFixed(0)}ths of a second, a quarter of the
game's, and replays every shot it reports as a proof with the game's own step first
(shared/analysis/shooter.js). The swept solver is exact within a step, so the step only sets how
often the path is sampled. On a fan of shots from each tee, played at both steps in this run:
**${differing} of ${compared} outcomes differ**, and where they agree the ends are at most
**${furthest.toExponential(1)}** of the course's size apart (slopes, whose curve is solved to the
last bits at every step, account for the largest).

| hole | shots | outcomes differing | largest end distance / course size |
| --- | ---: | ---: | ---: |
${agreementTable.join('\n')}
`;
writeFileSync(MD, md);
console.log(`wrote ${MD}`);
