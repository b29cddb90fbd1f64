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
 * At most `limit` events in any window of `windowMs`, exactly: the times of the last `limit`
 * events are kept in a ring, and one more is refused while the oldest of them is still inside
 * the window. (A token bucket of N refilled at N/s lets up to 2N − 1 through in one second.)
 */
export class SlidingWindow {
  /**
   * @param {{ limit: number, windowMs: number, now: () => number }} options
   */
  constructor({ limit, windowMs, now }) {
    this.windowMs = windowMs;
    this.now = now;
    this.times = new Float64Array(limit).fill(-Infinity);
    this.head = 0;
  }

  /** Counts one event; false (and not counted) when it would make `limit + 1` in a window. */
  take() {
    const t = this.now();
    if (t - this.times[this.head] < this.windowMs) return false;
    this.times[this.head] = t;
    this.head = (this.head + 1) % this.times.length;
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
