/**
 * The Funfair course (levels/funfair, issues 13 and 16): eleven holes that show the course
 * elements, each valid for level-check and finished within its par by recorded shots (from a
 * search with the game's physics, tests/fixtures/levels/funfair-plays.json) replayed from the
 * tee; at least two holes with slopes, one with one-way walls, one with teleporters, a windmill
 * and sliding gates; the bumper hole aced by banking off its bumper; and the movers' holes aced
 * only at the right moment of the hole clock.
 */
import { readFileSync } from 'node:fs';
import { shooter } from './planner.js';
import { load } from './svg.js';
import { holePhysics } from '../../../shared/game/index.js';

const dir = new URL('../../../levels/funfair/', import.meta.url);
const course = JSON.parse(readFileSync(new URL('course.json', dir), 'utf8'));
const plays = JSON.parse(
  readFileSync(new URL('../../fixtures/levels/funfair-plays.json', import.meta.url), 'utf8'),
).holes;
const levels = course.holes.map((h) => ({
  ...h,
  level: load(readFileSync(new URL(h.file, dir)), { fileName: h.file }),
}));

test('eleven holes, each valid with no warnings, with the par of course.json', () => {
  expect(course.name).toBe('Funfair');
  expect(levels).toHaveLength(11);
  for (const { file, par, level } of levels) {
    expect({ file, errors: level.errors, warnings: level.warnings }).toEqual({
      file,
      errors: [],
      warnings: [],
    });
    expect(level.par).toBe(par);
  }
});

test('the elements: slopes on at least two holes, one-way walls, teleporters and bumpers', () => {
  const having = (test) => levels.filter(({ level }) => test(level)).length;
  expect(having((l) => l.zones.some((z) => z.kind === 'slope'))).toBeGreaterThanOrEqual(2);
  expect(having((l) => l.walls.some((w) => w.oneWay))).toBeGreaterThanOrEqual(1);
  expect(having((l) => (l.teleports ?? []).length > 0)).toBeGreaterThanOrEqual(1);
  expect(
    having((l) => l.walls.some((w) => w.restitution !== undefined || w.kick)),
  ).toBeGreaterThanOrEqual(1);
  for (const kind of ['rotate', 'slide']) {
    expect(having((l) => (l.movers ?? []).some((m) => m.motion.kind === kind))).toBe(1);
  }
});

test.each(['10-windmill.svg', '11-sliding-gates.svg'])(
  '%s: the recorded ace holes out only at the right moment of the hole clock',
  (file) => {
    const { level } = levels.find((h) => h.file === file) ?? {};
    const [[vx, vy, tick]] = plays[file];
    const { tee, shoot } = shooter(level);
    expect(shoot(tee, [vx, vy, tick]).outcome).toBe('holed');
    // The same shot over one of the movers' periods: most moments it does not hole out.
    const periodTicks = Math.round(
      Math.abs(level.movers[0].motion.periodS) / holePhysics(level).dtS,
    );
    let holed = 0;
    const tries = 40;
    for (let i = 0; i < tries; i++) {
      if (shoot(tee, [vx, vy, tick + Math.round((i * periodTicks) / tries)]).outcome === 'holed')
        holed++;
    }
    expect(holed).toBeGreaterThan(0);
    expect(holed).toBeLessThan(tries / 2);
  },
);

test.each(levels.map((h) => [h.file, h]))(
  '%s is finished within its par by the recorded shots',
  (file, { par, level }) => {
    const shots = plays[file];
    expect(shots.length).toBeLessThanOrEqual(par);
    const { tee, shoot } = shooter(level);
    let at = { ...tee };
    let last = null;
    for (const shot of shots) {
      last = shoot(at, shot);
      expect(['rest', 'holed']).toContain(last.outcome);
      at = { x: last.x, y: last.y };
    }
    expect(last?.outcome).toBe('holed');
  },
);

test('Bumper Bank is aced by banking off its bumper', () => {
  const { level } = levels.find((h) => h.file === '02-bumper-bank.svg') ?? {};
  const [ace] = plays['02-bumper-bank.svg'];
  const { tee, shoot } = shooter(level);
  const result = shoot(tee, ace);
  expect(result.outcome).toBe('holed');
  // Not at the cup: the cup lies off the line of the shot, and the ball touched the bumper.
  const toCup = Math.atan2(level.cup.y - tee.y, level.cup.x - tee.x);
  expect(Math.abs(Math.atan2(ace[1], ace[0]) - toCup)).toBeGreaterThan(0.2);
  const bumpers = holePhysics(level).world.walls.filter((w) => !w.oneWay);
  const onBumper = (c) =>
    bumpers.some(({ segment: [x1, y1, x2, y2] }) => {
      const ex = x2 - x1;
      const ey = y2 - y1;
      const t = Math.max(0, Math.min(1, ((c.x - x1) * ex + (c.y - y1) * ey) / (ex * ex + ey * ey)));
      return Math.hypot(c.x - x1 - t * ex, c.y - y1 - t * ey) < level.ball.r + 1e-6;
    });
  expect(result.contacts.some(onBumper)).toBe(true);
});
