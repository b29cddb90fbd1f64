import { checkShotVector, shotVelocity } from '../../../shared/game/shot.js';

describe('checkShotVector', () => {
  test.each([
    [NaN, 0],
    [0, NaN],
    [Infinity, 0],
    [0, -Infinity],
  ])('rejects (%p, %p) as not finite', (vx, vy) => {
    expect(checkShotVector(vx, vy)?.code).toBe('SHOT_NOT_FINITE');
  });

  test('rejects a vector longer than 1 and names its length', () => {
    const error = checkShotVector(0.8, 0.8);
    expect(error?.code).toBe('SHOT_OUT_OF_RANGE');
    expect(error?.message).toMatch(/1\.13/);
  });

  test('rejects the zero vector', () => {
    expect(checkShotVector(0, 0)?.code).toBe('SHOT_ZERO');
  });

  test('accepts length exactly 1 and tiny taps', () => {
    expect(checkShotVector(1, 0)).toBeNull();
    expect(checkShotVector(0.6, -0.8)).toBeNull();
    expect(checkShotVector(1e-9, 0)).toBeNull();
  });
});

describe('shotVelocity', () => {
  test('scales the vector by the maximum speed', () => {
    expect(shotVelocity(0.5, -0.25, 900)).toEqual({ vx: 450, vy: -225 });
  });
});
