// What a long task is made of: opens the page, clicks one preset (or does one action), and
// records a Chromium trace (CDP Tracing) of the seconds after it; prints each main-thread task
// over a threshold with its wall time, its thread (CPU) time and what it spent it on, and the
// time widget.frame and render took inside the page (performance.now). Not a test.
//   node tests/e2e/longtasks-trace.mjs [chapter] [preset index|csv|png|param|reset] [rate] [ms]
import { startSite, openPage, waitReady } from './harness.mjs';

const [chapter = 'delayed', action = '0', rate = '1', ms = '3000'] = process.argv.slice(2);
const THRESHOLD = Number(process.env.THRESHOLD ?? 30);
const W = `[data-widget="${chapter}"]`;
/** Trace events that only wrap others. */
const WRAPPERS = new Set(['ThreadControllerImpl::RunTask', 'RunTask', 'ProxyMain::BeginMainFrame', 'WebFrameWidgetImpl::BeginMainFrame',
  'Blink.Animate.UpdateTime', 'PageAnimator::serviceScriptedAnimations', 'FrameRequestCallbackCollection::ExecuteFrameCallbacks',
  'AsyncTask Run', 'Receive mojo message']);

const site = await startSite();
try {
  const { page, context } = await openPage(site.browser, `${site.origin}/`, { viewport: { width: 1366, height: 900 } });
  await waitReady(page);
  await page.evaluate((id) => document.querySelector(`nav [data-nav="${id}"]`).click(), chapter);
  await page.waitForTimeout(1500);
  // Times the widget's frame and the controls' render from inside the page.
  await page.evaluate((id) => {
    const w = window.relativisticSprings.widget(id);
    const proto = Object.getPrototypeOf(w);
    window.frameTimes = [];
    const frame = proto.frame;
    proto.frame = function (now) {
      const t = performance.now();
      const r = frame.call(this, now);
      window.frameTimes.push(performance.now() - t);
      return r;
    };
  }, chapter);
  if (action === 'param' || action === 'csv' || action === 'png' || action === 'reset') {
    await page.evaluate((s) => document.querySelectorAll(s)[0].click(), `${W} .presets button`);
    await page.waitForFunction((id) => !window.relativisticSprings.widget(id).computing(), chapter, { timeout: 120000 });
    await page.waitForTimeout(500);
  }
  const cdp = await context.newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: Number(rate) });
  const events = [];
  cdp.on('Tracing.dataCollected', (e) => events.push(...e.value));
  const done = new Promise((ok) => cdp.once('Tracing.tracingComplete', ok));
  await cdp.send('Tracing.start', {
    categories: process.env.CATS ?? 'devtools.timeline,disabled-by-default-devtools.timeline,toplevel',
    transferMode: 'ReportEvents',
  });
  await page.evaluate(() => { window.frameTimes.length = 0; });
  await page.evaluate(([a, w]) => {
    if (a === 'csv') document.querySelector(`${w} [data-share="csv"]`).click();
    else if (a === 'png') document.querySelector(`${w} [data-export="png"]`).click();
    else if (a === 'reset') document.querySelector(`${w} [data-action="reset"]`).click();
    else if (a === 'param') {
      const input = document.querySelector(`${w} [data-param="a"]`);
      input.value = '0.4';
      input.dispatchEvent(new Event('change', { bubbles: true }));
    } else document.querySelectorAll(`${w} .presets button`)[Number(a)].click();
  }, [action, W]);
  await page.waitForTimeout(Number(ms));
  const frames = await page.evaluate(() => window.frameTimes);
  await cdp.send('Tracing.end');
  await done;
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });

  const main = events.find((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain' &&
    events.some((f) => f.pid === e.pid && f.name === 'FunctionCall'));
  const onMain = events.filter((e) => e.pid === main.pid && e.tid === main.tid && e.ph === 'X');
  const tasks = onMain.filter((e) => e.name === 'ThreadControllerImpl::RunTask' || e.name === 'RunTask');
  const top = tasks.filter((t) => !tasks.some((u) => u !== t && u.ts <= t.ts && u.ts + u.dur >= t.ts + t.dur && u.dur > t.dur));
  const long = top.filter((t) => t.dur / 1000 > THRESHOLD);
  const sorted = frames.slice().sort((a, b) => a - b);
  const q = (p) => sorted[Math.min(sorted.length - 1, Math.floor(p * sorted.length))]?.toFixed(1);
  console.log(`${chapter} ${action} at ${rate}x: ${top.length} tasks, ${long.length} over ${THRESHOLD} ms; widget.frame ms: n=${frames.length} median ${q(0.5)} p90 ${q(0.9)} max ${q(1)}`);
  if (process.env.EACH) {
    // Every event of that name on the main thread, with its size when it has one.
    const each = onMain.filter((e) => e.name === process.env.EACH).slice(0, 60);
    console.log(`${process.env.EACH}: ${each.map((e) => (e.dur / 1000).toFixed(2)).join(' ')}`);
  }
  if (process.env.INVALIDATIONS) {
    // What dirtied the layout and style (needs the invalidationTracking category).
    const by = new Map();
    for (const e of events) {
      if (!/InvalidationTracking/.test(e.name)) continue;
      const d = e.args?.data ?? {};
      const k = `${e.name} ${d.nodeName ?? ''} ${d.reason ?? d.invalidationSet ?? ''}`;
      by.set(k, (by.get(k) ?? 0) + 1);
    }
    console.log([...by].sort((a, b) => b[1] - a[1]).slice(0, 30).map(([k, n]) => `  ${n} ${k}`).join('\n'));
  }
  const stat = (xs) => {
    const v = xs.slice().sort((a, b) => a - b);
    const at = (p) => (v[Math.min(v.length - 1, Math.floor(p * v.length))] ?? 0).toFixed(1);
    return `p50 ${at(0.5)} p90 ${at(0.9)} max ${at(1)}`;
  };
  const busy = top.filter((t) => t.dur > 10000);
  console.log(`  tasks over 10 ms: ${busy.length}; wall ${stat(busy.map((t) => t.dur / 1000))}; cpu ${stat(busy.map((t) => (t.tdur ?? 0) / 1000))}`);
  if (process.env.SUMMARY) {
    // Mean time per busy task (over 10 ms) of each phase of a frame, over every such task.
    const phases = ['FunctionCall', 'UpdateLayoutTree', 'Layout', 'PrePaint', 'Paint', 'Commit',
      'Canvas2DResourceProvider::ProduceCanvasResource', 'UpdateLayer', 'MinorGC', 'MajorGC'];
    const sums = new Map(phases.map((p) => [p, 0]));
    for (const t of busy) {
      for (const e of onMain) {
        if (sums.has(e.name) && e.ts >= t.ts && e.ts + e.dur <= t.ts + t.dur) sums.set(e.name, sums.get(e.name) + e.dur / 1000);
      }
    }
    console.log(`  mean ms per busy task: ${[...sums].map(([k, v]) => `${k.replace(/^Canvas2DResourceProvider::/, '')} ${(v / Math.max(1, busy.length)).toFixed(1)}`).join(', ')}`);
  }
  for (const t of process.env.QUIET ? [] : long) {
    const inside = onMain.filter((e) => e !== t && e.ts >= t.ts && e.ts + e.dur <= t.ts + t.dur);
    const by = new Map();
    for (const e of inside) by.set(e.name, (by.get(e.name) ?? 0) + e.dur / 1000);
    const parts = [...by].filter(([k, v]) => v >= Number(process.env.MIN_PART ?? 2) && !WRAPPERS.has(k)).sort((a, b) => b[1] - a[1]).slice(0, Number(process.env.PARTS ?? 9))
      .map(([k, v]) => `${k} ${v.toFixed(1)}`);
    console.log(`  task ${(t.dur / 1000).toFixed(1)} ms (cpu ${((t.tdur ?? 0) / 1000).toFixed(1)}): ${parts.join(', ')}`);
  }
  if (process.env.OTHER_THREADS && long.length) {
    // What the renderer's other threads did during the longest task.
    const t = long.reduce((a, b) => (b.dur > a.dur ? b : a));
    const names = new Map(events.filter((e) => e.name === 'thread_name').map((e) => [`${e.pid}:${e.tid}`, e.args.name]));
    const by = new Map();
    for (const e of events) {
      if (e.pid !== main.pid || e.tid === main.tid || e.ph !== 'X' || e.ts < t.ts || e.ts > t.ts + t.dur) continue;
      const k = `${names.get(`${e.pid}:${e.tid}`) ?? e.tid} ${e.name}`;
      by.set(k, (by.get(k) ?? 0) + e.dur / 1000);
    }
    console.log([...by].filter(([, v]) => v >= 1).sort((a, b) => b[1] - a[1]).slice(0, 25).map(([k, v]) => `    ${k} ${v.toFixed(1)}`).join('\n'));
  }
  await context.close();
} finally {
  await site.close();
}
