// The page never freezes (issue 12, point 5): every action a reader takes — each preset button
// of every chapter ("All four models" too), a parameter change, an export (CSV and a plot's
// PNG), Reset — is followed by the main thread's long tasks (PerformanceObserver 'longtask':
// every task over 50 ms) until its work is done (a figure computed a slice a frame, then
// drawn). No long task at all on this machine, none over 200 ms under Chromium's 4x CPU
// throttling (Emulation.setCPUThrottlingRate, a school laptop). One page per rate.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const W = (id) => `[data-widget="${id}"]`;
const LIMITS = [{ rate: 1, limit: 50 }, { rate: 4, limit: 200 }];

/** Records every long task from the start, in window.longTasks. */
const OBSERVE = `window.longTasks = [];
new PerformanceObserver((list) => {
  for (const e of list.getEntries()) window.longTasks.push({ start: e.startTime, ms: e.duration });
}).observe({ type: 'longtask', buffered: true });`;

/**
 * `frames` animation frames after the widget of `id` has no figure left to compute, or after
 * `ms` of computing: a figure is computed in even slices, so a few seconds of them show what
 * every slice costs (figure 2.2's run (c), past light speed, takes far longer to finish).
 */
const settle = (page, id, ms = 4000, frames = 6) => page.evaluate(async ([c, limit, n]) => {
  const frame = () => new Promise((ok) => requestAnimationFrame(ok));
  const w = window.relativisticSprings.widget(c);
  const start = performance.now();
  while (w.computing() && performance.now() - start < limit) await frame();
  for (let k = 0; k < n; k++) await frame();
}, [id, ms, frames]);

/** Does `act`, waits until the widget has settled, and returns the long tasks since `act`. */
async function measure(page, id, act) {
  await page.evaluate(() => { window.longTasks.length = 0; });
  await act();
  await settle(page, id);
  return page.evaluate(() => window.longTasks.map((t) => Math.round(t.ms)));
}

async function download(page, selector) {
  const [file] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  await file.path();
}

for (const { rate, limit } of LIMITS) {
  test(`no action blocks the main thread over ${limit} ms at ${rate}x CPU throttling`, async () => {
    const { page, problems, context } = await openPage(site.browser, `${site.origin}/`, { viewport: { width: 1366, height: 900 } });
    await page.addInitScript(OBSERVE);
    await page.reload();
    await waitReady(page);
    const cdp = await context.newCDPSession(page);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate });
    const report = [];
    const record = (what, tasks) => {
      report.push(`${what}: ${tasks.length ? tasks.join(', ') + ' ms' : 'none'}`);
      return tasks.filter((ms) => ms > limit).map((ms) => `${what}: ${ms} ms`);
    };
    const over = [];
    const chapters = await page.evaluate(() => window.relativisticSprings.description().chapters.map((c) => c.id));
    for (const id of chapters) {
      await page.click(`nav [data-nav="${id}"]`);
      await settle(page, id);
      const presets = await page.$$eval(`${W(id)} .presets button`, (bs) => bs.map((b) => b.getAttribute('aria-label')));
      for (const [i, name] of presets.entries()) {
        const tasks = await measure(page, id, () => page.click(`${W(id)} .presets button >> nth=${i}`));
        over.push(...record(`chapter ${id}, ${name}`, tasks));
      }
    }
    // The rest on the closing chapter's "All four models", the heaviest figure.
    const id = 'closing';
    await page.click(`nav [data-nav="${id}"]`);
    await page.click(`${W(id)} .presets button >> nth=0`);
    await settle(page, id);
    over.push(...record('a parameter change (a = 0.4)', await measure(page, id, async () => {
      await page.fill(`${W(id)} [data-param="a"]`, '0.4');
      await page.press(`${W(id)} [data-param="a"]`, 'Enter');
    })));
    over.push(...record('CSV export', await measure(page, id, () => download(page, `${W(id)} [data-share="csv"]`))));
    over.push(...record('PNG export of the first plot', await measure(page, id, () => download(page, `${W(id)} [data-export="png"] >> nth=0`))));
    over.push(...record('Reset', await measure(page, id, () => page.click(`${W(id)} [data-action="reset"]`))));
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
    console.log(`long tasks at ${rate}x:\n  ${report.join('\n  ')}`);
    assert.deepEqual(over, [], `long tasks over ${limit} ms at ${rate}x`);
    assert.deepEqual(problems.filter((p) => !p.includes('willReadFrequently')), [], 'no console error or warning');
    await context.close();
  });
}
