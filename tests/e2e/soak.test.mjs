// A bounded soak of the page's memory (issue 12, point 4): chapter 3 played at the fastest
// speed (1000 τ per second) for a shortened while. The run must still be running at the end
// (not stopped at a history cap), and the page's memory — the wasm linear memory (it only
// grows: its high-water mark) plus the JS heap (Runtime.getHeapUsage) — must stay under
// 128 MB and stop growing once the traces are full. The full 90 s run, with its figures, is
// tests/e2e/soak-bench.mjs (BENCHMARKS.md).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { startSite, openPage, waitReady } from './harness.mjs';
import { soak } from './soak-run.mjs';

let site;
before(async () => { site = await startSite(); });
after(async () => { await site?.close(); });

const MB = 1 << 20;

test('chapter 3 at 1000 τ per second keeps running in bounded memory', async () => {
  const { page, problems, context } = await openPage(site.browser, `${site.origin}/?chapter=3`);
  await waitReady(page);
  const samples = await soak(page, context, { seconds: 12, every: 2 });
  const last = samples.at(-1);
  const total = (s) => s.wasm + s.heap;
  console.log(samples.map((s) => `t = ${s.t} s: τ = ${s.tau.toFixed(0)}, wasm ${(s.wasm / MB).toFixed(1)} MB, heap ${(s.heap / MB).toFixed(1)} MB`).join('\n'));
  assert.ok(last.playing && last.stopped === 0, `still running at τ = ${last.tau}`);
  assert.ok(last.tau > 1000, `it went far: τ = ${last.tau}`);
  for (const s of samples) assert.ok(total(s) < 128 * MB, `under 128 MB at ${s.t} s: ${total(s) / MB} MB`);
  // Bounded: over the second half the wasm memory grows by less than a tenth.
  const half = samples[Math.floor(samples.length / 2)];
  assert.ok(last.wasm <= 1.1 * half.wasm, `wasm ${half.wasm} -> ${last.wasm} bytes`);
  assert.deepEqual(problems.filter((p) => !p.includes('willReadFrequently')), []);
  await context.close();
});
