import { generateJoinCode } from '../../../server/game/join-code.js';
import { parseJoinCode } from '../../../shared/protocol.js';
import { JOIN_CODE_ALPHABET } from '../../../shared/protocol.js';

describe('join codes', () => {
  test('are 6 characters of an alphabet without look-alikes', () => {
    expect(JOIN_CODE_ALPHABET).toHaveLength(30);
    for (const ch of '01ILOU') expect(JOIN_CODE_ALPHABET).not.toContain(ch);
    for (let i = 0; i < 200; i += 1) expect(generateJoinCode()).toMatch(/^[2-9A-HJKMNP-TV-Z]{6}$/);
  });

  test('use every letter of the alphabet with the injected generator', () => {
    let n = 0;
    const seen = new Set();
    for (let i = 0; i < 5; i += 1) {
      for (const ch of generateJoinCode(() => n++ % 30)) seen.add(ch);
    }
    expect(seen.size).toBe(30);
  });

  test('parse as typed, in any case, and refuse anything else', () => {
    expect(parseJoinCode(' k7m2qx ')).toBe('K7M2QX');
    expect(parseJoinCode('K7M2Q0')).toBeNull();
    expect(parseJoinCode('K7M2Q')).toBeNull();
  });
});
