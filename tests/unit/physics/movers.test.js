/**
 * Movers (issue 16): the swept solver against the independent reference
 * (mover-reference.js) in random rotate and slide scenarios at every dt, and the model's
 * pose, velocity and speed bound.
 */
import { readFileSync } from 'node:fs';
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import {
  buildMovers,
  normalizeMovers,
  pointVelocity,
  poseAt,
} from '../../../shared/physics/movers.js';
import { finiteNumber } from '../../../shared/physics/definition.js';
import { rng } from '../../fixtures/random.js';
import { DTS, rectangle } from './helpers.js';
import { referenceGap, referenceShot } from './mover-reference.js';

/** The course size of the scenarios (scene units): agreement is asked to 1e-9 of it. */
const COURSE = 400;
const TOL = 1e-9 * COURSE;
const DURATION_S = 4;
const MAX_CONTACTS = 6;

/**
 * A random scenario: one mover near the middle, a ball at rest or moving, clear of it.
 * @param {'rotate' | 'slide'} kind
 * @param {number} seed
 */
function scenario(kind, seed) {
  const rand = rng(seed);
  const between = (lo, hi) => lo + (hi - lo) * rand();
  const period = between(0.5, 4) * (rand() < 0.5 ? -1 : 1);
  /** @type {any} */
  let mover;
  if (kind === 'rotate') {
    const px = between(-50, 50);
    const py = between(-50, 50);
    const blades = 1 + Math.floor(rand() * 4);
    const segments = [];
    const start = rand();
    for (let b = 0; b < blades; b++) {
      const ang = 2 * Math.PI * (start + b / blades);
      const len = between(40, 150);
      const inner = rand() < 0.3 ? between(5, 30) : 0;
      segments.push([
        px + inner * Math.cos(ang),
        py + inner * Math.sin(ang),
        px + len * Math.cos(ang),
        py + len * Math.sin(ang),
      ]);
    }
    mover = { segments, motion: { kind, pivot: [px, py], periodS: period, phase: rand() } };
  } else {
    const segments = [];
    const n = 1 + Math.floor(rand() * 2);
    for (let i = 0; i < n; i++) {
      const x = between(-100, 100);
      const y = between(-100, 100);
      const ang = 2 * Math.PI * rand();
      const len = between(20, 120);
      segments.push([x, y, x + len * Math.cos(ang), y + len * Math.sin(ang)]);
    }
    const ang = 2 * Math.PI * rand();
    const off = between(30, 200);
    mover = {
      segments,
      motion: {
        kind,
        offset: [off * Math.cos(ang), off * Math.sin(ang)],
        periodS: period,
        phase: rand(),
      },
    };
  }
  mover.restitution = between(0.3, 1);
  const radius = between(4, 10);
  const def = {
    segments: [],
    radius,
    restitution: 0.8,
    rollDecelPerS2: rand() < 0.2 ? 0 : between(20, 150),
    movers: [mover],
  };
  const speed = rand() < 0.25 ? 0 : between(20, 600);
  const dir = 2 * Math.PI * rand();
  // The hole time at the start, a whole number of ticks at every dt.
  const startS = Math.floor(rand() * 8) / 2;
  let x;
  let y;
  do {
    x = between(-180, 180);
    y = between(-180, 180);
  } while (referenceGap(def, x, y, startS) < 1);
  return { def, shot: { x, y, vx: speed * Math.cos(dir), vy: speed * Math.sin(dir) }, startS };
}

