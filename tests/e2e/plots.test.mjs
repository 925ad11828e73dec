// End-to-end tests of reading the plots (issue 10, points 2 to 4) on the built page: figure 2.2
// in panels by default and overlaid on request, with the runaway run clipped; a run hidden
// from its legend (pointer and keyboard) and the axes refitting; the log scale; zoom by box,
// wheel and keys, and reset; a click or Enter on a time plot moving the playback cursor (the τ
// readout); the crosshair; the spacetime diagram showing the whole run. Each plot's axes
// canvas carries what it drew (`data-x-range`, `data-y-range`, `data-log`, `data-clipped`,
// `data-labels`), which is what these read.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady, waitComputed } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const W = (id) => `[data-widget="${id}"]`;
const plot = (id, kind) => `${W(id)} figure[data-plot-kind="${kind}"]`;
const real = (problems) => problems.filter((p) => !p.includes('willReadFrequently'));

/** Opens `query`, paused, and waits until the plot `kind` has drawn its axes. */
async function open(query, id, kind) {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/${query}`, { viewport: { width: 1366, height: 900 } });
  await waitReady(page);
  await page.evaluate((id) => {
    const w = window.relativisticSprings.widget(id);
    w.set_playing(false);
    w.scrub(1); // a preset's run, once computed, is shown whole: show it to its end
  }, id);
  await waitComputed(page, id);
  await page.waitForSelector(`${plot(id, kind)} canvas.axes[data-x-range]`);
  return { page, problems, context };
}

/** [lo, hi] of an axis the first panel of plot `kind` drew (null while a new panel waits for its first drawing). */
async function range(page, id, kind, axis = 'x', panel = 0) {
  const text = await page.getAttribute(`${plot(id, kind)} .layers[data-panel="${panel}"] canvas.axes`, `data-${axis}-range`);
  return text?.split(',').map(Number) ?? null;
}

/** Waits until `read()` differs from `before` (a frame redrew it), and returns it. */
async function changed(page, read, before, what) {
  for (let i = 0; i < 60; i += 1) {
    const now = await read();
    if (now !== null && JSON.stringify(now) !== JSON.stringify(before)) return now;
    await page.waitForTimeout(50);
  }
  assert.fail(`${what} did not change from ${JSON.stringify(before)}`);
}

/** The plot rectangle of a panel in CSS px of its `.layers`: [left, top, width, height]. */
async function plotRect(page, id, kind, panel = 0) {
  return page.$eval(`${plot(id, kind)} .layers[data-panel="${panel}"] canvas.axes`, (c) =>
    c.dataset.plot.split(',').map((v) => Number(v) / window.devicePixelRatio));
}

/** A page point at fractions (fx, fy) of a panel's plot rectangle. */
async function at(page, id, kind, fx, fy, panel = 0) {
  const [l, t, w, h] = await plotRect(page, id, kind, panel);
  const box = await page.$eval(`${plot(id, kind)} .layers[data-panel="${panel}"]`, (e) => {
    e.scrollIntoView({ block: 'center' }); // the mouse reaches only what is in the viewport
    const r = e.getBoundingClientRect();
    return [r.left, r.top];
  });
  return { x: box[0] + l + fx * w, y: box[1] + t + fy * h };
}

const tau = async (page, id) => Number(await page.textContent(`${W(id)} [data-readout="tau"]`));

test('figure 2.2 shows its runs in panels, one run each, and overlaid on request with (c) clipped', async () => {
  const { page, problems, context } = await open('?chapter=2&preset=fig2.2&method=accurate', '2', 'position');
  const panels = await page.$$(`${plot('2', 'position')} .layers`);
  assert.equal(panels.length, 3, 'three panels');
  const titles = await page.$$eval(`${plot('2', 'position')} canvas.axes`, (cs) =>
    cs.map((c) => JSON.parse(c.dataset.labels).filter((l) => l.kind === 'title').map((l) => l.text).join(' ')));
  for (const [i, label] of ['(a) a = 0.001', '(b) a = 0.01', '(c) a = 0.05'].entries()) {
    assert.ok(titles[i].includes(label), `panel ${i} is titled after ${label}: ${titles[i]}`);
  }
  // Each panel has its own scale: (a)'s is far smaller than (c)'s.
  const ya = await range(page, '2', 'position', 'y', 0);
  const yc = await range(page, '2', 'position', 'y', 2);
  assert.ok(ya[1] - ya[0] < (yc[1] - yc[0]) / 10, `(a) ${ya} against (c) ${yc}`);
  assert.equal(await page.getAttribute(`${W('2')} [data-layout="panels"]`, 'aria-pressed'), 'true');

  await page.click(`${W('2')} [data-layout="overlay"]`);
  await page.waitForFunction((s) => document.querySelectorAll(s).length === 1, `${plot('2', 'position')} .layers`);
  assert.equal(await page.getAttribute(`${W('2')} [data-layout="overlay"]`, 'aria-pressed'), 'true');
  await page.waitForSelector(`${plot('2', 'position')} canvas.axes[data-clipped="2"]`);
  const y = await range(page, '2', 'position', 'y');
  assert.ok(y[1] < 0.5, `overlaid, the axis fits (a) and (b), not the runaway (c): ${y}`);
  const legend = await page.textContent(`${plot('2', 'position')} .legend [data-run="2"]`);
  assert.match(legend, /clipped/, 'its legend entry says it is clipped');
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('a run hidden from its legend, by pointer and by keyboard, and the axes refit', async () => {
  const { page, problems, context } = await open('?chapter=closing&preset=all0.5', 'closing', 'energy');
  const button = `${plot('closing', 'energy')} .legend [data-run="2"]`; // the delayed run
  assert.equal(await page.getAttribute(button, 'aria-pressed'), 'true');
  const before = await range(page, 'closing', 'energy', 'y');
  await page.click(button);
  const after = await changed(page, () => range(page, 'closing', 'energy', 'y'), before, 'the energy axis');
  assert.equal(await page.getAttribute(button, 'aria-pressed'), 'false');
  assert.ok(after[1] - after[0] < (before[1] - before[0]) / 10, `without the delayed run the axis shrinks: ${before} -> ${after}`);
  // Every plot's legend follows: the run is hidden everywhere.
  assert.equal(await page.getAttribute(`${plot('closing', 'position')} .legend [data-run="2"]`, 'aria-pressed'), 'false');
  // Keyboard: focus the entry and press Enter, then Space.
  await page.focus(button);
  await page.keyboard.press('Enter');
  await changed(page, () => range(page, 'closing', 'energy', 'y'), after, 'the energy axis');
  assert.equal(await page.getAttribute(button, 'aria-pressed'), 'true');
  await page.keyboard.press('Space');
  await page.waitForFunction((s) => document.querySelector(s).getAttribute('aria-pressed') === 'false', button);
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('the log scale labels decades', async () => {
  const { page, problems, context } = await open('?chapter=2&preset=fig2.2&method=accurate', '2', 'envelope');
  const tool = `${plot('2', 'envelope')} [data-plot-action="log"]`;
  await page.click(tool);
  await page.waitForSelector(`${plot('2', 'envelope')} canvas.axes[data-log="1"]`);
  assert.equal(await page.getAttribute(tool, 'aria-pressed'), 'true');
  const labels = await page.$eval(`${plot('2', 'envelope')} canvas.axes`, (c) =>
    JSON.parse(c.dataset.labels).filter((l) => l.kind === 'y-tick').map((l) => l.text));
  assert.ok(labels.length >= 3 && labels.every((l) => /^([25]×)?10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+$/.test(l)), `decade labels: ${labels}`);
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('zoom by a dragged box, the wheel and the keys, and reset', async () => {
  const { page, problems, context } = await open('?chapter=1&preset=fig1.1', '1', 'position');
  const full = await range(page, '1', 'position');
  // A dragged box from 20 % to 50 % of the plot's width.
  const a = await at(page, '1', 'position', 0.2, 0.1);
  const b = await at(page, '1', 'position', 0.5, 0.9);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps: 5 });
  await page.mouse.up();
  const boxed = await changed(page, () => range(page, '1', 'position'), full, 'the time range');
  const span = full[1] - full[0];
  assert.ok(Math.abs(boxed[0] - (full[0] + 0.2 * span)) < 0.03 * span && Math.abs(boxed[1] - (full[0] + 0.5 * span)) < 0.03 * span,
    `zoomed to the box: ${full} -> ${boxed}`);
  const reset = `${plot('1', 'position')} [data-plot-action="reset"]`;
  assert.equal(await page.isEnabled(reset), true, 'Reset zoom is offered');
  await page.click(reset);
  await changed(page, () => range(page, '1', 'position'), boxed, 'the time range');
  assert.deepEqual(await range(page, '1', 'position'), full, 'back to the whole run');
  assert.equal(await page.isEnabled(reset), false);

  // The wheel zooms a plot that has focus.
  const layers = `${plot('1', 'position')} .layers`;
  await page.focus(layers);
  const mid = await at(page, '1', 'position', 0.5, 0.5);
  await page.mouse.move(mid.x, mid.y);
  await page.mouse.wheel(0, -300);
  const wheeled = await changed(page, () => range(page, '1', 'position'), full, 'the time range');
  assert.ok(wheeled[1] - wheeled[0] < 0.8 * span, `the wheel zoomed in: ${wheeled}`);

  // Keys: 0 resets, + zooms in.
  await page.keyboard.press('0');
  await changed(page, () => range(page, '1', 'position'), wheeled, 'the time range');
  await page.keyboard.press('+');
  const keyed = await changed(page, () => range(page, '1', 'position'), full, 'the time range');
  assert.ok(Math.abs((keyed[1] - keyed[0]) - span / 2) < 0.05 * span, `+ halves the range: ${keyed}`);
  await page.keyboard.press('Shift+ArrowRight');
  const panned = await changed(page, () => range(page, '1', 'position'), keyed, 'the time range');
  assert.ok(panned[0] > keyed[0], `Shift+→ pans later: ${keyed} -> ${panned}`);
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('a click on a time plot moves the playback cursor there, and so do the keys', async () => {
  const { page, problems, context } = await open('?chapter=1&preset=fig1.1', '1', 'velocity');
  const full = await range(page, '1', 'velocity');
  const end = await tau(page, '1');
  assert.ok(end > 25, `a figure is shown whole: τ = ${end}`);
  const p = await at(page, '1', 'velocity', 0.3, 0.5);
  await page.mouse.click(p.x, p.y);
  const expected = full[0] + 0.3 * (full[1] - full[0]);
  await page.waitForFunction(([s, e]) => Math.abs(Number(document.querySelector(s).textContent) - e) < 0.5,
    [`${W('1')} [data-readout="tau"]`, expected]);
  const clicked = await tau(page, '1');
  assert.ok(Math.abs(clicked - expected) < 0.02 * (full[1] - full[0]), `τ readout ${clicked}, clicked at ${expected}`);
  // The thumb's value is the cursor's row in the recording (rows evenly spaced in τ here).
  const thumb = await page.$eval(`${W('1')} [data-action="scrub"]`, (s) => Number(s.value) / Number(s.max));
  assert.ok(Math.abs(thumb - clicked / end) < 0.01, `the scrub thumb follows: ${thumb}`);
  // The crosshair shows each run's value there (before the cursor: nothing is drawn after it).
  await page.mouse.move(p.x - 40, p.y);
  const readout = `${plot('1', 'velocity')} .crosshair`;
  await page.waitForSelector(`${readout}:not([hidden])`);
  const text = await page.textContent(readout);
  assert.match(text, /τ = /);
  for (const label of ['(a) a = 0.3', '(b) a = 1', '(c) a = 1.7']) assert.ok(text.includes(label), `${label} in ${text}`);
  // Keyboard: focus the plot, move the crosshair left ten times (1 % each), Enter.
  await page.focus(`${plot('1', 'velocity')} .layers`);
  for (let i = 0; i < 10; i += 1) await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('Enter');
  const keyed = await changed(page, () => tau(page, '1'), clicked, 'the τ readout');
  assert.ok(keyed < clicked, `Enter moved the cursor back to the crosshair: ${clicked} -> ${keyed}`);
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('the spacetime diagram shows the whole run up to the cursor, or its last periods', async () => {
  const { page, problems, context } = await open('?chapter=2', '2', 'spacetime');
  // τ = 40, before the a = 0.05 run passes light speed (near τ = 48.5) and runs away.
  await page.evaluate(() => window.relativisticSprings.widget('2').advance_to(40));
  await page.waitForFunction((s) => Number(document.querySelector(s).dataset.yRange.split(',')[1]) >= 40,
    `${plot('2', 'spacetime')} canvas.axes`);
  const y = await range(page, '2', 'spacetime', 'y');
  assert.ok(y[0] <= 0 && y[1] >= 40, `time from release to the cursor: ${y}`);
  // x is scaled to the motion: the widest excursion of either mass (from the run's CSV) takes
  // between four fifths and all of the half-width (a symmetric swing then fills the plot).
  const csv = await page.evaluate(() => window.relativisticSprings.widget('2').export_csv(0));
  const [header, ...rows] = csv.trim().split('\n');
  const cols = header.split(',');
  const widest = rows.reduce((m, row) => {
    const v = row.split(',');
    return Math.max(m, Math.abs(Number(v[cols.indexOf('x1')])), Math.abs(Number(v[cols.indexOf('x2')])));
  }, 0);
  const x = await range(page, '2', 'spacetime', 'x');
  const fill = widest / ((x[1] - x[0]) / 2);
  assert.ok(fill >= 0.75 && fill <= 1, `x range ${x} for a widest swing of ${widest}`);
  await page.click(`${plot('2', 'spacetime')} [data-plot-action="recent"]`);
  const recent = await changed(page, () => range(page, '2', 'spacetime', 'y'), y, 'the time range');
  assert.ok(recent[1] - recent[0] < 20 && recent[1] >= 40, `the last periods: ${recent}`);
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('while playing, the plots of the present take turns: each redrawn every other frame, the scene every frame', async () => {
  // Chapter 4 (two runs, four plots, seven panels: the heaviest live chapter), its frames driven
  // by hand at 60 a second. A canvas redrawn is cleared first: each canvas's clearRect calls
  // (the scene's background filled): each canvas's clearRect and fillRect calls are counted.
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=4`, { viewport: { width: 1366, height: 900 } });
  await waitReady(page);
  const counts = await page.evaluate(() => {
    const w = window.relativisticSprings.widget('4');
    w.set_playing(false);
    const root = document.querySelector('[data-widget="4"]');
    const counted = (canvas) => {
      const ctx = canvas.getContext('2d');
      const seen = { n: 0 };
      for (const name of ['clearRect', 'fillRect']) {
        const call = ctx[name];
        ctx[name] = function (...args) { seen.n += 1; return call.apply(this, args); };
      }
      return seen;
    };
    const figures = [...root.querySelectorAll('figure[data-plot-kind]')];
    let t = 1000;
    w.frame(t);
    w.set_playing(true);
    for (let k = 0; k < 10; k += 1) w.frame((t += 1000 / 60)); // past the first frames' full draw
    const scene = counted(root.querySelector('canvas.scene'));
    const plots = figures.map((f) => [...f.querySelectorAll('canvas.series')].map(counted));
    const drawn = figures.map(() => 0);
    const frames = 20;
    for (let k = 0; k < frames; k += 1) {
      const before = plots.map((p) => p.reduce((n, c) => n + c.n, 0));
      w.frame((t += 1000 / 60));
      plots.forEach((p, i) => { if (p.reduce((n, c) => n + c.n, 0) > before[i]) drawn[i] += 1; });
    }
    w.set_playing(false);
    return { frames, scene: scene.n, drawn, kinds: figures.map((f) => f.dataset.plotKind) };
  });
  const report = JSON.stringify(counts);
  assert.ok(counts.scene >= counts.frames, `the scene is drawn every frame: ${report}`);
  // The positions and the graph are plots of the present: each drawn in every other frame (one
  // more now and then, when its axes were left for a later frame). The energy split and the
  // growth plot show the whole recording: at most one each in 20 frames (twice a second).
  const drawn = Object.fromEntries(counts.kinds.map((k, i) => [k, counts.drawn[i]]));
  for (const kind of ['position', 'graph']) {
    assert.ok(drawn[kind] >= 9 && drawn[kind] <= 12, `${kind} drawn in ${drawn[kind]} of ${counts.frames} frames: ${report}`);
  }
  for (const kind of ['energy-split', 'growth']) {
    assert.ok(drawn[kind] <= 1, `${kind} drawn in ${drawn[kind]} of ${counts.frames} frames: ${report}`);
  }
  assert.deepEqual(real(problems), []);
  await context.close();
});
