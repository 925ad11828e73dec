// Embed mode (?embed=1): the page shows one chapter's widget without navigation or prose, fits
// the width of its iframe, and tells the parent page its height with postMessage so the
// iframe can size itself (www/embed-host.js does that on the parent's side). Also the iframe
// snippet the "Embed" button shows.

/** The message type the parent page listens for. */
export const HEIGHT_MESSAGE = "relativistic-springs:height";

/** Switches the page to embed mode for `chapter` and starts reporting its height. */
export function startEmbed(chapter) {
  document.documentElement.classList.add("embed");
  document.documentElement.dataset.embedChapter = chapter;
  if (window.parent === window) return; // opened on its own: nothing to report to
  let last = 0;
  const report = () => {
    // The document's own height, not the iframe's: html has height auto in embed mode.
    const height = Math.ceil(document.documentElement.getBoundingClientRect().height);
    if (height === last) return;
    last = height;
    window.parent.postMessage({ type: HEIGHT_MESSAGE, chapter, height }, "*");
  };
  new ResizeObserver(report).observe(document.body);
  report();
}

/** The width (CSS px) at which the Embed dialog measures a widget's height. */
export const MEASURE_WIDTH = 800;

let stopMeasuring = () => {}; // ends the measurement under way, if any

/**
 * Loads `embedUrl` (an embed link on this site) in a frame off screen, `MEASURE_WIDTH` px wide,
 * and resolves to the height its widget reports once it has stopped changing, or null if it
 * says nothing within 15 s or a newer measurement replaces it. The frame is removed either way.
 */
export function measureEmbed(embedUrl) {
  stopMeasuring();
  return new Promise((resolve) => {
    const frame = document.createElement("iframe");
    frame.setAttribute("aria-hidden", "true");
    frame.tabIndex = -1;
    frame.className = "embed-measure";
    frame.style.cssText = `position: fixed; left: -${2 * MEASURE_WIDTH}px; top: 0; width: ${MEASURE_WIDTH}px; height: 600px; border: 0; opacity: 0; pointer-events: none;`;
    let height = null;
    let quiet = 0;
    const done = () => {
      stopMeasuring = () => {};
      window.removeEventListener("message", onMessage);
      clearTimeout(quiet);
      clearTimeout(limit);
      frame.remove();
      resolve(height);
    };
    const onMessage = (event) => {
      if (event.source !== frame.contentWindow || event.data?.type !== HEIGHT_MESSAGE) return;
      height = Math.ceil(Number(event.data.height));
      clearTimeout(quiet);
      quiet = setTimeout(done, 700); // the widget settles within a few frames once drawn
    };
    const limit = setTimeout(done, 15000);
    stopMeasuring = () => {
      height = null;
      done();
    };
    window.addEventListener("message", onMessage);
    frame.src = embedUrl;
    document.body.append(frame);
  });
}

/** Escapes text for an HTML attribute value in double quotes (the snippet is shown as text). */
function attr(text) {
  return text.replace(/&/g, "&amp;").replace(/"/g, "&quot;").replace(/</g, "&lt;");
}

/**
 * The HTML a teacher pastes into course notes: an iframe showing `embedUrl` (an absolute link
 * with embed=1), `height` px tall to start with, and (unless `withHostScript` is false: the
 * single file has no www/ beside it) the optional script that resizes it.
 * (No HTML comment in it: this text is inlined in the single file's script, where "<!--" is not
 * allowed.)
 */
export function embedSnippet(embedUrl, height, title, withHostScript = true) {
  const frame = `<iframe src="${attr(embedUrl)}" title="${attr(title)}" loading="lazy"\n`
    + `  style="width: 100%; height: ${Math.round(height)}px; border: 0;"></iframe>`;
  if (!withHostScript) return frame;
  const host = new URL("www/embed-host.js", new URL(".", embedUrl)).href;
  return `${frame}\n<script src="${attr(host)}" defer></script>`;
}
