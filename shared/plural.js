/**
 * A count with its noun, for messages people read: "1 hole", "2 holes", "0 problems". One
 * home for the rule, so that no message says "1 holes" (client, server, tools and the level
 * loader all import it).
 */

/**
 * @param {number} n
 * @param {string} noun  the singular
 * @param {string} [nouns]  the plural, when it is not the singular with an "s"
 * @returns {string}
 */
export function plural(n, noun, nouns = `${noun}s`) {
  return `${n} ${n === 1 ? noun : nouns}`;
}
