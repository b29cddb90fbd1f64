/**
 * Characters that free text shown to other people must not carry, as the bodies of
 * regular-expression classes, and what a person sees as one character. One home for the
 * player names (shared/game/player-name.js), the hole names (shared/level/name.js) and the
 * terminal output of the tools, so that they can never disagree.
 *
 * - Controls: C0 and C1 controls and DEL (NUL, ESC starting a terminal colour sequence).
 * - Line separators: U+2028 and U+2029 break a line in a name as a newline would.
 * - Bidi controls: the marks, embeddings, overrides and isolates that reorder whatever
 *   text is shown after the name ("Trojan Source", U+202E turning "gnp.exe" around).
 * - Invisible: characters that show nothing and join nothing a script needs, so that two
 *   names that look the same could differ only by them (U+200B zero width space, U+2060
 *   word joiner and the invisible operators, U+FEFF, U+00AD soft hyphen, U+034F, U+180E,
 *   the Hangul fillers, U+2800 braille blank). U+200C and U+200D stay: emoji sequences and
 *   Indic and Persian scripts need them.
 */

export const CONTROL_CHARS = '\\u0000-\\u001f\\u007f-\\u009f';
export const LINE_SEPARATOR_CHARS = '\\u2028\\u2029';
export const BIDI_CHARS = '\\u061c\\u200e\\u200f\\u202a-\\u202e\\u2066-\\u2069';
export const INVISIBLE_CHARS =
  '\\u00ad\\u034f\\u115f\\u1160\\u180e\\u200b\\u2060-\\u2064\\u2800\\u3164\\ufeff\\uffa0';

/** @type {Intl.Segmenter | null} */
let segmenter = null;

/**
 * The grapheme clusters of a text: what a person counts as characters (an emoji with its
 * skin tone, a flag, a letter with its accents are one each), by Unicode's extended
 * grapheme cluster rules (UAX #29) as Intl.Segmenter implements them in Node and browsers.
 * @param {string} text
 * @returns {string[]}
 */
export function graphemes(text) {
  segmenter ??= new Intl.Segmenter(undefined, { granularity: 'grapheme' });
  const out = [];
  for (const { segment } of segmenter.segment(text)) out.push(segment);
  return out;
}

const UNSHOWN = new RegExp(`[${CONTROL_CHARS}${BIDI_CHARS}]`, 'g');

/**
 * Text from a file or a player, for a terminal: controls (escape sequences) and bidi
 * controls shown as "?".
 * @param {unknown} value
 */
export function printable(value) {
  return String(value).replace(UNSHOWN, '?');
}
