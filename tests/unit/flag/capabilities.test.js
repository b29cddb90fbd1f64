import { chooseBannerMode, chooseMode } from '../../../client/flag/capabilities.js';

/** @param {Partial<{ webgl2: boolean, floatTargets: boolean, halfFloatTargets: boolean }>} s */
function support(s) {
  const full = { webgl2: true, floatTargets: false, halfFloatTargets: false, timerQuery: false };
  const merged = { ...full, ...s, renderer: 'test' };
  const best = !merged.webgl2
    ? 'static'
    : merged.floatTargets
      ? 'gpu-float'
      : merged.halfFloatTargets
        ? 'gpu-half'
        : 'cpu';
  return /** @type {any} */ ({ ...merged, best });
}

describe('which flag a browser gets', () => {
  test('the game banner: gpu-float, else gpu-half, else static; never the CPU cloth', () => {
    expect(chooseBannerMode(support({ floatTargets: true, halfFloatTargets: true }))).toBe(
      'gpu-float',
    );
    expect(chooseBannerMode(support({ halfFloatTargets: true }))).toBe('gpu-half');
    // WebGL 2 without float render targets: the lab would run the CPU cloth; the banner
    // keeps the game's main thread for the ball and draws the static banner.
    expect(support({}).best).toBe('cpu');
    expect(chooseBannerMode(support({}))).toBe('static');
    expect(chooseBannerMode(support({ webgl2: false }))).toBe('static');
  });

  test('the lab: what it asks for when the browser can, else the best the browser can', () => {
    const halfOnly = support({ halfFloatTargets: true });
    expect(chooseMode(halfOnly, 'auto')).toBe('gpu-half');
    expect(chooseMode(halfOnly, 'gpu-float')).toBe('gpu-half');
    expect(chooseMode(halfOnly, 'cpu')).toBe('cpu');
    expect(chooseMode(support({}), 'auto')).toBe('cpu');
    expect(chooseMode(support({ webgl2: false }), 'cpu')).toBe('static');
  });
});
