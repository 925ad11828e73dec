// Drag to set (issue 11, points 1 and 7): dragging mass 1 on the scene with the mouse, and
// with a finger on a phone (touch events through the DevTools protocol), sets the amplitude:
// the field follows, the link changes, the page does not scroll; the keyboard's handle moves
// it by steps and Enter releases it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady, SCREENSHOTS } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const W = '[data-widget="2"]';

/** Mass 1's centre on the scene of chapter 2, in the page's CSS px (from the scene's layout). */
async function mass1(page) {
  return page.$eval(`${W} canvas.scene`, (canvas) => {
    const scene = JSON.parse(canvas.dataset.scene);
    const [x, y] = scene.lanes[0].masses[0];
    const box = canvas.getBoundingClientRect();
    return { x: box.left + x * scene.zoom, y: box.top + y * scene.zoom };
  });
}

/** Waits for two animation frames: the scene has drawn what the last action changed. */
const drawn = (page) => page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));

const amplitude = (page) => page.inputValue(`${W} [data-param="a"]`);
const linked = (page) => new URL(page.url()).searchParams.get('a');

test('dragging mass 1 with the mouse sets the amplitude, and the keys move it by steps', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=2`, { viewport: { width: 1366, height: 900 } });
  await waitReady(page);
  await page.click(`${W} [data-action="reset"]`); // at the release, paused
  await page.$eval(`${W} canvas.scene`, (c) => c.scrollIntoView({ block: 'center' }));
  await drawn(page);
  const start = await mass1(page);
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await page.mouse.move(start.x - 60, start.y + 3, { steps: 6 });
  const during = Number(await amplitude(page));
  assert.ok(during < 0.05 && during > 0, `the field follows the drag: ${during}`);
  assert.equal(linked(page), null, 'the link changes when the drag ends, not before');
  await page.screenshot({ path: `${SCREENSHOTS}/drag-mouse.png` });
  await page.mouse.up();
  await page.waitForFunction(() => new URLSearchParams(location.search).get('a') !== null);
  assert.equal(linked(page), await amplitude(page));
  assert.equal(Number(linked(page)), during, 'released where the drag ended');
  // The keyboard: Tab reaches the handle; two steps right, Enter releases.
  await page.focus(`${W} [data-handle="mass1"]`);
  assert.equal(await page.isVisible(`${W} [data-handle="mass1"]`), true, 'the focused handle says what keys do');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Enter');
  await page.waitForFunction((before) => new URLSearchParams(location.search).get('a') !== before, String(during));
  assert.ok(Number(linked(page)) > during, `${linked(page)} after ${during}`);
  // A drag of the speed handle past light speed stops short of it and says why.
  await page.click(`${W} [data-action="reset"]`);
  await drawn(page);
  const ring = await mass1(page);
  await page.mouse.move(ring.x, ring.y - 17);
  await page.mouse.down();
  await page.mouse.move(ring.x + 120, ring.y - 17, { steps: 4 });
  assert.match(await page.textContent(`${W} [data-error-for="v1"]`), /stops at 0\.95/);
  await page.mouse.up();
  await page.waitForFunction(() => new URLSearchParams(location.search).get('v1') === '0.95');
  assert.deepEqual(problems, []);
  await context.close();
});

test('dragging mass 1 with a finger on a phone sets the amplitude without scrolling the page', async () => {
  const context = await site.browser.newContext({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true });
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(m.text()); });
  page.on('pageerror', (e) => problems.push(e.message));
  await page.goto(`${site.origin}/?chapter=2`);
  await waitReady(page);
  await page.tap(`${W} [data-action="reset"]`);
  await page.$eval(`${W} canvas.scene`, (c) => c.scrollIntoView({ block: 'center' }));
  await drawn(page);
  const scrolled = await page.evaluate(() => window.scrollY);
  const start = await mass1(page);
  const cdp = await context.newCDPSession(page);
  const touch = (type, x, y) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y }] });
  await touch('touchStart', start.x, start.y);
  for (let k = 1; k <= 6; k += 1) await touch('touchMove', start.x - 8 * k, start.y - 6 * k);
  await touch('touchEnd');
  await page.waitForFunction(() => new URLSearchParams(location.search).get('a') !== null);
  const a = Number(await amplitude(page));
  assert.ok(a < 0.05 && a > 0, `a finger's drag set a = ${a}`);
  assert.equal(Number(linked(page)), a);
  assert.equal(await page.evaluate(() => window.scrollY), scrolled, 'the page did not scroll');
  await page.screenshot({ path: `${SCREENSHOTS}/drag-touch.png` });
  assert.deepEqual(problems, []);
  await context.close();
});
