/**
 * CSS declaration lists ("a: b; c: d"), as in style attributes and in the body of a style
 * rule.
 */

/**
 * Splits "a: b; c: d" into [['a', 'b'], ['c', 'd']], with property names in
 * lower case, "!important" dropped, and semicolons inside quotes or
 * parentheses kept in their value.
 * @param {string} text
 * @returns {[string, string][]}
 */
export function parseDeclarations(text) {
  /** @type {[string, string][]} */
  const out = [];
  let start = 0;
  let depth = 0;
  /** @type {string | null} */
  let quoteChar = null;
  const flush = (/** @type {number} */ end) => {
    const part = text.slice(start, end);
    const colon = part.indexOf(':');
    if (colon > 0) {
      const name = part.slice(0, colon).trim().toLowerCase();
      const value = part
        .slice(colon + 1)
        .replace(/!\s*important\s*$/i, '')
        .trim();
      if (name) out.push([name, value]);
    }
    start = end + 1;
  };
  for (let i = 0; i < text.length; i += 1) {
    const c = text.charAt(i);
    if (quoteChar) {
      if (c === '\\') i += 1;
      else if (c === quoteChar) quoteChar = null;
    } else if (c === '"' || c === "'") quoteChar = c;
    else if (c === '(') depth += 1;
    else if (c === ')') depth = Math.max(0, depth - 1);
    else if (c === ';' && depth === 0) flush(i);
  }
  flush(text.length);
  return out;
}
