/**
 * Every key Flagstick keeps in Redis, in one place. All of them start with one prefix
 * (`flagstick:` unless a deployment, or a test, picks another), so that one Redis can hold
 * several deployments and an operator can tell Flagstick's keys at a glance:
 *
 *   <prefix>levels                   sorted set: the ids of uploaded levels not deleted, by first upload time
 *   <prefix>level:<id>:meta          string: a level and its versions (JSON, server/store/level-doc.js)
 *   <prefix>level:<address>:svg      string: a version's bytes as uploaded, by its address (the
 *                                    level id for version 1, <id>-v<N> from 2: shared/protocol.js)
 *   <prefix>rooms                    hash: every live room's code to its createdAt (its log)
 *   <prefix>room:<CODE>              string: the node that owns a room (a lease)
 *   <prefix>node:<ID>                string: a live node (a lease)
 *   <prefix>nodes                    set: every node that may still own rooms
 *   <prefix>owned:<ID>               set: the codes a node owns (its rooms, once it dies)
 *   <prefix>log:<CODE>-<createdAt>   stream: a room's event log, one event an entry
 *   <prefix>relay:<ID>               pub/sub channel: messages relayed to a node
 *   <prefix>replay:<ID>              string: a replay (JSON)
 *   <prefix>replays:time             sorted set: replay ids by the time their hole started
 *   <prefix>replays:level:<LEVEL>    sorted set: one level's replay ids, the same way
 *   <prefix>replays:sizes            hash: replay id to its size in bytes
 *   <prefix>replays:bytes            string: the replays' size in all
 *   <prefix>records:level:<LEVEL>    string: a level's record tables (JSON)
 *   <prefix>best:<LEVEL>:<WHO>       string: a player's personal best on a level (JSON, expires)
 *   <prefix>records:replays          set: the replay ids the record tables point at
 */
export const DEFAULT_PREFIX = 'flagstick:';

/** @param {string} [prefix] */
export function redisKeys(prefix = DEFAULT_PREFIX) {
  return {
    levels: `${prefix}levels`,
    /** @param {string} id */
    levelMeta: (id) => `${prefix}level:${id}:meta`,
    /** @param {string} address  a version's (shared/protocol.js `versionAddress`) */
    levelSvg: (address) => `${prefix}level:${address}:svg`,
    rooms: `${prefix}rooms`,
    /** @param {string} code */
    room: (code) => `${prefix}room:${code}`,
    nodes: `${prefix}nodes`,
    /** What every owned-set key starts with (a script adds the id). */
    ownedPrefix: `${prefix}owned:`,
    /** @param {string} id */
    owned: (id) => `${prefix}owned:${id}`,
    /** @param {string} id */
    relay: (id) => `${prefix}relay:${id}`,
    /** @param {string} id */
    replay: (id) => `${prefix}replay:${id}`,
    replaysByTime: `${prefix}replays:time`,
    /** @param {string} levelId */
    replaysOfLevel: (levelId) => `${prefix}replays:level:${levelId}`,
    replaySizes: `${prefix}replays:sizes`,
    replayBytes: `${prefix}replays:bytes`,
    /** @param {string} levelId */
    records: (levelId) => `${prefix}records:level:${levelId}`,
    /**
     * @param {string} levelId
     * @param {string} who  an identity hash
     */
    best: (levelId, who) => `${prefix}best:${levelId}:${who}`,
    recordedReplays: `${prefix}records:replays`,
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
