/**
 * The sounds a shot makes (client/audio/sounds.js), from real replays: the box hole of the
 * replay tests played with shared/physics, events on, exactly as the client replays a shot.
 */
import { mapShared } from './import-map.js';
import { boxHole } from './box-hole.js';
import { simulateShot } from '../../../shared/physics/index.js';
import { pointInPolygon } from '../../../shared/level/geometry.js';

mapShared('game/announcements.js');
mapShared('level/geometry.js');
const {
  SOUND,
  shotCues,
  shotPower,
  puttCue,
  wallCue,
  fanfareCue,
  WALL_MIN_SPEED_FRACTION,
  FANFARE_DELAY_S,
} = await import('../../../client/audio/sounds.js');
const { impactSpeeds, createMomentFollower, shotMoments } =
  await import('../../../client/game/shot-moments.js');

const TEE = { x: 60, y: 100 };
const R = 5;
const ROLL_DECEL = 40 * R; // shared/game/defaults.js, scene units / s²
const RESTITUTION = 0.75;

/** A hole, and a shot in it replayed as the client does (record and events). */
function replayIn(options = {}) {
  const { physics, world } = boxHole(options);
  const shoot = (vx, vy, start = TEE) => {
    const result = simulateShot(
      world,
      { x: start.x, y: start.y, vx, vy },
      { dtS: physics.dtS, maxTimeS: physics.maxTimeS, record: true, events: true },
    );
    const cues = shotCues(result, {
      power: shotPower({ vx, vy }, physics.maxShotSpeed),
      maxShotSpeed: physics.maxShotSpeed,
      zones: physics.world.zones,
    });
    return { result, cues };
  };
  return { physics, shoot };
}

const only = (cues, sound) => cues.filter((c) => c.sound === sound);

describe('the putt', () => {
  test('is louder for a harder shot, and a tap is still heard', () => {
    const gains = [0, 0.25, 0.5, 0.75, 1].map((p) => puttCue(p).gain);
    for (let i = 1; i < gains.length; i++) expect(gains[i]).toBeGreaterThan(gains[i - 1]);
    expect(gains[0]).toBeGreaterThan(0);
    expect(gains[4]).toBe(1);
  });

  test("takes its power from the shot vector's length, at t = 0 of every shot", () => {
    const { physics, shoot } = replayIn();
    const max = physics.maxShotSpeed;
    expect(shotPower({ vx: 0.3 * max, vy: 0.4 * max }, max)).toBeCloseTo(0.5, 12);
    expect(shotPower({ vx: 2 * max, vy: 0 }, max)).toBe(1);
    const soft = shoot(0.2 * max, 0).cues;
    const hard = shoot(0.8 * max, 0).cues;
    expect(soft[0]).toMatchObject({ sound: SOUND.PUTT, tS: 0 });
    expect(hard[0]).toMatchObject({ sound: SOUND.PUTT, tS: 0 });
    expect(hard[0].gain).toBeGreaterThan(soft[0].gain);
  });
});

