// The soak benchmark (issue 12, point 4): chapter 3 at 1000 τ per second for 90 s, the page's
// memory every 10 s (wasm linear memory, JS heap). `make dist` first; run with
// `node tests/e2e/soak-bench.mjs`. The figures are in BENCHMARKS.md.
import { startSite, openPage, waitReady } from './harness.mjs';
import { soak } from './soak-run.mjs';

const MB = 1 << 20;
const site = await startSite();
try {
  const { page, context } = await openPage(site.browser, `${site.origin}/?chapter=3`);
  await waitReady(page);
  const samples = await soak(page, context, { seconds: 90, every: 10 });
  console.log('t (s)  tau      playing  wasm (MB)  JS heap (MB)  total (MB)');
  for (const s of samples) {
    console.log(`${String(s.t).padStart(5)}  ${s.tau.toFixed(0).padStart(7)}  ${String(s.playing).padEnd(7)}  ${(s.wasm / MB).toFixed(1).padStart(9)}  ${(s.heap / MB).toFixed(1).padStart(12)}  ${((s.wasm + s.heap) / MB).toFixed(1).padStart(10)}`);
  }
  await context.close();
} finally {
  await site.close();
}
