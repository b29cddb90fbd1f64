/**
 * Token buckets: `capacity` tokens, refilled continuously at `refillPerS`. A bucket
 * allows bursts of `capacity` and a sustained rate of `refillPerS`. Time comes from an
 * injected `now` (ms) so that tests need no sleeping.
 */

export class TokenBucket {
  /**
   * @param {{ capacity: number, refillPerS: number, now: () => number }} options
   */
  constructor({ capacity, refillPerS, now }) {
    this.capacity = capacity;
    this.refillPerMs = refillPerS / 1000;
    this.now = now;
    this.tokens = capacity;
    this.at = now();
  }

  #refill() {
    const t = this.now();
    this.tokens = Math.min(this.capacity, this.tokens + (t - this.at) * this.refillPerMs);
    this.at = t;
  }

  /** Takes one token; false when none is left. */
  take() {
    this.#refill();
    if (this.tokens < 1) return false;
    this.tokens -= 1;
    return true;
  }

  /** True when a token is available (without taking it). */
  peek() {
    this.#refill();
    return this.tokens >= 1;
  }

  /** Milliseconds until the next token. */
  retryAfterMs() {
    this.#refill();
    if (this.tokens >= 1) return 0;
    return Math.ceil((1 - this.tokens) / this.refillPerMs);
  }

  get full() {
    this.#refill();
    return this.tokens >= this.capacity;
  }
}

/**
 * At most `limit` events in any window of `windowMs`, judged by when each event *arrived*,
 * and only when that is proved: the server may read late (a garbage collection, a slow
 * disk, a stop of the whole process), and a client that kept to the limit is never closed
 * for the server's stall.
 *
 * Each event comes with the earliest time it can have arrived (for a socket, see
 * connection.js), and is handled at `now`, the latest. Two pigeonhole proofs of a flood:
 *  - the ring: with the lower bounds of the last `limit × spans` events, if the events from
 *    the (j·limit)-th previous one to this one, j·limit + 1 of them, all arrived within
 *    less than j windows (now − its lower bound < j·windowMs), one of those j windows held
 *    at least limit + 1 of them. j = 1 is the plain sliding window, exact when events are
 *    read as they arrive (a token bucket of N refilled at N/s lets up to 2N − 1 through in
 *    one second); j up to `spans` proves a flood spread over a few reads after a stall;
 *  - the run: the events in a row that share one lower bound b (one read of a socket) all
 *    arrived within now − b, which k whole windows and a part cover (k = ⌊(now − b)/window⌋);
 *    more than (k + 1)·limit of them is a flood, however long the stall before the read.
 */
export class SlidingWindow {
  /**
   * @param {{ limit: number, windowMs: number, now: () => number, spans?: number }} options
   */
  constructor({ limit, windowMs, now, spans = 4 }) {
    this.limit = limit;
    this.windowMs = windowMs;
    this.now = now;
    this.spans = spans;
    this.times = new Float64Array(limit * spans).fill(-Infinity);
    this.head = 0;
    /** The lower bound the last events shared, and how many of them in a row. */
    this.runBound = NaN;
    this.runCount = 0;
  }

  /**
   * Counts one event; false (and not counted) when it proves more than `limit` in a window.
   * @param {number} [arrivedAfter]  the earliest it can have arrived (default: now)
   */
  take(arrivedAfter) {
    const now = this.now();
    const bound = Math.min(arrivedAfter ?? now, now);
    const size = this.times.length;
    for (let j = 1; j <= this.spans; j += 1) {
      const earlier = this.times[(this.head - j * this.limit + size * j) % size];
      if (now - earlier < j * this.windowMs) return false;
    }
    const run = bound === this.runBound ? this.runCount : 0;
    if (run >= (Math.floor((now - bound) / this.windowMs) + 1) * this.limit) return false;
    this.runBound = bound;
    this.runCount = run + 1;
    this.times[this.head] = bound;
    this.head = (this.head + 1) % size;
    return true;
  }
}

/**
 * One bucket per key (an IP address). Keys whose bucket is full again are forgotten, so
 * memory stays bounded by the addresses active in the last refill period.
 */
export class KeyedLimiter {
  /**
   * @param {{ capacity: number, refillPerS: number, now: () => number, maxKeys?: number }} options
   *   capacity 0 disables the limit.
   */
  constructor({ capacity, refillPerS, now, maxKeys = 100_000 }) {
    this.options = { capacity, refillPerS, now };
    this.maxKeys = maxKeys;
    /** @type {Map<string, TokenBucket>} */
    this.buckets = new Map();
  }

  get enabled() {
    return this.options.capacity > 0;
  }

  /** @param {string} key */
  #bucket(key) {
    let bucket = this.buckets.get(key);
    if (!bucket) {
      if (this.buckets.size >= this.maxKeys) this.prune();
      bucket = new TokenBucket(this.options);
      this.buckets.set(key, bucket);
    }
    return bucket;
  }

  /**
   * @param {string} key
   * @returns {{ ok: boolean, retryAfterMs: number }}
   */
  take(key) {
    if (!this.enabled) return { ok: true, retryAfterMs: 0 };
    const bucket = this.#bucket(key);
    if (bucket.take()) return { ok: true, retryAfterMs: 0 };
    return { ok: false, retryAfterMs: bucket.retryAfterMs() };
  }

  /**
   * Whether `key` may try now, without spending: for limits that only charge failures.
   * @param {string} key
   */
  check(key) {
    if (!this.enabled) return { ok: true, retryAfterMs: 0 };
    const bucket = this.buckets.get(key);
    if (!bucket || bucket.peek()) return { ok: true, retryAfterMs: 0 };
    return { ok: false, retryAfterMs: bucket.retryAfterMs() };
  }

  /** Forgets the keys whose bucket has refilled. */
  prune() {
    for (const [key, bucket] of this.buckets) if (bucket.full) this.buckets.delete(key);
    // Under a flood of distinct keys, forget the oldest rather than grow without bound.
    while (this.buckets.size >= this.maxKeys) {
      this.buckets.delete(/** @type {string} */ (this.buckets.keys().next().value));
    }
  }
}