describe('wall hits', () => {
  test('a faster impact is louder; one too soft to hear makes no sound', () => {
    const max = 750;
    expect(wallCue(1, 0.9 * max, max).gain).toBeGreaterThan(wallCue(1, 0.3 * max, max).gain);
    expect(wallCue(1, 0.3 * max, max).gain).toBeGreaterThan(wallCue(1, 0.05 * max, max).gain);
    expect(wallCue(1, 3 * max, max).gain).toBe(1);
    expect(wallCue(1, 0.5 * WALL_MIN_SPEED_FRACTION * max, max)).toBeNull();
  });

  test('the impact speed is the velocity change at the contact: (1 + k) times the speed into the wall', () => {
    const { shoot } = replayIn();
    const v0 = 375;
    const { result } = shoot(-v0, 0); // straight into the left wall, whose face is at x = 10
    expect(result.contacts.length).toBeGreaterThan(0);
    const first = result.contacts[0];
    expect(first.x).toBeCloseTo(10 + R, 6);
    // Rolling deceleration over the 45 units to the wall: v² = v0² − 2 a d.
    const into = Math.sqrt(v0 * v0 - 2 * ROLL_DECEL * 45);
    const [speed] = impactSpeeds(result.trajectory, result.contacts);
    expect(speed / ((1 + RESTITUTION) * into)).toBeCloseTo(1, 2);
  });

  test('a glancing hit is quieter than a head-on one at the same speed', () => {
    const { shoot } = replayIn();
    const speed = 500;
    const angle = (15 * Math.PI) / 180; // 15° off the bottom wall
    const headOn = only(shoot(0, speed).cues, SOUND.WALL)[0];
    const glancing = only(
      shoot(speed * Math.cos(angle), speed * Math.sin(angle)).cues,
      SOUND.WALL,
    )[0];
    expect(headOn.gain).toBeGreaterThan(glancing.gain);
  });

  test('each contact of a shot is a wall hit at its own time, in order; a harder shot hits louder', () => {
    const { shoot } = replayIn();
    const { result, cues } = shoot(600, 260); // a long diagonal, banking off several walls
    const walls = only(cues, SOUND.WALL);
    const speeds = impactSpeeds(result.trajectory, result.contacts);
    const audible = result.contacts.filter((_, i) => speeds[i] >= WALL_MIN_SPEED_FRACTION * 750);
    expect(audible.length).toBeGreaterThanOrEqual(3);
    expect(walls.map((c) => c.tS)).toEqual(audible.map((c) => c.t));
    const softer = only(shoot(300, 130).cues, SOUND.WALL);
    expect(softer[0].gain).toBeLessThan(walls[0].gain);
    // The cues of a shot are in time order.
    const times = cues.map((c) => c.tS);
    expect(times).toEqual([...times].sort((a, b) => a - b));
  });

  test('hits closer together than a rattle are one sound, the loudest', () => {
    const contacts = [
      { t: 0.5, x: 0, y: 0 },
      { t: 0.51, x: -1, y: 0 },
    ];
    // A made-up path along x: in at +400/s, out of the first contact at −100/s, out of the
    // second at +500/s: Δv 500, then 600.
    const trajectory = [0.4, -40, 0, 0.6, -1 + 500 * 0.09, 0];
    const shot = { trajectory, contacts, outcome: 'rest', events: [] };
    const speeds = impactSpeeds(trajectory, contacts);
    expect(speeds[0]).toBeCloseTo(500, 6);
    expect(speeds[1]).toBeCloseTo(600, 6);
    const cues = only(shotCues(shot, { power: 0.5, maxShotSpeed: 750 }), SOUND.WALL);
    expect(cues).toHaveLength(1);
    expect(cues[0].tS).toBe(0.5);
    expect(cues[0].gain).toBeCloseTo(wallCue(0.51, speeds[1], 750).gain, 12);
  });
});

describe('the ground and the end of a shot', () => {
  const SAND = {
    kind: 'sand',
    polygon: [
      [150, 50],
      [250, 50],
      [250, 150],
      [150, 150],
    ],
  };
  const WATER = {
    kind: 'water',
    polygon: [
      [150, 50],
      [250, 50],
      [250, 150],
      [150, 150],
    ],
  };

  test('entering sand sounds each time the ball crosses into it, never when it leaves', () => {
    const { shoot } = replayIn({ zones: [SAND] });
    // Through the sand, off the far wall, and back into the sand, where it stops.
    const { result, cues } = shoot(700, 0);
    const crossings = result.events.filter((e) => e.kind === 'zone');
    expect(crossings.map((e) => e.x)).toEqual([150, 250, 250]); // in, out, in
    expect(only(cues, SOUND.SAND).map((c) => c.tS)).toEqual([crossings[0].t, crossings[2].t]);
  });

  test('a faster ball enters the sand louder; a slope is not sand', () => {
    const fast = only(replayIn({ zones: [SAND] }).shoot(700, 0).cues, SOUND.SAND)[0];
    const slow = only(replayIn({ zones: [SAND] }).shoot(320, 0).cues, SOUND.SAND)[0];
    expect(fast.gain).toBeGreaterThan(slow.gain);
    const slope = { ...SAND, kind: 'slope', slope: [0.1, 0] };
    expect(only(replayIn({ zones: [slope] }).shoot(700, 0).cues, SOUND.SAND)).toHaveLength(0);
  });

  test('water: the splash, where the ball goes in, last; no cup', () => {
    const { result, cues } = replayIn({ zones: [WATER] }).shoot(500, 0);
    expect(result.outcome).toBe('water');
    const splash = cues[cues.length - 1];
    expect(splash.sound).toBe(SOUND.SPLASH);
    expect(splash.tS).toBe(result.events.filter((e) => e.kind === 'zone').at(-1).t);
    expect(only(cues, SOUND.CUP)).toHaveLength(0);
    expect(only(cues, SOUND.SAND)).toHaveLength(0);
  });

  test('holed: the cup drop when the ball is captured, last; no splash', () => {
    const { result, cues } = replayIn().shoot(360, 0); // straight at the cup, slow enough to drop
    expect(result.outcome).toBe('holed');
    expect(cues.at(-1)).toMatchObject({ sound: SOUND.CUP, tS: result.restTime });
    expect(only(cues, SOUND.SPLASH)).toHaveLength(0);
  });

  test('a ball that stops on the green ends in silence', () => {
    const { result, cues } = replayIn().shoot(100, 0);
    expect(result.outcome).toBe('rest');
    expect(cues.map((c) => c.sound)).toEqual([SOUND.PUTT]);
  });

  test("the cues made from the shot's moments (made once, with the cup, for its fate too) are the ones it makes itself", () => {
    const { physics, world } = boxHole({ zones: [SAND] });
    const cup = { x: 340, y: 100 };
    for (const [vx, vy, start] of [
      [700, 0, TEE],
      [360, 0, TEE],
      [-500, 300, { x: 200, y: 100 }],
    ]) {
      const result = simulateShot(
        world,
        { x: start.x, y: start.y, vx, vy },
        { dtS: physics.dtS, maxTimeS: physics.maxTimeS, record: true, events: true },
      );
      const context = {
        power: shotPower({ vx, vy }, physics.maxShotSpeed),
        maxShotSpeed: physics.maxShotSpeed,
        zones: physics.world.zones,
      };
      const moments = shotMoments(result, { zones: physics.world.zones, cup });
      expect(shotCues(result, { ...context, moments })).toEqual(shotCues(result, context));
    }
  });

  test('a point is inside a polygon by the even-odd rule', () => {
    expect(pointInPolygon(200, 100, SAND.polygon)).toBe(true);
    expect(pointInPolygon(100, 100, SAND.polygon)).toBe(false);
    expect(pointInPolygon(200, 151, SAND.polygon)).toBe(false);
  });
});

