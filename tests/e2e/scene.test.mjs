// The scene as a reader meets it (issue 10, points 5 and 6), on the built page at 1366x900 and
// 390x844 (deviceScaleFactor 3): every chapter, while playing and after its preset, read from
// the layout the scene exports (`data-scene`) and from its pixels: masses at least 14 CSS px
// across and never on top of each other, arrows on the canvas and off the gauge and the bars,
// energy bars for every run; chapter 2 at a = 0.05 keeps its two masses apart (sampled pixels
// hold both colours) while its total energy grows, chapter 1's stays.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, waitReady } from './harness.mjs';

const SCREENS = [
  { name: 'desktop', viewport: { width: 1366, height: 900 }, deviceScaleFactor: 1 },
  { name: 'phone', viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true },
];
const CHAPTERS = [['intro', 'fig0.2'], ['1', 'fig1.1'], ['2', 'fig2.2'], ['3', 'fig3.2'], ['closing', 'all0.5']];

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const W = (id) => `[data-widget="${id}"]`;

/** The scene's exported layout, and its canvas's CSS and backing sizes. */
async function readScene(page, id) {
  return page.$eval(`${W(id)} canvas.scene`, (c) => ({
    ...JSON.parse(c.dataset.scene),
    css: [c.clientWidth, c.clientHeight],
    backing: [c.width, c.height],
  }));
}

/** The scene's layout and, read in the same task (no frame in between), the colours of the
 * pixels at each lane's mass centres, as [r, g, b]. */
async function massPixels(page, id) {
  return page.$eval(`${W(id)} canvas.scene`, (c) => {
    const scene = JSON.parse(c.dataset.scene);
    const dpr = c.width / c.clientWidth;
    const ctx = c.getContext('2d');
    const colour = ([x, y]) => [...ctx.getImageData(Math.round(x * dpr), Math.round(y * dpr), 1, 1).data.slice(0, 3)];
    return { scene, colours: scene.lanes.map((lane) => lane.masses.map(colour)) };
  });
}

const overlaps = (a, [x, y, w, h]) => a.x0 < x + w && x < a.x1 && a.y0 < y + h && y < a.y1;

/** Problems of one scene layout. */
function sceneProblems(s, where) {
  const bad = [];
  // The layout's px are CSS px divided by the zoom (1 but in the projector theme).
  if (Math.abs(s.css[1] - s.height * s.zoom) > 1) bad.push(`${where}: canvas ${s.css[1]} px tall, lanes need ${s.height * s.zoom}`);
  if (Math.abs(s.css[0] - s.width * s.zoom) > 1) bad.push(`${where}: canvas ${s.css[0]} px wide, laid out for ${s.width * s.zoom}`);
  for (const [i, lane] of s.lanes.entries()) {
    const at = `${where} lane ${i}`;
    if (2 * lane.r < 14) bad.push(`${at}: masses ${2 * lane.r} px across`);
    if (lane.masses.length === 2) {
      const [[x1, y1], [x2, y2]] = lane.masses;
      if (Math.hypot(x1 - x2, y1 - y2) < 2 * lane.r + 2) bad.push(`${at}: masses overlap`);
    }
    for (const [x, y] of lane.masses) {
      if (x - lane.r < 0 || x + lane.r > s.width) bad.push(`${at}: a mass leaves the canvas at ${x}`);
      if (y - lane.r < lane.area[1] || y + lane.r > lane.area[1] + lane.area[3]) bad.push(`${at}: a mass leaves its lane`);
    }
    for (const [from, tip, y] of lane.arrows) {
      const box = { x0: Math.min(from, tip) - 5, x1: Math.max(from, tip) + 5, y0: y - 4, y1: y + 4 };
      if (box.x0 < -5 || box.x1 > s.width + 5) bad.push(`${at}: arrow off the canvas (${from} → ${tip})`);
      if (overlaps(box, lane.gauge)) bad.push(`${at}: arrow over the gauge`);
      if (overlaps(box, lane.bars)) bad.push(`${at}: arrow over the energy bars`);
    }
    const [gx, , gw] = lane.gauge;
    const [bx, , bw] = lane.bars;
    if (gx < 0 || gx + gw > s.width || bx < 0 || bx + bw > s.width) bad.push(`${at}: gauge or bars off the canvas`);
    const parts = lane.energy.parts.length;
    if (parts !== (lane.masses.length === 2 ? 3 : 2)) bad.push(`${at}: ${parts} energy parts`);
    const sum = lane.energy.parts.reduce((t, [, v]) => t + v, 0);
    if (Math.abs(sum - lane.energy.total) > 1e-9 * Math.max(1, Math.abs(sum))) bad.push(`${at}: parts do not add up`);
  }
  return bad;
}

