/**
 * The hole's name as other players see it: one line of plain text. The title is
 * free text from the file, so it may carry characters that are never meant to be
 * shown: C0 and C1 controls (NUL, ESC starting a terminal colour sequence, DEL)
 * and the bidi embeddings, overrides, isolates and marks that reorder whatever
 * text is shown after the name ("Trojan Source").
 */

/** The C0 and C1 controls and DEL, as the body of a regular-expression class. */
export const CONTROL_CHARS = '\\u0000-\\u001f\\u007f-\\u009f';
/** The bidi marks, embeddings, overrides and isolates, likewise. */
export const BIDI_CHARS = '\\u061c\\u200e\\u200f\\u202a-\\u202e\\u2066-\\u2069';

/** Controls become a space: they stand between words more often than inside one. */
const CONTROLS = new RegExp(`[${CONTROL_CHARS}]`, 'g');
/** Bidi controls are zero-width, so they go without a trace. */
const BIDI = new RegExp(`[${BIDI_CHARS}]`, 'g');

/**
 * @param {string} text  a title, whitespace already collapsed, or a file name
 * @returns {{ name: string, replaced: number }}  replaced: how many characters were taken out
 */
export function cleanName(text) {
  let replaced = 0;
  const name = text
    .replace(CONTROLS, () => {
      replaced += 1;
      return ' ';
    })
    .replace(BIDI, () => {
      replaced += 1;
      return '';
    })
    .replace(/\s+/g, ' ')
    .trim();
  return { name, replaced };
}
