import { TokenBucket, KeyedLimiter, SlidingWindow } from '../../../server/net/rate-limit.js';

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

  test('lets up to 2N - 1 through in one second at N per second (why floods use SlidingWindow)', () => {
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

describe('SlidingWindow', () => {
  test('a burst of N, then nothing until the first of them is a window old', () => {
    let now = 0;
    const window = new SlidingWindow({ limit: 20, windowMs: 1000, now: () => now });
    for (let i = 0; i < 20; i++) expect(window.take()).toBe(true);
    expect(window.take()).toBe(false);
    now = 900; // the audit's case: 20 at once and 17 more 0.9 s later
    expect(window.take()).toBe(false);
    now = 999;
    expect(window.take()).toBe(false);
    now = 1000;
    for (let i = 0; i < 20; i++) expect(window.take()).toBe(true);
    expect(window.take()).toBe(false);
  });

  test('never more than N in any one-second window, whatever the pattern', () => {
    let now = 0;
    const window = new SlidingWindow({ limit: 20, windowMs: 1000, now: () => now });
    /** @type {number[]} */
    const accepted = [];
    // A deterministic irregular pattern: bursts and gaps over 5 simulated seconds.
    let seed = 7;
    while (now < 5000) {
      seed = (seed * 1103515245 + 12345) % 2147483648;
      now += seed % 97;
      const burst = 1 + (seed % 5);
      for (let i = 0; i < burst; i++) if (window.take()) accepted.push(now);
    }
    for (let i = 20; i < accepted.length; i++) {
      expect(accepted[i] - accepted[i - 20]).toBeGreaterThanOrEqual(1000);
    }
    expect(accepted.length).toBeGreaterThan(90); // it does let a steady 20/s through
  });

  test('a stall of the reader never closes a client that kept to the limit', () => {
    let now = 0;
    const window = new SlidingWindow({ limit: 20, windowMs: 1000, now: () => now });
    // 15 a second, evenly; the reader stalls for 400 ms, 1.5 s, 3.5 s and 10 s, and reads
    // what came meanwhile at once, each knowing only when the socket was last read.
    const sent = Array.from({ length: 330 }, (_, i) => Math.round(i * (1000 / 15)));
    const stalls = [
      [2000, 2400],
      [4000, 5500],
      [6000, 9500],
      [10_000, 20_000],
    ];
    let lastRead = 0;
    let i = 0;
    for (now = 0; now <= 22_000; now += 10) {
      if (stalls.some(([from, to]) => now >= from && now < to)) continue;
      const batch = [];
      while (i < sent.length && sent[i] <= now) batch.push(sent[i++]);
      for (const at of batch) expect([at, window.take(lastRead)]).toEqual([at, true]);
      lastRead = now;
    }
    expect(i).toBe(sent.length);
  });

  test('a flood read in one go after a stall is still a flood, however long the stall', () => {
    // Up to `spans` windows the ring proves it; beyond, the run of one read's events does.
    for (const stallMs of [400, 1500, 3500, 10_000, 60_000]) {
      let now = 0;
      const window = new SlidingWindow({ limit: 20, windowMs: 1000, now: () => now });
      // 100 a second during the stall, read at its end with the read before it as the bound.
      const count = Math.ceil((stallMs / 1000) * 100);
      now = stallMs;
      let refused = 0;
      for (let k = 0; k < count; k++) if (!window.take(0)) refused += 1;
      expect([stallMs, refused > 0]).toEqual([stallMs, true]);
    }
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
