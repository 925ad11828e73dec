// Keep a run (issue 11, points 2 and 7), in one page load: keep chapter 1's main run, change
// the amplitude so the runs start again, and find the kept run in the plots' legends, the kept
// list and the CSV menu; download the kept run's CSV and
// check that it is the run kept (its release is the old amplitude); keep the comparison run
// from the menu; a fifth keep says four is the limit; Remove and Clear kept runs empty it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { startSite, openPage, waitReady, SCREENSHOTS } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const W = '[data-widget="1"]';

async function downloadOf(page, selector) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  return { name: download.suggestedFilename(), text: (await readFile(await download.path())).toString('utf8') };
}

const legends = (page) => page.$$eval(`${W} figure.plot .legend`, (ls) => ls.map((l) => l.textContent));
const keptLabels = (page) => page.$$eval(`${W} .kept-list .kept-label`, (ls) => ls.map((l) => l.textContent));

test('a kept run is a grey ghost in every plot, in the legends, the kept list and the CSV menu', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=1&a=0.5&speed=8`, { viewport: { width: 1366, height: 900 } });
  await waitReady(page);
  // Past three crossings (T₁(0.5) ≈ 6.6), so the period plot has the run's point to keep too.
  await page.waitForFunction(() => Number(document.querySelector('[data-widget="1"] [data-readout="tau"]')?.textContent) > 9);
  await page.click(`${W} [data-kept="keep"]`);
  assert.deepEqual(await keptLabels(page), ['kept 1: a = 0.5, relativistic']);
  // A new amplitude starts the runs again; the kept run stays, in every plot's legend.
  await page.fill(`${W} [data-param="a"]`, '0.3');
  await page.press(`${W} [data-param="a"]`, 'Enter');
  await page.waitForFunction(() => new URLSearchParams(location.search).get('a') === '0.3');
  // Ghosts are drawn up to the cursor, as the live runs are: past three crossings (a measured period), every plot has it.
  await page.waitForFunction(() => Number(document.querySelector('[data-widget="1"] [data-readout="tau"]')?.textContent) > 9);
  assert.deepEqual(await keptLabels(page), ['kept 1: a = 0.5, relativistic']);
  // A frame redraws the axes (and legends) of as many plots as it has time for: the others
  // follow on the next frames, so wait until none is waiting before reading every legend.
  await page.waitForFunction(() => window.relativisticSprings.widget('1').plots_waiting() === 0);
  // The period plot's point of the kept run appears once the cursor has passed the run's
  // third zero crossing on a drawn frame; give the legends a few frames to list it.
  await page.waitForFunction((label) => [...document.querySelectorAll('[data-widget="1"] figure.plot .legend')].every((l) => l.textContent.includes(label)), 'kept 1: a = 0.5, relativistic', { timeout: 10000 }).catch(() => {});
  const before = await legends(page);
  assert.ok(before.length >= 2 && before.every((l) => l.includes('kept 1: a = 0.5, relativistic')), JSON.stringify(before));
  // The readouts list it after the runs shown, read at the cursor as they are.
  const rowsRead = await page.$$eval(`${W} .readout-table tbody tr`, (trs) => trs.map((tr) => [tr.querySelector('th').textContent, tr.querySelector('[data-readout="tau"]')?.textContent]));
  assert.equal(rowsRead.length, 3, JSON.stringify(rowsRead));
  assert.ok(rowsRead[2][0].includes('kept 1: a = 0.5, relativistic') && Number(rowsRead[2][1]) > 0, JSON.stringify(rowsRead));
  assert.equal(new URL(page.url()).searchParams.has('kept'), false, 'kept runs are not in the link');
  // The CSV menu lists the runs shown, then the kept run; its CSV is the run kept at a = 0.5.
  const options = await page.$$eval(`${W} [data-share="run"] option`, (o) => o.map((x) => x.textContent));
  assert.deepEqual(options, ['relativistic', 'classical', 'kept 1: a = 0.5, relativistic']);
  await page.selectOption(`${W} [data-share="run"]`, '2');
  const { name, text } = await downloadOf(page, `${W} [data-share="csv"]`);
  assert.match(name, /kept-1/);
  const lines = text.trim().split('\n');
  assert.equal(lines[0], 'tau,x1,v1,p1,energy');
  const rows = lines.slice(1).map((l) => l.split(',').map(Number));
  assert.ok(rows.length > 100 && rows.every((r) => r.length === 5 && r.every(Number.isFinite)), `${rows.length} rows`);
  assert.deepEqual(rows[0].slice(0, 2), [0, 0.5], 'released at the kept amplitude');
  assert.ok(rows.at(-1)[0] > 9, `recorded to τ = ${rows.at(-1)[0]} when kept`);
  const xs = rows.map((r) => r[1]);
  assert.ok(Math.max(...xs) <= 0.5 + 1e-12 && Math.min(...xs) < -0.4, 'a swing of amplitude 0.5');
  await page.screenshot({ path: `${SCREENSHOTS}/keep-ch1-desktop.png`, fullPage: true });
  // The menu keeps the comparison run; four kept, a fifth is refused in one sentence.
  await page.selectOption(`${W} [data-kept-run]`, '1');
  await page.click(`${W} [data-kept="keep"]`);
  await page.click(`${W} [data-kept="keep"]`);
  await page.click(`${W} [data-kept="keep"]`);
  const four = await keptLabels(page);
  assert.equal(four.length, 4);
  assert.equal(four[1], 'kept 2: a = 0.3, classical');
  await page.click(`${W} [data-kept="keep"]`);
  assert.match(await page.textContent(`${W} [data-kept-error]`), /^At most four runs can be kept/);
  assert.equal((await keptLabels(page)).length, 4);
  await page.click(`${W} [data-kept="remove"][data-index="1"]`);
  assert.deepEqual((await keptLabels(page)).map((l) => l.slice(0, 6)), ['kept 1', 'kept 3', 'kept 4']);
  assert.equal(await page.textContent(`${W} [data-kept-error]`), '');
  await page.click(`${W} [data-kept="clear"]`);
  assert.deepEqual(await keptLabels(page), []);
  assert.equal(await page.isVisible(`${W} [data-kept="clear"]`), false);
  const after = await legends(page);
  assert.ok(after.every((l) => !l.includes('kept')), JSON.stringify(after));
  assert.deepEqual(problems, []);
  await context.close();
});
