// The single-file build (dist/relativistic-springs.html) opened straight from disk: it starts its
// inlined wasm, draws, logs nothing, fetches nothing, and runs under its own hash-based CSP.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createHash } from 'node:crypto';
import { readFile } from 'node:fs/promises';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { startSite, openPage, waitReady, canvasReport, SCREENSHOTS } from './harness.mjs';

const FILE = resolve('dist/relativistic-springs.html');
const fileUrl = pathToFileURL(FILE).href;
let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

test('the single file is self-contained: one inline module script, allowed by its hash', async () => {
  const html = await readFile(FILE, 'utf8');
  const inline = [...html.matchAll(/<script type="module">([\s\S]*?)<\/script>/g)];
  assert.equal(inline.length, 1, 'exactly one inline module script');
  const rest = html.replace(inline[0][0], '');
  assert.doesNotMatch(rest, /<script\b/, 'no other script');
  assert.doesNotMatch(rest, /\b(?:src|href)="(?!data:|#|\?)[^"]*"/, 'every src/href outside the script is a data: URL or in-page');
  const policy = rest.match(/http-equiv="Content-Security-Policy" content="([^"]+)"/)?.[1] ?? '';
  const hash = createHash('sha256').update(inline[0][1], 'utf8').digest('base64');
  assert.ok(policy.includes(`script-src 'sha256-${hash}' 'wasm-unsafe-eval';`), policy);
  assert.doesNotMatch(policy, /'unsafe-inline'[^;]*;.*style|script-src[^;]*'unsafe-inline'/, 'no unsafe-inline for scripts');
  assert.match(policy, /^default-src 'none';/);
});

test('opened from file:// it starts the wasm, draws every canvas, and logs no error', async () => {
  const { page, problems, context } = await openPage(site.browser, fileUrl, { origin: 'file://' });
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  await waitReady(page);
  await page.waitForTimeout(500);
  const canvases = await canvasReport(page);
  assert.ok(canvases.length > 0, 'at least one canvas');
  for (const c of canvases) assert.ok(c.drawn, `canvas ${c.id} (${c.width}x${c.height}) is all one colour`);
  assert.ok(page.url().startsWith(fileUrl), page.url());
  assert.deepEqual(requests.filter((u) => !/^(data|blob):/.test(u) && !u.startsWith(fileUrl)), [], 'no request but the file');
  // The policy is in force: a string timer (eval) is refused; only wasm instantiation is allowed.
  const ran = await page.evaluate(() => new Promise((done) => {
    setTimeout('window.stringTimerRan = true', 0);
    setTimeout(() => done(window.stringTimerRan === true), 200);
  }));
  assert.equal(ran, false, 'eval refused');
  const violations = problems.filter((p) => p.includes('Content Security Policy'));
  assert.equal(violations.length, 1, problems.join('\n'));
  await page.screenshot({ path: `${SCREENSHOTS}/single-file.png`, fullPage: true });
  assert.deepEqual(problems.filter((p) => !violations.includes(p)), [], 'no other console error or warning');
  await context.close();
});

test('from file:// a link to a state restores it, and another chapter runs too', async () => {
  const { page, problems, context } = await openPage(site.browser, `${fileUrl}?chapter=1&a=0.5&dt=0.005`, { origin: 'file://' });
  await waitReady(page);
  assert.equal(await page.inputValue('[data-widget="1"] [data-param="a"]'), '0.5');
  assert.equal(await page.inputValue('[data-widget="1"] [data-param="dt"]'), '0.005');
  await page.click('[data-nav="3"]');
  await page.waitForTimeout(500);
  assert.match(page.url(), /\?chapter=3/);
  const canvases = await canvasReport(page);
  assert.ok(canvases.length >= 3 && canvases.every((c) => c.drawn), JSON.stringify(canvases));
  assert.equal(await page.$('[data-widget="1"] [data-share="embed"]'), null, 'no Embed button on a file');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-widget="3"] [data-share="csv"]')]);
  const csv = await readFile(await download.path(), 'utf8');
  assert.match(csv, /^tau,x1,v1,p1,energy,x2,v2,p2,r1,r2\n0(\.0)?,/, 'the CSV export works offline too');
  assert.deepEqual(problems, []);
  await context.close();
});