function compare(kind, seeds) {
  const worst = { pos: 0, t: 0 };
  let compared = 0;
  let grazes = 0;
  let carriedShots = 0;
  for (const seed of seeds) {
    const sc = scenario(kind, seed);
    const world = createWorld(sc.def);
    for (const dtS of DTS) {
      const startTick = Math.round(sc.startS / dtS);
      let res;
      try {
        res = simulateShot(world, sc.shot, {
          dtS,
          maxTimeS: DURATION_S,
          startTick,
        });
      } catch (e) {
        throw new Error(`seed ${seed} dt ${dtS}: ${e.message}`, { cause: e });
      }
      const ref = referenceShot(sc.def, sc.shot, {
        holeT0: startTick * dtS,
        tEnd: res.t,
        maxContacts: MAX_CONTACTS + 1,
        pushGap: world.scale / 1048576,
      });
      if (ref.graze) {
        grazes++;
        continue;
      }
      // Carried: contacts closing in on one instant (a ball caught in a notch of the mover,
      // an inelastic collapse without end); the solver's per-step budget ends it (the pinch
      // rule), the reference cannot. Compared up to there.
      const gaps = ref.contacts.slice(1).map((c, i) => c.t - ref.contacts[i].t);
      const carried = gaps.findIndex((g) => g < 0.01);
      if (carried >= 0) {
        carriedShots++;
        ref.contacts.length = carried;
      }
      expect(Number.isFinite(res.x) && Number.isFinite(res.y)).toBe(true);
      const n = Math.min(MAX_CONTACTS, ref.contacts.length);
      const got = res.contacts.slice(0, n);
      if (got.length !== n) {
        throw new Error(
          `seed ${seed} dt ${dtS}: ${res.contacts.length} contacts, reference ${ref.contacts.length}: ${JSON.stringify(res.contacts.slice(0, 3))} vs ${JSON.stringify(ref.contacts.slice(0, 3))}`,
        );
      }
      for (let c = 0; c < n; c++) {
        const d = Math.hypot(got[c].x - ref.contacts[c].x, got[c].y - ref.contacts[c].y);
        worst.pos = Math.max(worst.pos, d);
        worst.t = Math.max(worst.t, Math.abs(got[c].t - ref.contacts[c].t));
        if (!(d <= TOL)) {
          throw new Error(`seed ${seed} dt ${dtS} contact ${c}: off by ${d}`);
        }
      }
      if (carried < 0 && ref.contacts.length <= MAX_CONTACTS) {
        expect(res.contacts.length).toBe(ref.contacts.length);
        const d = Math.hypot(res.x - ref.x, res.y - ref.y);
        worst.pos = Math.max(worst.pos, d);
        if (!(d <= TOL)) throw new Error(`seed ${seed} dt ${dtS}: final off by ${d}`);
      }
      compared++;
    }
  }
  return { worst, compared, grazes, carriedShots };
}

const SEEDS = Array.from({ length: 200 }, (_, i) => 1000 + i);

describe('movers against the independent reference', () => {
  test.each(['rotate', 'slide'])(
    '200 random %s scenarios agree within 1e-9 of the course at every dt',
    (kind) => {
      const { worst, compared, grazes, carriedShots } = compare(kind, SEEDS);
      console.log(
        `${kind}: ${compared} shots compared (${carriedShots} carried, compared up to there), ` +
          `${grazes} grazes skipped; worst ${worst.pos / COURSE} of the course, ${worst.t} s`,
      );
      expect(compared).toBeGreaterThanOrEqual(0.95 * SEEDS.length * DTS.length);
      expect(carriedShots).toBeLessThanOrEqual(0.05 * SEEDS.length * DTS.length);
    },
  );
});

/** A built mover set from plain definitions. */
function built(movers) {
  return buildMovers(normalizeMovers(movers, finiteNumber, 0.8));
}

