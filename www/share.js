// The "Share and export" bar of a widget (Copy link, Embed, CSV), the PNG/SVG buttons under each
// plot, and the note listing what a link asked for that was ignored. Everything from a URL is
// shown with textContent or as a form value, never as HTML.
import { describeIgnored, linkTo } from "./state.js";
import { embedSnippet, measureEmbed, MEASURE_WIDTH } from "./embed.js";
import { csvBlob, download, fileName, pngBlob, svgBlob } from "./export.js";

function el(tag, props = {}, children = []) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(props)) {
    if (key === "text") node.textContent = value;
    else if (key in node && typeof value !== "string") node[key] = value;
    else node.setAttribute(key, value);
  }
  node.append(...children);
  return node;
}

function say(bar, message) {
  bar.querySelector("[data-share-status]").textContent = message;
}

/** For restoreValues: the values a menu (select) of the widget in `root` offers, or null. */
export function menuChoices(root) {
  return (name) => {
    const menu = root.querySelector(`select[data-param="${CSS.escape(name)}"]`);
    return menu ? [...menu.options].map((o) => o.value) : null;
  };
}

/**
 * Shows the parts of a link that were ignored, with why, at the top of `root` (a widget).
 * `ignored` is [{ name, value, reason }]; nothing is shown when it is empty. `where` says what
 * held them ("in the link", or "of this element" for an inline widget's attributes).
 */
export function showIgnored(root, ignored, where = "in the link") {
  root.querySelector(".url-note")?.remove();
  if (!ignored.length) return;
  const list = el("ul", {}, ignored.map((item) => el("li", { "data-ignored": item.name, text: describeIgnored(item) })));
  const close = el("button", { type: "button", class: "url-note-close", text: "Dismiss" });
  const note = el("div", { class: "url-note", role: "status" }, [
    el("p", { text: ignored.length === 1 ? `One setting ${where} was ignored:` : `${ignored.length} settings ${where} were ignored:` }),
    list, close,
  ]);
  close.addEventListener("click", () => note.remove());
  root.prepend(note);
}

async function copyText(text) {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false; // no clipboard (permissions, an old browser): the text is shown to copy by hand
  }
}

/** Fills `field` (a read-only input or textarea) with `text`, copies it, and says so. */
async function offer(bar, field, text, what) {
  field.value = text;
  field.hidden = false;
  field.closest("[data-share-panel]")?.removeAttribute("hidden");
  const copied = await copyText(text);
  field.select();
  say(bar, copied ? `${what} copied to the clipboard.` : `Select and copy the ${what.toLowerCase()} below.`);
}

/** The menu of runs to export: the runs shown then the kept runs, refilled whenever they change. */
function runPicker() {
  return el("select", { "data-share": "run", "aria-label": "Run to export as CSV" });
}

function fillPicker(picker, labels) {
  const now = [...picker.options].map((o) => o.textContent);
  if (now.length === labels.length && now.every((t, i) => t === labels[i])) return;
  const keep = Math.min(Number(picker.value) || 0, labels.length - 1);
  picker.replaceChildren(...labels.map((label, i) => el("option", { value: String(i), text: label })));
  picker.value = String(Math.max(0, keep));
}

/**
 * The Embed dialog's choices: which of the chapter's plots the embedded widget shows and
 * whether it has every control or the basic ones, with the height they come to.
 */
function embedOptions(chapter, page) {
  const plots = chapter.plots.map((p) => el("label", { class: "embed-plot" }, [
    el("input", { type: "checkbox", checked: true, "data-embed-plot": p.name }), ` ${p.name}`,
  ]));
  const basic = page.controlSets.find((c) => c.keeps);
  // The controls it keeps, by their labels where they are settings ("Amplitude a").
  const named = (name) => (page.settings.find((s) => s.name === name)?.label ?? name).toLowerCase();
  const controls = basic ? [el("label", {}, [
    el("input", { type: "checkbox", "data-embed-controls": basic.name }),
    ` Basic controls only (${basic.keeps.map(named).join(", ")})`,
  ])] : [];
  return el("fieldset", { class: "embed-options" }, [
    el("legend", { text: "What the embedded widget shows" }),
    el("div", { class: "embed-plots", role: "group", "aria-label": "Plots" }, [el("span", { text: "Plots:" }), ...plots]),
    ...controls,
    el("p", { class: "embed-height", "data-embed-height": "", role: "status" }),
  ]);
}

/** The plots and control set the Embed dialog's choices ask for (empty plots: all of them). */
function chosenView(panel) {
  const boxes = [...panel.querySelectorAll("[data-embed-plot]")];
  const ticked = boxes.filter((b) => b.checked).map((b) => b.dataset.embedPlot);
  const basic = panel.querySelector("[data-embed-controls]");
  return {
    plots: ticked.length === boxes.length || ticked.length === 0 ? "" : ticked.join(","),
    controls: basic?.checked ? basic.dataset.embedControls : "full",
  };
}

function buildBar(embedded, chapter, page) {
  const bar = el("div", { class: "share", role: "group", "aria-label": "Share and export" });
  if (!embedded) {
    bar.append(el("button", { type: "button", "data-share": "link", text: "Copy link" }));
    // An iframe needs a hosted page: a file opened from disk cannot be embedded elsewhere.
    if (window.location.protocol !== "file:") {
      bar.append(el("button", { type: "button", "data-share": "embed", text: "Embed", "aria-expanded": "false" }));
    }
  } else {
    // In an iframe: a way out to the whole page (its href is set when clicked, see below).
    bar.append(el("a", { href: ".", target: "_blank", rel: "noopener", "data-share": "full", text: "Open the full page ↗" }));
  }
  bar.append(el("button", { type: "button", "data-share": "csv", text: "Download CSV" }));
  bar.append(el("span", { class: "share-status", "data-share-status": "", role: "status" }));
  const link = el("input", { type: "text", readOnly: true, "data-share-field": "link", "aria-label": "Link to this state", hidden: true });
  const snippet = el("textarea", { readOnly: true, rows: 5, "data-share-field": "embed", "aria-label": "Embed snippet (HTML)" });
  const panel = el("div", { class: "share-panel", "data-share-panel": "", hidden: true }, [
    ...(embedded ? [] : [embedOptions(chapter, page)]),
    el("p", { text: "Paste this into your course notes (any page that allows iframes). The script line is optional: it lets the frame take the height of the widget." }), snippet,
  ]);
  bar.append(link, panel);
  return bar;
}

