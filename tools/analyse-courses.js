#!/usr/bin/env node
/**
 * analyse-courses: plays every built-in hole with the hole analysis (shared/analysis) and
 * writes each course's analysis.json (server/levels/builtin-analysis.js), which the server
 * shows in the lobby. Run it after changing a built-in hole; the built-in test fails until then.
 *
 *   node tools/analyse-courses.js [LEVELS_DIR]   (default: levels/)
 */
import { readFile, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { analyzeHole } from '../shared/analysis/index.js';
import { loadLevel } from '../shared/level/index.js';
import { parseXml } from '../shared/level/xml-xmldom.js';
import { builtinCourses } from '../server/levels/builtin-courses.js';
import { ANALYSIS_FILE, sha256 } from '../server/levels/builtin-analysis.js';

const levelsDir = process.argv[2] ?? fileURLToPath(new URL('../levels/', import.meta.url));

for (const course of await builtinCourses(levelsDir, console)) {
  /** @type {Record<string, { sha256: string, analysis: any }>} */
  const holes = {};
  for (const hole of course.holes) {
    const bytes = await readFile(hole.path);
    const level = loadLevel(bytes, { parseXml, fileName: hole.fileName });
    const analysed = analyzeHole(level);
    if (!analysed) {
      console.error(`${course.id}/${hole.fileName}: not valid, not analysed`);
      continue;
    }
    const a = analysed.analysis;
    holes[hole.fileName] = { sha256: sha256(bytes), analysis: a };
    console.log(
      `${course.id}/${hole.fileName}: par ${level.par ?? '-'}, suggested ${a.suggestedPar}, ` +
        `fewest ${a.minStrokes.strokes}, expected ${a.expectedStrokes.mean?.toFixed(2)}, ` +
        `difficulty ${a.difficulty}, ${a.budget.shotsSimulated} shots, ${a.budget.ms} ms`,
    );
  }
  const file = join(levelsDir, course.dir, ANALYSIS_FILE);
  await writeFile(file, `${JSON.stringify({ holes }, null, 2)}\n`);
  console.log(`wrote ${file}`);
}
