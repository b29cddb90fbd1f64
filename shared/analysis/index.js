/**
 * The hole analysis: the machine plays a hole before any person does, with the game's own
 * physics (docs/levels.md, "Hole analysis"). `level-check` and every upload run it.
 *
 *   holeInOne       the tee scan (tee-scan.js): a grid of aims from the tee
 *   minStrokes      the fewest strokes found (fewest.js), or fewer from the modelled player
 *   solvable        'yes' with a sequence of shots as the proof; 'no' only when proved (the
 *                   loader's route check, CUP_UNREACHABLE); else 'unknown'
 *   expectedStrokes the modelled player (player.js), mean and 95 % interval
 *   suggestedPar, difficulty  from those (par.js)
 *   budget          shots simulated and the time taken
 *
 * Deterministic: the budget is work (simulated steps, shooter.js), never time; the random
 * numbers are seeded (random.js), the trigonometry our own (shared/physics/trig.js), and
 * every choice breaks ties by order. The same file gives the same analysis everywhere; only
 * `budget.ms` differs.
 */
import { DEFAULT_OPTIONS } from '../game/options.js';
import { problem } from '../level/problems.js';
import { plural } from '../plural.js';
import { aimedAt } from './aim.js';
import { cupDistance } from './distance.js';
import { fewestStrokes } from './fewest.js';
import { parOutsideInterval, rateDifficulty, suggestPar } from './par.js';
import { expectedStrokes } from './player.js';
import { createRandom } from './random.js';
import { createShooter } from './shooter.js';
import { aceOutOfReach, holeInOne, scanTee } from './tee-scan.js';

/**
 * The default budget, in work units (shooter.js WORK): at most about 2.5 s on one core of the
 * reference machine (docs/bench/analysis.md; a flat hole seldom needs it all), split between
 * the phases so that each
 * has a share even when an earlier one is hard: the tee scan up to 30 %, the search up to 65 %,
 * the modelled player the rest. `seed` seeds the modelled player's errors.
 */
export const ANALYSIS = Object.freeze({ work: 60_000_000, seed: 1, aceWarnFraction: 0.05 });

/**
 * The analysis's sizes, finest first. A hole plays the finest whose tee scan costs at most a
 * quarter of the budget, judged from the work of the probe (PROBE_SHOTS shots from the tee
 * straight at the cup): a hole of slopes, whose shots cost many times a flat hole's, is
 * analysed on coarser grids rather than not at all. Work is deterministic, so the choice is
 * the same everywhere.
 * @type {ReadonlyArray<{ tee: { directions: number, powers: number },
 *   search: import('./fewest.js').SearchShape, player: import('./player.js').PlayerShape }>}
 */
export const TIERS = Object.freeze([
  {
    tee: { directions: 360, powers: 24 },
    search: { beam: 8, directions: 120, powers: 12, aimedPowers: 24 },
    player: { rounds: 48, directions: 48, powers: 8, aimedPowers: 12, finalists: 6, samples: 8 },
  },
  {
    tee: { directions: 240, powers: 16 },
    search: { beam: 6, directions: 72, powers: 8, aimedPowers: 16 },
    player: { rounds: 32, directions: 36, powers: 6, aimedPowers: 8, finalists: 5, samples: 6 },
  },
  {
    tee: { directions: 180, powers: 12 },
    search: { beam: 5, directions: 48, powers: 6, aimedPowers: 12 },
    player: { rounds: 24, directions: 24, powers: 6, aimedPowers: 8, finalists: 4, samples: 6 },
  },
  {
    tee: { directions: 120, powers: 8 },
    search: { beam: 4, directions: 36, powers: 5, aimedPowers: 8 },
    player: { rounds: 20, directions: 16, powers: 5, aimedPowers: 6, finalists: 4, samples: 4 },
  },
  {
    tee: { directions: 72, powers: 6 },
    search: { beam: 3, directions: 24, powers: 4, aimedPowers: 6 },
    player: { rounds: 20, directions: 12, powers: 4, aimedPowers: 4, finalists: 3, samples: 4 },
  },
]);

