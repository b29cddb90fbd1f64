/**
 * The element tests' comparison with the reference (not a test file): a kind of random arena
 * (tests/fixtures/physics/arenas.js), the reference's solution of each, and the swept
 * solver held to it at one dt, to 1e-9 of the arena: each contact it can be held to
 * (comparableContacts), and the outcome and the end of every shot whose contacts all are.
 */
import { expect } from '@jest/globals';
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { referenceShot } from '../../../bench/physics-reference.js';
import { ARENA_SIZE, comparableContacts } from '../../fixtures/physics/arenas.js';

/**
 * @param {(seed: number) => { def: any, shot: any }} make
 * @param {{ seed: number, count: number, maxTimeS: number, cap?: number }} options
 *   cap: at most this many contacts compared one by one (arenas.js comparableContacts)
 */
export function arenaSuite(make, { seed, count, maxTimeS, cap = Infinity }) {
  const cases = Array.from({ length: count }, (_, i) => make(seed + i));
  const references = cases.map(({ def, shot }) => referenceShot(def, shot, { maxTimeS }));
  /** @param {any} ref */
  const comparable = (ref) => comparableContacts(ref, cap);
  return {
    cases,
    references,
    /** The shots compared to their end. */
    whole: () => references.filter((ref) => comparable(ref) === ref.contacts.length),
    /** @param {number} dtS */
    expectLikeReference(dtS) {
      cases.forEach(({ def, shot }, i) => {
        const ref = references[i];
        const result = simulateShot(createWorld(def), shot, { dtS, maxTimeS });
        const n = comparable(ref);
        expect(result.contacts.length).toBeGreaterThanOrEqual(n);
        for (let c = 0; c < n; c++) {
          const [got, want] = [result.contacts[c], ref.contacts[c]];
          expect(Math.hypot(got.x - want.x, got.y - want.y)).toBeLessThan(1e-9 * ARENA_SIZE);
          expect(Math.abs(got.t - want.t)).toBeLessThan(1e-9);
        }
        if (n === ref.contacts.length) {
          expect(result.outcome).toBe(ref.outcome);
          expect(result.contacts).toHaveLength(n);
          expect(Math.hypot(result.x - ref.x, result.y - ref.y)).toBeLessThan(1e-9 * ARENA_SIZE);
        }
      });
    },
  };
}
