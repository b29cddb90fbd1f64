/**
 * Movers in levels (issue 16): the `movers` layer's groups become the physics' movers, with
 * their transforms honoured as for walls (the pivot and the offset too); every bad attribute is
 * an error naming the group and the attribute; the speeds, swept areas and slopes are checked
 * with the physics' own bound and areas; and the two fixture holes (a windmill, a sliding gate)
 * play through holePhysics and the real swept solver.
 */
import { readFileSync } from 'node:fs';
import { errorCodes, hole, layer, load, warningCodes } from './svg.js';
import { holePhysics } from '../../../shared/game/index.js';
import { createWorld, moverSegmentsAt, simulateShot } from '../../../shared/physics/index.js';
import { LIMITS } from '../../../shared/level/index.js';
import { aceOutOfReach } from '../../../shared/analysis/tee-scan.js';

const fixture = (name) =>
  readFileSync(new URL(`../../fixtures/levels/movers/${name}.svg`, import.meta.url), 'utf8');

/** A hole (400 × 200, tee (50, 100), cup (350, 100)) with a movers layer of `content`. */
const withMovers = (content, parts = {}) =>
  load(hole({ ...parts, layers: `${layer('movers', content)}${parts.layers ?? ''}` }));

/** A windmill group about (200, 100) with `attrs`, two blades 40 long. */
const rotor = (attrs, id = 'mill') =>
  `<g id="${id}" ${attrs}><path d="M 160,100 H 240"/><path d="M 200,60 V 140"/></g>`;

/** Distance from (x, y) to the segment s. */
function distance([x1, y1, x2, y2], x, y) {
  const ex = x2 - x1;
  const ey = y2 - y1;
  const f = Math.max(0, Math.min(1, ((x - x1) * ex + (y - y1) * ey) / (ex * ex + ey * ey)));
  return Math.hypot(x - x1 - f * ex, y - y1 - f * ey);
}

/** The shot from the tee towards (x, y) at a fraction of full power. */
function aimed(hp, x, y, power) {
  const dx = x - hp.tee.x;
  const dy = y - hp.tee.y;
  const l = Math.hypot(dx, dy);
  const v = power * hp.maxShotSpeed;
  return { x: hp.tee.x, y: hp.tee.y, vx: (v * dx) / l, vy: (v * dy) / l };
}