/** Shots of the probe that picks the tier. */
const PROBE_SHOTS = 16;

/**
 * @typedef {object} Analysis  the `analysis` object of level-check --json (the contract)
 * @property {{ possible: boolean | null, fraction: number,
 *   shot: { vx: number, vy: number } | null }} holeInOne
 * @property {{ strokes: number | null, shots: Array<{ vx: number, vy: number }> }} minStrokes
 * @property {'yes' | 'no' | 'unknown'} solvable
 * @property {{ mean: number | null, low: number | null, high: number | null }} expectedStrokes
 * @property {number | null} suggestedPar
 * @property {number | null} difficulty  1 (easy) to 5
 * @property {{ shotsSimulated: number, ms: number }} budget
 */

/**
 * @param {any} level  loadLevel output
 * @param {{ work?: number, seed?: number, maxStrokes?: number, timeLimitMs?: number,
 *   now?: () => number }} [options]
 *   maxStrokes: the cap the search and the player stop at (the room's default);
 *   timeLimitMs: a guard, not the budget (shooter.js `deadline`): a server's level job passes
 *   part of its time limit; now: the clock for budget.ms and the guard (milliseconds)
 * @returns {{ analysis: Analysis, problems: import('../level/problems.js').Problem[],
 *   scan: import('./tee-scan.js').TeeScan | null,
 *   distance: ((x: number, y: number) => number) | null, stats: any } | null}  null for an
 *   invalid level whose errors leave nothing to analyse; problems: warnings to add to the
 *   level's; scan and distance: the tee scan and the distance to the cup it was ranked by (the
 *   heatmap's data, heatmap.js); stats: shots and work per phase (the bench's)
 */
export function analyzeHole(level, options = {}) {
  const now = options.now ?? (() => globalThis.performance.now());
  const started = now();
  const maxStrokes = options.maxStrokes ?? DEFAULT_OPTIONS.maxStrokes;
  if (!level.ok) {
    if (!level.errors.some((/** @type {any} */ e) => e.code === 'CUP_UNREACHABLE')) return null;
    return {
      analysis: unreachable(now() - started),
      problems: [],
      scan: null,
      distance: null,
      stats: null,
    };
  }
  const work = options.work ?? ANALYSIS.work;
  const deadline = started + (options.timeLimitMs ?? Infinity);
  const shooter = createShooter(level, { work, deadline, now });
  const distance = cupDistance(level);

  const phase = () => ({ shots: shooter.shots(), work: shooter.work() });
  const probe = aimedAt(shooter.tee, shooter.cup, PROBE_SHOTS);
  for (let i = 0; 2 * i < probe.length; i += 1) {
    shooter.shoot(shooter.tee.x, shooter.tee.y, probe[2 * i], probe[2 * i + 1]);
  }
  const perShot = shooter.work() / Math.max(1, shooter.shots());
  const tier =
    TIERS.find((t) => t.tee.directions * t.tee.powers * perShot <= 0.25 * work) ??
    TIERS[TIERS.length - 1];
  shooter.limitWork(0.3 * work);
  const scan = scanTee(shooter, tier.tee);
  const ace = holeInOne(scan, aceOutOfReach(shooter.hole), shooter.confirm);
  const afterScan = phase();

  shooter.limitWork(0.65 * work);
  const fewest = fewestStrokes(shooter, scan, distance, maxStrokes, tier.search);
  const afterSearch = phase();

  shooter.limitWork(work);
  const player = expectedStrokes(
    shooter,
    distance,
    createRandom(options.seed ?? ANALYSIS.seed),
    maxStrokes,
    tier.player,
  );
  const afterPlayer = phase();
  const stats = {
    tier: TIERS.indexOf(tier),
    work: afterPlayer.work,
    scan: afterScan,
    search: { shots: afterSearch.shots - afterScan.shots, work: afterSearch.work - afterScan.work },
    player: {
      shots: afterPlayer.shots - afterSearch.shots,
      work: afterPlayer.work - afterSearch.work,
      rounds: player?.rounds ?? 0,
    },
  };

  let min = { strokes: fewest.strokes, shots: fewest.shots };
  if (
    player?.best &&
    (min.strokes === null || player.best.length < min.strokes) &&
    shooter.confirm(player.best) === player.best.length
  ) {
    min = { strokes: player.best.length, shots: player.best };
  }
  const solvable = min.strokes !== null ? 'yes' : 'unknown';
  const expected = player
    ? { mean: player.mean, low: player.low, high: player.high }
    : { mean: null, low: null, high: null };
  const suggestedPar = suggestPar(expected.mean, min.strokes, maxStrokes);
  /** @type {Analysis} */
  const analysis = {
    holeInOne: ace,
    minStrokes: min,
    solvable,
    expectedStrokes: expected,
    suggestedPar,
    difficulty: rateDifficulty(expected.mean, min.strokes),
    budget: { shotsSimulated: shooter.shots(), ms: Math.round(now() - started) },
  };
  return {
    analysis,
    problems: analysisProblems(level, analysis, maxStrokes),
    scan,
    distance,
    stats,
  };
}

