/**
 * Every key Flagstick keeps in Redis, in one place. All of them start with one prefix
 * (`flagstick:` unless a deployment, or a test, picks another), so that one Redis can hold
 * several deployments and an operator can tell Flagstick's keys at a glance:
 *
 *   <prefix>levels                   sorted set: uploaded level ids by upload time
 *   <prefix>level:<id>:meta          string: a level's metadata (JSON)
 *   <prefix>level:<id>:svg           string: a level's bytes as uploaded
 *   <prefix>room:<CODE>              string: the node that owns a room (a lease)
 *   <prefix>node:<ID>                string: a live node (a lease)
 *   <prefix>log:<CODE>-<createdAt>   stream: a room's event log, one event an entry
 */
export const DEFAULT_PREFIX = 'flagstick:';

/** @param {string} [prefix] */
export function redisKeys(prefix = DEFAULT_PREFIX) {
  return {
    levels: `${prefix}levels`,
    /** @param {string} id */
    levelMeta: (id) => `${prefix}level:${id}:meta`,
    /** @param {string} id */
    levelSvg: (id) => `${prefix}level:${id}:svg`,
    /** @param {string} code */
    room: (code) => `${prefix}room:${code}`,
    /** What every node key starts with (a script adds the id). */
    nodePrefix: `${prefix}node:`,
    /** @param {string} id */
    node: (id) => `${prefix}node:${id}`,
    /**
     * @param {string} code
     * @param {number} createdAt
     */
    log: (code, createdAt) => `${prefix}log:${code}-${createdAt}`,
  };
}
