// Chapter 4, the spring with a body (issue 13, point 4), in one page load: its heading and its
// place in the navigation, the widget running model R and the chain side by side, playing, the
// scene's energy bars for both, the plots, a bad bead count in the link refused with its
// sentence, and the chain's CSV with the command line's chain columns. Every wait is for a
// condition, not a fixed time.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { startSite, openPage, waitReady, canvasReport, SCREENSHOTS } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const W = '[data-widget="4"]';

test('chapter 4: both models play side by side, bars, plots, a refused N and the chain CSV', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=4&N=5000&L=1`);
  await waitReady(page);
  // The heading and the navigation, between chapter 3 and the closing.
  assert.match(await page.textContent('#h-4'), /^4\. /);
  const nav = await page.$$eval('nav [data-nav]', (links) => links.map((a) => a.dataset.nav));
  assert.deepEqual(nav.slice(nav.indexOf('3'), nav.indexOf('3') + 3), ['3', '4', 'closing']);
  // The link's bad N is refused in a sentence, its good L is taken, the default N stays.
  const ignored = await page.$$eval(`${W} .url-note li`, (lis) => lis.map((li) => [li.dataset.ignored, li.textContent]));
  assert.deepEqual(ignored, [['N', 'Beads N must be a whole number from 1 to 1024, not 5000.']]);
  const param = (name) => page.evaluate((n) => window.relativisticSprings.widget('4').param(n), name);
  assert.equal(await param('L'), '1');
  assert.equal(await param('N'), '64');
  assert.equal(await page.inputValue(`${W} [data-param="N"]`), '64', 'the field shows the N in use');
  // Two runs, model R and the chain; play (the page starts playing unless motion is reduced)
  // until the head is past tau = 1.
  assert.equal(await page.evaluate(() => window.relativisticSprings.widget('4').run_count()), 2);
  if ((await page.textContent(`${W} [data-action="play"]`)) !== 'Pause') await page.click(`${W} [data-action="play"]`);
  await page.waitForFunction(() => window.relativisticSprings.widget('4').tau() > 1, null, { timeout: 15000 });
  await page.evaluate(() => window.relativisticSprings.widget('4').set_playing(false));
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  // The scene: one lane per model, each with its energy bars (both masses, the spring).
  const scene = JSON.parse(await page.getAttribute(`${W} canvas.scene`, 'data-scene'));
  assert.equal(scene.lanes.length, 2);
  for (const lane of scene.lanes) {
    const parts = lane.energy.parts.map(([symbol]) => symbol);
    assert.deepEqual(parts, ['K₁', 'K₂', 'U'], JSON.stringify(lane.energy));
    const sum = lane.energy.parts.reduce((s, [, v]) => s + v, 0);
    assert.ok(Math.abs(sum - lane.energy.total) <= 1e-12 * lane.energy.total, JSON.stringify(lane.energy));
  }
  // The chain's total stays, model R's has grown since the release.
  const [r, c] = scene.lanes.map((l) => l.energy);
  assert.ok(r.total > r.release, `model R ${r.release} -> ${r.total}`);
  assert.ok(Math.abs(c.total / c.release - 1) < 1e-6, `the chain ${c.release} -> ${c.total}`);
  // Every canvas drawn, the four plots among them.
  const plots = await page.$$eval(`${W} figure[data-plot-kind]`, (fs) => fs.map((f) => f.dataset.plotKind));
  assert.deepEqual(plots, ['position', 'energy-split', 'growth', 'graph']);
  const blank = (await canvasReport(page)).filter((c) => !c.drawn);
  assert.deepEqual(blank, [], 'every visible canvas has something drawn');
  await page.screenshot({ path: `${SCREENSHOTS}/chapter-4.png`, fullPage: true });
  // The chain's CSV: the columns of `springs simulate --model chain`.
  await page.selectOption(`${W} [data-share="run"]`, '1');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(`${W} [data-share="csv"]`)]);
  const lines = (await readFile(await download.path(), 'utf8')).trim().split('\n');
  assert.equal(lines[0], 'tau,x1,v1,p1,energy,x2,v2,p2,masses_energy,spring_energy');
  const row = lines[lines.length - 1].split(',').map(Number);
  assert.ok(row.every(Number.isFinite) && row.length === 10, lines[lines.length - 1]);
  assert.ok(Math.abs(row[8] + row[9] - row[4]) <= 1e-12 * row[4], 'masses + spring = total');
  assert.deepEqual(problems, []);
  await context.close();
});