/**
 * The analysis of a hole whose cup the route check proved unreachable.
 * @param {number} ms
 * @returns {Analysis}
 */
function unreachable(ms) {
  return {
    holeInOne: { possible: false, fraction: 0, shot: null },
    minStrokes: { strokes: null, shots: [] },
    solvable: 'no',
    expectedStrokes: { mean: null, low: null, high: null },
    suggestedPar: null,
    difficulty: null,
    budget: { shotsSimulated: 0, ms: Math.round(ms) },
  };
}

/**
 * The warnings an analysis gives a designer: no way found to hole the ball, a par more than
 * one from the suggestion, a hole in one from more than 5 % of the aim space.
 * @param {any} level
 * @param {Analysis} a
 * @param {number} maxStrokes
 */
export function analysisProblems(level, a, maxStrokes) {
  const problems = [];
  const shots = a.budget.shotsSimulated.toLocaleString('en-US');
  const strokes = (/** @type {number} */ n) => plural(n, 'stroke');
  if (a.solvable === 'unknown') {
    problems.push(
      problem(
        'ANALYSIS_UNSOLVED',
        `The analysis found no way to hole the ball in at most ${strokes(maxStrokes)} ` +
          `(${shots} shots simulated). The hole may be impossible, or need shots the search did not try.`,
      ),
    );
  }
  const { mean, low, high } = a.expectedStrokes;
  if (level.par !== null && a.suggestedPar !== null && Math.abs(level.par - a.suggestedPar) > 1) {
    const played =
      mean === null || low === null || high === null
        ? ''
        : ` a modelled good player takes ${mean.toFixed(2)} strokes on average ` +
          `(95 % interval ${low.toFixed(2)} to ${high.toFixed(2)}),`;
    const doubt = parOutsideInterval(level.par, a.expectedStrokes, a.minStrokes.strokes, maxStrokes)
      ? ''
      : ' The interval is wide (few rounds fitted the budget): play-test the hole before changing its par.';
    problems.push(
      problem(
        'PAR_UNFAIR',
        `Par ${level.par} is ${strokes(Math.abs(level.par - a.suggestedPar))} from the suggested par ${a.suggestedPar}:` +
          `${played} and the fewest found are ${a.minStrokes.strokes ?? 'none'}.${doubt}`,
      ),
    );
  }
  if (a.holeInOne.fraction > ANALYSIS.aceWarnFraction && a.holeInOne.shot) {
    const { vx, vy } = a.holeInOne.shot;
    problems.push(
      problem(
        'ACE_TOO_EASY',
        `A hole in one from ${(100 * a.holeInOne.fraction).toFixed(1)} % of the aim space ` +
          `(direction and power, from the tee), over the ${100 * ANALYSIS.aceWarnFraction} % ` +
          `a hole should allow: for example the shot (${vx.toFixed(3)}, ${vy.toFixed(3)}).`,
      ),
    );
  }
  return problems;
}
