/**
 * What the load benchmarks read about the processes they run (Linux /proc), and a free port
 * for them: shared by bench/load.js and bench/cluster.js.
 */
import { readFileSync } from 'node:fs';
import { createServer } from 'node:net';

/** A loopback port that was free a moment ago (the kernel's choice for port 0). */
export function freePort() {
  return new Promise((resolvePort, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const { port } = /** @type {import('node:net').AddressInfo} */ (s.address());
      s.close(() => resolvePort(port));
    });
  });
}

/**
 * A process's CPU seconds and memory so far, from /proc.
 * @param {number} pid
 * @returns {{ cpuS: number, runQueueWaitS: number, rssBytes: number, peakRssBytes: number }}
 *   cpuS: user + system time of all its threads; runQueueWaitS: time its main thread was
 *   ready to run but had no core (schedstat), the share the machine's other work took
 */
export function processStats(pid) {
  const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
  const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
  const ticks = Number(fields[11]) + Number(fields[12]); // utime + stime, in 1/100 s
  const status = readFileSync(`/proc/${pid}/status`, 'utf8');
  const kb = (name) => Number(new RegExp(`^${name}:\\s+(\\d+)`, 'm').exec(status)?.[1] ?? 0);
  // schedstat of the main thread: ns on the CPU, ns waiting for a CPU (run queue).
  const sched = readFileSync(`/proc/${pid}/task/${pid}/schedstat`, 'utf8').split(' ').map(Number);
  return {
    cpuS: ticks / 100,
    runQueueWaitS: sched[1] / 1e9,
    rssBytes: kb('VmRSS') * 1024,
    peakRssBytes: kb('VmHWM') * 1024,
  };
}

/**
 * A process's scheduling as the kernel reports it: its session's group and its nice value,
 * e.g. "autogroup-42 nice 0, process nice 0".
 * @param {number | 'self'} pid
 */
export function scheduling(pid) {
  let group = 'no autogroup information';
  try {
    group = readFileSync(`/proc/${pid}/autogroup`, 'utf8').trim().replace(/^\//, '');
  } catch {
    // no autogroup (kernel option off)
  }
  const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
  const nice = stat.slice(stat.lastIndexOf(')') + 2).split(' ')[16];
  return `${group}, process nice ${nice}`;
}
