/**
 * The built-in holes' analyses (levels/<course>/analysis.json) are what the analysis makes of
 * their files today: made again here and compared, all but the time each took. This is also
 * the analysis's golden test: the same files give the same numbers on every machine (the
 * browser's run is compared with these in tests/e2e/client-analysis.spec.js).
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { analyzeHole } from '../../../shared/analysis/index.js';
import { parOutsideInterval } from '../../../shared/analysis/par.js';
import { loadLevel } from '../../../shared/level/index.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { builtinCourses } from '../../../server/levels/builtin-courses.js';
import { readCourseAnalyses, sha256 } from '../../../server/levels/builtin-analysis.js';

const levelsDir = fileURLToPath(new URL('../../../levels/', import.meta.url));
const courses = await builtinCourses(levelsDir);
const cases = [];
for (const course of courses) {
  const analyses = await readCourseAnalyses(`${levelsDir}${course.dir}`);
  for (const hole of course.holes) cases.push([`${course.id}/${hole.fileName}`, hole, analyses]);
}
const noTime = (a) => ({ ...a, budget: { ...a.budget, ms: 0 } });

test('both built-in courses are analysed, every hole', () => {
  expect(courses.map((c) => c.id)).toEqual(['classic', 'funfair']);
  expect(cases).toHaveLength(20);
});

test.each(cases)(
  '%s: analysis.json is the analysis of the file as it is',
  (name, hole, analyses) => {
    const bytes = readFileSync(hole.path);
    const stored = analyses.get(hole.fileName);
    expect(stored?.sha256).toBe(sha256(bytes));
    const level = loadLevel(bytes, { parseXml, fileName: hole.fileName });
    const { analysis } = analyzeHole(level);
    expect(noTime(analysis)).toEqual(noTime(stored.analysis));
    // Every built-in hole can be finished, and no par is unfair beyond doubt (docs/levels.md
    // has the table of designer par against computed par).
    expect(analysis.solvable).toBe('yes');
    expect(
      parOutsideInterval(level.par, analysis.expectedStrokes, analysis.minStrokes.strokes, 10),
    ).toBe(false);
  },
);
