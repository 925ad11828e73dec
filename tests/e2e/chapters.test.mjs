// End-to-end tests of every chapter of the page (issue 4, point 8): for each chapter no console
// error, every visible canvas drawn, play advances tau and pause holds it, a preset sets its
// parameters, a bad input shows its message while the last good run keeps going; plus the URL,
// the keyboard, reduced motion, HiDPI and a phone-sized screen. Screenshots go to target/e2e/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady, canvasReport, SCREENSHOTS } from './harness.mjs';

const CHAPTERS = [
  { id: 'intro', preset: 'fig0.2', expect: { a: '1', dt: '0.01', steps: '1257' } },
  { id: '1', preset: 'fig1.1', expect: { a: '0.3', dt: '0.01', steps: '3000' } },
  { id: '2', preset: 'fig2.2', expect: { a: '0.001', dt: '0.005', steps: '35000', method: 'accurate' }, note: /swap/ },
  { id: '3', preset: 'fig3.2', expect: { a: '0.5', dt: '0.001', steps: '30000', method: 'accurate' } },
  { id: '4', preset: 'spring1', expect: { a: '0.01', L: '1', N: '256', dt: '0.002', steps: '10000' }, note: /This app's preset/ },
  { id: 'closing', preset: 'all0.5', expect: { a: '0.5', dt: '0.001', steps: '30000' } },
];

/** Problems minus Chromium's hint about our own repeated pixel readback (canvasReport). */
const real = (problems) => problems.filter((p) => !p.includes('willReadFrequently'));

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

/** The visible chapter's widget, as a selector prefix. */
const W = (id) => `[data-widget="${id}"]`;

async function tau(page, id) {
  return Number(await page.textContent(`${W(id)} [data-readout="tau"]`));
}

/** Whether the widget plays: its play button then offers to pause (a label that says what
 * pressing does, so no aria-pressed beside it). */
async function playing(page, id) {
  const button = `${W(id)} [data-action="play"]`;
  assert.equal(await page.getAttribute(button, 'aria-pressed'), null, 'the play button carries no aria-pressed');
  return (await page.textContent(button)) === 'Pause';
}

async function setPlaying(page, id, on) {
  if ((await playing(page, id)) !== on) await page.click(`${W(id)} [data-action="play"]`);
  assert.equal(await playing(page, id), on, `play button shows ${on ? 'playing' : 'paused'}`);
}

/** Types `value` into the named control and commits it (a change event). */
async function enter(page, id, name, value) {
  const input = `${W(id)} [data-param="${name}"]`;
  await page.fill(input, value);
  await page.press(input, 'Enter');
  await page.dispatchEvent(input, 'change');
}

for (const chapter of CHAPTERS) {
  test(`chapter ${chapter.id}: draws, plays, pauses, loads its preset, rejects bad input`, async () => {
    const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=${chapter.id}`);
    await waitReady(page);
    assert.equal(await page.isVisible(`[data-chapter="${chapter.id}"]`), true, 'the chapter is shown');
    assert.match(await page.textContent(`${W(chapter.id)} [data-field="a"] label`), /Amplitude/);

    // Play advances tau, pause holds it.
    await setPlaying(page, chapter.id, true);
    const t0 = await tau(page, chapter.id);
    await page.waitForTimeout(700);
    const t1 = await tau(page, chapter.id);
    assert.ok(t1 > t0, `tau advances while playing (${t0} -> ${t1})`);
    await setPlaying(page, chapter.id, false);
    await page.waitForTimeout(100);
    const held = await tau(page, chapter.id);
    await page.waitForTimeout(500);
    assert.equal(await tau(page, chapter.id), held, 'tau holds while paused');

    // Every visible canvas is drawn.
    const canvases = await canvasReport(page);
    assert.ok(canvases.length >= 3, `animation and plots are visible (${canvases.length} canvases)`);
    for (const c of canvases) assert.ok(c.drawn, `canvas ${c.id} (${c.width}x${c.height}) is drawn`);
    await page.screenshot({ path: `${SCREENSHOTS}/chapter-${chapter.id}.png`, fullPage: true });

    // A preset sets its parameters (and the URL names it).
    await page.click(`${W(chapter.id)} [data-preset="${chapter.preset}"]`);
    for (const [name, value] of Object.entries(chapter.expect)) {
      assert.equal(await page.inputValue(`${W(chapter.id)} [data-param="${name}"]`), value, `preset sets ${name}`);
    }
    assert.equal(await page.getAttribute(`${W(chapter.id)} [data-preset="${chapter.preset}"]`, 'aria-pressed'), 'true');
    assert.match(page.url(), new RegExp(`preset=${chapter.preset.replace('.', '\\.')}`));
    if (chapter.note) assert.match(await page.textContent(`${W(chapter.id)} [data-show="note"]`), chapter.note);
    // A preset's figure is computed a slice a frame and its plots drawn in turns as it grows
    // (issue 12.5), so its new panels are drawn over a few frames: each within 5 s.
    let report = await canvasReport(page);
    for (const start = Date.now(); report.some((c) => !c.drawn) && Date.now() - start < 5000;) {
      await page.waitForTimeout(100);
      report = await canvasReport(page);
    }
    for (const c of report) assert.ok(c.drawn, `after the preset, canvas ${c.id} is drawn`);
    await page.screenshot({ path: `${SCREENSHOTS}/chapter-${chapter.id}-preset.png`, fullPage: true });

    // Bad input: a message beside the control, and the last good run keeps going.
    await setPlaying(page, chapter.id, true);
    await enter(page, chapter.id, 'a', 'abc');
    const message = await page.textContent(`${W(chapter.id)} [data-error-for="a"]`);
    assert.equal(message, 'Amplitude a must be a number from −20 to 20; “abc” is not a number.');
    assert.equal(await page.getAttribute(`${W(chapter.id)} [data-param="a"]`, 'aria-invalid'), 'true');
    const before = await tau(page, chapter.id);
    await page.waitForTimeout(500);
    assert.ok((await tau(page, chapter.id)) > before, 'the last good run keeps going');
    await enter(page, chapter.id, 'dt', '0');
    assert.match(await page.textContent(`${W(chapter.id)} [data-error-for="dt"]`), /^Time step dτ must be a number from 0\.00001 to 0\.1, not 0\.$/);
    await enter(page, chapter.id, 'a', '0.2');
    assert.equal(await page.textContent(`${W(chapter.id)} [data-error-for="a"]`), '', 'a good value clears the message');

    assert.deepEqual(real(problems), [], 'no console error or warning, no page error, no off-origin request');
    await context.close();
  });
}

test('a NaN in the URL: the field shows the value in use, the note says why, the default run goes on', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=1&a=NaN&dt=0.02`);
  await waitReady(page);
  const inUse = await page.evaluate(() => window.relativisticSprings.widget('1').param('a'));
  assert.equal(await page.inputValue(`${W('1')} [data-param="a"]`), inUse, 'the field shows the amplitude in use');
  assert.notEqual(await page.getAttribute(`${W('1')} [data-param="a"]`, 'aria-invalid'), 'true');
  assert.equal(await page.textContent(`${W('1')} [data-error-for="a"]`), '');
  assert.equal(await page.textContent(`${W('1')} .url-note [data-ignored="a"]`),
    'Amplitude a must be a number from −20 to 20; “NaN” is not a finite number.');
  assert.equal(await page.inputValue(`${W('1')} [data-param="dt"]`), '0.02', 'the valid value is taken');
  await setPlaying(page, '1', true);
  const t0 = await tau(page, '1');
  await page.waitForTimeout(400);
  assert.ok((await tau(page, '1')) > t0);
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('navigation keeps each chapter state and updates the URL; back returns', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=1`);
  await waitReady(page);
  await enter(page, '1', 'a', '1.5');
  assert.match(page.url(), /chapter=1&a=1\.5/);
  await page.click('[data-nav="2"]');
  assert.match(page.url(), /chapter=2$/);
  assert.equal(await page.isVisible('[data-chapter="1"]'), false);
  assert.equal(await page.getAttribute('[data-nav="2"]', 'aria-current'), 'page');
  await page.click('[data-nav="1"]');
  assert.equal(await page.inputValue(`${W('1')} [data-param="a"]`), '1.5', 'chapter 1 kept its amplitude');
  assert.match(page.url(), /chapter=1&a=1\.5/);
  await page.goBack();
  await page.waitForFunction(() => !document.querySelector('[data-chapter="2"]').hidden);
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('keyboard: space plays and pauses, arrows step; every control has a name', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=1`);
  await waitReady(page);
  await setPlaying(page, '1', false);
  await page.focus('main');
  await page.keyboard.press(' ');
  assert.equal(await playing(page, '1'), true, 'space plays');
  await page.keyboard.press(' ');
  assert.equal(await playing(page, '1'), false, 'space pauses');
  const t0 = await tau(page, '1');
  await page.keyboard.press('ArrowRight');
  await page.waitForTimeout(100);
  const t1 = await tau(page, '1');
  assert.ok(t1 > t0, `right arrow steps forward (${t0} -> ${t1})`);
  await page.focus(`${W('1')} [data-action="reset"]`);
  await page.keyboard.press('ArrowRight');
  await page.waitForTimeout(100);
  assert.ok((await tau(page, '1')) > t1, 'arrows step with a button focused too');
  const t2 = await tau(page, '1');
  await page.keyboard.press('ArrowLeft');
  await page.waitForTimeout(100);
  assert.ok((await tau(page, '1')) < t2, 'left arrow steps back');
  const unnamed = await page.$$eval('[data-widget="1"] :is(button, input, select)', (els) =>
    els.filter((el) => el.offsetParent !== null).filter((el) => {
      const label = el.labels && el.labels.length ? el.labels[0].textContent.trim() : '';
      return !(label || el.getAttribute('aria-label') || el.textContent.trim());
    }).map((el) => el.outerHTML));
  assert.deepEqual(unnamed, [], 'every visible control has an accessible name');
  await page.keyboard.press('Tab');
  const focused = await page.evaluate(() => document.activeElement && document.activeElement.tagName);
  assert.ok(focused && focused !== 'BODY', 'Tab moves focus onto a control');
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('prefers-reduced-motion starts paused', async () => {
  const context = await site.browser.newContext({ reducedMotion: 'reduce' });
  const page = await context.newPage();
  await page.goto(`${site.origin}/?chapter=intro`);
  await waitReady(page);
  assert.equal(await playing(page, 'intro'), false);
  await context.close();
});

test('HiDPI and a phone-sized screen: sharp canvases, no sideways scrolling', async () => {
  const context = await site.browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 2 });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (msg) => { if (msg.type() === 'error') errors.push(msg.text()); });
  await page.goto(`${site.origin}/?chapter=3`);
  await waitReady(page);
  await page.waitForTimeout(300);
  const sizes = await page.$$eval('[data-chapter="3"] canvas', (cs) => cs.map((c) => [c.width, c.clientWidth]));
  for (const [backing, css] of sizes) assert.equal(backing, 2 * css, 'backing store is css size x dpr');
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 1, `no horizontal overflow at phone width (${overflow}px)`);
  await page.screenshot({ path: `${SCREENSHOTS}/phone-chapter-3.png`, fullPage: true });
  // In every chapter each control fits inside its widget (a menu's longest choice once pushed
  // chapter 4's past the edge) and the readouts need no sideways scrolling to be read.
  const chapters = await page.evaluate(() => window.relativisticSprings.description().chapters.map((c) => c.id));
  for (const id of chapters) {
    await page.click(`nav [data-nav="${id}"]`);
    await page.waitForTimeout(100);
    const wide = await page.evaluate((c) => {
      const w = document.querySelector(`[data-widget="${c}"]`);
      const right = w.getBoundingClientRect().right;
      const controls = [...w.querySelectorAll('select, input, button')]
        .filter((e) => e.offsetParent && e.getBoundingClientRect().right > right + 1)
        .map((e) => e.dataset.param || e.textContent || e.tagName);
      const readouts = [...w.querySelectorAll('.readouts')]
        .filter((r) => r.scrollWidth > r.clientWidth + 1).map((r) => `readouts ${r.scrollWidth} > ${r.clientWidth}`);
      return [...controls, ...readouts];
    }, id);
    assert.deepEqual(wide, [], `chapter ${id} at 390 px: wider than the widget`);
  }
  await page.click('nav [data-nav="3"]');
  await page.setViewportSize({ width: 700, height: 844 });
  await page.waitForTimeout(200);
  const wider = await page.$eval('[data-chapter="3"] canvas.scene', (c) => [c.width, c.clientWidth]);
  assert.equal(wider[0], 2 * wider[1], 'the canvas follows the window size');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a hidden tab pauses the model and showing it again resumes without a catch-up burst', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=1`);
  await waitReady(page);
  await setPlaying(page, '1', true);
  const setHidden = (hidden) => page.evaluate((h) => {
    Object.defineProperty(document, 'hidden', { value: h, configurable: true });
    document.dispatchEvent(new Event('visibilitychange'));
  }, hidden);
  await setHidden(true);
  assert.equal(await playing(page, '1'), false, 'paused while hidden');
  const t0 = await page.evaluate(() => window.relativisticSprings.widget('1').tau());
  await page.waitForTimeout(1500);
  assert.equal(await page.evaluate(() => window.relativisticSprings.widget('1').tau()), t0, 'nothing runs while hidden');
  await setHidden(false);
  assert.equal(await playing(page, '1'), true, 'resumed when shown');
  await page.waitForTimeout(100);
  const t1 = await page.evaluate(() => window.relativisticSprings.widget('1').tau());
  // 100 ms at 2 tau/s is 0.2 tau; the 1.5 s hidden must not be caught up (that would be 3 tau).
  assert.ok(t1 > t0 && t1 - t0 < 1.0, `resumed cleanly (${t0} -> ${t1})`);
  assert.deepEqual(real(problems), []);
  await context.close();
});
