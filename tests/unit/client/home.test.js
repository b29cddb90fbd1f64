import { mapShared } from './import-map.js';

mapShared('protocol.js', 'game/player-name.js');
const { checkName, checkCode, mistypedShareCode, enterAction } =
  await import('../../../client/screens/home.js');

describe('the home form checks', () => {
  test('Enter joins whenever a code is typed (a share link fills it in), else creates a room', () => {
    expect(enterAction('K7M2QX')).toBe('join');
    expect(enterAction(' k7m-2qx ')).toBe('join');
    // A wrong code is reported by the join, never turned into a new room.
    expect(enterAction('K7M2Q0')).toBe('join');
    expect(enterAction('')).toBe('create');
    expect(enterAction('   ')).toBe('create');
  });

  test('names: trimmed, 1 to 24 characters, no control characters', () => {
    expect(checkName('  Ada ')).toEqual({ ok: true, name: 'Ada' });
    expect(checkName('   ')).toMatchObject({
      ok: false,
      message: expect.stringMatching(/Enter your name/),
    });
    expect(checkName('x'.repeat(25))).toMatchObject({
      ok: false,
      message: expect.stringMatching(/at most 24/),
    });
    expect(checkName('A\u0007da')).toMatchObject({ ok: false });
    expect(checkName('Zoë 🏌')).toEqual({ ok: true, name: 'Zoë 🏌' });
  });

  test('codes: any case, pasted with a dash or spaces, only the unambiguous alphabet', () => {
    expect(checkCode('k7m2qx')).toEqual({ ok: true, code: 'K7M2QX' });
    expect(checkCode(' K7M-2QX ')).toEqual({ ok: true, code: 'K7M2QX' });
    expect(checkCode('')).toMatchObject({ ok: false });
    expect(checkCode('K7M2Q0')).toMatchObject({
      ok: false,
      message: expect.stringMatching(/no 0, 1, I, L, O or U/),
    });
    expect(checkCode('K7M2Q')).toMatchObject({ ok: false });
  });
});

describe('mistyped share links', () => {
  test('a path under /join/ that is no room code is named, decoded; anything else is not', () => {
    expect(mistypedShareCode('/join/UNKNOWN')).toBe('UNKNOWN');
    expect(mistypedShareCode('/join/K7M2Q0/')).toBe('K7M2Q0');
    expect(mistypedShareCode('/join/K7M%3CQX')).toBe('K7M<QX');
    expect(mistypedShareCode('/join/%E0%A4%A')).toBe('%E0%A4%A');
    expect(mistypedShareCode(`/join/${'X'.repeat(40)}`)).toHaveLength(32);
    // A valid code (any case) is joined, not reported; other pages are not share links.
    expect(mistypedShareCode('/join/k7m2qx')).toBeNull();
    expect(mistypedShareCode('/join/K7M-2QX')).toBeNull();
    expect(mistypedShareCode('/join/')).toBeNull();
    expect(mistypedShareCode('/')).toBeNull();
    expect(mistypedShareCode('/flag/')).toBeNull();
  });
});
