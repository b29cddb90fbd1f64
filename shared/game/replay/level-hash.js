/**
 * A level's content hash, as a replay names it: SHA-256 of what a shot's simulation depends
 * on, the world definition and the hole's parameters (tee, step, time limit, full-power
 * speed), in canonical JSON. The artwork is not in it: a level whose drawing changed but
 * whose physics did not still replays the same. Web Crypto, in Node and in browsers alike.
 */
import { canonicalJson } from '../match/hash.js';

/**
 * @param {{ world: object, tee: { x: number, y: number }, dtS: number, maxTimeS: number,
 *   maxShotSpeed: number }} physics  holePhysics's fields (shared/game/world.js)
 * @returns {Promise<string>}  64 hex digits
 */
export async function levelHash(physics) {
  const text = levelHashText(physics);
  const digest = await globalThis.crypto.subtle.digest('SHA-256', new TextEncoder().encode(text));
  return [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, '0')).join('');
}

/**
 * The text levelHash digests (the server hashes it with node:crypto, synchronously).
 * @param {{ world: object, tee: { x: number, y: number }, dtS: number, maxTimeS: number,
 *   maxShotSpeed: number }} physics
 */
export function levelHashText({ world, tee, dtS, maxTimeS, maxShotSpeed }) {
  return canonicalJson({ world, tee: { x: tee.x, y: tee.y }, dtS, maxTimeS, maxShotSpeed });
}
