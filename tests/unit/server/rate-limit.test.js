import { TokenBucket, KeyedLimiter } from '../../../server/net/rate-limit.js';

describe('TokenBucket', () => {
  test('allows a burst of its capacity, then refills at its rate', () => {
    let now = 0;
    const bucket = new TokenBucket({ capacity: 3, refillPerS: 1, now: () => now });
    expect([bucket.take(), bucket.take(), bucket.take(), bucket.take()]).toEqual([
      true,
      true,
      true,
      false,
    ]);
    expect(bucket.retryAfterMs()).toBe(1000);
    now = 999;
    expect(bucket.take()).toBe(false);
    now = 1000;
    expect(bucket.take()).toBe(true);
    now = 1_000_000;
    expect(bucket.full).toBe(true);
    expect([1, 2, 3, 4].map(() => bucket.take())).toEqual([true, true, true, false]);
  });

  test('never allows more than N messages in any one second at N per second', () => {
    let now = 0;
    const bucket = new TokenBucket({ capacity: 20, refillPerS: 20, now: () => now });
    let allowed = 0;
    for (let t = 0; t < 1000; t += 10) {
      now = t;
      if (bucket.take()) allowed += 1;
      if (bucket.take()) allowed += 1;
    }
    expect(allowed).toBeLessThanOrEqual(40); // 20 at once + 20 refilled over the second
    expect(allowed).toBeGreaterThanOrEqual(39);
  });
});

describe('KeyedLimiter', () => {
  test('keeps one bucket per key', () => {
    const now = 0;
    const limiter = new KeyedLimiter({ capacity: 1, refillPerS: 1, now: () => now });
    expect(limiter.take('a').ok).toBe(true);
    expect(limiter.take('a')).toEqual({ ok: false, retryAfterMs: 1000 });
    expect(limiter.take('b').ok).toBe(true);
  });

  test('check only looks; only take spends', () => {
    const limiter = new KeyedLimiter({ capacity: 1, refillPerS: 1, now: () => 0 });
    expect(limiter.check('a').ok).toBe(true);
    expect(limiter.check('a').ok).toBe(true);
    limiter.take('a');
    expect(limiter.check('a').ok).toBe(false);
  });

  test('capacity 0 disables the limit', () => {
    const limiter = new KeyedLimiter({ capacity: 0, refillPerS: 0, now: () => 0 });
    for (let i = 0; i < 100; i += 1) expect(limiter.take('a').ok).toBe(true);
  });

  test('forgets refilled keys and never holds more than maxKeys', () => {
    let now = 0;
    const limiter = new KeyedLimiter({ capacity: 1, refillPerS: 1, now: () => now, maxKeys: 3 });
    for (const key of ['a', 'b', 'c']) limiter.take(key);
    now = 5000;
    limiter.take('d');
    expect(limiter.buckets.size).toBe(1);
    for (const key of ['e', 'f', 'g', 'h']) limiter.take(key);
    expect(limiter.buckets.size).toBeLessThanOrEqual(3);
  });
});
