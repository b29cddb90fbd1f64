/**
 * The hole analysis (shared/analysis) on crafted holes with known answers. Every sequence of
 * shots it reports is replayed here from the tee through simulateShot, with the game's
 * physics (holePhysics), and must hole the ball in as many strokes as it says.
 */
import { analyzeHole, analysisProblems } from '../../../shared/analysis/index.js';
import { createShooter, EXPLORE_DT_S } from '../../../shared/analysis/shooter.js';
import { holePhysics } from '../../../shared/game/index.js';
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { checkShotVector } from '../../../shared/game/shot.js';
import { hole, layer, load } from '../level/svg.js';

/** Replays shots from the tee as the server plays them; the results, in order. */
function replay(level, shots) {
  const physics = holePhysics(level);
  const world = createWorld(physics.world);
  let at = { ...physics.tee };
  return shots.map(({ vx, vy }) => {
    expect(checkShotVector(vx, vy)).toBeNull();
    const result = simulateShot(
      world,
      { x: at.x, y: at.y, vx: vx * physics.maxShotSpeed, vy: vy * physics.maxShotSpeed },
      { dtS: physics.dtS, maxTimeS: physics.maxTimeS, events: true },
    );
    if (result.outcome === 'rest') at = { x: result.x, y: result.y };
    return result;
  });
}

/** The analysis's proofs hold: the fewest-strokes shots and the ace replay to the cup. */
function expectProofs(level, analysis) {
  if (analysis.solvable === 'yes') {
    const results = replay(level, analysis.minStrokes.shots);
    expect(results).toHaveLength(analysis.minStrokes.strokes);
    expect(results.slice(0, -1).map((r) => r.outcome)).toEqual(
      results.slice(0, -1).map(() => 'rest'),
    );
    expect(results[results.length - 1].outcome).toBe('holed');
  } else {
    expect(analysis.minStrokes).toEqual({ strokes: null, shots: [] });
  }
  if (analysis.holeInOne.shot) {
    expect(replay(level, [analysis.holeInOne.shot])[0].outcome).toBe('holed');
  }
}

const ANALYSIS_KEYS = [
  'holeInOne',
  'minStrokes',
  'solvable',
  'expectedStrokes',
  'suggestedPar',
  'difficulty',
  'budget',
];

