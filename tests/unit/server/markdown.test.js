import { readFileSync } from 'node:fs';
import { renderMarkdown, headingId, escapeHtml } from '../../../server/http/markdown.js';

describe('renderMarkdown', () => {
  test('headings get GitHub anchors; paragraphs join their lines', () => {
    expect(renderMarkdown('## Checking a hole: level-check\n\nOne\ntwo.')).toBe(
      '<h2 id="checking-a-hole-level-check">Checking a hole: level-check</h2>\n<p>One two.</p>',
    );
    expect(headingId('1. The page is the `playing` field')).toBe('1-the-page-is-the-playing-field');
  });

  test('lists, with continuation lines and numbered starts', () => {
    expect(renderMarkdown('- a\n- b\n  more\n\n3. c\n4. d')).toBe(
      '<ul><li>a</li><li>b more</li></ul>\n<ol start="3"><li>c</li><li>d</li></ol>',
    );
  });

  test('tables, with pipes inside code', () => {
    expect(renderMarkdown('| a | b |\n| --- | :-: |\n| `x|y` | **z** |')).toBe(
      '<div class="table-wrap"><table><thead><tr><th>a</th><th>b</th></tr></thead><tbody>' +
        '<tr><td><code>x|y</code></td><td><strong>z</strong></td></tr></tbody></table></div>',
    );
  });

  test('fenced code is literal', () => {
    expect(renderMarkdown('```js\nconst a = 1 < 2 && "**";\n```')).toBe(
      '<pre><code class="language-js">const a = 1 &lt; 2 &amp;&amp; &quot;**&quot;;</code></pre>',
    );
  });

  test('every character of the source is escaped: no markup gets through', () => {
    const hostile = [
      '# <script>alert(1)</script>',
      '<img src=x onerror=alert(2)> and `<b>code</b>`',
      '[<i>label</i>](#x" onclick="alert(3))',
      '| <svg onload=alert(4)> |',
      '| --- |',
      '| cell |',
      '- <iframe src="//evil">',
    ].join('\n\n');
    const html = renderMarkdown(hostile);
    // Every tag is one the renderer makes, with no attribute but id, class, href and rel.
    const allowed =
      /^<\/?(h[1-6]|p|ul|ol|li|pre|code|strong|em|a|div|table|thead|tbody|tr|th|td)( (id|class|href|rel|start)="[^"<>]*")*>$/;
    for (const [tag] of html.matchAll(/<[^>]*>/g))
      expect([tag, allowed.test(tag)]).toEqual([tag, true]);
    expect(html).not.toContain('<a'); // a target with spaces is no link
    expect(html).toContain('&lt;script&gt;');
    expect(html).toContain('<code>&lt;b&gt;code&lt;/b&gt;</code>');
  });

  test('links: anchors and http(s) stay; javascript: and unknown relative links become text', () => {
    const html = renderMarkdown(
      '[a](#limits) [b](https://inkscape.org) [c](javascript:alert(1)) [d](hosting.md) [e](../levels/template.svg)',
      { mapLink: (href) => (href.endsWith('levels/template.svg') ? '/levels/template.svg' : null) },
    );
    expect(html).toBe(
      '<p><a href="#limits">a</a> <a href="https://inkscape.org" rel="noopener noreferrer">b</a>' +
        ' c d <a href="/levels/template.svg">e</a></p>',
    );
  });

  test('the level guide renders with every table-of-contents anchor it can resolve', () => {
    const source = readFileSync(new URL('../../../docs/levels.md', import.meta.url), 'utf8');
    const html = renderMarkdown(source);
    expect(html).toMatch(/^<h1 id="making-holes-for-flagstick">/);
    expect(html).not.toMatch(/\*\*|\]\(/); // no markup left unrendered
    const ids = new Set([...html.matchAll(/ id="([^"]+)"/g)].map((m) => m[1]));
    for (const id of ['quick-start', 'every-error-and-warning', 'limits']) {
      expect(ids.has(id)).toBe(true);
    }
  });

  test('escapeHtml escapes the five HTML characters', () => {
    expect(escapeHtml(`<a href="x" title='y'>&</a>`)).toBe(
      '&lt;a href=&quot;x&quot; title=&#39;y&#39;&gt;&amp;&lt;/a&gt;',
    );
  });
});