for (const screen of SCREENS) {
  test(`the scene of every chapter is readable on ${screen.name}`, async () => {
    const context = await site.browser.newContext(screen);
    const page = await context.newPage();
    const problems = [];
    for (const [id, preset] of CHAPTERS) {
      for (const query of [`chapter=${id}`, `chapter=${id}&preset=${preset}`]) {
        await page.goto(`${site.origin}/?${query}`);
        await waitReady(page);
        await page.waitForFunction((w) => document.querySelector(`${w} canvas.scene`)?.dataset.scene, W(id));
        await page.waitForTimeout(600);
        const s = await readScene(page, id);
        problems.push(...sceneProblems(s, `${screen.name} ${query}`));
        const runs = await page.evaluate((c) => window.relativisticSprings.widget(c).run_count(), id);
        if (s.lanes.length !== runs) problems.push(`${query}: ${s.lanes.length} lanes for ${runs} runs`);
        if (Math.abs(s.backing[0] / s.css[0] - screen.deviceScaleFactor) > 0.02) problems.push(`${query}: backing store not at dpr`);
      }
    }
    await context.close();
    assert.deepEqual(problems, []);
  });
}

test('chapter 2 at a = 0.05: two distinct masses while the energy grows, chapter 1 keeps its energy', async () => {
  for (const screen of SCREENS) {
    const context = await site.browser.newContext(screen);
    const page = await context.newPage();
    await page.goto(`${site.origin}/?chapter=2&a=0.05&speed=20`);
    await waitReady(page);
    const first = await (async () => {
      await page.waitForFunction(() => document.querySelector('[data-widget="2"] canvas.scene')?.dataset.scene);
      return readScene(page, '2');
    })();
    const release = first.lanes[0].energy.release;
    assert.ok(Math.abs(release - 0.005) < 1e-12, `released with 2a² = 0.005 (${release})`);
    // Play to about τ = 40 (speed 20 τ/s), sampling as it goes.
    let last = first;
    for (let k = 0; k < 8; k++) {
      await page.waitForTimeout(250);
      const { scene, colours } = await massPixels(page, '2');
      last = scene;
      const lane = scene.lanes[0];
      const [[x1, y1], [x2, y2]] = lane.masses;
      assert.ok(Math.hypot(x1 - x2, y1 - y2) >= 2 * lane.r + 2, `${screen.name}: masses apart at sample ${k}`);
      // Each centre holds its own mass's colour: mass 1 blue, mass 2 vermillion.
      assert.deepEqual(colours[0][0], [0, 114, 178], `${screen.name}: mass 1 visible`);
      assert.deepEqual(colours[0][1], [213, 94, 0], `${screen.name}: mass 2 visible`);
    }
    assert.ok(last.lanes[0].energy.total > 2 * release, `${screen.name}: the total grew (${last.lanes[0].energy.total})`);
    await page.goto(`${site.origin}/?chapter=1&speed=20`);
    await waitReady(page);
    await page.waitForTimeout(1500);
    const kept = (await readScene(page, '1')).lanes[0].energy;
    assert.ok(Math.abs(kept.total / kept.release - 1) < 1e-3, `chapter 1 keeps its energy: ${kept.total} / ${kept.release}`);
    await context.close();
  }
});
