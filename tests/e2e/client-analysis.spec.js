/**
 * End to end: the hole analysis in Chromium. The browser's own run of shared/analysis gives
 * the numbers Node gave (levels/<course>/analysis.json, which tests/unit/analysis/builtin.test.js
 * makes again in Node): bit for bit, all but the time. The upload preview shows the analysis
 * and its heatmap, computed in a worker, and the server's answer carries the same analysis;
 * the lobby shows each hole's suggested par and difficulty next to the designer's par.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { test, expect, createRoom, saveScreenshot, PHONE } from './client-fixtures.js';

const levels = fileURLToPath(new URL('../../levels/', import.meta.url));
const stored = (course) =>
  JSON.parse(readFileSync(`${levels}${course}/analysis.json`, 'utf8')).holes;
const noTime = (a) => ({ ...a, budget: { ...a.budget, ms: 0 } });

test('the same analysis comes out in Chromium as in Node, slopes and bumpers included', async ({
  page,
  consoleErrors,
}) => {
  test.setTimeout(120_000);
  await page.goto('/');
  const holes = [
    ['classic', '01-first-putt.svg'],
    ['funfair', '02-bumper-bank.svg'],
    ['funfair', '01-welcome-ramp.svg'],
  ];
  for (const [course, file] of holes) {
    const text = readFileSync(`${levels}${course}/${file}`, 'utf8');
    const analysis = await page.evaluate(
      async ({ text, file }) => {
        const { loadLevel } = await import('/shared/level/index.js');
        const { parseXml } = await import('/shared/level/xml-dom.js');
        const { analyzeHole } = await import('/shared/analysis/index.js');
        const level = loadLevel(text, { parseXml, fileName: file });
        return analyzeHole(level)?.analysis ?? null;
      },
      { text, file },
    );
    expect({ file, analysis: noTime(analysis) }).toEqual({
      file,
      analysis: noTime(stored(course)[file].analysis),
    });
  }
  expect(consoleErrors).toEqual([]);
});

test('the upload preview shows the analysis and its heatmap; the server answers the same', async ({
  page,
  consoleErrors,
}) => {
  test.setTimeout(120_000);
  await page.setViewportSize({ width: 1000, height: 650 });
  await createRoom(page, 'Ada');
  await page.locator('#lobby-upload-link').click();
  await expect(page.locator('#screen-upload')).toBeVisible();
  const answered = page.waitForResponse(
    (r) => r.url().endsWith('/api/levels') && r.request().method() === 'POST',
  );
  // Zigzag, uploaded as a designer's own file: its analysis is known (analysis.json).
  const file = `${levels}classic/06-zigzag.svg`;
  const expected = stored('classic')['06-zigzag.svg'].analysis;
  await page.getByTestId('upload-input').setInputFiles(file);
  const panel = page.getByTestId('analysis');
  await expect(panel).toBeVisible({ timeout: 60_000 });
  await expect(page.getByTestId('analysis-suggested-par')).toHaveText(
    String(expected.suggestedPar),
  );
  await expect(page.getByTestId('analysis-solvable')).toHaveText(
    new RegExp(`^yes, in ${expected.minStrokes.strokes} strokes: `),
  );
  await expect(page.getByTestId('analysis-difficulty')).toHaveText(
    new RegExp(`^${expected.difficulty} of 5, `),
  );
  await expect(page.getByTestId('analysis-expected')).toHaveText(
    `${expected.expectedStrokes.mean.toFixed(1)} strokes on average ` +
      `(${expected.expectedStrokes.low.toFixed(1)} to ${expected.expectedStrokes.high.toFixed(1)})`,
  );
  await expect(page.getByTestId('analysis-hole-in-one')).toHaveText('none found');
  const heatmap = page.getByTestId('analysis-heatmap');
  await expect
    .poll(() => heatmap.evaluate((img) => img.complete && img.naturalWidth > 0))
    .toBe(true);
  // The server played it too, on its level workers: the same analysis, and its warning.
  const answer = await (await answered).json();
  expect(noTime(answer.analysis)).toEqual(noTime(expected));
  await expect(page.locator('#upload-status')).toHaveText(/Uploaded “Zigzag” \(par 3\)/);
  await saveScreenshot(page, 'upload-analysis', { fullPage: true });

  // The lobby's card for it: the designer's par beside the suggestion and the difficulty.
  await page.locator('#upload-to-lobby').press('Enter');
  const card = page.getByTestId('course-picker').locator('[data-level-name="Zigzag"]');
  await expect(card.getByTestId('hole-par')).toHaveText(
    `Par 3 · suggested ${expected.suggestedPar} · easy (${expected.difficulty}/5)`,
  );
  await expect(card).toHaveAttribute(
    'aria-label',
    new RegExp(`^Zigzag, Par 3 · suggested ${expected.suggestedPar} · easy`),
  );
  expect(consoleErrors).toEqual([]);
});

test("the lobby shows each built-in hole's suggested par and difficulty, on a phone too", async ({
  page,
  consoleErrors,
}) => {
  await page.setViewportSize(PHONE);
  await createRoom(page, 'Bea');
  const classic = JSON.parse(readFileSync(`${levels}classic/course.json`, 'utf8')).holes;
  const analyses = stored('classic');
  const words = ['', 'easy', 'fair', 'tricky', 'hard', 'very hard'];
  const labels = classic.map(({ file, par }) => {
    const a = analyses[file].analysis;
    return `Par ${par} · suggested ${a.suggestedPar} · ${words[a.difficulty]} (${a.difficulty}/5)`;
  });
  await expect(page.getByTestId('course-records').getByTestId('hole-par')).toHaveText(labels);
  await saveScreenshot(page, 'lobby-hole-analysis', { fullPage: true });
  expect(consoleErrors).toEqual([]);
});
