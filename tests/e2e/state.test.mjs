// The widget's state on the built page (issue 9, point 7), for every preset of every chapter
// (each preset button, the thesis's-scheme companions too): after the run ends the play button
// says Play or Replay and carries no aria-pressed, and the scrub thumb is at the end; a preset
// scrubbed to tau = 0 shows no event; Reset shows tau = 0 with the thumb at 0; Step moves the
// cursor one recorded row and the thumb to its time (the slider is in time: steps are uneven); the CSV menu has one entry per run shown and each downloads its own run. Plus events
// as buttons that move the cursor, and "−0.05" typed with the Unicode minus.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { startSite, openPage, waitReady, SCREENSHOTS } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const real = (problems) => problems.filter((p) => !p.includes('willReadFrequently'));
const W = (id) => `[data-widget="${id}"]`;

/** The widget's snapshot as the page reads it. */
const snapshot = (page, id) => page.evaluate((c) => JSON.parse(window.relativisticSprings.widget(c).snapshot()), id);

async function playButton(page, id) {
  const button = `${W(id)} [data-action="play"]`;
  return { label: await page.textContent(button), pressed: await page.getAttribute(button, 'aria-pressed') };
}

async function thumb(page, id) {
  const scrub = `${W(id)} [data-action="scrub"]`;
  return page.$eval(scrub, (s) => ({ value: Number(s.value), max: Number(s.max) }));
}

const shownTau = (page, id) => page.textContent(`${W(id)} [data-readout="tau"]`);

/** Plays the loaded preset to its end at the fastest speed and waits until it has ended. */
async function playToTheEnd(page, id) {
  await page.evaluate((c) => window.relativisticSprings.widget(c).set_param('speed', '1000'), id);
  if ((await playButton(page, id)).label !== 'Pause') await page.click(`${W(id)} [data-action="play"]`);
  await page.waitForFunction((c) => {
    const label = document.querySelector(`[data-widget="${c}"] [data-action="play"]`).textContent;
    return label === 'Play' || label === 'Replay';
  }, id, { timeout: 60000 });
}

async function downloadCsv(page, id, run) {
  await page.selectOption(`${W(id)} [data-share="run"]`, String(run));
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(`${W(id)} [data-share="csv"]`)]);
  return (await readFile(await download.path())).toString('utf8');
}

/** Each entry of the CSV menu downloads its own run: the run's own text, from its release. */
async function checkCsvMenu(page, id, what) {
  const state = await snapshot(page, id);
  const options = await page.$$eval(`${W(id)} [data-share="run"] option`, (o) => o.map((x) => x.textContent));
  assert.deepEqual(options, state.runs.map((r) => r.label), `${what}: the CSV menu lists exactly the runs shown`);
  const rows = await page.$$eval(`${W(id)} .readouts [data-readout="tau"]`, (cells) => cells.length);
  assert.equal(rows, state.runs.length, `${what}: one row of readouts per run`);
  for (let i = 0; i < state.runs.length; i++) {
    const csv = await downloadCsv(page, id, i);
    const expected = await page.evaluate(([c, run]) => window.relativisticSprings.widget(c).export_csv(run), [id, i]);
    assert.equal(csv, expected, `${what}: entry ${i} downloads run ${i}`);
    const [header, first] = csv.split('\n');
    const columns = header.split(',');
    const row = Object.fromEntries(first.split(',').map((v, k) => [columns[k], Number(v)]));
    assert.equal(row.tau, 0, `${what}: run ${i}'s CSV starts at its release`);
    assert.equal(row.x1, state.runs[i].a, `${what}: run ${i} (${state.runs[i].label}) starts at its own a`);
    if (state.runs[i].x2 !== null) assert.equal(row.x2, state.runs[i].x2, `${what}: run ${i}'s mass 2 starts at its own x2`);
  }
}

async function scrubTo(page, id, value) {
  await page.$eval(`${W(id)} [data-action="scrub"]`, (s, v) => {
    s.value = String(v);
    s.dispatchEvent(new Event('input', { bubbles: true }));
  }, value);
}

