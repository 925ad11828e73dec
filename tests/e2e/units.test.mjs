// The units switch (issue 10, point 7) on the built page: nondimensional by default; SI for a
// chosen mass and spring constant (1 kg and 1 N/m unless asked) turns the readouts, the axis
// titles and the scene's scale bar into seconds, metres and joules; a link asks for it with
// &units=si&mass=...&k=... and the URL keeps it; a bad mass or spring constant is refused with
// a message and the last good units stay.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const C = 299792458; // m/s, the SI value

/** The readouts, the position plot's axis titles and the scene's scale bar of `chapter`. */
async function shown(page, chapter) {
  await page.waitForTimeout(300); // a frame or two after a change
  // A frame redraws the axes of as many plots as it has time for: the others come after.
  await page.waitForFunction((c) => window.relativisticSprings.widget(c).plots_waiting() === 0, chapter, { polling: 'raf' });
  return page.evaluate((c) => {
    const root = document.querySelector(`[data-widget="${c}"]`);
    const readout = (name) => root.querySelector(`[data-readout="${name}"]`).textContent;
    const labels = JSON.parse(root.querySelector('canvas.axes').dataset.labels ?? '[]');
    return {
      // One run reads as a list (the label beside its value), several as a table (the label
      // heads the column).
      tauLabel: (() => {
        const cell = root.querySelector('[data-readout="tau"]');
        if (cell.tagName === 'DD') return cell.previousElementSibling.textContent;
        const table = cell.closest('table');
        const index = [...cell.parentElement.children].indexOf(cell);
        return table.querySelector('thead tr').children[index].textContent;
      })(),
      tau: readout('tau'),
      energy: root.querySelector('[data-readout="energy"]')?.textContent ?? null,
      denergy: readout('denergy'),
      exact: readout('exact'),
      titles: labels.filter((l) => l.kind === 'x-title' || l.kind === 'y-title').map((l) => l.text),
      scale: JSON.parse(root.querySelector('canvas.scene').dataset.scene).lanes[0].scale,
      url: window.location.search,
    };
  }, chapter);
}

async function openChapter(query, chapter = '1') {
  const opened = await openPage(site.browser, `${site.origin}/${query}`);
  await waitReady(opened.page);
  await opened.page.evaluate((c) => window.relativisticSprings.widget(c).set_playing(false), chapter);
  return opened;
}

