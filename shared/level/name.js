/**
 * The hole's name as other players see it: one line of plain text. The title is
 * free text from the file, so it may carry characters that are never meant to be
 * shown (shared/characters.js): controls and the bidi controls that reorder whatever
 * text is shown after the name.
 */
import { BIDI_CHARS, CONTROL_CHARS } from '../characters.js';

export { BIDI_CHARS, CONTROL_CHARS };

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