describe('the fixture holes', () => {
  test('the windmill: four blades on a pivot, the group transform applied to the pivot and the blades', () => {
    const level = load(fixture('windmill'));
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    expect(level.movers).toHaveLength(1);
    const [mill] = level.movers;
    // data-pivot="200 100" in the group's coordinates; its translate(40,0) takes it to (240, 100).
    expect(mill).toMatchObject({
      id: 'windmill',
      motion: { kind: 'rotate', pivot: [240, 100], periodS: 4, phase: 0 },
    });
    expect(mill).not.toHaveProperty('restitution');
    // Four rectangles of four sides; the ones rotated by their own transform point south and
    // north of the pivot.
    expect(mill.segments).toHaveLength(16);
    expect(mill.segments).toContainEqual([242, 150, 238, 150]);
    expect(mill.segments).toContainEqual([238, 50, 242, 50]);
    expect(level.walls.flatMap((w) => w.segments)).toHaveLength(4);
  });

  test('the sliding gate: the flipped group turns its offset too; its own restitution', () => {
    const level = load(fixture('sliding-gate'));
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    expect(level.movers).toEqual([
      {
        id: 'gate',
        segments: [
          [310, 130, 316, 130],
          [316, 130, 316, 70],
          [316, 70, 310, 70],
          [310, 70, 310, 130],
        ],
        // data-offset="0 45" under matrix(1,0,0,-1,0,200): up the page.
        motion: { kind: 'slide', offset: [0, -45], periodS: 3, phase: 0 },
        restitution: 0.5,
      },
    ]);
  });

  test('holePhysics gives createWorld the movers; a level without keeps its world', () => {
    const hp = holePhysics(load(fixture('windmill')));
    expect(hp.world.movers).toEqual([
      {
        segments: load(fixture('windmill')).movers[0].segments,
        motion: { kind: 'rotate', pivot: [240, 100], periodS: 4, phase: 0 },
      },
    ]);
    expect(createWorld(hp.world).movers).not.toBeNull();
    expect(holePhysics(load(hole())).world).not.toHaveProperty('movers');
    expect(load(hole())).not.toHaveProperty('movers');
  });

  test('the analysis never rules out an ace by distance on a hole with movers (a blade can push the ball on)', () => {
    const heavy = fixture('windmill').replace('data-par="3"', 'data-par="3" data-roll-decel="500"');
    const hp = holePhysics(load(heavy));
    expect(aceOutOfReach({ ...hp, world: { ...hp.world, movers: undefined } })).toBe(true);
    expect(aceOutOfReach(hp)).toBe(false);
  });

  test('a shot through the windmill: one passes between the turning blades, one is struck by a blade where the blade is', () => {
    const hp = holePhysics(load(fixture('windmill')));
    const world = createWorld(hp.world);
    const bare = createWorld({ ...hp.world, movers: undefined });
    const options = { dtS: hp.dtS, maxTimeS: hp.maxTimeS, record: true };

    // Aimed above the pivot: it crosses the swept disk (within 39 of the pivot, the blades
    // reach 50) between two blades and rolls on past the windmill.
    const through = simulateShot(world, aimed(hp, 240, 60, 0.65), options);
    const tr = through.trajectory;
    let nearest = Infinity;
    for (let i = 0; i < tr.length; i += 3) {
      nearest = Math.min(nearest, Math.hypot(tr[i + 1] - 240, tr[i + 2] - 100));
    }
    expect(nearest).toBeLessThan(40);
    expect(through.x).toBeGreaterThan(300);
    expect(through.contacts.every((c) => Math.hypot(c.x - 240, c.y - 100) > 56)).toBe(true);

    // Straight at the cup through the pivot: holed without the windmill; with it, a blade
    // strikes the ball, at a time when a posed blade is one ball radius from its centre.
    const straight = aimed(hp, 540, 100, 0.6);
    expect(simulateShot(bare, straight, options).outcome).toBe('holed');
    const struck = simulateShot(world, straight, options);
    expect(struck.outcome).not.toBe('holed');
    const hit = struck.contacts[0];
    expect(Math.hypot(hit.x - 240, hit.y - 100)).toBeLessThan(56);
    const blades = moverSegmentsAt(world.movers, hit.t);
    const gap = Math.min(...blades.map((s) => distance(s, hit.x, hit.y)));
    expect(gap).toBeCloseTo(5, 6);
    // Bit for bit the same shot again.
    expect(simulateShot(world, straight, options).hash).toBe(struck.hash);
  });

  test('the sliding gate closes the gap at phase 0; a phase of 0.3 has it up when the ball arrives', () => {
    const closed = holePhysics(load(fixture('sliding-gate')));
    const shut = simulateShot(createWorld(closed.world), aimed(closed, 540, 100, 0.6), {
      dtS: closed.dtS,
      maxTimeS: closed.maxTimeS,
    });
    // Stopped by the gate's face at x = 310 (not by the fence, which ends at y = 70).
    expect(shut.contacts[0].x).toBeCloseTo(305, 6);
    expect(shut.x).toBeLessThan(310);

    const half = fixture('sliding-gate').replace(
      'data-period="3"',
      'data-period="3" data-phase="0.3"',
    );
    const opened = holePhysics(load(half));
    expect(opened.world.movers[0].motion.phase).toBe(0.3);
    const open = simulateShot(createWorld(opened.world), aimed(opened, 540, 100, 0.6), {
      dtS: opened.dtS,
      maxTimeS: opened.maxTimeS,
    });
    // It reaches the gate's line after about 0.6 s, when the gate (fully up at u = 0.5) is
    // near the top of its slide.
    expect(open.outcome).toBe('holed');
    expect(open.contacts).toEqual([]);
  });
});

