import { checkClientMessage } from '../../../server/net/schema.js';

const ok = (value) => {
  const checked = checkClientMessage(value);
  if (!checked.ok) throw new Error(checked.message);
  return checked.message;
};
const problem = (value) => {
  const checked = checkClientMessage(value);
  if (checked.ok) throw new Error('expected a problem');
  return checked;
};

describe('checkClientMessage', () => {
  test('accepts each client message and keeps only its fields', () => {
    expect(ok({ v: 1, type: 'create', name: '  Ada  ' })).toEqual({ type: 'create', name: 'Ada' });
    expect(ok({ v: 1, type: 'join', code: 'k7m2qx', name: 'G', spectator: true, ref: 3 })).toEqual({
      type: 'join',
      code: 'K7M2QX',
      name: 'G',
      spectator: true,
      ref: 3,
    });
    expect(ok({ v: 1, type: 'shot', vx: 0.5, vy: -0.25 })).toEqual({
      type: 'shot',
      vx: 0.5,
      vy: -0.25,
    });
    expect(
      ok({ v: 1, type: 'configure', mode: 'turns', course: { holes: ['classic-01', 'u-ab12'] } }),
    ).toEqual({ type: 'configure', mode: 'turns', course: { holes: ['classic-01', 'u-ab12'] } });
    for (const type of ['leave', 'start', 'sync', 'ping'])
      expect(ok({ v: 1, type }).type).toBe(type);
  });

  test('lets Infinity through to the game, which names it precisely', () => {
    expect(ok({ v: 1, type: 'shot', vx: Infinity, vy: 0 }).vx).toBe(Infinity);
  });

  test('a join code is read the way a person types it: any case, with dashes and spaces', () => {
    expect(ok({ v: 1, type: 'join', code: ' k7m-2qx ', name: 'G' }).code).toBe('K7M2QX');
  });

  test('names count what a person sees: 24 emoji fit, 25 do not; invisible characters go', () => {
    expect(ok({ v: 1, type: 'create', name: '😀'.repeat(24) }).name).toBe('😀'.repeat(24));
    expect(problem({ v: 1, type: 'create', name: '😀'.repeat(25) }).field).toBe('name');
    expect(ok({ v: 1, type: 'create', name: 'A\u200bda\u202e' }).name).toBe('Ada');
    expect(problem({ v: 1, type: 'create', name: '\u200b\u202e' }).message).toMatch(/empty/);
  });

  test('option values are not for the schema to judge: it checks their types only', () => {
    // Ranges are shared/game/options.js's rule (BAD_OPTIONS), whoever asks.
    expect(ok({ v: 1, type: 'configure', mode: 'solo', maxStrokes: 0 })).toMatchObject({
      mode: 'solo',
      maxStrokes: 0,
    });
    expect(
      ok({ v: 1, type: 'configure', course: { holes: new Array(37).fill('a') } }),
    ).toBeDefined();
  });

  test.each([
    [null, 'BAD_JSON', undefined],
    [[], 'BAD_JSON', undefined],
    [{ type: 'ping' }, 'UNSUPPORTED_VERSION', 'v'],
    [{ v: 2, type: 'ping' }, 'UNSUPPORTED_VERSION', 'v'],
    [{ v: 1 }, 'BAD_MESSAGE', 'type'],
    [{ v: 1, type: 'toString' }, 'UNKNOWN_TYPE', 'type'],
    [{ v: 1, type: 'shot', vx: 1 }, 'BAD_MESSAGE', 'vy'],
    [{ v: 1, type: 'shot', vx: '1', vy: 0 }, 'BAD_MESSAGE', 'vx'],
    [{ v: 1, type: 'shot', vx: 0, vy: 0, speed: 3 }, 'BAD_MESSAGE', 'speed'],
    [{ v: 1, type: 'create', name: '' }, 'BAD_MESSAGE', 'name'],
    [{ v: 1, type: 'create', name: 'x'.repeat(25) }, 'BAD_MESSAGE', 'name'],
    [{ v: 1, type: 'create', name: 'a\nb' }, 'BAD_MESSAGE', 'name'],
    [{ v: 1, type: 'create', name: 'a\u2028b' }, 'BAD_MESSAGE', 'name'],
    [{ v: 1, type: 'join', code: 'K7M2Q0', name: 'a' }, 'BAD_MESSAGE', 'code'],
    [{ v: 1, type: 'configure', mode: 3 }, 'BAD_MESSAGE', 'mode'],
    [{ v: 1, type: 'configure', maxStrokes: 2.5 }, 'BAD_MESSAGE', 'maxStrokes'],
    [{ v: 1, type: 'configure', course: [] }, 'BAD_MESSAGE', 'course'],
    [{ v: 1, type: 'configure', course: { holes: ['A'] } }, 'BAD_MESSAGE', 'course.holes[0]'],
    [{ v: 1, type: 'configure', course: { hole: ['a'] } }, 'BAD_MESSAGE', 'course.hole'],
    [{ v: 1, type: 'ping', t: Infinity }, 'BAD_MESSAGE', 't'],
    [{ v: 1, type: 'ping', ref: { a: 1 } }, 'BAD_MESSAGE', 'ref'],
    [{ v: 1, type: 'ping', ref: 'x'.repeat(65) }, 'BAD_MESSAGE', 'ref'],
  ])('%j is refused with %s naming %s', (value, code, field) => {
    const p = problem(value);
    expect(p.code).toBe(code);
    expect(p.field).toBe(field);
    if (field) expect(p.message.startsWith(`${field}:`)).toBe(true);
  });

  test('echoes a valid ref in the problem', () => {
    expect(problem({ v: 1, type: 'shot', vx: null, vy: 0, ref: 'a1' }).ref).toBe('a1');
  });
});