/** Adds PNG and SVG buttons under every plot of the widget in `root` (chapter: its page description entry). */
function addPlotButtons(root, widget, chapter) {
  const names = widget.export_plot_names();
  root.querySelectorAll(".plots figure").forEach((figure, i) => {
    const buttons = el("span", { class: "plot-export", role: "group", "aria-label": `Export the ${names[i]} plot` }, [
      el("button", { type: "button", "data-export": "png", "data-plot": String(i), text: "PNG" }),
      el("button", { type: "button", "data-export": "svg", "data-plot": String(i), text: "SVG" }),
    ]);
    figure.append(buttons);
  });
  root.addEventListener("click", async (event) => {
    const button = event.target.closest("[data-export]");
    if (!button || !root.contains(button)) return;
    const i = Number(button.dataset.plot);
    const figure = button.closest("figure");
    // One group of stacked canvases (axes, series) per panel, side by side.
    const panels = [...figure.querySelectorAll(".layers")].map((layers) => [...layers.querySelectorAll("canvas")]);
    const width = panels.reduce((sum, p) => sum + p[0].getBoundingClientRect().width, 0);
    const { height } = panels[0][0].getBoundingClientRect();
    if (button.dataset.export === "png") {
      download(await pngBlob(widget, i, width, height), fileName(chapter, names[i], "png"));
    } else {
      download(svgBlob(widget, i, width, height), fileName(chapter, names[i], "svg"));
    }
  });
}

/**
 * Adds the share and export controls to the widget in `root` of `chapter` (its entry in the
 * page description). `current()` returns the state to link to (the page's, read from the
 * widget); `embedded` leaves out Copy link and Embed; `page` is the page description.
 */
export function attachShare(root, widget, chapter, current, embedded, page) {
  const bar = buildBar(embedded, chapter, page);
  const picker = runPicker();
  bar.querySelector('[data-share="csv"]').before(picker);
  fillPicker(picker, widget.export_run_labels());
  // The widget's snapshot names the runs shown and the kept runs after them (the CSV's order).
  root.addEventListener("snapshot", (event) => fillPicker(picker, [...event.detail.runs, ...event.detail.kept].map((r) => r.label)));
  const controls = root.querySelector(".controls");
  if (controls) controls.after(bar);
  else root.append(bar);
  addPlotButtons(root, widget, chapter);
  // The snippet for the dialog's choices: at once with the height of the widget on this page,
  // then with the height measured in a hidden frame of the chosen widget (www/embed.js).
  let measuring = 0;
  const showSnippet = async (copy) => {
    const panel = bar.querySelector("[data-share-panel]");
    const now = current();
    const state = { ...now, embed: true, view: { ...now.view, ...chosenView(panel) } }; // the graph's axes go along
    const url = linkTo(state);
    const title = `Relativistic Springs: ${document.querySelector(`#h-${chapter.id}`)?.textContent ?? chapter.title}`;
    const hosted = !document.documentElement.hasAttribute("data-single-file");
    const field = bar.querySelector('[data-share-field="embed"]');
    const fill = (height) => embedSnippet(url, height, title, hosted);
    if (copy) await offer(bar, field, fill(root.getBoundingClientRect().height + 24), "Embed snippet");
    else field.value = fill(root.getBoundingClientRect().height + 24);
    const heightNote = panel.querySelector("[data-embed-height]");
    const ticket = ++measuring;
    delete heightNote.dataset.height;
    heightNote.textContent = `Measuring the height at ${MEASURE_WIDTH} px wide…`;
    const height = await measureEmbed(url);
    if (ticket !== measuring) return; // the choices changed meanwhile
    if (height === null) {
      heightNote.textContent = "The height could not be measured; the script line fits the frame to its widget.";
      return;
    }
    heightNote.dataset.height = String(height);
    heightNote.textContent = `Height: ${height} px at ${MEASURE_WIDTH} px wide (the script line fits the frame at other widths).`;
    field.value = fill(height);
  };
  bar.addEventListener("change", (event) => {
    if (event.target.closest(".embed-options")) showSnippet(false);
  });
  bar.addEventListener("click", (event) => {
    const action = event.target.closest("[data-share]")?.dataset.share;
    if (action === "full") {
      event.target.closest("a").href = linkTo({ ...current(), embed: false });
    } else if (action === "link") {
      offer(bar, bar.querySelector('[data-share-field="link"]'), linkTo({ ...current(), embed: false }), "Link");
    } else if (action === "embed") {
      const button = event.target.closest("button");
      const panel = bar.querySelector("[data-share-panel]");
      const open = panel.hidden;
      panel.hidden = !open;
      button.setAttribute("aria-expanded", String(open));
      if (open) showSnippet(true);
    } else if (action === "csv") {
      const run = Number(picker.value) || 0;
      const labels = widget.export_run_labels();
      csvBlob(widget, run).then((blob) => download(blob, fileName(chapter, labels.length > 1 ? labels[run] : "run", "csv")));
    }
  });
  return bar;
}
