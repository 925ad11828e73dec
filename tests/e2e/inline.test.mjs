// The inline widget (issue 11, point 5): a host page on one origin places two
// <relativistic-springs> elements from the site served on another (with CORS, as static hosts
// send it), under a Content Security Policy that allows the site as the README says. Both run
// (τ advances, plots drawn), share one wasm instance (the .wasm is fetched once), keep their
// CSS apart from the host's, and an attribute the widget refuses is listed in its note.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtemp, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { serve } from '../../scripts/serve.mjs';
import { SCREENSHOTS } from './harness.mjs';

let siteServer, hostServer, browser, site, host;

before(async () => {
  siteServer = await serve('dist', 0, '/', { cors: true });
  site = `http://127.0.0.1:${siteServer.address().port}`;
  const dir = await mkdtemp(join(tmpdir(), 'springs-host-'));
  await writeFile(join(dir, 'notes.html'), `<!doctype html><html lang="en"><head><meta charset="utf-8">
<title>Notes</title><link rel="icon" href="favicon.svg">
<style>p { color: rgb(200, 0, 0); } button { display: none; } .controls { border: 9px solid rgb(0, 200, 0); }</style>
<script type="module" src="${site}/www/relativistic-springs.js"></script></head><body>
<p id="host-text">Course notes with two live widgets.</p>
<relativistic-springs id="one" chapter="2" a="0.05" plots="position,energy" controls="basic"></relativistic-springs>
<relativistic-springs id="two" chapter="1" a="0.8" v1="2" plots="position,graph" xy="tau,energy"></relativistic-springs>
</body></html>`);
  await writeFile(join(dir, 'favicon.svg'), '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1 1"/>');
  const csp = `default-src 'self'; script-src 'self' ${site} 'wasm-unsafe-eval'; connect-src 'self' ${site}; style-src 'self' 'unsafe-inline'`;
  hostServer = await serve(dir, 0, '/', { csp });
  host = `http://127.0.0.1:${hostServer.address().port}`;
  browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'] });
});

after(async () => {
  await browser?.close();
  for (const s of [siteServer, hostServer]) if (s) await new Promise((ok) => s.close(ok));
});

test('two inline widgets from another origin run, share one wasm and keep their CSS apart', async () => {
  const context = await browser.newContext({ viewport: { width: 1366, height: 900 } });
  const page = await context.newPage();
  const problems = [];
  const wasm = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(m.text()); });
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('request', (r) => { if (r.url().endsWith('.wasm')) wasm.push(r.url()); });
  await page.goto(`${host}/notes.html`);
  await page.waitForFunction(() => ['one', 'two'].every((id) => document.getElementById(id).widget?.tau() > 1), null, { timeout: 30000 });
  assert.equal(wasm.length, 1, `one wasm fetch for two widgets: ${wasm.join(', ')}`);
  assert.ok(wasm[0].startsWith(site), 'from the site, beside the script');
  const state = await page.evaluate(() => {
    const [one, two] = ['one', 'two'].map((id) => document.getElementById(id));
    const kinds = (el) => [...el.shadowRoot.querySelectorAll('figure.plot')].map((f) => f.dataset.plotKind);
    return {
      same: one.widget.constructor === two.widget.constructor,
      chapters: [one.widget.param('a'), two.widget.param('a')],
      kinds: [kinds(one), kinds(two)],
      xy: two.widget.xy_value(),
      hostText: getComputedStyle(document.getElementById('host-text')).color,
      play: getComputedStyle(one.shadowRoot.querySelector('[data-action="play"]')).display,
      border: getComputedStyle(one.shadowRoot.querySelector('.controls')).borderTopWidth,
      note: two.shadowRoot.querySelector('.url-note')?.textContent ?? '',
      blank: [one, two].flatMap((el) => [...el.shadowRoot.querySelectorAll('canvas')].filter((c) => c.width > 0).map((c) => {
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        for (let i = 4; i < d.length; i += 4) if (d[i] !== d[0] || d[i + 1] !== d[1] || d[i + 2] !== d[2] || d[i + 3] !== d[3]) return null;
        return `${el.id} ${c.className}`;
      })).filter(Boolean),
    };
  });
  assert.equal(state.same, true, 'one module: both widgets are of one wasm instance');
  assert.deepEqual(state.chapters, ['0.05', '0.8']);
  assert.deepEqual(state.kinds, [['position', 'energy'], ['position', 'graph']]);
  assert.equal(state.xy, 'tau,energy');
  assert.equal(state.hostText, 'rgb(200, 0, 0)', "the widget's CSS leaves the host's text alone");
  assert.notEqual(state.play, 'none', "the host's CSS does not hide the widget's buttons");
  assert.notEqual(state.border, '9px');
  assert.match(state.note, /One setting of this element was ignored:.*start speed v₁ must be .* not 2\./, 'a speed of 2 is refused and listed');
  assert.deepEqual(state.blank, [], 'every canvas drawn');
  // Issue 12, point 5: a preset's figure is computed a slice per frame in an inline widget too
  // (no Worker): still computing, with the page's frames going on, 20 frames after the click
  // (figure 2.2 takes seconds), and no task as long as those frames took (the longest is
  // reported; the longtasks benchmark measures them on a quiet machine).
  const work = await page.evaluate(async () => {
    const one = document.getElementById('one');
    const tasks = [];
    new PerformanceObserver((list) => tasks.push(...list.getEntries().map((e) => e.duration))).observe({ type: 'longtask' });
    const start = performance.now();
    one.shadowRoot.querySelector('.presets button').click();
    const sliced = one.widget.computing();
    let frames = 0;
    await new Promise((done) => { const wait = () => (one.widget.computing() && frames < 20 ? (frames++, requestAnimationFrame(wait)) : done()); wait(); });
    return { sliced, frames, still: one.widget.computing(), total: performance.now() - start, longest: Math.max(0, ...tasks) };
  });
  assert.ok(work.sliced && work.still && work.frames === 20, JSON.stringify(work));
  assert.ok(work.longest < work.total, JSON.stringify(work));
  console.log(`inline preset: ${work.frames} frames in ${work.total.toFixed(0)} ms, longest task ${work.longest.toFixed(0)} ms`);
  await page.screenshot({ path: `${SCREENSHOTS}/inline-1366.png`, fullPage: true });
  await page.setViewportSize({ width: 390, height: 844 });
  await page.waitForTimeout(300);
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 390, `no sideways scroll on a phone: ${width} px`);
  await page.screenshot({ path: `${SCREENSHOTS}/inline-390.png`, fullPage: true });
  assert.deepEqual(problems, []);
  await context.close();
});
