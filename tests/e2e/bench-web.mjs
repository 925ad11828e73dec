// The page's benchmark in headless Chromium on the release build in dist/ (`make bench-web`;
// a script that prints figures, not a test). It measures:
//  1. per-frame script time of the busiest chapter (3: seven live plots, two runs) with every
//     plot 800 CSS px wide and 10^6 steps recorded per run: median, p95, max over 300 frames;
//     with everything the plots offer on (a crosshair on every time plot, the log scale on every
//     plot that has one, a zoomed position plot); then figure 2.2 (three runs) in its panels,
//     21 panels in all, playing through its recording with the same on;
//     then chapter 4's two models (the chain of 256 beads) playing live at 20 τ per second, its
//     frames called back to back and then paced by the page's own animation loop;
//  2. figure 2.2 recomputed (three runs of 35 000 steps) when a control changes, plus the
//     first frame that shows it;
//  3. the core's steps per second in wasm on the native benchmark's workloads;
//  4. the .wasm size, raw and gzipped.
import { readFile } from 'node:fs/promises';
import { gzipSync } from 'node:zlib';
import { startSite, openPage, waitReady } from './harness.mjs';

const RECORDED = 1_000_000;
const FRAMES = 300;
const BUSY = process.env.BENCH_CHAPTER ?? '3'; // the chapter with the most plots and runs

const site = await startSite();
const open = async (chapter) => {
  const { page, context } = await openPage(site.browser, `${site.origin}/?chapter=${chapter}`, {
    viewport: { width: 1000, height: 900 },
  });
  await waitReady(page);
  await page.addStyleTag({ content: '.plots { grid-template-columns: 800px !important; }' });
  return { page, context };
};

