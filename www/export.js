// Export of what a widget shows: the run as CSV (the columns of `springs simulate`) and each
// plot as PNG or SVG (the chart code of the canvas, drawn afresh at print resolution).
// The data comes from the widget (Rust); this file only names files and hands them over.

/** Saves `blob` as a download called `name` (no network: a blob: URL, revoked afterwards). */
export function download(blob, name) {
  const url = URL.createObjectURL(blob);
  const link = document.createElement("a");
  link.href = url;
  link.download = name;
  link.hidden = true;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/**
 * A file name for `what` of `chapter` (its entry in the page description, whose `file` part
 * names it), e.g. "relativistic-springs-ch2-position.svg".
 */
export function fileName(chapter, what, ext) {
  const part = chapter.file;
  const slug = String(what).toLowerCase().replace(/[^a-z0-9.]+/g, "-").replace(/^-+|-+$/g, "");
  return `relativistic-springs-${part}${slug ? `-${slug}` : ""}.${ext}`;
}

/** Rows of the first part of a CSV; later parts are sized to take about PART_MS each. */
const FIRST_PART_ROWS = 2000;
const PART_MS = 8;

/** The exports under way, one after another (a widget writes one CSV at a time). */
let queue = Promise.resolve();

/**
 * The CSV of run `run` of `widget` as it is now, resolving to a Blob: written in parts with a
 * task between them, so that a long recording never blocks the page (issue 12).
 */
export function csvBlob(widget, run) {
  const job = queue.then(() => csvParts(widget, run));
  queue = job.catch(() => {});
  return job;
}

async function csvParts(widget, run) {
  widget.export_csv_start(run);
  const parts = [];
  let rows = FIRST_PART_ROWS;
  for (;;) {
    const start = performance.now();
    const part = widget.export_csv_part(rows);
    if (part === undefined) break;
    parts.push(part);
    const ms = performance.now() - start;
    rows = Math.max(100, Math.min(1_000_000, Math.round((rows * PART_MS) / Math.max(ms, 0.5))));
    await new Promise((resolve) => setTimeout(resolve, 0));
  }
  return new Blob(parts, { type: "text/csv;charset=utf-8" });
}

/** Plot `plot` of `widget` as an SVG document of the size it has on the page. */
export function svgBlob(widget, plot, width, height) {
  const svg = widget.export_svg(plot, Math.max(200, Math.round(width)), Math.max(150, Math.round(height)));
  return new Blob([svg], { type: "image/svg+xml" });
}

/**
 * Plot `plot` of `widget` as a PNG blob for slides: its panels side by side, `width` × `height`
 * CSS px, drawn afresh by the chart code at widget.export_png_scale() device pixels per CSS
 * pixel (at least 2, the screen's ratio when higher), in the page's theme and units.
 */
export function pngBlob(widget, plot, width, height) {
  const out = document.createElement("canvas");
  widget.export_png(plot, out, width, height);
  return new Promise((resolve, reject) => {
    out.toBlob((blob) => (blob ? resolve(blob) : reject(new Error("the plot could not be encoded as PNG"))), "image/png");
  });
}
