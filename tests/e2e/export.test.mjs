// Export (issue 5, point 4): the run as CSV with the columns of `springs simulate`, each plot as
// PNG and as SVG (plotters' SVG backend, the chart code of the canvas), as downloads; the PNG at
// least twice the plot's CSS size, or the screen's devicePixelRatio when higher (issue 10, point 7).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { startSite, openPage, waitReady } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

async function downloadOf(page, selector) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  const path = await download.path();
  return { name: download.suggestedFilename(), bytes: await readFile(path) };
}

async function openChapter(chapter, query = '', deviceScaleFactor = 1) {
  const opened = await openPage(site.browser, `${site.origin}/?chapter=${chapter}${query}`, { deviceScaleFactor });
  await waitReady(opened.page);
  await opened.page.waitForTimeout(400); // a few frames of the run
  return opened;
}

test('CSV of a two-mass run has the simulate columns and numeric rows', async () => {
  const { page, problems, context } = await openChapter('2');
  const { name, bytes } = await downloadOf(page, '[data-widget="2"] [data-share="csv"]');
  assert.equal(name, 'relativistic-springs-ch2-run.csv');
  const lines = bytes.toString('utf8').trim().split('\n');
  assert.equal(lines[0], 'tau,x1,v1,p1,energy,x2,v2,p2,r1,r2');
  assert.ok(lines.length > 2, `${lines.length} lines`);
  for (const line of lines.slice(1)) {
    const fields = line.split(',').map(Number);
    assert.equal(fields.length, 10);
    assert.ok(fields.every(Number.isFinite), line);
  }
  assert.equal(Number(lines[1].split(',')[0]), 0, 'the first row is the release');
  assert.deepEqual(problems, []);
  await context.close();
});

test('CSV of a one-mass chapter, with a choice of run when the widget runs several', async () => {
  const { page, problems, context } = await openChapter('1');
  const labels = await page.$$eval('[data-widget="1"] [data-share="run"] option', (o) => o.map((x) => x.textContent));
  assert.deepEqual(labels, ['relativistic', 'classical']);
  await page.selectOption('[data-widget="1"] [data-share="run"]', '1');
  const { name, bytes } = await downloadOf(page, '[data-widget="1"] [data-share="csv"]');
  assert.equal(name, 'relativistic-springs-ch1-classical.csv');
  assert.equal(bytes.toString('utf8').split('\n')[0], 'tau,x1,v1,p1,energy');
  assert.deepEqual(problems, []);
  await context.close();
});

const PNG_SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

for (const [dpr, scale] of [[1, 2], [2, 2], [3, 3]]) {
  test(`at devicePixelRatio ${dpr} a plot's PNG is ${scale}x its CSS size`, async () => {
    const { page, problems, context } = await openChapter('2', '', dpr);
    const png = await downloadOf(page, '[data-widget="2"] [data-export="png"][data-plot="0"]');
    assert.equal(png.name, 'relativistic-springs-ch2-position.png');
    assert.deepEqual([...png.bytes.subarray(0, 8)], PNG_SIGNATURE, 'PNG signature');
    const [width, height] = [png.bytes.readUInt32BE(16), png.bytes.readUInt32BE(20)];
    const css = await page.$eval('[data-widget="2"] .plots figure canvas', (c) => c.getBoundingClientRect().toJSON());
    assert.equal(width, Math.round(css.width * scale), `PNG width ${width} for ${css.width} CSS px`);
    assert.equal(height, Math.round(css.height * scale), `PNG height ${height} for ${css.height} CSS px`);
    assert.ok(png.bytes.length > 5000, `${png.bytes.length} bytes`);
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('a PNG is drawn in the page theme, on its background', async () => {
  const { page, problems, context } = await openChapter('2', '&theme=dark');
  const corner = await page.evaluate(() => {
    const canvas = document.createElement('canvas');
    window.relativisticSprings.widget('2').export_png(0, canvas, 400, 250);
    return [canvas.width, canvas.height, ...canvas.getContext('2d').getImageData(1, 1, 1, 1).data];
  });
  // The dark theme's background, rgb(24, 26, 31) (charts::Theme::dark), fully opaque.
  assert.deepEqual(corner, [800, 500, 24, 26, 31, 255]);
  const refused = await page.evaluate(() => {
    try {
      window.relativisticSprings.widget('2').export_png(0, document.createElement('canvas'), 9000, 250);
      return 'drawn';
    } catch (e) { return e.message; }
  });
  assert.match(refused, /each side must be from 1 to 8192 pixels/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('each plot downloads as a PNG and as an SVG drawn by the chart code', async () => {
  const { page, problems, context } = await openChapter('2');
  const plots = await page.$$('[data-widget="2"] .plots figure');
  assert.ok(plots.length >= 4, `${plots.length} plots`);

  for (let i = 0; i < plots.length; i += 1) {
    const svg = await downloadOf(page, `[data-widget="2"] [data-export="svg"][data-plot="${i}"]`);
    const text = svg.bytes.toString('utf8');
    assert.match(svg.name, /^relativistic-springs-ch2-[a-z-]+\.svg$/);
    assert.match(text, /^<svg[^>]*width="\d+"[^>]*height="\d+"/, `${svg.name} is an SVG document`);
    assert.match(text, /<(polyline|path|line)\b/, `${svg.name} has drawn lines`);
    assert.ok(text.length > 1000, `${svg.name}: ${text.length} chars`);
  }
  const position = (await downloadOf(page, '[data-widget="2"] [data-export="svg"][data-plot="0"]')).bytes.toString('utf8');
  assert.match(position, />\s*Position\s*</, 'the SVG carries the plot title as the canvas shows it');
  assert.deepEqual(problems, []);
  await context.close();
});
