// Shared end-to-end test helpers: serve dist/ on 127.0.0.1, drive Debian's Chromium with
// playwright-core, and record everything a test must check on every page: console errors and
// warnings, uncaught exceptions, and requests that leave the origin.
import { chromium } from 'playwright-core';
import { mkdir } from 'node:fs/promises';
import { serve } from '../../scripts/serve.mjs';

export const SCREENSHOTS = 'target/e2e';

/** Every request that tried to leave its page's origin, in any test of this process. */
export const offOriginRequests = [];

const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

/** Starts the static server on a free port and the browser; `close()` stops both. */
export async function startSite(dir = 'dist', prefix = '/') {
  const server = await serve(dir, 0, prefix);
  const origin = `http://127.0.0.1:${server.address().port}`;
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  await mkdir(SCREENSHOTS, { recursive: true });
  return {
    origin,
    browser,
    /** Stops both; throws (failing the test file) if any page tried to leave its origin. */
    async close() {
      await browser.close();
      await new Promise((ok) => server.close(ok));
      if (offOriginRequests.length) throw new Error(`requests left the origin: ${offOriginRequests.join(', ')}`);
    },
  };
}

/**
 * Opens `url` in a new page and returns it with `problems`: every console error or warning,
 * page error and off-origin request seen so far. Any request to another host is aborted.
 */
export async function openPage(browser, url, { viewport = { width: 1200, height: 900 }, origin, deviceScaleFactor = 1 } = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor });
  const page = await context.newPage();
  const problems = [];
  const home = origin ?? new URL(url).origin;
  page.on('console', (msg) => {
    if (msg.type() === 'error' || msg.type() === 'warning') problems.push(`console ${msg.type()}: ${msg.text()}`);
  });
  page.on('pageerror', (err) => problems.push(`page error: ${err.message}`));
  await context.route('**/*', (route) => {
    const target = route.request().url();
    if (target.startsWith('data:') || target.startsWith('blob:') || target.startsWith(home + '/') || target === home) {
      return route.continue();
    }
    problems.push(`request left the origin: ${target}`);
    offOriginRequests.push(target);
    return route.abort();
  });
  await page.goto(url);
  return { page, problems, context };
}

/** Waits until the page's script has started the wasm module (it sets body[data-ready]). */
export async function waitReady(page, timeout = 20000) {
  await page.waitForSelector('body[data-ready]', { timeout });
}

/**
 * Waits until chapter `id`'s widget has computed its figure (a slice a frame, issue 12) and
 * drawn every plot of it (a frame redraws the axes of as many plots as it has time for).
 */
export async function waitComputed(page, id, timeout = 60000) {
  await page.waitForFunction((c) => {
    const w = window.relativisticSprings.widget(c);
    return !w.computing() && w.plots_waiting() === 0;
  }, id, { timeout, polling: 'raf' });
}

/**
 * For every visible canvas, whether its pixels are more than one colour.
 * Returns [{id, width, height, drawn}].
 */
export async function canvasReport(page) {
  return page.$$eval('canvas', (canvases) =>
    canvases
      .filter((c) => c.offsetParent !== null && c.width > 0 && c.height > 0)
      .map((c) => {
        const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let drawn = false;
        for (let i = 4; i < data.length && !drawn; i += 4) {
          if (data[i] !== data[0] || data[i + 1] !== data[1] || data[i + 2] !== data[2] || data[i + 3] !== data[3]) drawn = true;
        }
        return { id: c.id || c.className || '(canvas)', width: c.width, height: c.height, drawn };
      }),
  );
}