describe('crafted holes with known answers', () => {
  test('a straight ace: an open green with the cup in line', () => {
    const level = load(hole());
    const { analysis } = analyzeHole(level);
    expect(Object.keys(analysis)).toEqual(ANALYSIS_KEYS);
    expect(analysis.holeInOne.possible).toBe(true);
    expect(analysis.holeInOne.fraction).toBeGreaterThan(0);
    expect(analysis.minStrokes.strokes).toBe(1);
    expect(analysis.solvable).toBe('yes');
    // Straight at the cup, some power of the grid holes without touching a wall.
    const straight = replay(
      level,
      Array.from({ length: 24 }, (_, k) => ({ vx: (k + 1) / 24, vy: 0 })),
    );
    expect(straight.some((r) => r.outcome === 'holed' && r.contacts.length === 0)).toBe(true);
    const { mean, low, high } = analysis.expectedStrokes;
    expect(low).toBeLessThanOrEqual(mean);
    expect(high).toBeGreaterThanOrEqual(mean);
    expect(mean).toBeLessThan(2.5);
    expect(analysis.suggestedPar).toBe(2);
    expect(analysis.budget.shotsSimulated).toBeGreaterThan(1000);
    expectProofs(level, analysis);
  });

  test('a hole whose only ace is a bank shot: a wall hides the cup from the tee', () => {
    // A wall across the green from the top down to y = 150 at x = 200: the straight line from
    // the tee (50, 100) to the cup (350, 100) is blocked; banking off the bottom wall, through
    // the gap below it, reaches the cup.
    const walls =
      '<rect id="border" x="10" y="10" width="380" height="180"/>' +
      '<path id="screen" d="M 200,10 V 150"/>';
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([]);
    const { analysis } = analyzeHole(level);
    expect(analysis.holeInOne.possible).toBe(true);
    const [ace] = replay(level, [analysis.holeInOne.shot]);
    expect(ace.outcome).toBe('holed');
    expect(ace.contacts.length).toBeGreaterThanOrEqual(1);
    // The aim is not at the cup: straight at it, every power stops at the screen.
    const straight = replay(
      level,
      Array.from({ length: 20 }, (_, i) => ({ vx: (i + 1) / 20, vy: 0 })),
    );
    expect(straight.every((r) => r.outcome !== 'holed')).toBe(true);
    expectProofs(level, analysis);
  });

  test('a maze that needs at least three strokes: each finds the next turn', () => {
    // A corridor 2,980 long with baffles from alternate sides: one route, and the cup 2,920
    // from the tee. On this hole a ball rolls at most v^2 / (2a) = 150^2 / 80 r = 1,406.25
    // units (r = 5, no slopes, no kicks, restitution below 1), so two strokes reach at most
    // 2,812.5 < 2,920 - 8: three strokes at least, a proof the analysis's answer must respect.
    const baffles = [400, 800, 1200, 1600, 2000, 2400]
      .map((x, i) => `<path id="baffle${i}" d="M ${x},${i % 2 ? 110 : 10} V ${i % 2 ? 190 : 90}"/>`)
      .join('');
    const level = load(
      hole({
        viewBox: '0 0 3000 200',
        walls: `<rect id="border" x="10" y="10" width="2980" height="180"/>${baffles}`,
        tee: '<circle id="tee" cx="40" cy="100" r="5"/>',
        cup: '<circle id="cup" cx="2960" cy="100" r="8"/>',
      }),
    );
    expect(level.errors).toEqual([]);
    const { analysis } = analyzeHole(level);
    expect(analysis.holeInOne.possible).toBe(false); // proved: out of reach
    expect(analysis.solvable).toBe('yes');
    expect(analysis.minStrokes.strokes).toBeGreaterThanOrEqual(3);
    expect(analysis.minStrokes.strokes).toBeLessThanOrEqual(5);
    expect(analysis.expectedStrokes.mean).toBeGreaterThanOrEqual(3);
    expect(analysis.suggestedPar).toBeGreaterThanOrEqual(analysis.minStrokes.strokes);
    expectProofs(level, analysis);
  });

  test('a proved-unreachable cup: "no", as strong as the route proof', () => {
    const walls =
      '<rect id="border" x="10" y="10" width="380" height="180"/>' +
      '<rect id="box" x="320" y="70" width="60" height="60"/>';
    const level = load(hole({ walls }));
    expect(level.errors.map((e) => e.code)).toContain('CUP_UNREACHABLE');
    const { analysis, problems } = analyzeHole(level);
    expect(analysis.solvable).toBe('no');
    expect(analysis.holeInOne).toEqual({ possible: false, fraction: 0, shot: null });
    expect(analysis.minStrokes).toEqual({ strokes: null, shots: [] });
    expect(analysis.suggestedPar).toBeNull();
    expect(problems).toEqual([]); // the loader's CUP_UNREACHABLE error says it already
  });

  test('a gap exactly the ball wide: only a perfect straight shot grazes through', () => {
    // A wall across the green at x = 200 with a gap from y = 95 to 105, 10 = 2r, centred on
    // the line from the tee (50, 100) to the cup (350, 100). The route check cannot decide
    // (REACH_UNCHECKED); the physics lets through a ball that touches both ends at once and
    // moves along the gap, so exactly straight shots hole, and nothing else gets through.
    const walls =
      '<rect id="border" x="10" y="10" width="380" height="180"/>' +
      '<path id="upper" d="M 200,10 V 95"/><path id="lower" d="M 200,105 V 190"/>';
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([]);
    expect(level.warnings.map((w) => w.code)).toEqual(['REACH_UNCHECKED']);
    const { analysis } = analyzeHole(level);
    expect(analysis.solvable).toBe('yes');
    expect(analysis.minStrokes.strokes).toBe(1);
    expect(analysis.minStrokes.shots[0].vy).toBe(0);
    expect(analysis.holeInOne.shot?.vy).toBe(0);
    // One direction of 360: a few powers of the straight one.
    expect(analysis.holeInOne.fraction).toBeGreaterThan(0);
    expect(analysis.holeInOne.fraction).toBeLessThan(1 / 360);
    // A person's 2° never threads it: every round ends at the cap.
    expect(analysis.expectedStrokes).toEqual({ mean: 10, low: 10, high: 10 });
    expect(analysis.difficulty).toBe(5);
    expectProofs(level, analysis);
  });

  test('teleporters: the only way to the cup is through one', () => {
    // The tee's half is closed; an entry circle there leads to the cup's half.
    const walls =
      '<rect id="border" x="10" y="10" width="380" height="180"/>' +
      '<path id="divide" d="M 200,10 V 190"/>';
    const teleports = layer(
      'teleports',
      '<circle id="in-a" data-exit="out-a" cx="130" cy="150" r="14"/>' +
        '<circle id="out-a" cx="260" cy="100" r="4"/>',
    );
    const level = load(hole({ walls, layers: teleports }));
    expect(level.errors).toEqual([]);
    const { analysis } = analyzeHole(level);
    expect(analysis.solvable).toBe('yes');
    const results = replay(level, analysis.minStrokes.shots);
    expect(results.flatMap((r) => r.events.filter((e) => e.kind === 'teleport'))).not.toEqual([]);
    expectProofs(level, analysis);
  });
});