describe('docs/levels.md', () => {
  test('the worked windmill of step 6d loads as written, as the fixture does', () => {
    const docs = readFileSync(new URL('../../../docs/levels.md', import.meta.url), 'utf8');
    const step = docs.slice(docs.indexOf('### 6d.'));
    const xml = /```xml\n([\s\S]*?)```/.exec(step)[1];
    const level = load(
      hole({
        walls: '<rect id="border" x="10" y="10" width="580" height="180"/>',
        tee: '<circle id="tee" cx="60" cy="100" r="5"/>',
        cup: '<circle id="cup" cx="540" cy="100" r="8"/>',
        viewBox: '0 0 600 200',
        layers: xml,
      }),
    );
    expect(level.errors).toEqual([]);
    expect(level.movers).toEqual(load(fixture('windmill')).movers);
  });
});

describe('the movers layer', () => {
  test('a windmill with every attribute, anticlockwise, with a phase', () => {
    const level = withMovers(
      rotor(
        'data-motion="rotate" data-pivot="200 100" data-period="-2" data-phase="0.25" data-restitution="0.9"',
      ),
    );
    expect(level.errors).toEqual([]);
    expect(level.movers).toEqual([
      {
        id: 'mill',
        segments: [
          [160, 100, 240, 100],
          [200, 60, 200, 140],
        ],
        motion: { kind: 'rotate', pivot: [200, 100], periodS: -2, phase: 0.25 },
        restitution: 0.9,
      },
    ]);
  });

  test('transforms on the layer, the group and the children, as for walls; the offset takes only the linear part', () => {
    const level = load(
      hole({
        layers: layer(
          'movers',
          `<g id="g" transform="scale(2)" data-motion="slide" data-offset="5 0" data-period="4"><path transform="translate(0 10)" d="M 80,30 V 40"/></g>`,
          'transform="translate(10 0)"',
        ),
      }),
    );
    expect(level.errors).toEqual([]);
    expect(level.movers[0].segments).toEqual([[170, 80, 170, 100]]);
    expect(level.movers[0].motion.offset).toEqual([10, 0]);
    const pivoted = load(
      hole({
        layers: layer(
          'movers',
          `<g id="g" transform="rotate(90)" data-motion="rotate" data-pivot="100 -200" data-period="4"><path d="M 90,-200 H 110"/></g>`,
        ),
      }),
    );
    expect(pivoted.errors).toEqual([]);
    expect(pivoted.movers[0].motion.pivot).toEqual([200, 100]);
    expect(pivoted.movers[0].segments).toEqual([[200, 90, 200, 110]]);
  });

  test('groups inside a mover are part of it; a sublayer of the movers layer holds movers', () => {
    const level = load(
      hole({
        layers: layer(
          'movers',
          `${layer('rotors', rotor('data-motion="rotate" data-pivot="200 100" data-period="4"'))}`,
        ),
      }),
    );
    expect(level.errors).toEqual([]);
    expect(level.movers.map((m) => m.id)).toEqual(['mill']);
    const nested = withMovers(
      `<g id="m" data-motion="rotate" data-pivot="200 100" data-period="4"><g><g><path d="M 170,100 H 230"/></g></g></g>`,
    );
    expect(nested.errors).toEqual([]);
    expect(nested.movers[0].segments).toEqual([[170, 100, 230, 100]]);
  });

  test('in Plain SVG the layer is the top-level group with the id "movers"; a near miss of the name is a warning', () => {
    const plain = load(
      hole({
        layers: `<g id="movers">${rotor('data-motion="rotate" data-pivot="200 100" data-period="4"')}</g>`,
      }),
    );
    expect(plain.errors).toEqual([]);
    expect(plain.movers.map((m) => m.id)).toEqual(['mill']);
    const near = load(
      hole({
        layers: layer('mover', rotor('data-motion="rotate" data-pivot="200 100" data-period="4"')),
      }),
    );
    expect(warningCodes(near)).toEqual(['LAYER_NAME_SUSPICIOUS']);
    expect(near.warnings[0].message).toContain('"movers"');
    expect(near).not.toHaveProperty('movers');
  });

  test('a group without an id is named by its place', () => {
    const level = withMovers(
      `<g data-motion="rotate" data-pivot="200 100" data-period="4"><path d="M 170,100 H 230"/></g>`,
    );
    expect(level.errors).toEqual([]);
    expect(level.movers[0].id).toBe('movers/g[1]');
  });

  test('missing attributes are errors naming the group and the attribute', () => {
    const cases = [
      [rotor(''), 'data-motion'],
      [rotor('data-motion="rotate" data-period="4"'), 'data-pivot'],
      [rotor('data-motion="slide" data-period="4"'), 'data-offset'],
      [rotor('data-motion="rotate" data-pivot="200 100"'), 'data-period'],
    ];
    for (const [content, attribute] of cases) {
      const level = withMovers(content);
      expect(errorCodes(level)).toEqual(['MOVER_SETTING_MISSING']);
      expect(level.errors[0].element).toBe('mill');
      expect(level.errors[0].message).toContain(attribute);
      expect(level.errors[0].message).toContain('The group "mill" in layer "movers"');
      expect(level).not.toHaveProperty('movers');
    }
  });

  test('bad numbers and values are errors naming the attribute', () => {
    const rotate = (over) =>
      Object.entries({ motion: 'rotate', pivot: '200 100', period: '4', ...over })
        .map(([k, v]) => `data-${k}="${v}"`)
        .join(' ');
    const cases = [
      [rotate({ motion: 'spin' }), 'SETTING_INVALID', 'data-motion'],
      [rotate({ pivot: '200' }), 'SETTING_INVALID', 'data-pivot'],
      [rotate({ pivot: '200 NaN' }), 'SETTING_INVALID', 'data-pivot'],
      [rotate({ pivot: '1e999 0' }), 'SETTING_INVALID', 'data-pivot'],
      [rotate({ pivot: '1e308 0' }), 'COORDINATE_OUT_OF_RANGE', 'data-pivot'],
      [rotate({ period: 'fast' }), 'SETTING_INVALID', 'data-period'],
      [rotate({ period: 'NaN' }), 'SETTING_INVALID', 'data-period'],
      [rotate({ period: '0.4' }), 'SETTING_OUT_OF_RANGE', 'data-period'],
      [rotate({ period: '-0.4' }), 'SETTING_OUT_OF_RANGE', 'data-period'],
      [rotate({ period: '0' }), 'SETTING_OUT_OF_RANGE', 'data-period'],
      [rotate({ period: '1e308' }), 'SETTING_OUT_OF_RANGE', 'data-period'],
      [rotate({ phase: '1' }), 'SETTING_OUT_OF_RANGE', 'data-phase'],
      [rotate({ phase: '-0.1' }), 'SETTING_OUT_OF_RANGE', 'data-phase'],
      [rotate({ phase: 'x' }), 'SETTING_INVALID', 'data-phase'],
      [rotate({ restitution: '1.5' }), 'SETTING_OUT_OF_RANGE', 'data-restitution'],
      [
        'data-motion="slide" data-offset="0 0" data-period="4"',
        'SETTING_OUT_OF_RANGE',
        'data-offset',
      ],
      [
        'data-motion="slide" data-offset="1e-9 0" data-period="4"',
        'SETTING_OUT_OF_RANGE',
        'data-offset',
      ],
    ];
    for (const [attrs, code, attribute] of cases) {
      const level = withMovers(rotor(attrs));
      expect({ attrs, codes: errorCodes(level) }).toEqual({ attrs, codes: [code] });
      expect(level.errors[0].message).toContain(attribute);
      expect(level.errors[0].element).toBe('mill');
    }
  });

  test("the other kind's attribute is ignored with a warning", () => {
    const level = withMovers(
      rotor('data-motion="rotate" data-pivot="200 100" data-offset="10 0" data-period="4"'),
    );
    expect(level.errors).toEqual([]);
    expect(warningCodes(level)).toEqual(['SETTING_UNKNOWN']);
    expect(level.warnings[0].message).toContain('data-offset');
  });

  test('a shape outside every group, an empty group, a group of dots', () => {
    const loose = withMovers('<path id="stray" d="M 170,100 H 230"/>');
    expect(errorCodes(loose)).toEqual(['MOVER_NOT_IN_GROUP']);
    expect(loose.errors[0].element).toBe('stray');
    const empty = withMovers(
      '<g id="e" data-motion="rotate" data-pivot="200 100" data-period="4"/>',
    );
    expect(errorCodes(empty)).toEqual(['MOVER_EMPTY']);
    expect(empty.errors[0]).toMatchObject({ element: 'e' });
    expect(empty.errors[0].message).toContain('nothing in it');
    const dots = withMovers(
      '<g id="d" data-motion="rotate" data-pivot="200 100" data-period="4"><path d="M 170,100 Z"/></g>',
    );
    expect(errorCodes(dots)).toEqual(['MOVER_EMPTY']);
    expect(warningCodes(dots)).toContain('SHAPE_DEGENERATE');
    // A group whose only shape is refused (hidden) is that error alone.
    const hidden = withMovers(
      '<g id="h" data-motion="rotate" data-pivot="200 100" data-period="4"><path id="p" style="display:none" d="M 170,100 H 230"/></g>',
    );
    expect(errorCodes(hidden)).toEqual(['OBJECT_HIDDEN']);
  });

  test('too many movers, too many mover segments (limits.js)', () => {
    const one = (i) =>
      `<g id="m${i}" data-motion="rotate" data-pivot="200 100" data-period="4"><path d="M 190,100 H 210"/></g>`;
    const many = withMovers(
      Array.from({ length: LIMITS.maxMovers + 1 }, (_, i) => one(i)).join(''),
    );
    expect(errorCodes(many)).toEqual(['TOO_MANY_MOVERS']);
    expect(many.errors[0].element).toBe(`m${LIMITS.maxMovers}`);
    const zigzag = Array.from(
      { length: LIMITS.maxMoverSegments + 1 },
      (_, i) => `${180 + (i % 2) * 5},${60 + i * 0.1}`,
    ).join(' ');
    const long = withMovers(
      `<g id="z" data-motion="rotate" data-pivot="200 100" data-period="4"><polyline points="${zigzag} 180,100"/></g>`,
    );
    expect(errorCodes(long)).toEqual(['TOO_MANY_MOVER_SEGMENTS']);
    expect(withMovers(one(0), {}).errors).toEqual([]);
  });
});