const chapters = await (async () => {
  // The chapters and their preset buttons come from the page itself (one page to ask).
  const s = await startSite();
  try {
    const { page, context } = await openPage(s.browser, `${s.origin}/`);
    await waitReady(page);
    const ids = await page.evaluate(() => window.relativisticSprings.description().chapters.map((c) => c.id));
    const out = [];
    for (const id of ids) {
      await page.click(`nav [data-nav="${id}"]`);
      const presets = await page.$$eval(`${W(id)} .presets button`, (bs) => bs.map((b, i) => ({ index: i, name: b.getAttribute('aria-label') })));
      out.push({ id, presets });
    }
    await context.close();
    return out;
  } finally {
    await s.close();
  }
})();

for (const { id, presets } of chapters) {
  test(`chapter ${id}: every preset ends saying Play or Replay, resets to tau = 0, steps the thumb, exports each run`, async () => {
    assert.ok(presets.length > 0, `chapter ${id} offers presets`);
    const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=${id}`);
    await waitReady(page);
    for (const { index, name } of presets) {
      const what = `chapter ${id}, ${name}`;
      await page.click(`${W(id)} .presets button >> nth=${index}`);
      assert.equal(await page.getAttribute(`${W(id)} .presets button >> nth=${index}`, 'aria-pressed'), 'true', `${what} is the one pressed`);
      await playToTheEnd(page, id);
      const ended = await playButton(page, id);
      assert.ok(['Play', 'Replay'].includes(ended.label), `${what}: ended, the button says ${ended.label}`);
      assert.equal(ended.pressed, null, `${what}: no aria-pressed on a button whose label changes`);
      const end = await thumb(page, id);
      assert.equal(end.value, end.max, `${what}: the thumb is at the end of the run`);
      const headTau = (await snapshot(page, id)).tau;
      await checkCsvMenu(page, id, what);

      await scrubTo(page, id, 0);
      assert.equal(await shownTau(page, id), '0.000', `${what}: scrubbed to the release`);
      assert.equal(await page.$$eval(`${W(id)} .events button`, (b) => b.length), 0, `${what}: scrubbed to tau = 0, no event is shown`);
      assert.equal(await page.isVisible(`${W(id)} .events`), false);

      await playToTheEnd(page, id);
      await page.click(`${W(id)} [data-action="reset"]`);
      const reset = await playButton(page, id);
      assert.equal(await shownTau(page, id), '0.000', `${what}: Reset shows tau = 0`);
      assert.equal((await thumb(page, id)).value, 0, `${what}: Reset puts the thumb at 0`);
      assert.equal(reset.label, 'Play', `${what}: Reset pauses`);
      await page.click(`${W(id)} [data-action="step"]`);
      const stepped = await snapshot(page, id);
      assert.ok(stepped.row === 1 && stepped.tau > 0, `${what}: Step moves the cursor one recorded row on, to τ = ${stepped.tau}`);
      const stepThumb = await thumb(page, id);
      assert.equal(stepThumb.value, Math.round((stepped.tau / headTau) * stepThumb.max), `${what}: the thumb is at the cursor's time`);
      await page.click(`${W(id)} [data-action="back"]`);
      assert.equal((await thumb(page, id)).value, 0, `${what}: Step back moves it back`);
    }
    assert.deepEqual(real(problems), [], 'no console error or warning, no page error');
    await context.close();
  });
}

