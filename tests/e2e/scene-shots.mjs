// Screenshots for looking at the scene and the display themes (not a test): every chapter, run
// for a while, at 1366x900 and 390x844 (deviceScaleFactor 3), in the light, dark and projector
// themes, saved to target/scene-shots/. Usage: node tests/e2e/scene-shots.mjs [chapter ...]
//   env THEMES="light dark" SIZES="desktop" to narrow it; PRESET=1 loads each chapter's preset.
import { mkdir } from 'node:fs/promises';
import { startSite, waitReady } from './harness.mjs';

const OUT = 'target/scene-shots';
const CHAPTERS = process.argv.slice(2).length ? process.argv.slice(2) : ['intro', '1', '2', '3', 'closing'];
const THEMES = (process.env.THEMES ?? 'light dark projector').split(' ');
const SIZES = {
  desktop: { viewport: { width: 1366, height: 900 }, deviceScaleFactor: 1 },
  phone: { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true },
};
const sizes = (process.env.SIZES ?? 'desktop phone').split(' ');
const PRESETS = { intro: 'fig0.2', 1: 'fig1.1', 2: 'fig2.2', 3: 'fig3.2', closing: 'all0.5' };

await mkdir(OUT, { recursive: true });
const site = await startSite();
try {
  for (const size of sizes) {
    for (const theme of THEMES) {
      const context = await site.browser.newContext(SIZES[size]);
      const page = await context.newPage();
      for (const chapter of CHAPTERS) {
        const preset = process.env.PRESET ? `&preset=${PRESETS[chapter]}` : '';
        await page.goto(`${site.origin}/?chapter=${chapter}&theme=${theme}${preset}`);
        await waitReady(page);
        // Let it play a few seconds of simulated time, then pause so the picture is still.
        await page.waitForTimeout(Number(process.env.PLAY_MS ?? 2500));
        await page.evaluate((c) => window.relativisticSprings.widget(c)?.set_playing(false), chapter);
        await page.waitForTimeout(200);
        const name = `${OUT}/${chapter}-${size}-${theme}${preset ? '-preset' : ''}.png`;
        const scene = await page.$(`[data-widget="${chapter}"] canvas.scene`);
        await page.screenshot({ path: name, fullPage: true });
        await scene.screenshot({ path: name.replace('.png', '-scene.png') });
        // The widget from its controls down, one screen and a half tall: small enough to look at.
        const box = await page.$eval(`[data-widget="${chapter}"]`, (w) => {
          const r = w.getBoundingClientRect();
          return { x: 0, y: r.top + window.scrollY, width: document.documentElement.clientWidth, height: r.height };
        });
        const viewport = SIZES[size].viewport;
        box.height = Math.min(box.height, Math.round(1.5 * viewport.height));
        await page.screenshot({ path: name.replace('.png', '-widget.png'), fullPage: true, clip: box });
        console.log(name);
      }
      await context.close();
    }
  }
} finally {
  await site.close();
}
