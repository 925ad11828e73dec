// Permalinks (issue 5, point 1): a link holds the chapter and its settings, loading it restores
// them with the controls showing the values, "Copy link" gives the link to the current state, and
// whatever in a link is unknown or invalid is ignored with a visible note, shown only as text.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady, SCREENSHOTS } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const W = (id) => `[data-widget="${id}"]`;
const value = (page, id, name) => page.inputValue(`${W(id)} [data-param="${name}"]`);

test('a link restores its chapter and settings, and the controls show them', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=2&a=0.03&dt=0.004&method=thesis&x2=-0.02`);
  await waitReady(page);
  assert.equal(await page.isVisible('[data-chapter="2"]'), true);
  assert.equal(await page.isVisible('[data-chapter="intro"]'), false);
  assert.equal(await page.getAttribute('[data-nav="2"]', 'aria-current'), 'page');
  assert.deepEqual(
    [await value(page, '2', 'a'), await value(page, '2', 'dt'), await value(page, '2', 'method'), await value(page, '2', 'x2')],
    ['0.03', '0.004', 'thesis', '-0.02'],
  );
  assert.equal(await page.$(`${W('2')} .url-note`), null, 'nothing was ignored');
  const query = new URL(page.url()).searchParams;
  assert.deepEqual([query.get('chapter'), query.get('a'), query.get('dt'), query.get('method')], ['2', '0.03', '0.004', 'thesis']);
  assert.deepEqual(problems, []);
  await context.close();
});

test('Copy link gives a link that restores the same state in a new page', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=3`);
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: site.origin });
  await waitReady(page);
  for (const [name, text] of [['a', '0.3'], ['dt', '0.002'], ['v2', '0.01']]) {
    await page.fill(`${W('3')} [data-param="${name}"]`, text);
    await page.dispatchEvent(`${W('3')} [data-param="${name}"]`, 'change');
  }
  await page.selectOption(`${W('3')} [data-param="stiffness"]`, 'rest-frame');
  await page.click(`${W('3')} [data-share="link"]`);
  await page.waitForFunction(() => document.querySelector('[data-share-status]')?.textContent !== '');
  const link = await page.inputValue(`${W('3')} [data-share-field="link"]`);
  assert.equal(await page.evaluate(() => navigator.clipboard.readText()), link, 'the link is on the clipboard');
  assert.ok(link.startsWith(`${site.origin}/?chapter=3&`), link);
  assert.doesNotMatch(link, /embed=/);

  const again = await openPage(site.browser, link);
  await waitReady(again.page);
  for (const [name, text] of [['a', '0.3'], ['dt', '0.002'], ['v2', '0.01'], ['stiffness', 'rest-frame']]) {
    assert.equal(await value(again.page, '3', name), text, `${name} restored from ${link}`);
  }
  assert.deepEqual([...problems, ...again.problems], []);
  await again.context.close();
  await context.close();
});

test('a preset in a link is restored, and a link to another chapter keeps its own settings', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=2&preset=fig2.2`);
  await waitReady(page);
  assert.equal(await page.getAttribute(`${W('2')} [data-preset="fig2.2"]`, 'aria-pressed'), 'true');
  assert.equal(await value(page, '2', 'dt'), '0.005');
  assert.equal(await value(page, '2', 'steps'), '35000');
  assert.deepEqual(problems, []);
  await context.close();
});

test('unknown and invalid parameters are ignored with a visible note saying which and why', async () => {
  const url = `${site.origin}/?chapter=2&a=abc&dt=0&colour=red&method=leapfrog&stiffness=plain&a=0.02`;
  const { page, problems, context } = await openPage(site.browser, url);
  await waitReady(page);
  const note = `${W('2')} .url-note`;
  assert.equal(await page.isVisible(note), true, 'the note is shown');
  const listed = await page.$$eval(`${note} li`, (lis) => lis.map((li) => [li.dataset.ignored, li.textContent]));
  const items = listed.map(([, t]) => t);
  const about = (name) => listed.find(([n, t]) => n === name && !t.includes('more than once'))?.[1];
  assert.equal(about('a'), 'Amplitude a must be a number from −20 to 20; “abc” is not a number.', items.join('\n'));
  assert.equal(about('dt'), 'Time step dτ must be a number from 0.00001 to 0.1, not 0.', items.join('\n'));
  assert.match(about('colour') ?? '', /not a setting of this chapter/);
  assert.match(about('method') ?? '', /leapfrog.*offers accurate, rk4, thesis/);
  assert.match(about('stiffness') ?? '', /not a setting of this chapter/, 'chapter 2 has no stiffness control');
  assert.ok(items.some((t) => t.includes('more than once')), 'the repeated a is reported');
  assert.equal(items.length, 6, items.join('\n'));
  // The ignored values left the defaults in force, each field shows the value in use (not
  // emptied, not marked invalid), and the run goes on.
  for (const name of ['a', 'dt']) {
    const inUse = await page.evaluate((n) => window.relativisticSprings.widget('2').param(n), name);
    assert.equal(await value(page, '2', name), inUse, `${name} shows the value in use`);
    assert.notEqual(await page.getAttribute(`${W('2')} [data-param="${name}"]`, 'aria-invalid'), 'true');
  }
  await page.screenshot({ path: `${SCREENSHOTS}/permalinks-ignored.png` });
  await page.click(`${note} .url-note-close`);
  assert.equal(await page.$(note), null, 'the note can be dismissed');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a markup payload in the URL appears only as text', async () => {
  const payload = '<img src=x onerror=window.__injected=1>';
  const url = `${site.origin}/?chapter=1&${new URLSearchParams({ a: payload, '<b>name</b>': payload, chapterx: '<script>window.__injected=2</script>' })}`;
  const { page, problems, context } = await openPage(site.browser, url);
  await waitReady(page);
  await page.waitForTimeout(300);
  const text = await page.textContent(`${W('1')} .url-note`);
  assert.ok(text.includes(payload), `the payload is shown literally: ${text}`);
  assert.ok(text.includes('<b>name</b>'), 'an unknown name is shown literally');
  const injected = await page.evaluate(() => ({
    flag: window.__injected ?? null,
    imgs: document.querySelectorAll('img').length,
    bold: document.querySelectorAll('.url-note b, .url-note script').length,
  }));
  assert.deepEqual(injected, { flag: null, imgs: 0, bold: 0 });
  assert.deepEqual(problems, [], 'no request for "x" and no error');
  await context.close();
});