test('events are listed once reached, in order; each is a button that moves the cursor there', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=2&preset=fig2.2`);
  await waitReady(page);
  await playToTheEnd(page, '2');
  const state = await snapshot(page, '2');
  assert.ok(state.events.length > 0, 'run (c) passes light speed');
  const taus = state.events.map((e) => e.tau);
  assert.deepEqual(taus, [...taus].sort((x, y) => x - y), 'ordered by tau');
  const buttons = await page.$$eval(`${W('2')} .events button`, (bs) => bs.map((b) => b.textContent));
  assert.equal(buttons.length, state.events.length);
  assert.ok(buttons.every((t) => !/\btau\b/.test(t)), `"τ" everywhere: ${buttons.join(' | ')}`);
  await page.screenshot({ path: `${SCREENSHOTS}/state-events.png`, fullPage: true });
  await page.click(`${W('2')} .events button >> nth=0`);
  const there = await snapshot(page, '2');
  assert.ok(Math.abs(there.tau - state.events[0].tau) < 0.05, `the cursor moved to the event (${there.tau} vs ${state.events[0].tau})`);
  assert.ok(there.events.every((e) => e.tau <= there.tau), 'nothing after the cursor is listed');
  assert.equal((await playButton(page, '2')).label, 'Play', 'paused there, with the rest of the run still to play');
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('"−0.05" with the Unicode minus is a number; so are "+0,5" and " 0.5 "; "1,000" is refused saying why', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=2`);
  await waitReady(page);
  const enter = async (name, text) => {
    const input = `${W('2')} [data-param="${name}"]`;
    await page.fill(input, text);
    await page.dispatchEvent(input, 'change');
    return page.textContent(`${W('2')} [data-error-for="${name}"]`);
  };
  assert.equal(await enter('x2', '−0.05'), '', 'the minus the placeholder shows is accepted');
  assert.equal(await page.evaluate(() => window.relativisticSprings.widget('2').param('x2')), '-0.05');
  assert.equal(await enter('a', '+0,03'), '');
  assert.equal(await page.evaluate(() => window.relativisticSprings.widget('2').param('a')), '0.03');
  assert.equal(await enter('dt', ' 0.004 '), '');
  const refused = await enter('a', '1,000');
  assert.match(refused, /^Amplitude a must be a number from −20 to 20; “1,000” is ambiguous/);
  assert.equal(await page.getAttribute(`${W('2')} [data-param="a"]`, 'aria-invalid'), 'true');
  assert.equal(await page.evaluate(() => window.relativisticSprings.widget('2').param('a')), '0.03', 'the run keeps its last good value');
  await page.screenshot({ path: `${SCREENSHOTS}/state-refused.png`, fullPage: true });
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('accessibility: the speed slider says "2 τ per second", equations are no tab stops', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=1`);
  await waitReady(page);
  const speed = `${W('1')} [data-param="speed"]`;
  assert.equal(await page.getAttribute(speed, 'aria-valuetext'), '2 τ per second');
  await page.$eval(speed, (s) => {
    s.value = '1'; // the slider's logarithm: 10 τ per second
    s.dispatchEvent(new Event('input', { bubbles: true }));
    s.dispatchEvent(new Event('change', { bubbles: true }));
  });
  assert.equal(await page.getAttribute(speed, 'aria-valuetext'), '10 τ per second');
  // Tab through the whole page: focus lands on controls and links, never on an equation.
  await page.focus('body');
  const stops = [];
  for (let i = 0; i < 80; i++) {
    await page.keyboard.press('Tab');
    stops.push(await page.evaluate(() => document.activeElement?.tagName.toLowerCase() ?? ''));
  }
  assert.ok(!stops.includes('math'), `no equation is a tab stop: ${[...new Set(stops)].join(', ')}`);
  assert.ok(stops.includes('button') && stops.includes('input'), 'the controls are');
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('on a phone every button and slider is at least 44 by 44 CSS px to touch', async () => {
  const context = await site.browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
  const page = await context.newPage();
  for (const id of ['2', '3']) {
    await page.goto(`${site.origin}/?chapter=${id}&preset=fig${id}.2`);
    await waitReady(page);
    // Figure 2.2's run (c) passes light speed: its events are buttons too.
    if (id === '2') await page.waitForSelector(`${W(id)} .events button`, { timeout: 20000 });
    else await page.waitForTimeout(500);
    const small = await page.$$eval('button, input, select', (els) => els
      .filter((e) => e.offsetParent !== null && e.type !== 'hidden')
      .map((e) => ({ what: e.outerHTML.slice(0, 80), box: e.getBoundingClientRect() }))
      .filter(({ box }) => box.width < 44 || box.height < 44)
      .map(({ what, box }) => `${what} (${box.width.toFixed(0)}x${box.height.toFixed(0)})`));
    assert.deepEqual(small, [], `chapter ${id}: every control is big enough to touch`);
  }
  await page.screenshot({ path: `${SCREENSHOTS}/state-phone.png`, fullPage: true });
  await context.close();
});
