/**
 * Player and spectator names: the one rule the server checks with (the `name` fields of
 * `create` and `join`) and the client checks a typed name with before sending it.
 *
 * - Length is counted as a person counts it, in grapheme clusters (an emoji with its skin
 *   tone is one): at most LIMITS.nameMaxChars. A second bound in UTF-16 code units,
 *   LIMITS.nameMaxUnits, keeps a cluster of a hundred stacked accents from filling the
 *   course; ordinary names, emoji sequences included, never reach it.
 * - Controls and line separators are refused: they are a mistake, not a name.
 * - Bidi controls and invisible characters (shared/characters.js) are taken out: they show
 *   nothing themselves, but they reorder the text shown after them or make two names that
 *   look the same differ.
 * - Whitespace runs become one space; the name is trimmed and put in Unicode NFC, so the
 *   same letters typed on two keyboards are the same name.
 * - U+200C and U+200D stay (emoji sequences and Indic and Persian scripts need them), but
 *   two names that differ only by them, or by case or compatibility forms, are the same name
 *   to `uniqueName`: the second gets its " (2)".
 */
import { LIMITS } from '../protocol.js';
import {
  BIDI_CHARS,
  CONTROL_CHARS,
  INVISIBLE_CHARS,
  LINE_SEPARATOR_CHARS,
  graphemes,
} from '../characters.js';

const REFUSED = new RegExp(`[${CONTROL_CHARS}${LINE_SEPARATOR_CHARS}]`);
const REMOVED = new RegExp(`[${BIDI_CHARS}${INVISIBLE_CHARS}]`, 'g');

/**
 * @param {string} raw  the name as typed or sent
 * @returns {{ ok: true, name: string } | { ok: false, problem: 'empty' | 'control' | 'long', message: string }}
 */
export function checkPlayerName(raw) {
  if (REFUSED.test(raw)) {
    return { ok: false, problem: 'control', message: 'control characters are not allowed' };
  }
  const name = raw.replace(REMOVED, '').replace(/\s+/g, ' ').trim().normalize('NFC');
  if (name.length === 0) return { ok: false, problem: 'empty', message: 'must not be empty' };
  const clusters = graphemes(name).length;
  if (clusters > LIMITS.nameMaxChars) {
    return {
      ok: false,
      problem: 'long',
      message: `at most ${LIMITS.nameMaxChars} characters (this one has ${clusters})`,
    };
  }
  if (name.length > LIMITS.nameMaxUnits) {
    return {
      ok: false,
      problem: 'long',
      message: `too long to store: at most ${LIMITS.nameMaxUnits} UTF-16 code units (this one has ${name.length}; emoji sequences and stacked accents take several)`,
    };
  }
  return { ok: true, name };
}

/**
 * A checked name made unique among the names taken, ignoring case: "Ada", then "Ada (2)",
 * "Ada (3)" … The name is shortened by whole grapheme clusters so that it still fits the
 * limits with its suffix.
 * @param {string} name  checked by checkPlayerName
 * @param {Iterable<string>} takenNames
 */
export function uniqueName(name, takenNames) {
  const taken = new Set();
  for (const t of takenNames) taken.add(sameNameKey(t));
  if (!taken.has(sameNameKey(name))) return name;
  const clusters = graphemes(name);
  for (let n = 2; ; n += 1) {
    const suffix = ` (${n})`;
    let keep = Math.min(clusters.length, LIMITS.nameMaxChars - suffix.length);
    let base = clusters.slice(0, keep).join('');
    while (keep > 1 && base.length + suffix.length > LIMITS.nameMaxUnits) {
      keep -= 1;
      base = clusters.slice(0, keep).join('');
    }
    const candidate = `${base.trimEnd()}${suffix}`;
    if (!taken.has(sameNameKey(candidate))) return candidate;
  }
}

/** Format characters (Unicode category Cf: joiners, marks that show nothing). */
const FORMAT = /\p{Cf}/gu;

/**
 * What makes two names the same name: letters as a person reads them, without joiners,
 * case or compatibility forms (NFKC: "ﬁ" is "fi", full-width "Ａ" is "A").
 * @param {string} name
 */
export function sameNameKey(name) {
  return name.normalize('NFKC').replace(FORMAT, '').toLowerCase();
}
