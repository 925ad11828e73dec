// Embed mode (issue 5, point 2): ?embed=1 shows one chapter's widget without navigation or prose,
// fits its iframe's width, reports its height to the parent; the "Embed" button gives the
// snippet; the demo course-notes page embeds two chapters and both run.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady, canvasReport, SCREENSHOTS } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

async function tauOf(frame) {
  return Number(await frame.textContent('[data-chapter]:not([hidden]) [data-readout="tau"]'));
}

test('embed mode shows only the widget and fits a narrow iframe', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=1&embed=1`, { viewport: { width: 420, height: 800 } });
  await waitReady(page);
  for (const hidden of ['header.site', 'nav', '[data-chapter="1"] .prose', 'footer.site']) {
    assert.equal(await page.isVisible(hidden), false, `${hidden} is hidden`);
  }
  assert.equal(await page.isVisible('[data-widget="1"] canvas.scene'), true);
  assert.equal(await page.isVisible('[data-widget="1"] [data-share="embed"]'), false, 'no Embed button inside an embed');
  const widths = await page.evaluate(() => ({ doc: document.documentElement.scrollWidth, view: window.innerWidth }));
  assert.ok(widths.doc <= widths.view, `no horizontal scroll (${widths.doc} > ${widths.view})`);
  const canvases = await canvasReport(page);
  assert.ok(canvases.length >= 3 && canvases.every((c) => c.drawn), JSON.stringify(canvases));
  assert.match(page.url(), /embed=1/, 'the URL keeps embed=1 as the state changes');
  await page.screenshot({ path: `${SCREENSHOTS}/embedding-narrow.png`, fullPage: true });
  assert.deepEqual(problems, []);
  await context.close();
});

test('the Embed button shows a ready iframe snippet for the current state', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=2&a=0.03`);
  await waitReady(page);
  await page.click('[data-widget="2"] [data-share="embed"]');
  const snippet = await page.inputValue('[data-widget="2"] [data-share-field="embed"]');
  const src = snippet.match(/<iframe src="([^"]+)"/)?.[1]?.replaceAll('&amp;', '&');
  assert.ok(src, snippet);
  const query = new URL(src).searchParams;
  assert.deepEqual([query.get('chapter'), query.get('a'), query.get('embed')], ['2', '0.03', '1']);
  assert.match(snippet, /style="width: 100%; height: \d+px; border: 0;"/);
  assert.match(snippet, new RegExp(`<script src="${site.origin}/www/embed-host.js" defer></script>`));
  assert.deepEqual(problems, []);
  await context.close();
});

test('the demo course-notes page embeds two chapters: both run and size their iframes', async () => {
  const { page, problems, context } = await openPage(site.browser, 'about:blank', { origin: site.origin });
  // Record, in the parent page, every height message its iframes send.
  await context.addInitScript(() => {
    if (window.top !== window) return;
    window.__heights = [];
    window.addEventListener('message', (e) => window.__heights.push(e.data));
  });
  await page.goto(`${site.origin}/www/embed-demo.html`);
  const frames = {};
  for (const id of ['chapter-1', 'chapter-2']) {
    const frame = await (await page.waitForSelector(`iframe#${id}`)).contentFrame();
    await waitReady(frame);
    frames[id] = frame;
  }
  await page.waitForFunction(() => document.querySelectorAll('iframe[data-reported-height]').length === 2);
  for (const [id, frame] of Object.entries(frames)) {
    const t0 = await tauOf(frame);
    await page.waitForTimeout(600);
    assert.ok((await tauOf(frame)) > t0, `${id} plays`);
    const canvases = await canvasReport(frame);
    assert.ok(canvases.length >= 3 && canvases.every((c) => c.drawn), `${id}: ${JSON.stringify(canvases)}`);
  }
  const heights = await page.evaluate(() => window.__heights.filter((m) => m && m.type === 'relativistic-springs:height'));
  for (const chapter of ['1', '2']) {
    assert.ok(heights.some((m) => m.chapter === chapter && m.height > 300), `chapter ${chapter} reported its height`);
  }
  await page.waitForTimeout(300);
  for (const [id, frame] of Object.entries(frames)) {
    const box = await page.$eval(`iframe#${id}`, (f) => ({ css: f.getBoundingClientRect().height, reported: Number(f.dataset.reportedHeight) }));
    const content = await frame.evaluate(() => Math.ceil(document.documentElement.getBoundingClientRect().height));
    assert.ok(Math.abs(box.css - box.reported) <= 2, `${id} took its reported height ${JSON.stringify(box)}`);
    assert.ok(Math.abs(box.reported - content) <= 2, `${id} fits its content (${box.reported} vs ${content})`);
  }
  await page.screenshot({ path: `${SCREENSHOTS}/embedding-demo.png`, fullPage: true });
  assert.deepEqual(problems, []);
  await context.close();
});
