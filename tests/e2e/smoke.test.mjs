// The first end-to-end check: the built site starts its wasm in Chromium and draws.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady, canvasReport, SCREENSHOTS } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

test('the page starts its wasm, draws its canvases, and stays on its origin', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/`);
  await waitReady(page);
  await page.waitForTimeout(500); // a few animation frames
  const canvases = await canvasReport(page);
  assert.ok(canvases.length > 0, 'the page shows at least one canvas');
  for (const c of canvases) assert.ok(c.drawn, `canvas ${c.id} (${c.width}x${c.height}) is all one colour`);
  await page.screenshot({ path: `${SCREENSHOTS}/smoke.png`, fullPage: true });
  assert.deepEqual(problems, [], 'no console error or warning, no page error, no off-origin request');
  await context.close();
});

test('the site works hosted under a sub-path', async () => {
  const sub = await startSite('dist', '/course/springs/');
  try {
    const { page, problems, context } = await openPage(sub.browser, `${sub.origin}/course/springs/`);
    await waitReady(page);
    const canvases = await canvasReport(page);
    assert.ok(canvases.length > 0 && canvases.every((c) => c.drawn), 'canvases drawn under the sub-path');
    assert.deepEqual(problems, [], 'every asset loads from relative URLs under the sub-path');
    await context.close();
  } finally {
    await sub.close();
  }
});

// The size budget of issue 8: what a school laptop downloads on a slow line. Measured as
// `gzip -9` measures it (zlib at level 9), on the optimised wasm the site serves.
test('the served wasm stays under 256 000 bytes gzipped', async () => {
  const { readFileSync, readdirSync } = await import('node:fs');
  const { gzipSync } = await import('node:zlib');
  const files = readdirSync('dist/pkg').filter((f) => f.endsWith('.wasm'));
  assert.equal(files.length, 1, `one wasm in dist/pkg (found ${files.join(', ')})`);
  const bytes = gzipSync(readFileSync(`dist/pkg/${files[0]}`), { level: 9 }).length;
  assert.ok(bytes < 256_000, `the wasm is ${bytes} bytes gzipped; the budget is 256 000`);
});