describe('the fanfare', () => {
  test('plays for a hole in one only, after the cup drop', () => {
    expect(fanfareCue(1, 3, 2)).toEqual({
      sound: SOUND.FANFARE,
      tS: 2 + FANFARE_DELAY_S,
      gain: expect.any(Number),
    });
    expect(fanfareCue(1, null, 0)?.sound).toBe(SOUND.FANFARE); // an ace needs no par
    expect(fanfareCue(2, 4, 2)).toBeNull(); // an eagle is big, but not an ace
    expect(fanfareCue(3, 3, 2)).toBeNull();
    expect(fanfareCue(2, null, 2)).toBeNull();
  });
});

describe('following shots being played', () => {
  const cues = [
    { sound: SOUND.PUTT, tS: 0, gain: 1 },
    { sound: SOUND.WALL, tS: 0.5, gain: 0.5 },
    { sound: SOUND.CUP, tS: 2, gain: 0.9 },
  ];
  const follower = () => createMomentFollower({ lookaheadMs: 100, lateMs: 50 });

  test('gives each cue once, a lookahead before its moment, at its clock time', () => {
    const f = follower();
    const shot = {};
    let asked = 0;
    const cuesOf = () => (asked++, cues);
    expect(f.due(shot, cuesOf, 1000, 900).map((d) => d.atMs)).toEqual([1000]);
    expect(f.due(shot, cuesOf, 1000, 950)).toEqual([]);
    expect(f.due(shot, cuesOf, 1000, 1420)).toEqual([{ item: cues[1], atMs: 1500 }]);
    expect(f.due(shot, cuesOf, 1000, 1430)).toEqual([]);
    expect(f.due(shot, cuesOf, 1000, 2950)).toEqual([{ item: cues[2], atMs: 3000 }]);
    expect(f.due(shot, cuesOf, 1000, 5000)).toEqual([]);
    expect(asked).toBe(1);
  });

  test('drops what is already past (a shot seen halfway); a new replay starts over', () => {
    const f = follower();
    const seenLate = {};
    expect(f.due(seenLate, () => cues, 1000, 1480).map((d) => d.item.sound)).toEqual([SOUND.WALL]);
    expect(f.due(seenLate, () => cues, 1000, 5000)).toEqual([]); // the cup: 2 s late, dropped
    const replaced = {};
    expect(f.due(replaced, () => cues, 5000, 5000).map((d) => d.item.sound)).toEqual([SOUND.PUTT]);
  });
});
