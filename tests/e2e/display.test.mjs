// Display (issue 10, point 7) on the built page: the page and every canvas follow
// prefers-color-scheme (emulated), a link's &theme=dark or &theme=projector wins over it, an
// unknown theme is ignored with the usual note, the theme menu sets it and the URL keeps it; the
// text colours the browser computes meet WCAG AA in each theme; the projector's plot text is
// larger and at least 12 CSS px everywhere.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const DARK_CANVAS = [24, 26, 31]; // charts::Theme::dark().background
const WHITE = [255, 255, 255];

/** WCAG 2 contrast ratio of two "rgb(r, g, b)" colours. */
function contrast(a, b) {
  const lum = (css) => {
    const [r, g, b] = css.match(/\d+(\.\d+)?/g).slice(0, 3).map((v) => Number(v) / 255)
      .map((c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4));
    return 0.2126 * r + 0.7152 * g + 0.0722 * b;
  };
  const [hi, lo] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

/** What the page looks like now: its theme attribute, the widget's, a few canvas pixels, and
 * the computed text and background colours of elements that carry text. */
async function look(page, chapter) {
  await page.waitForTimeout(300); // a frame or two after a change
  // A frame redraws the axes of as many plots as it has time for: the others come after.
  await page.waitForFunction((c) => window.relativisticSprings.widget(c).plots_waiting() === 0, chapter, { polling: 'raf' });
  return page.evaluate((c) => {
    const root = document.querySelector(`[data-widget="${c}"]`);
    const pixel = (canvas) => {
      const d = canvas.getContext('2d').getImageData(2, 2, 1, 1).data;
      return [d[0], d[1], d[2]];
    };
    // The background a text sits on: the nearest ancestor with a non-transparent one.
    const background = (el) => {
      for (let e = el; e; e = e.parentElement) {
        const bg = getComputedStyle(e).backgroundColor;
        if (!/rgba\(.*, 0\)|transparent/.test(bg)) return bg;
      }
      return 'rgb(255, 255, 255)';
    };
    const texts = [...document.querySelectorAll('h2, .prose p, .chapters a, button, label, .readouts dt, .readouts dd, figcaption, .theme-choice, select')]
      .filter((e) => e.offsetParent !== null && e.textContent.trim())
      .slice(0, 60)
      .map((e) => ({ what: e.tagName + (e.className ? '.' + e.className : ''), fg: getComputedStyle(e).color, bg: background(e) }));
    const axes = root.querySelector('canvas.axes');
    return {
      attr: document.documentElement.dataset.theme ?? null,
      widget: window.relativisticSprings.widget(c).theme(),
      scene: pixel(root.querySelector('canvas.scene')),
      axes: pixel(axes),
      body: getComputedStyle(document.documentElement).backgroundColor,
      texts,
      fonts: JSON.parse(axes.dataset.labels ?? '[]').map((l) => l.font / window.devicePixelRatio),
      zoom: JSON.parse(root.querySelector('canvas.scene').dataset.scene).zoom,
      url: window.location.search,
    };
  }, chapter);
}

/** Problems minus Chromium's hint about our own repeated pixel readback (`look`). */
const real = (problems) => problems.filter((p) => !p.includes('willReadFrequently'));

function lowContrast(l) {
  return l.texts.filter((t) => contrast(t.fg, t.bg) < 4.5).map((t) => `${t.what}: ${t.fg} on ${t.bg} = ${contrast(t.fg, t.bg).toFixed(2)}`);
}

test('the page and its canvases follow the dark preference, and back', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=2`);
  await page.emulateMedia({ colorScheme: 'dark' });
  await waitReady(page);
  let l = await look(page, '2');
  assert.equal(l.attr, null, 'no theme asked: the stylesheet follows the preference');
  assert.equal(l.widget, 'dark');
  assert.deepEqual(l.scene, DARK_CANVAS);
  assert.deepEqual(l.axes, DARK_CANVAS);
  assert.equal(l.body, 'rgb(21, 23, 27)');
  assert.deepEqual(lowContrast(l), []);
  await page.emulateMedia({ colorScheme: 'light' });
  l = await look(page, '2');
  assert.equal(l.widget, 'light');
  assert.deepEqual(l.scene, WHITE);
  assert.deepEqual(l.axes, WHITE);
  assert.deepEqual(lowContrast(l), []);
  assert.doesNotMatch(l.url, /theme=/, 'following the preference puts nothing in the URL');
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('a link asks for the dark theme over a light preference, and the URL keeps it', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=1&theme=dark`);
  await page.emulateMedia({ colorScheme: 'light' });
  await waitReady(page);
  const l = await look(page, '1');
  assert.equal(l.attr, 'dark');
  assert.equal(l.widget, 'dark');
  assert.deepEqual(l.scene, DARK_CANVAS);
  assert.deepEqual(lowContrast(l), []);
  await page.fill('[data-widget="1"] [data-param="a"]', '0.8');
  await page.dispatchEvent('[data-widget="1"] [data-param="a"]', 'change');
  await page.waitForFunction(() => window.location.search.includes('a=0.8'));
  assert.match(page.url(), /theme=dark/, 'the URL keeps the asked theme after a change');
  assert.equal(await page.inputValue('[data-theme="menu"]'), 'dark');
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('the projector theme: black on white, larger plot text, a larger scene', async () => {
  const plain = await openPage(site.browser, `${site.origin}/?chapter=3`);
  await waitReady(plain.page);
  const light = await look(plain.page, '3');
  await plain.context.close();
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=3&theme=projector`);
  await waitReady(page);
  const l = await look(page, '3');
  assert.equal(l.attr, 'projector');
  assert.equal(l.widget, 'projector');
  assert.deepEqual(l.axes, WHITE);
  assert.equal(l.body, 'rgb(255, 255, 255)');
  assert.ok(Math.min(...light.fonts) >= 12, `light plot text ${Math.min(...light.fonts)} px`);
  assert.ok(Math.max(...l.fonts) > Math.max(...light.fonts), 'larger titles');
  assert.ok(Math.min(...l.fonts) > Math.min(...light.fonts), `larger ticks: ${Math.min(...l.fonts)} px`);
  assert.ok(l.zoom > 1 && light.zoom === 1, `scene zoom ${l.zoom}`);
  const black = l.texts.filter((t) => t.fg === 'rgb(0, 0, 0)').length;
  assert.ok(black > l.texts.length / 2, 'most text is black');
  assert.deepEqual(lowContrast(l), []);
  assert.deepEqual(real(problems), []);
  await context.close();
});

test('an unknown theme is ignored with the usual note; the menu chooses one', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=intro&theme=sepia`);
  await page.emulateMedia({ colorScheme: 'light' });
  await waitReady(page);
  const note = await page.textContent('[data-widget="intro"] .url-note');
  assert.match(note, /theme = "sepia": must be one of light, dark, projector/);
  let l = await look(page, 'intro');
  assert.equal(l.widget, 'light');
  assert.doesNotMatch(l.url, /theme=/);
  await page.selectOption('[data-theme="menu"]', 'dark');
  l = await look(page, 'intro');
  assert.equal(l.widget, 'dark');
  assert.deepEqual(l.scene, DARK_CANVAS);
  assert.match(l.url, /theme=dark/);
  await page.selectOption('[data-theme="menu"]', '');
  l = await look(page, 'intro');
  assert.equal(l.widget, 'light', 'back to the system setting');
  assert.doesNotMatch(l.url, /theme=/);
  assert.deepEqual(real(problems), []);
  await context.close();
});