describe('the mover model', () => {
  test('a positive period turns clockwise on screen (y down), a negative one anticlockwise, a quarter turn exactly', () => {
    const cw = built([
      { segments: [[10, 0, 20, 0]], motion: { kind: 'rotate', pivot: [0, 0], periodS: 4 } },
    ]);
    poseAt(cw, 1);
    expect(Array.from(cw.posed)).toEqual([0, 10, 0, 20]);
    const ccw = built([
      { segments: [[10, 0, 20, 0]], motion: { kind: 'rotate', pivot: [0, 0], periodS: -4 } },
    ]);
    poseAt(ccw, 1);
    expect(Array.from(ccw.posed)).toEqual([0, -10, 0, -20]);
    // The phase adds to u: half a turn at t = 0.
    const half = built([
      {
        segments: [[13, 7, 23, 7]],
        motion: { kind: 'rotate', pivot: [3, 7], periodS: 2, phase: 0.5 },
      },
    ]);
    poseAt(half, 0);
    expect(Array.from(half.posed)).toEqual([-7, 7, -17, 7]);
  });

  test('a slide follows the triangle wave: out at constant speed, back, turning at the ends', () => {
    const mv = built([
      { segments: [[0, 0, 10, 0]], motion: { kind: 'slide', offset: [0, 40], periodS: 2 } },
    ]);
    const at = (t) => {
      poseAt(mv, t);
      return [mv.posed[1], mv.pose[5]];
    };
    expect(at(0)).toEqual([0, 40]);
    expect(at(0.5)).toEqual([20, 40]);
    expect(at(1)).toEqual([40, -40]);
    expect(at(1.5)).toEqual([20, -40]);
    expect(at(2)).toEqual([0, 40]);
  });

  test('the velocity of a point is the derivative of its pose, and the speed bound holds for every point', () => {
    const rand = rng(5);
    for (let n = 0; n < 200; n++) {
      const kind = n % 2 === 0 ? 'rotate' : 'slide';
      const seg = [rand() * 200 - 100, rand() * 200 - 100, rand() * 200 - 100, rand() * 200 - 100];
      const periodS = (0.5 + 3 * rand()) * (rand() < 0.5 ? -1 : 1);
      const motion =
        kind === 'rotate'
          ? { kind, pivot: [rand() * 100 - 50, rand() * 100 - 50], periodS, phase: rand() }
          : { kind, offset: [rand() * 100 - 50, rand() * 100 - 50], periodS, phase: rand() };
      const mv = built([{ segments: [seg], motion }]);
      const t = 10 * rand();
      const f = rand();
      const h = 1e-6;
      const point = (tt) => {
        poseAt(mv, tt);
        const p = mv.posed;
        return [p[0] + f * (p[2] - p[0]), p[1] + f * (p[3] - p[1])];
      };
      const a = point(t - h);
      const b = point(t + h);
      const [x, y] = point(t);
      const v = [0, 0];
      pointVelocity(mv, 0, x, y, v);
      const fd = [(b[0] - a[0]) / (2 * h), (b[1] - a[1]) / (2 * h)];
      // A slide's turn is a kink: the difference straddles it only within h of the turn.
      const u = t / periodS + motion.phase;
      const nearTurn =
        Math.abs(2 * (u - Math.floor(u)) - Math.round(2 * (u - Math.floor(u)))) < 1e-5;
      if (!nearTurn)
        expect(Math.hypot(fd[0] - v[0], fd[1] - v[1])).toBeLessThan(1e-4 * (1 + Math.hypot(...v)));
      expect(Math.hypot(...v)).toBeLessThanOrEqual(mv.maxSpeed);
      for (const e of [0, 2]) {
        pointVelocity(mv, 0, mv.posed[e], mv.posed[e + 1], v);
        expect(Math.hypot(...v)).toBeLessThanOrEqual(mv.maxSpeed);
      }
      // Tight: within 1e-5 of the fastest point's speed.
      const fastest =
        kind === 'rotate'
          ? (2 *
              Math.PI *
              Math.max(
                Math.hypot(seg[0] - motion.pivot[0], seg[1] - motion.pivot[1]),
                Math.hypot(seg[2] - motion.pivot[0], seg[3] - motion.pivot[1]),
              )) /
            Math.abs(periodS)
          : (2 * Math.hypot(...motion.offset)) / Math.abs(periodS);
      expect(mv.maxSpeed).toBeLessThan(fastest * (1 + 1e-5));
    }
  });

  test("the pose uses trig.js's own sine and cosine, never Math.sin or Math.cos", () => {
    for (const file of ['movers.js', 'mover-contact.js']) {
      const src = readFileSync(new URL(`../../../shared/physics/${file}`, import.meta.url), 'utf8');
      // The code, without its comments (which name what it does not use).
      const code = src.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
      expect(code).not.toMatch(/Math\.(sin|cos|tan|atan2|pow|hypot)\b|[\w)\]] *\*\* *[\w(]/);
    }
  });

  test.each([
    [{ movers: 3 }, 'movers'],
    [
      { movers: [{ segments: [], motion: { kind: 'rotate', pivot: [0, 0], periodS: 1 } }] },
      'movers[0].segments',
    ],
    [
      {
        movers: [
          { segments: [[0, 0, 0, 0]], motion: { kind: 'rotate', pivot: [0, 0], periodS: 1 } },
        ],
      },
      'movers[0].segments[0]',
    ],
    [
      {
        movers: [
          { segments: [[0, 0, 1, NaN]], motion: { kind: 'rotate', pivot: [0, 0], periodS: 1 } },
        ],
      },
      'movers[0].segments[0][3]',
    ],
    [
      {
        movers: [{ segments: [[0, 0, 1, 0]], motion: { kind: 'spin', pivot: [0, 0], periodS: 1 } }],
      },
      'movers[0].motion.kind',
    ],
    [
      { movers: [{ segments: [[0, 0, 1, 0]], motion: { kind: 'rotate', periodS: 1 } }] },
      'movers[0].motion.pivot',
    ],
    [
      {
        movers: [
          { segments: [[0, 0, 1, 0]], motion: { kind: 'rotate', pivot: [0, 0], periodS: 0 } },
        ],
      },
      'movers[0].motion.periodS',
    ],
    [
      {
        movers: [
          {
            segments: [[0, 0, 1, 0]],
            motion: { kind: 'rotate', pivot: [0, 0], periodS: 1, phase: 1 },
          },
        ],
      },
      'movers[0].motion.phase',
    ],
    [
      {
        movers: [
          { segments: [[0, 0, 1, 0]], motion: { kind: 'slide', offset: [0, 0], periodS: 1 } },
        ],
      },
      'movers[0].motion.offset',
    ],
    [
      {
        movers: [
          {
            segments: [[0, 0, 1, 0]],
            motion: { kind: 'slide', offset: [0, 1], periodS: 1 },
            restitution: 2,
          },
        ],
      },
      'movers[0].restitution',
    ],
    [
      {
        movers: [
          { segments: [[0, 0, 1, 0]], motion: { kind: 'slide', offset: [0, 1], periodS: 1 } },
        ],
        solver: 'discrete',
      },
      'movers',
    ],
  ])('a bad definition is refused, naming the field (%#)', (extra, field) => {
    expect(() => createWorld({ segments: [], radius: 1, ...extra })).toThrow(
      expect.objectContaining({ code: 'PHYSICS_BAD_DEFINITION', field }),
    );
  });

  test('startTick must be a whole number of ticks >= 0, and sets the hole clock', () => {
    const world = createWorld({
      segments: [],
      radius: 5,
      rollDecelPerS2: 0,
      movers: [
        { segments: [[0, 0, 100, 0]], motion: { kind: 'slide', offset: [0, 100], periodS: 2 } },
      ],
    });
    const ball = { x: 50, y: 50, vx: 0, vy: 0 };
    for (const bad of [-1, 1.5, NaN, '3']) {
      expect(() => simulateShot(world, ball, { dtS: 1 / 60, maxTimeS: 1, startTick: bad })).toThrow(
        expect.objectContaining({ field: 'options.startTick' }),
      );
    }
    // From hole time 0 the slide meets the ball at s = 0.45, 0.45 s; from tick 15 (0.25 s) on,
    // 0.25 s earlier in shot time.
    const a = simulateShot(world, ball, { dtS: 1 / 60, maxTimeS: 1 });
    const b = simulateShot(world, ball, { dtS: 1 / 60, maxTimeS: 1, startTick: 15 });
    expect(a.contacts[0].t).toBeCloseTo(0.45, 12);
    expect(b.contacts[0].t).toBeCloseTo(0.2, 12);
  });
});

