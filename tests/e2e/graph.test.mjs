// Graph anything (issue 11, point 3): the reader picks p1 against x1 in the graph's menus and
// sees it drawn (the SVG export's axis titles, the curve's extent against the run's own
// amplitude), the link keeps the choice as &xy=x1,p1 and restores it, and an unknown column in
// the link is listed in its note. One page load per link, screenshots at 1366x900 and 390x844.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady, canvasReport, SCREENSHOTS } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const GRAPH = '[data-widget="2"] figure[data-plot-kind="graph"]';

/** The graph's index, its menus' values, the x range it shows and its SVG export's text. */
async function readGraph(page) {
  return page.evaluate((sel) => {
    const figure = document.querySelector(sel);
    const plot = Number(figure.dataset.plotIndex);
    const widget = window.relativisticSprings.widget('2');
    const menus = [...figure.querySelectorAll('select[data-plot-axis]')].map((m) => m.value);
    const csv = widget.export_csv(0).trim().split('\n');
    const header = csv[0].split(',');
    const x1 = csv.slice(1).map((row) => Number(row.split(',')[header.indexOf('x1')]));
    return { plot, menus, range: widget.plot_x_range(plot, 0), svg: widget.export_svg(plot, 600, 400), amplitude: Math.max(...x1.map(Math.abs)) };
  }, GRAPH);
}

test('p1 against x1 chosen in the graph is drawn, kept in the link and restored from it', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=2`, { viewport: { width: 1366, height: 900 } });
  await waitReady(page);
  await page.waitForFunction(() => Number(document.querySelector('[data-widget="2"] [data-readout="tau"]')?.textContent) > 3);
  // Chapter 2's graph starts as the delay against x1; the menus offer its columns only.
  const offered = await page.$$eval(`${GRAPH} select[data-plot-axis="y"] option`, (o) => o.map((x) => x.value));
  assert.ok(offered.includes('delay1') && offered.includes('separation') && offered.includes('x2'), offered.join());
  assert.deepEqual((await readGraph(page)).menus, ['x1', 'delay1']);
  await page.selectOption(`${GRAPH} select[data-plot-axis="y"]`, 'p1');
  await page.waitForFunction(() => new URLSearchParams(location.search).get('xy') === 'x1,p1');
  await page.click('[data-widget="2"] [data-action="play"]'); // pause: the plot holds still
  await page.waitForTimeout(100);
  const g = await readGraph(page);
  assert.deepEqual(g.menus, ['x1', 'p1']);
  assert.match(g.svg, />\s*position x₁\s*</);
  assert.match(g.svg, />\s*momentum p₁\s*</);
  assert.match(g.svg, />\s*p₁ against x₁\s*</);
  // The curve spans the run's swing: the axis covers ±(most of) the amplitude and not much more.
  const [lo, hi] = g.range;
  const a = g.amplitude;
  assert.ok(lo <= -0.8 * a && hi >= 0.8 * a && hi - lo <= 4 * a, `x range ${lo}..${hi} against amplitude ${a}`);
  const canvases = await canvasReport(page);
  assert.ok(canvases.every((c) => c.drawn), JSON.stringify(canvases));
  await page.locator(GRAPH).screenshot({ path: `${SCREENSHOTS}/graph-1366.png` });

  // The link restores the choice; on a phone the graph and its menus fit the width.
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto(`${site.origin}/?chapter=2&xy=x1,p1`);
  await waitReady(page);
  await page.waitForFunction(() => Number(document.querySelector('[data-widget="2"] [data-readout="tau"]')?.textContent) > 1);
  const restored = await readGraph(page);
  assert.deepEqual(restored.menus, ['x1', 'p1']);
  assert.match(restored.svg, />\s*momentum p₁\s*</);
  const width = await page.$eval(GRAPH, (f) => f.getBoundingClientRect().width);
  assert.ok(width <= 390, `the graph is ${width} px wide on a 390 px phone`);
  await page.locator(GRAPH).screenshot({ path: `${SCREENSHOTS}/graph-390.png` });

  // An unknown column: the note says so and that axis keeps the chapter's own quantity.
  await page.goto(`${site.origin}/?chapter=2&xy=tau,zz`);
  await waitReady(page);
  const note = await page.textContent('[data-widget="2"] .url-note');
  assert.match(note, /xy = "zz": not a column of this chapter's runs \(they have tau, x1, v1, p1, energy, x2/);
  assert.deepEqual((await readGraph(page)).menus, ['tau', 'delay1']);
  assert.deepEqual(problems, []);
  await context.close();
});
