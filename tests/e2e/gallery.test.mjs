// The gallery (issue 10, point 8): screenshots of every chapter and every preset, run to its
// end, on a desktop (1366 x 900) and a phone (390 x 844), in the light and the dark colour
// scheme (dark only when the page has a dark theme: otherwise the pictures would be the light
// ones again, and the index says so), saved to target/e2e/gallery/ with an index.html that
// shows each state's pictures side by side. The presets are read from each chapter's widget,
// so a new chapter or preset is in the gallery without an edit here. A person looks at them:
// the test checks only that every picture was taken with no error on the page.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir, writeFile } from 'node:fs/promises';
import { startSite, waitReady, waitComputed, SCREENSHOTS } from './harness.mjs';

const GALLERY = `${SCREENSHOTS}/gallery`;
const SCREENS = [
  { name: 'desktop', options: { viewport: { width: 1366, height: 900 }, deviceScaleFactor: 1 } },
  { name: 'phone', options: { viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true } },
];
const SCHEMES = ['light', 'dark'];
/** Steps an open-ended chapter runs before its picture (its own time step: tens of periods). */
const OPEN_STEPS = 6000;

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

/** A page in `context` that records errors and refuses requests off the site. */
async function newPage(context, problems) {
  const page = await context.newPage();
  page.on('console', (msg) => {
    if (msg.type() === 'error') problems.push(`console error: ${msg.text()}`);
  });
  page.on('pageerror', (err) => problems.push(`page error: ${err.message}`));
  return page;
}

/** Every state to picture: each chapter (run a while) and each of its presets (run whole). */
async function states(context, problems) {
  const page = await newPage(context, problems);
  await page.goto(`${site.origin}/`);
  await waitReady(page);
  const chapters = await page.evaluate(() => window.relativisticSprings.description().chapters.map((c) => ({ id: c.id, title: c.title })));
  const out = [];
  for (const chapter of chapters) {
    out.push({ slug: `chapter-${chapter.id}`, title: chapter.title, query: `?chapter=${chapter.id}`, chapter: chapter.id, preset: null });
    await page.goto(`${site.origin}/?chapter=${chapter.id}`);
    await waitReady(page);
    const presets = await page.evaluate((id) => window.relativisticSprings.widget(id).presets(), chapter.id);
    for (const [id, label] of presets) {
      out.push({ slug: `chapter-${chapter.id}-${id}`, title: `${chapter.title}: ${label}`, query: `?chapter=${chapter.id}&preset=${id}`, chapter: chapter.id, preset: id });
    }
  }
  await page.close();
  return out;
}

/** Whether the page looks different in the dark scheme (it has a dark theme). */
async function hasDarkTheme(context, problems) {
  const page = await newPage(context, problems);
  await page.goto(`${site.origin}/`);
  await waitReady(page);
  const background = () => page.evaluate(() => getComputedStyle(document.body).backgroundColor + getComputedStyle(document.documentElement).backgroundColor);
  await page.emulateMedia({ colorScheme: 'light' });
  const light = await background();
  await page.emulateMedia({ colorScheme: 'dark' });
  const dark = await background();
  await page.close();
  return light !== dark;
}

/** Opens `state`, runs it to its end (a preset's whole run; a chapter OPEN_STEPS), paused. */
async function show(page, state) {
  await page.goto(`${site.origin}/${state.query}`);
  await waitReady(page);
  await page.evaluate(([id, preset, steps]) => {
    const w = window.relativisticSprings.widget(id);
    w.set_playing(false);
    if (preset) w.scrub(1); // a preset's run is computed whole: the cursor at its end
    // Every run to the same time (steps of the chapter's dt): adaptive runs take uneven steps.
    else w.advance_to(steps * Number(w.param('dt')));
  }, [state.chapter, state.preset, OPEN_STEPS]);
  if (state.preset) await waitComputed(page, state.chapter);
  // Two animation frames: the widget draws everything on the first one after a change.
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
}

function indexHtml(list, schemes, darkNote) {
  const columns = SCREENS.flatMap((s) => schemes.map((c) => ({ screen: s.name, scheme: c })));
  const head = columns.map((c) => `<th>${c.screen}, ${c.scheme}</th>`).join('');
  const rows = list.map((s) => {
    const cells = columns.map((c) => {
      const file = `${s.slug}-${c.screen}-${c.scheme}.png`;
      return `<td><a href="${file}"><img src="${file}" alt="${s.title}, ${c.screen}, ${c.scheme}" loading="lazy"></a></td>`;
    }).join('');
    return `<tr><th scope="row">${s.title}<br><code>${s.query}</code></th>${cells}</tr>`;
  }).join('\n');
  return `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Relativistic Springs: gallery</title>
<style>
  body { font-family: system-ui, sans-serif; margin: 1rem; }
  table { border-collapse: collapse; }
  th, td { border: 1px solid #ccc; padding: .4rem; vertical-align: top; text-align: left; }
  tbody th { width: 12rem; font-weight: 600; }
  img { display: block; width: 320px; height: auto; }
  td:nth-child(n) img[alt*="phone"] { width: 160px; }
</style></head><body>
<h1>Relativistic Springs: every chapter and preset</h1>
<p>Each chapter run for ${OPEN_STEPS} steps, each preset run to its end; desktop 1366 × 900 and phone 390 × 844.
Click a picture for the full page. ${darkNote}</p>
<table><thead><tr><th>state</th>${head}</tr></thead><tbody>
${rows}
</tbody></table></body></html>
`;
}

test('gallery: every chapter and preset, run to its end, desktop and phone, light and dark', async () => {
  await mkdir(GALLERY, { recursive: true });
  const problems = [];
  const probe = await site.browser.newContext({ reducedMotion: 'reduce' });
  const list = await states(probe, problems);
  const dark = await hasDarkTheme(probe, problems);
  await probe.close();
  const schemes = dark ? SCHEMES : ['light'];
  let taken = 0;
  for (const screen of SCREENS) {
    const context = await site.browser.newContext({ ...screen.options, reducedMotion: 'reduce' });
    await context.route('**/*', (route) => {
      const url = route.request().url();
      return url.startsWith(site.origin) || url.startsWith('data:') || url.startsWith('blob:') ? route.continue() : route.abort();
    });
    const page = await newPage(context, problems);
    for (const state of list) {
      // Each state is computed once per screen and pictured in every scheme: the page follows
      // a change of the preference live (www/theme.js), so the later schemes also check that
      // every canvas is redrawn in the new theme.
      await page.emulateMedia({ colorScheme: schemes[0] });
      await show(page, state);
      for (const [i, scheme] of schemes.entries()) {
        if (i > 0) {
          await page.emulateMedia({ colorScheme: scheme });
          await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
        }
        await page.screenshot({ path: `${GALLERY}/${state.slug}-${screen.name}-${scheme}.png`, fullPage: true });
        taken += 1;
      }
    }
    await context.close();
  }
  const note = dark ? '' : 'This build has no dark theme yet: only the light pictures are taken.';
  await writeFile(`${GALLERY}/index.html`, indexHtml(list, schemes, note));
  assert.ok(list.length >= 15, `${list.length} states (6 chapters and their presets)`);
  assert.ok(list.some((s) => s.slug === 'chapter-4-kick1'), 'chapter 4\'s presets are pictured');
  assert.equal(taken, list.length * SCREENS.length * schemes.length);
  assert.deepEqual(problems, []);
});