describe('movers and the rest of the world', () => {
  test('an empty movers list gives the walls-only results bit for bit', () => {
    const rand = rng(11);
    const def = {
      segments: rectangle(0, 0, 400, 300),
      radius: 6,
      restitution: 0.75,
      rollDecelPerS2: 120,
    };
    const plain = createWorld(def);
    const empty = createWorld({ ...def, movers: [] });
    expect(empty.movers).toBeNull();
    for (let n = 0; n < 50; n++) {
      const shot = {
        x: 20 + 360 * rand(),
        y: 20 + 260 * rand(),
        vx: 1500 * rand() - 750,
        vy: 1500 * rand() - 750,
      };
      const opts = { dtS: DTS[n % DTS.length], maxTimeS: 20 };
      expect(simulateShot(empty, shot, opts).hash).toBe(simulateShot(plain, shot, opts).hash);
    }
  });

  test('a world is reusable: the same shot at the same tick gives the same hash after any other', () => {
    const world = createWorld({
      segments: rectangle(0, 0, 400, 400),
      radius: 5,
      rollDecelPerS2: 50,
      movers: [
        {
          segments: [
            [200, 200, 200, 396],
            [200, 200, 200, 4],
          ],
          motion: { kind: 'rotate', pivot: [200, 200], periodS: 1 },
        },
      ],
    });
    const a = { x: 200, y: 395, vx: 0, vy: 0 };
    const b = { x: 50, y: 50, vx: 900, vy: 700 };
    const opts = { dtS: 1 / 60, maxTimeS: 10, startTick: 17 };
    const first = simulateShot(world, a, opts).hash;
    simulateShot(world, b, { ...opts, startTick: 3 });
    expect(simulateShot(world, a, opts).hash).toBe(first);
  });
});
