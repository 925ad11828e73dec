// Compact embeds (issue 11, point 4): a link chooses the plots (&plots=...) and the basic
// control set (&controls=basic); a chapter 2 widget with two plots fits in 700 CSS px at
// 800 px wide; unknown plot names are listed in the link's note; the Embed dialog offers
// these choices and shows the height it measured; the scene never scrolls the page on touch.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady, canvasReport, SCREENSHOTS } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const COMPACT = '?chapter=2&a=0.05&embed=1&plots=position,energy&controls=basic';

test('a compact chapter 2 embed shows two plots and the basic controls within 700 px', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/${COMPACT}`, { viewport: { width: 800, height: 900 } });
  await waitReady(page);
  const w = '[data-widget="2"]';
  const kinds = await page.$$eval(`${w} figure.plot`, (f) => f.map((x) => x.dataset.plotKind));
  assert.deepEqual(kinds, ['position', 'energy']);
  for (const shown of ['[data-action="play"]', '[data-action="reset"]', '[data-param="a"]', '.presets button']) {
    assert.equal(await page.isVisible(`${w} ${shown}`), true, `${shown} is shown`);
  }
  for (const left of ['[data-action="step"]', '[data-action="back"]', '[data-param="dt"]', '[data-param="x2"]', '[data-action="scrub"]', '[data-param="speed"]']) {
    assert.equal(await page.isVisible(`${w} ${left}`), false, `${left} is left out`);
  }
  await page.waitForFunction(() => Number(document.querySelector('[data-widget="2"] [data-readout="tau"]')?.textContent) > 0.3);
  const height = await page.evaluate(() => Math.ceil(document.documentElement.getBoundingClientRect().height));
  assert.ok(height <= 700, `the compact widget is ${height} px tall at 800 px wide`);
  assert.equal(await page.$eval(`${w} canvas.scene`, (c) => getComputedStyle(c).touchAction), 'none');
  const canvases = await canvasReport(page);
  assert.ok(canvases.length >= 3 && canvases.every((c) => c.drawn), JSON.stringify(canvases));
  // The link keeps the choice as the state changes.
  await page.fill(`${w} [data-param="a"]`, '0.04');
  await page.press(`${w} [data-param="a"]`, 'Enter');
  await page.waitForFunction(() => new URLSearchParams(location.search).get('a') === '0.04');
  const query = new URL(page.url()).searchParams;
  assert.deepEqual([query.get('plots'), query.get('controls')], ['position,energy', 'basic']);
  await page.screenshot({ path: `${SCREENSHOTS}/compact-embed.png`, fullPage: true });
  // An unknown plot name: the note says so and the others are shown; a repeated plots= is
  // ignored, the first one used.
  await page.goto(`${site.origin}/?chapter=2&embed=1&plots=position,nope&plots=energy`);
  await waitReady(page);
  const note = await page.textContent(`${w} .url-note`);
  assert.match(note, /plots = "nope": not a plot name \(this chapter has position, velocity/);
  assert.match(note, /plots = "energy": given more than once/);
  assert.deepEqual(await page.$$eval(`${w} figure.plot`, (f) => f.map((x) => x.dataset.plotKind)), ['position']);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the Embed dialog offers plots and basic controls and shows the measured height', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=2`);
  await waitReady(page);
  const w = '[data-widget="2"]';
  await page.click(`${w} [data-share="embed"]`);
  for (const kind of ['velocity', 'envelope', 'spectrum', 'delay', 'spacetime', 'graph']) {
    await page.uncheck(`${w} [data-embed-plot="${kind}"]`);
  }
  await page.check(`${w} [data-embed-controls="basic"]`);
  await page.waitForSelector(`${w} [data-embed-height][data-height]`, { timeout: 20000 });
  const height = Number(await page.getAttribute(`${w} [data-embed-height]`, 'data-height'));
  assert.ok(height > 300 && height <= 700, `measured ${height} px`);
  const snippet = await page.inputValue(`${w} [data-share-field="embed"]`);
  const src = new URL(snippet.match(/<iframe src="([^"]+)"/)[1].replaceAll('&amp;', '&'));
  assert.deepEqual([src.searchParams.get('plots'), src.searchParams.get('controls'), src.searchParams.get('embed')], ['position,energy', 'basic', '1']);
  assert.match(snippet, new RegExp(`height: ${height}px`));
  assert.equal(await page.locator('iframe.embed-measure').count(), 0, 'the measuring frame is gone');
  await page.screenshot({ path: `${SCREENSHOTS}/compact-embed-dialog.png` });
  assert.deepEqual(problems, []);
  await context.close();
});
