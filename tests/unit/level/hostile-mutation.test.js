/**
 * A mutation check of the hostile suite: its cases (hostile-cases.js), with the very
 * assertions hostile.test.js makes, run against two broken sanitizers. Each case must fail
 * against each of them, so that no case can pass whatever the sanitizer does (the suite once
 * stayed green with a sanitizer that always throws, because it checked the output only "if"
 * there was one).
 */
import { LevelSanitizeError } from '../../../shared/level/index.js';
import { CASES, checkLoader, checkSanitizer } from './hostile-cases.js';

/** Broken sanitizers: one gives the file back as it came, one refuses everything. */
const MUTANTS = {
  'returns its input unchanged': (input) =>
    typeof input === 'string' ? input : new TextDecoder().decode(/** @type {Uint8Array} */ (input)),
  'always throws': () => {
    throw new LevelSanitizeError({ code: 'INTERNAL_ERROR', message: 'mutant', element: null });
  },
};

// The loader is not mutated: its answer to each file is checked once, and must pass, so that
// each failure below is the sanitizer's.
const loaderPasses = CASES.filter((c) => {
  try {
    checkLoader(c);
    return true;
  } catch {
    return false;
  }
}).map((c) => c.name);

test('the loader half of every case passes on its own', () => {
  expect(CASES.map((c) => c.name).filter((n) => !loaderPasses.includes(n))).toEqual([]);
  expect(CASES.length).toBeGreaterThan(80);
});

test.each(Object.keys(MUTANTS))('every hostile case fails against a sanitizer that %s', (name) => {
  const passed = CASES.filter((c) => {
    try {
      // The same assertions as hostile.test.js's checkCase; its loader half passed above.
      checkSanitizer(c, MUTANTS[name]);
      return true;
    } catch {
      return false;
    }
  }).map((c) => c.name);
  expect(passed).toEqual([]);
});
