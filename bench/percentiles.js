/**
 * Percentiles of latency samples, as the load benchmarks report them: the nearest-rank
 * value (no interpolation) of an ascending array.
 */

/**
 * @param {number[]} sorted  ascending
 * @param {number} p  0 to 100
 */
export const pct = (sorted, p) =>
  sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor((p / 100) * sorted.length))] : NaN;

/**
 * @param {number[]} sorted  ascending
 * @returns {{ n: number, p50: number, p99: number, max: number }}
 */
export function summary(sorted) {
  return {
    n: sorted.length,
    p50: pct(sorted, 50),
    p99: pct(sorted, 99),
    max: sorted.at(-1) ?? NaN,
  };
}

/**
 * How many values of an ascending array are at most `limit` (binary search).
 * @param {number[]} sorted
 * @param {number} limit
 */
export function countAtMost(sorted, limit) {
  let lo = 0;
  let hi = sorted.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (sorted[mid] <= limit) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}
