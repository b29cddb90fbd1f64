import { readFileSync } from 'node:fs';
import { API_ERROR } from '../../../shared/protocol.js';
import { httpStatus } from '../../../server/http/http-status.js';

const hosting = readFileSync(new URL('../../../docs/hosting.md', import.meta.url), 'utf8');

describe('HTTP API error codes', () => {
  test('every code has its own status, documented in docs/hosting.md with that status', () => {
    for (const code of Object.values(API_ERROR)) {
      const row = new RegExp(`^\\| \`${code}\` +\\| \`(\\d{3})\` +\\|$`, 'm').exec(hosting);
      expect([code, row?.[1]]).toEqual([code, String(httpStatus(code))]);
    }
  });

  test("a level loader's problem is the request's fault (400); a file too large is 413", () => {
    expect(httpStatus('TEE_MISSING')).toBe(400);
    expect(httpStatus('FILE_TOO_LARGE')).toBe(413);
    expect(httpStatus(API_ERROR.INTERNAL)).toBe(500);
  });
});
