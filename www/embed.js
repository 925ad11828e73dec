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
