/**
 * The built-in holes' analyses, kept beside their files: `<course>/analysis.json` holds, per
 * hole file, the SHA-256 of the file it was made from and its analysis (shared/analysis). The
 * analysis is deterministic, so it is made once (`node tools/analyse-courses.js`) and not at
 * every start; a test (tests/unit/analysis/builtin.test.js) makes it again and compares.
 * A hole whose file changed since has no analysis until the tool is run again.
 *
 *   { "holes": { "<file>": { "sha256": "<hex>", "analysis": { ... } } } }
 */
import { createHash } from 'node:crypto';
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';

export const ANALYSIS_FILE = 'analysis.json';

/** @param {Uint8Array} bytes */
export const sha256 = (bytes) => createHash('sha256').update(bytes).digest('hex');

/**
 * The analyses of a course folder, by hole file name; empty when the file is missing or
 * unreadable (logged).
 * @param {string} dir
 * @param {{ warn?: Function }} [log]
 * @returns {Promise<Map<string, { sha256: string, analysis: any }>>}
 */
export async function readCourseAnalyses(dir, log) {
  const file = join(dir, ANALYSIS_FILE);
  try {
    const data = JSON.parse(await readFile(file, 'utf8'));
    const holes = data && typeof data.holes === 'object' && data.holes !== null ? data.holes : {};
    return new Map(
      Object.entries(holes).filter(
        ([, v]) => typeof v?.sha256 === 'string' && typeof v?.analysis === 'object',
      ),
    );
  } catch (err) {
    if (/** @type {any} */ (err).code !== 'ENOENT') {
      log?.warn?.(
        { event: 'analysis_unreadable', file, err: String(err) },
        'analysis.json unreadable',
      );
    }
    return new Map();
  }
}

/**
 * The analysis of one built-in hole's bytes, when the course's file has one made from them.
 * @param {Map<string, { sha256: string, analysis: any }>} analyses
 * @param {string} fileName
 * @param {Uint8Array} bytes
 * @returns {any | undefined}
 */
export function analysisFor(analyses, fileName, bytes) {
  const entry = analyses.get(fileName);
  return entry && entry.sha256 === sha256(bytes) ? entry.analysis : undefined;
}
