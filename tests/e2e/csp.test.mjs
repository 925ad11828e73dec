// The served site under the Content Security Policy of issue 5, sent as a header by
// scripts/serve.mjs and repeated in index.html's meta tag: it runs with no violation (a violation
// is a console error), and the policy really is enforced (eval and inline scripts are refused).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { CSP } from '../../scripts/serve.mjs';
import { startSite, openPage, waitReady, canvasReport, offOriginRequests } from './harness.mjs';

const POLICY = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self' 'unsafe-inline'";
let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

test('the server sends the policy and index.html carries the same one in a meta tag', async () => {
  assert.equal(CSP, POLICY);
  const response = await fetch(`${site.origin}/`);
  assert.equal(response.headers.get('content-security-policy'), POLICY);
  const html = await readFile('dist/index.html', 'utf8');
  assert.equal(html.match(/http-equiv="Content-Security-Policy" content="([^"]+)"/)?.[1], POLICY);
});

test('no served page has an inline script, an inline handler or a javascript: URL', async () => {
  const pages = ['dist/index.html', 'dist/www/embed-demo.html'];
  for (const file of pages) {
    const html = await readFile(file, 'utf8');
    assert.equal(html.match(/http-equiv="Content-Security-Policy" content="([^"]+)"/)?.[1], POLICY, `${file} carries the policy`);
    for (const tag of html.match(/<script\b[^>]*>/g) ?? []) assert.match(tag, /\bsrc="/, `${file}: ${tag}`);
    assert.doesNotMatch(html, /\son[a-z]+=|javascript:/i, file);
  }
});

test('the site runs under the policy with no violation, and the policy is enforced', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/`);
  await waitReady(page);
  await page.waitForTimeout(500);
  const canvases = await canvasReport(page);
  assert.ok(canvases.length > 0 && canvases.every((c) => c.drawn), JSON.stringify(canvases));
  assert.deepEqual(problems, [], 'no console error (a CSP violation is one), no page error');
  // Code that DevTools evaluates is exempt from the policy, so the probes run from a timer.
  const refused = await page.evaluate(() => new Promise((done) => {
    setTimeout('window.stringTimerRan = true', 0); // eval of a string: refused
    const s = document.createElement('script');
    s.textContent = 'window.inlineRan = true;';
    document.body.append(s); // an inline script: refused
    setTimeout(() => done({ stringTimerRan: window.stringTimerRan === true, inlineRan: window.inlineRan === true }), 200);
  }));
  assert.deepEqual(refused, { stringTimerRan: false, inlineRan: false });
  // Each refusal is reported once per policy in force: the header and the meta tag.
  assert.ok(problems.length >= 2, 'the refusals are reported');
  for (const p of problems) assert.match(p, /violates the following Content Security Policy/);
  for (const what of ['Evaluating a string', 'Executing inline script']) {
    assert.ok(problems.some((p) => p.includes(what)), `${what} reported`);
  }
  await context.close();
});

test('a request to another host is refused by the policy, and aborted and reported without it', async () => {
  const site1 = await openPage(site.browser, `${site.origin}/`);
  await waitReady(site1.page);
  const probe = (url) => fetch(url, { mode: 'no-cors' }).then(() => 'fetched', (e) => e.name);
  assert.equal(await site1.page.evaluate(probe, 'http://192.0.2.1/probe.json'), 'TypeError');
  assert.ok(site1.problems.some((p) => p.includes('violates') && p.includes('192.0.2.1')), 'the policy refused it');
  await site1.context.close();
  // A page with no policy: the harness itself aborts the request and records it.
  const bare = await openPage(site.browser, 'about:blank', { origin: site.origin });
  assert.equal(await bare.page.evaluate(probe, 'http://192.0.2.1/probe.json'), 'TypeError');
  assert.equal(bare.problems[0], 'request left the origin: http://192.0.2.1/probe.json');
  assert.deepEqual(offOriginRequests, ['http://192.0.2.1/probe.json'], 'recorded: startSite().close() fails on it');
  offOriginRequests.length = 0; // expected here; any other one would fail this file in after()
  await bare.context.close();
});
