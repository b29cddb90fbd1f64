/**
 * HTTP helpers for tests against a running server (spawned or in process).
 */

/**
 * POSTs a level upload to /api/levels.
 * @param {string} url  the server's base URL
 * @param {string | Buffer} body
 * @param {string} [type]  the Content-Type
 */
export const uploadLevel = (url, body, type = 'image/svg+xml') =>
  fetch(`${url}/api/levels`, { method: 'POST', headers: { 'content-type': type }, body });

/**
 * Reads one sample from /metrics by its name with labels, e.g.
 * 'flagstick_ws_closed_total{reason="flooding"}'; undefined while it is not exported yet.
 * @param {string} url  the server's base URL
 * @param {string} sample
 * @returns {Promise<number | undefined>}
 */
export async function readMetric(url, sample) {
  const text = await (await fetch(`${url}/metrics`)).text();
  const line = text.split('\n').find((l) => l.startsWith(`${sample} `));
  return line === undefined ? undefined : Number(line.split(' ')[1]);
}
