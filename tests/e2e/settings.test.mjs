// The page's controls are the core's settings (issue 8, point 5): the page builds its
// navigation, controls and readouts from the description Rust exports (page_description()),
// so every control it offers is a setting the core knows, and every setting of a chapter has
// its control. Checked on the built page, chapter by chapter.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady } from './harness.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

test('every control the page offers is a setting the core takes, and every setting has one', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/`);
  await waitReady(page);
  const chapters = await page.evaluate(() => window.relativisticSprings.description().chapters.map((c) => c.id));
  assert.ok(chapters.length >= 5, `the description names the chapters (${chapters})`);
  const nav = await page.$$eval('nav [data-nav]', (links) => links.map((l) => l.dataset.nav));
  assert.deepEqual(nav, chapters, 'the navigation is the description\'s chapters');
  for (const id of chapters) {
    await page.click(`nav [data-nav="${id}"]`);
    const report = await page.evaluate((chapter) => {
      const handle = window.relativisticSprings;
      const described = handle.description().chapters.find((c) => c.id === chapter);
      const widget = handle.widget(chapter);
      const root = document.querySelector(`[data-widget="${chapter}"]`);
      const controls = [...root.querySelectorAll('[data-param]')].map((e) => e.dataset.param);
      const refused = [];
      for (const name of controls) {
        try {
          widget.set_param(name, widget.param(name)); // the core parses its own text back
        } catch (err) {
          refused.push(`${name}: ${err.message}`);
        }
      }
      const readouts = [...new Set([...root.querySelectorAll('[data-readout]')].map((e) => e.dataset.readout))];
      const described_readouts = handle.description().readouts.map((r) => r.name);
      return { controls, settings: described.settings, refused, readouts, described_readouts };
    }, id);
    for (const name of report.controls) {
      assert.ok(report.settings.includes(name), `chapter ${id} offers ${name}, which its description does not name`);
    }
    assert.deepEqual(report.refused, [], `chapter ${id}: the core takes every offered setting`);
    const withControls = report.settings.filter((n) => n !== 'preset');
    assert.deepEqual([...report.controls].sort(), [...withControls].sort(), `chapter ${id}: one control per setting`);
    // One run shows its list, several a table: either way described readouts only, and the
    // time, energy change, both periods and the top speed always.
    for (const name of report.readouts) {
      assert.ok(report.described_readouts.includes(name), `chapter ${id} shows readout ${name}, which the description does not name`);
    }
    for (const name of ['tau', 'denergy', 'period', 'exact', 'vmax']) {
      assert.ok(report.readouts.includes(name), `chapter ${id} shows ${name}`);
    }
  }
  assert.deepEqual(problems.filter((p) => !p.includes('willReadFrequently')), []);
  await context.close();
});