describe('the movers against the rest of the hole', () => {
  test('a mover faster than a full-power shot (150 ball radii per second) is an error', () => {
    // Full power is 150 r/s = 750 units/s. A blade tip 10 from the pivot at T = 0.5 s moves
    // at 2 pi 10 / 0.5 = 126 units/s; one 300 away at 3770; a slide of 200 out and back in
    // 0.5 s at 800.
    const fast = withMovers(
      `<g id="f" data-motion="rotate" data-pivot="200 100" data-period="0.5"><path d="M 200,100 H 210"/></g>`,
      {
        walls: '<rect id="border" x="-400" y="-400" width="1200" height="1000"/>',
        viewBox: '-400 -400 1200 1000',
      },
    );
    expect(fast.errors).toEqual([]);
    const far = withMovers(
      `<g id="f" data-motion="rotate" data-pivot="200 100" data-period="0.5"><path d="M 200,-200 H 210"/></g>`,
      {
        walls: '<rect id="border" x="-400" y="-400" width="1200" height="1000"/>',
        viewBox: '-400 -400 1200 1000',
      },
    );
    expect(errorCodes(far)).toEqual(['MOVER_TOO_FAST']);
    expect(far.errors[0]).toMatchObject({ element: 'f' });
    expect(far.errors[0].message).toContain('data-period="0.5"');
    const slide = withMovers(
      `<g id="s" data-motion="slide" data-offset="0 200" data-period="0.5"><path d="M 200,-190 H 210"/></g>`,
      {
        walls: '<rect id="border" x="-400" y="-400" width="1200" height="1000"/>',
        viewBox: '-400 -400 1200 1000',
      },
    );
    expect(errorCodes(slide)).toEqual(['MOVER_TOO_FAST']);
  });

  test('a mover sweeping over the tee, the cup or a teleporter exit is an error naming both', () => {
    // The tee (50, 100) r 5: a rotor about (100, 100) with a blade 45 long sweeps to 55 from
    // the pivot, grown by r to 50: over the ball.
    const tee = withMovers(
      `<g id="t" data-motion="rotate" data-pivot="100 100" data-period="4"><path d="M 100,100 H 146"/></g>`,
    );
    expect(errorCodes(tee)).toEqual(['MOVER_SWEEPS_TEE']);
    expect(tee.errors[0].message).toContain('"tee"');
    expect(tee.errors[0].element).toBe('t');
    const clear = withMovers(
      `<g id="t" data-motion="rotate" data-pivot="100 100" data-period="4"><path d="M 100,100 H 139"/></g>`,
    );
    expect(clear.errors).toEqual([]);
    // A gate sliding down onto the cup's circle (350, 100) r 8.
    const cup = withMovers(
      `<g id="g" data-motion="slide" data-offset="0 70" data-period="4"><path d="M 330,30 H 370"/></g>`,
    );
    expect(errorCodes(cup)).toEqual(['MOVER_SWEEPS_CUP']);
    const exit = withMovers(
      `<g id="g" data-motion="slide" data-offset="0 40" data-period="4"><path d="M 180,30 H 220"/></g>`,
      {
        layers: layer(
          'teleports',
          '<circle id="in" cx="150" cy="150" r="10" data-exit="out"/><circle id="out" cx="200" cy="50" r="3"/>',
        ),
      },
    );
    expect(errorCodes(exit)).toEqual(['TELEPORT_EXIT_BLOCKED']);
    expect(exit.errors[0].message).toContain('mover "g"');
  });

  test('a wall within a ball diameter of what a mover sweeps is a warning (the pinch rule)', () => {
    const border = withMovers(
      `<g id="m" data-motion="rotate" data-pivot="200 100" data-period="8"><path d="M 200,100 H 282"/></g>`,
    );
    expect(border.errors).toEqual([]);
    expect(warningCodes(border)).toEqual(['MOVER_PINCH']);
    expect(border.warnings[0]).toMatchObject({ element: 'm' });
    expect(border.warnings[0].message).toContain('"border"');
    const gate = (wall) =>
      load(
        hole({
          walls: `<rect id="border" x="10" y="10" width="380" height="180"/>${wall}`,
          layers: layer(
            'movers',
            '<g id="g" data-motion="slide" data-offset="0 60" data-period="4"><path d="M 150,30 H 250"/></g>',
          ),
        }),
      );
    // A post inside the gate's path; a fence across it, both ends well outside; one 10 away.
    expect(warningCodes(gate('<path id="post" d="M 200,60 V 70"/>'))).toEqual(['MOVER_PINCH']);
    const fence = gate('<path id="fence" d="M 100,60 H 300"/>');
    expect(warningCodes(fence)).toEqual(['MOVER_PINCH']);
    expect(fence.warnings[0].message).toContain('"fence"');
    expect(gate('<path id="clear" d="M 260,30 V 90"/>').warnings).toEqual([]);
    expect(warningCodes(gate('<path id="near" d="M 259,30 V 90"/>'))).toEqual(['MOVER_PINCH']);
  });

  test('movers and slopes together are refused', () => {
    const level = withMovers(rotor('data-motion="rotate" data-pivot="200 100" data-period="4"'), {
      layers: layer(
        'slopes',
        '<rect id="hill" x="250" y="20" width="40" height="40" data-slope="0 20"/>',
      ),
    });
    expect(errorCodes(level)).toEqual(['MOVERS_WITH_SLOPES']);
    expect(level.errors[0].message).toContain('"hill"');
  });
});
