/**
 * Stand-ins for shared/level and shared/physics, so the server's own layers (sockets,
 * HTTP, storage) are tested without them: any SVG containing "BAD" is invalid, every other
 * one loads as the same straight hole; a shot comes to rest after 50 ms, or holes out when
 * its vector x is 1.
 */
export function fakeLevel(segmentCount = 4) {
  const segments = [];
  for (let i = 0; i < segmentCount; i += 1) segments.push([i, 0, i + 1, 0]);
  return {
    ok: true,
    name: 'Fake hole',
    viewBox: [0, 0, 400, 200],
    ball: { x: 50, y: 100, r: 5 },
    cup: { x: 350, y: 100, r: 8 },
    walls: [{ id: 'walls', segments }],
    zones: [],
    par: 2,
    errors: [],
    warnings: [],
    settings: {},
  };
}

export function fakeEngines({ segmentCount = 4, shotTimeS = 0.05 } = {}) {
  return {
    loadLevel(input) {
      const text = typeof input === 'string' ? input : Buffer.from(input).toString('utf8');
      if (text.includes('BAD')) {
        return {
          ok: false,
          errors: [{ code: 'TEE_MISSING', message: 'no tee layer', element: 'layer1' }],
          warnings: [],
        };
      }
      const level = fakeLevel(segmentCount);
      const title = /<title>([^<]*)<\/title>/.exec(text);
      if (title) level.name = title[1];
      return level;
    },
    sanitizeSvg: () => '<svg xmlns="http://www.w3.org/2000/svg"><rect width="1" height="1"/></svg>',
    parseXml: () => null,
    createWorld: (definition) => ({ definition }),
    simulateShot(world, state) {
      const holed = Math.abs(state.vx - 750) < 1e-9;
      return {
        x: holed ? 350 : state.x + 10,
        y: state.y,
        vx: 0,
        vy: 0,
        t: shotTimeS,
        outcome: holed ? 'holed' : 'rest',
        hash: `fake-${state.x}`,
      };
    },
  };
}