test('the units switch shows readouts, axis titles and the scale bar in SI', async () => {
  const { page, problems, context } = await openChapter('?chapter=1');
  const natural = await shown(page, '1');
  assert.equal(natural.tauLabel, 'τ');
  assert.match(natural.exact, /^7\.38068 \(/, 'T1(1) nondimensionally');
  assert.ok(natural.titles.includes('time τ') && natural.titles.includes('position x'), natural.titles.join(' | '));
  assert.ok(await page.isHidden('.units-si'), 'mass and k only for SI');

  await page.selectOption('[data-units="system"]', 'si');
  const si = await shown(page, '1');
  assert.equal(si.tauLabel, 't');
  assert.match(si.tau, / s$/);
  assert.match(si.exact, /^7\.38068 s \(/, 'at 1 kg on 1 N/m, t0 = 1 s');
  // Chapter 1 shows two runs: a table with the energy change, in joules (E itself, γ + x²/2 =
  // 1.5 m c² = 1.348×10¹⁷ J at release, is in the list of a single run).
  assert.equal(si.energy, null);
  assert.match(si.denergy, / J$/, si.denergy);
  // A large axis puts its power of ten after the unit: "position x (m) (×10⁸)".
  assert.ok(si.titles.includes('time t (s)') && si.titles.some((t) => t.startsWith('position x (m)')), si.titles.join(' | '));
  // The scale bar: a round length in metres, on the same track (x0 = c × 1 s per unit of x).
  const perPx = (bar) => bar[0] / bar[1];
  assert.ok(Math.abs(perPx(si.scale) / (perPx(natural.scale) * C) - 1) < 1e-9, `${si.scale} against ${natural.scale}`);
  assert.match(si.url, /units=si/);
  assert.ok(await page.isVisible('.units-si'));

  // 4 kg on the same spring: t0 = 2 s, so the period doubles.
  await page.fill('[data-units="mass"]', '4');
  await page.press('[data-units="mass"]', 'Enter');
  await page.locator('[data-units="k"]').focus(); // a text field changes on blur or Enter
  const heavy = await shown(page, '1');
  assert.match(heavy.exact, /^14\.7614 s \(/, `2 T1(1): ${heavy.exact}`);
  assert.match(heavy.url, /units=si&mass=4/);

  // A bad value: a message beside the switch, the field marked, the last good units kept.
  await page.fill('[data-units="k"]', '-1');
  await page.press('[data-units="k"]', 'Enter');
  await page.locator('[data-units="mass"]').focus();
  assert.match(await page.textContent('.units-note'), /^k = -1: must be a finite number > 0/);
  assert.equal(await page.getAttribute('[data-units="k"]', 'aria-invalid'), 'true');
  assert.match((await shown(page, '1')).exact, /^14\.7614 s \(/);

  await page.selectOption('[data-units="system"]', 'natural');
  const back = await shown(page, '1');
  assert.equal(back.tauLabel, 'τ');
  assert.match(back.exact, /^7\.38068 \(/);
  assert.doesNotMatch(back.url, /units=/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a link asks for SI units; a bad mass in it is ignored with the usual note', async () => {
  let opened = await openChapter('?chapter=1&units=si&mass=4&k=1');
  let now = await shown(opened.page, '1');
  assert.match(now.exact, /^14\.7614 s \(/);
  assert.equal(await opened.page.inputValue('[data-units="mass"]'), '4');
  assert.match(now.url, /units=si&mass=4&k=1/, 'the URL keeps them');
  // The crosshair reads in the same units as the axes: t in s (and any run's velocity in m/s).
  const layers = '[data-widget="1"] figure[data-plot-kind="velocity"] .layers';
  const box = await opened.page.$eval(layers, (e) => {
    e.scrollIntoView({ block: 'center' });
    const r = e.getBoundingClientRect();
    // The plot rectangle inside the canvas (device px), a fifth of the way along.
    const [l, t, w, h] = e.querySelector('canvas.axes').dataset.plot.split(',').map((v) => Number(v) / devicePixelRatio);
    return { x: r.left + l + 0.2 * w, y: r.top + t + 0.5 * h };
  });
  await opened.page.mouse.move(box.x, box.y);
  const crosshair = `${layers.replace(' .layers', '')} .crosshair`;
  await opened.page.waitForSelector(`${crosshair}:not([hidden])`);
  const reading = await opened.page.textContent(crosshair);
  assert.match(reading, /^t = [0-9.]+ s/, `the time in seconds: ${reading}`);
  // Each labelled curve's value carries the axis's unit.
  for (const part of reading.split('  ·  ').slice(1)) assert.match(part, / m\/s$/, `in m/s: ${part}`);
  assert.doesNotMatch(reading, /τ/, `no nondimensional time: ${reading}`);
  assert.deepEqual(opened.problems, []);
  await opened.context.close();

  opened = await openChapter('?chapter=1&units=si&mass=heavy');
  now = await shown(opened.page, '1');
  assert.match(now.exact, /^7\.38068 s \(/, 'SI with the default 1 kg');
  const note = await opened.page.textContent('[data-widget="1"] .url-note');
  assert.match(note, /mass = "?heavy"?: is not a number; must be a finite number > 0/);
  assert.deepEqual(opened.problems, []);
  await opened.context.close();

  // One run: the energy plot's title quotes the release energy, in joules too (a = 1 on 1 kg:
  // E₀ = m c² a²/2 = 4.494×10¹⁶ J).
  opened = await openChapter('?chapter=intro&units=si', 'intro');
  const energyTitle = await opened.page.$eval('[data-widget="intro"] figure[data-plot-kind="energy"] canvas.axes',
    (c) => JSON.parse(c.dataset.labels).filter((l) => l.kind === 'title').map((l) => l.text).join(' '));
  assert.match(energyTitle, /E₀ = \S+ J,/, energyTitle);
  assert.deepEqual(opened.problems, []);
  await opened.context.close();
});