try {
  // 1. Busiest chapter, all plots at 800 px, 10^6 recorded steps per run, every plot tool on;
  //    then figure 2.2 in panels.
  const frameTimes = async (page, { chapter, preset, recorded }) => page.evaluate(async ({ chapter, preset, recorded, frames }) => {
    const w = window.relativisticSprings.widget(chapter);
    w.set_playing(false);
    if (preset) w.load_preset(preset);
    // The recorded workload is 10^6 fixed RK4 steps, as before "accurate" became adaptive (10^6
    // adaptive steps of the growing chapter 3 run would take it to tau ~ 1e31).
    else w.set_param('method', 'rk4');
    const start = performance.now();
    for (let done = 0; done < recorded; done += 50_000) w.advance(50_000);
    const advanceMs = performance.now() - start;
    // A preset's figure is computed a slice a frame (issue 12): those frames are timed on
    // their own (a slice of the computation and the drawing of what it has reached), and the
    // playback through the recording once it is computed.
    const computing = [];
    for (let k = 0; w.computing(); k += 1) {
      const t0 = performance.now();
      w.compute_slice(); // the page computes between frames (www/slices.js), then draws
      w.frame(0);
      computing.push(performance.now() - t0);
    }
    computing.sort((a, b) => a - b);
    // Every plot drawn (a frame redraws the axes of as many plots as its budget allows).
    for (let k = 0; k < 100; k += 1) {
      w.frame(0);
      if (w.plots_waiting() === 0) break;
    }
    const widths = [...document.querySelectorAll(`[data-chapter="${chapter}"] .plots canvas.axes`)].map((c) => c.clientWidth);
    // Everything on: the log scale where offered, a crosshair on every time plot (in the
    // middle of its first panel), the position plot zoomed in by half.
    const figures = [...document.querySelectorAll(`[data-chapter="${chapter}"] figure[data-plot-index]`)];
    for (const f of figures) {
      const plot = Number(f.dataset.plotIndex);
      if (f.querySelector('[data-plot-action="log"]')) w.toggle_log(plot);
      const layers = f.querySelector('.layers');
      if (f.querySelector('[data-plot-action="reset"]')) w.plot_hover(plot, 0, layers.clientWidth / 2, layers.clientHeight / 2);
    }
    w.plot_zoom(0, 0, figures[0].querySelector('.layers').clientWidth / 2, 100, 0.5);
    if (preset) w.scrub(0); // (which pauses: play after it)
    w.set_playing(true);
    const panels = document.querySelectorAll(`[data-chapter="${chapter}"] .layers`).length;
    const times = [];
    let t = 0;
    w.frame(t);
    for (let i = 0; i < frames; i += 1) {
      t += 1000 / 60;
      const t0 = performance.now();
      w.frame(t);
      times.push(performance.now() - t0);
    }
    w.set_playing(false);
    times.sort((a, b) => a - b);
    const q = (p) => times[Math.min(times.length - 1, Math.floor(p * times.length))];
    const cq = (p) => computing[Math.min(computing.length - 1, Math.floor(p * computing.length))] ?? 0;
    return {
      advanceMs, steps: w.head_steps(), runs: w.run_count(), panels, widths, p50: q(0.5), p95: q(0.95), max: times[times.length - 1],
      computing: { frames: computing.length, p50: cq(0.5), p95: cq(0.95), max: cq(1) },
    };
  }, { chapter, preset, recorded, frames: FRAMES });
  {
    const { page, context } = await open(BUSY);
    const result = await frameTimes(page, { chapter: BUSY, preset: null, recorded: RECORDED });
    console.log(`chapter ${BUSY} (${result.runs} runs, ${result.panels} panels, plots ${[...new Set(result.widths)].join('/')} px wide, ${result.steps} steps recorded per run; recording took ${(result.advanceMs / 1000).toFixed(1)} s; crosshairs, log scales and a zoom on)`);
    console.log(`  per-frame script time over ${FRAMES} frames: median ${result.p50.toFixed(2)} ms, p95 ${result.p95.toFixed(2)} ms, max ${result.max.toFixed(2)} ms (target p95 < 8 ms)`);
    await page.screenshot({ path: `target/e2e/bench-chapter-${BUSY}.png`, fullPage: true });
    await context.close();
  }
  {
    const { page, context } = await open('2');
    const result = await frameTimes(page, { chapter: '2', preset: 'fig2.2', recorded: 0 });
    const c = result.computing;
    console.log(`figure 2.2 computed a slice a frame: ${c.frames} frames, each a slice of computing (web::frame_budget) and the drawing of what it reached: median ${c.p50.toFixed(2)} ms, p95 ${c.p95.toFixed(2)} ms, max ${c.max.toFixed(2)} ms`);
    console.log(`figure 2.2 in panels (${result.runs} runs, ${result.panels} panels, ${result.steps} steps each, playing through the recording; crosshairs, log scales and a zoom on)`);
    console.log(`  per-frame script time over ${FRAMES} frames: median ${result.p50.toFixed(2)} ms, p95 ${result.p95.toFixed(2)} ms, max ${result.max.toFixed(2)} ms (target p95 < 8 ms)`);
    await context.close();
  }

  // 1b. Chapter 4 (issue 13, point 6): model R beside the chain of 256 beads, playing live at
  //     20 τ per second from the chapter's release (L = 0.5, dt = 0.001: about 333 steps of
  //     each run per frame), every plot at 800 px: the frame budget of the other chapters,
  //     and whether the simulation kept up (the time reached against what the clock asked).
  {
    const { page, context } = await open('4');
    const result = await page.evaluate(({ frames }) => {
      const w = window.relativisticSprings.widget('4');
      w.set_playing(false);
      w.set_param('N', '256');
      w.set_param('speed', '20');
      w.set_playing(true);
      let t = 0;
      w.frame(t);
      const times = [];
      for (let i = 0; i < frames; i += 1) {
        t += 1000 / 60;
        const t0 = performance.now();
        w.frame(t);
        times.push(performance.now() - t0);
      }
      w.set_playing(false);
      times.sort((a, b) => a - b);
      const q = (p) => times[Math.min(times.length - 1, Math.floor(p * times.length))];
      return { tau: w.tau(), asked: (frames / 60) * 20, L: w.param('L'), dt: w.param('dt'), runs: w.run_count(), p50: q(0.5), p95: q(0.95), max: times[times.length - 1] };
    }, { frames: FRAMES });
    console.log(`chapter 4 (${result.runs} runs: model R and the chain, N = 256, L = ${result.L}, dt = ${result.dt}, live at 20 τ/s, plots 800 px wide)`);
    console.log(`  per-frame script time over ${FRAMES} frames: median ${result.p50.toFixed(2)} ms, p95 ${result.p95.toFixed(2)} ms, max ${result.max.toFixed(2)} ms (target p95 < 8 ms); reached τ = ${result.tau.toFixed(2)} of ${result.asked.toFixed(2)} asked`);
    await page.screenshot({ path: 'target/e2e/bench-chapter-4.png', fullPage: true });
    await context.close();
  }

  // 1c. Chapter 4 again, paced by the page's own requestAnimationFrame loop instead of frames
  //     called back to back: each frame's canvases are painted before the next (called back to
  //     back, the browser defers their painting and charges a few frames with all of it, the
  //     200-300 ms maxima of 1b). The widget's frame() is wrapped to time each call the loop makes.
  {
    const { page, context } = await open('4');
    const result = await page.evaluate(async ({ frames }) => {
      const w = window.relativisticSprings.widget('4');
      w.set_playing(false);
      w.set_param('N', '256');
      w.set_param('speed', '20');
      const times = [];
      const frame = w.frame;
      w.frame = function timed(t) {
        const t0 = performance.now();
        frame.call(this, t);
        times.push(performance.now() - t0);
      };
      w.set_playing(true);
      const start = performance.now();
      while (times.length < frames) await new Promise((ok) => requestAnimationFrame(ok));
      const seconds = (performance.now() - start) / 1000;
      w.set_playing(false);
      delete w.frame;
      times.sort((a, b) => a - b);
      const q = (p) => times[Math.min(times.length - 1, Math.floor(p * times.length))];
      return { tau: w.tau(), asked: seconds * 20, seconds, p50: q(0.5), p95: q(0.95), max: times[times.length - 1], over: times.filter((t) => t > 8).length };
    }, { frames: FRAMES });
    console.log(`chapter 4 in the page's own animation loop (${FRAMES} frames in ${result.seconds.toFixed(2)} s)`);
    console.log(`  per-frame script time: median ${result.p50.toFixed(2)} ms, p95 ${result.p95.toFixed(2)} ms, max ${result.max.toFixed(2)} ms, ${result.over} frames over 8 ms (target p95 < 8 ms); reached τ = ${result.tau.toFixed(2)} of ${result.asked.toFixed(2)} asked`);
    await context.close();
  }

  // 2. Figure 2.2: three runs of 35 000 steps, recomputed when a control changes.
  {
    const { page, context } = await open('2');
    const result = await page.evaluate(() => {
      const w = window.relativisticSprings.widget('2');
      w.set_playing(false);
      w.load_preset('fig2.2');
      w.frame(performance.now());
      const compute = [];
      const total = [];
      for (let i = 0; i < 7; i += 1) {
        const t0 = performance.now();
        w.set_param('dt', '0.005'); // a control moved: the three runs are recomputed
        const t1 = performance.now();
        w.compute_slice(); // as the page does after a frame (www/slices.js)
        w.frame(performance.now()); // and drawn, axes and all
        const t2 = performance.now();
        compute.push(t1 - t0);
        total.push(t2 - t0);
      }
      const median = (xs) => xs.sort((a, b) => a - b)[Math.floor(xs.length / 2)];
      return { runs: w.run_count(), steps: w.param('steps'), compute: median(compute), total: median(total), worst: Math.max(...total) };
    });
    console.log(`figure 2.2 (${result.runs} runs x ${result.steps} steps, thesis scheme): recompute ${result.compute.toFixed(1)} ms, with the first frame drawn ${result.total.toFixed(1)} ms (medians of 7; worst ${result.worst.toFixed(1)} ms; target < 50 ms)`);
    await context.close();
  }

  // 3. The core's steps per second in wasm, on the native benchmark's workloads.
  {
    const { page, context } = await open('intro');
    const rows = await page.evaluate(() => {
      const bench = window.relativisticSprings.core_steps_per_second;
      const cases = [
        ['classical', 'accurate', 1.0, 0.001, 1_000_000],
        ['relativistic', 'accurate', 1.0, 0.001, 1_000_000],
        ['relativistic', 'rk4', 1.0, 0.001, 1_000_000],
        ['delayed', 'accurate', 0.001, 0.005, 35_000],
        ['delayed', 'thesis', 0.001, 0.005, 35_000],
        ['combined', 'accurate', 0.5, 0.001, 30_000],
        ['combined', 'thesis', 0.5, 0.001, 30_000],
      ];
      return cases.map(([model, method, a, dt, steps]) => {
        try {
          return [model, method, bench(model, method, a, dt, steps, 3)];
        } catch (e) {
          return [model, method, String(e.message || e)];
        }
      });
    });
    console.log('core steps per second in wasm (best of 3; compare `make bench` natively):');
    for (const [model, method, rate] of rows) {
      console.log(`  ${model.padEnd(13)} ${method.padEnd(9)} ${typeof rate === 'number' ? (rate / 1e6).toFixed(2) + ' M steps/s' : rate}`);
    }
    await context.close();
  }

  // 4. The .wasm size.
  const wasm = await readFile('dist/pkg/relativistic_springs_bg.wasm');
  console.log(`wasm: ${wasm.length} bytes, ${gzipSync(wasm, { level: 9 }).length} gzipped (target <= 256000)`);
} finally {
  await site.close();
}
