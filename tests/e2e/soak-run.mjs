// Plays chapter 3 at the fastest speed and samples the page's memory (shared by the soak test
// and the soak benchmark): returns [{ t, tau, playing, stopped, wasm, heap }] every `every` s.
export async function soak(page, context, { seconds, every }) {
  const cdp = await context.newCDPSession(page);
  await page.evaluate(() => {
    const w = window.relativisticSprings.widget('3');
    w.set_param('speed', '1000');
    w.set_playing(true);
  });
  const samples = [];
  const start = Date.now();
  for (let t = every; t <= seconds; t += every) {
    await page.waitForTimeout(Math.max(0, start + t * 1000 - Date.now()));
    const s = await page.evaluate(() => {
      const w = window.relativisticSprings.widget('3');
      return { tau: w.tau(), playing: w.playing(), stopped: w.stopped_runs(), wasm: window.relativisticSprings.memoryBytes() };
    });
    const { usedSize } = await cdp.send('Runtime.getHeapUsage');
    samples.push({ t, ...s, heap: usedSize });
  }
  await cdp.detach();
  return samples;
}