describe('proofs are confirmed with the game’s own step', () => {
  test('confirm: the strokes of a sequence that holes, null for one that does not', () => {
    const level = load(hole());
    const shooter = createShooter(level, { work: 1e9 });
    const { analysis } = analyzeHole(level);
    const ace = /** @type {{ vx: number, vy: number }} */ (analysis.holeInOne.shot);
    expect(shooter.confirm([ace])).toBe(1);
    // A soft putt stops short; a sequence that holes before its last shot proves nothing.
    const soft = { vx: 0.1, vy: 0 };
    expect(shooter.confirm([soft])).toBeNull();
    expect(shooter.confirm([ace, soft])).toBeNull(); // holed before its last shot
    expect(shooter.confirm([])).toBeNull();
    // Confirming plays even when the exploring budget is spent.
    const spent = createShooter(level, { work: 0 });
    expect(spent.shoot(50, 100, 0.5, 0)).toBeNull();
    expect(spent.confirm([ace])).toBe(1);
  });

  test('the exploring step is coarser than the game’s, and gives the game’s outcomes', () => {
    expect(EXPLORE_DT_S).toBe(1 / 30);
    const level = load(hole());
    const physics = holePhysics(level);
    expect(physics.dtS).toBeLessThan(EXPLORE_DT_S);
    const world = createWorld(physics.world);
    for (let d = 0; d < 36; d += 1) {
      for (const power of [0.3, 0.45, 0.6, 1]) {
        const a = (2 * Math.PI * d) / 36;
        const shot = {
          ...physics.tee,
          vx: Math.cos(a) * power * physics.maxShotSpeed,
          vy: Math.sin(a) * power * physics.maxShotSpeed,
        };
        const game = simulateShot(world, shot, { dtS: physics.dtS, maxTimeS: physics.maxTimeS });
        const coarse = simulateShot(world, shot, { dtS: EXPLORE_DT_S, maxTimeS: physics.maxTimeS });
        expect(coarse.outcome).toBe(game.outcome);
        expect(Math.hypot(coarse.x - game.x, coarse.y - game.y)).toBeLessThan(1e-9);
      }
    }
  });
});

describe('the budget and determinism', () => {
  const walls =
    '<rect id="border" x="10" y="10" width="380" height="180"/>' +
    '<path id="screen" d="M 200,10 V 150"/>';

  test('the same hole gives the same analysis, but for the time it took', () => {
    const level = load(hole({ walls }));
    const strip = (a) => ({ ...a, budget: { ...a.budget, ms: 0 } });
    const one = analyzeHole(level);
    const two = analyzeHole(load(hole({ walls })));
    expect(strip(two.analysis)).toEqual(strip(one.analysis));
    expect(two.problems).toEqual(one.problems);
  });

  test('the seed is the modelled player’s: another seed plays other errors', () => {
    const level = load(hole({ walls }));
    const a = analyzeHole(level, { seed: 1 }).analysis;
    const b = analyzeHole(level, { seed: 2 }).analysis;
    expect(b.holeInOne).toEqual(a.holeInOne);
    expect(b.minStrokes).toEqual(a.minStrokes);
    expect(b.budget.shotsSimulated).not.toBe(a.budget.shotsSimulated);
  });

  test('a budget too small gives "unknown", never an error', () => {
    const level = load(hole({ walls }));
    const { analysis, problems } = analyzeHole(level, { work: 2_000 });
    expect(analysis.budget.shotsSimulated).toBeLessThan(40);
    expect(analysis.solvable).toBe('unknown');
    expect(analysis.holeInOne.possible).toBeNull();
    expect(analysis.expectedStrokes).toEqual({ mean: null, low: null, high: null });
    expect(problems.map((p) => p.code)).toEqual(['ANALYSIS_UNSOLVED']);
  });

  test('an invalid hole that is not proved unreachable is not analysed', () => {
    const level = load(hole({ cup: null }));
    expect(level.ok).toBe(false);
    expect(analyzeHole(level)).toBeNull();
  });
});

describe('what a designer is told', () => {
  const base = {
    holeInOne: { possible: true, fraction: 0.072, shot: { vx: 0.5, vy: -0.125 } },
    minStrokes: { strokes: 1, shots: [{ vx: 0.5, vy: -0.125 }] },
    solvable: 'yes',
    expectedStrokes: { mean: 1.6, low: 1.4, high: 1.8 },
    suggestedPar: 2,
    difficulty: 2,
    budget: { shotsSimulated: 12345, ms: 800 },
  };

  test('a hole in one from more than 5 % of the aim space, with the shot', () => {
    const [p] = analysisProblems({ par: 2 }, base, 10);
    expect(p.code).toBe('ACE_TOO_EASY');
    expect(p.message).toMatch(/7\.2 % of the aim space .* over the 5 % .*\(0\.500, -0\.125\)/);
  });

  test('a par more than one stroke from the suggestion, with what was found', () => {
    const problems = analysisProblems(
      { par: 4 },
      { ...base, holeInOne: { ...base.holeInOne, fraction: 0.01 } },
      10,
    );
    expect(problems.map((p) => p.code)).toEqual(['PAR_UNFAIR']);
    expect(problems[0].message).toMatch(
      /^Par 4 is 2 strokes from the suggested par 2: a modelled good player takes 1\.60 strokes on average \(95 % interval 1\.40 to 1\.80\), and the fewest found are 1\./,
    );
    // One stroke away is fair; no par set is nothing to judge.
    expect(
      analysisProblems(
        { par: 3 },
        { ...base, holeInOne: { ...base.holeInOne, fraction: 0.01 } },
        10,
      ),
    ).toEqual([]);
    expect(
      analysisProblems(
        { par: null },
        { ...base, holeInOne: { ...base.holeInOne, fraction: 0.01 } },
        10,
      ),
    ).toEqual([]);
  });
});
