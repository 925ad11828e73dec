// Bootstrapping: load the wasm module and its page description (chapters, settings,
// readouts), build the navigation from it, show one chapter at a time, drive the active widget
// from requestAnimationFrame, keep the URL in step with the state, and map the keyboard.
import init, { Widget, core_steps_per_second, page_description, plots_left_out } from "../pkg/relativistic_springs.js";
import { chapterIds, parseQuery, restoreValues, toQuery, widgetState } from "./state.js";
import { startEmbed } from "./embed.js";
import { attachShare, menuChoices, showIgnored } from "./share.js";
import { buildControls, render, wireControls } from "./controls.js";
import { startTheme, themeInEffect, themeMenu } from "./theme.js";
import { applyUnits, startUnits, unitsMenu } from "./units.js";
import { wirePlots } from "./plots.js";
import { wireDrag } from "./drag.js";
import { sliceAfterFrame } from "./slices.js";

const widgets = new Map();          // chapter -> { widget, root }; each keeps its state while hidden
let active = null;                  // chapter shown now
let resumeOnVisible = false;
let embedded = false;               // ?embed=1: one widget, no navigation (see embed.js)
let linkIgnored = [];               // what the opening link asked for that the page ignored
let page = null;                    // the page description (Rust's page_description())
let theme = null;                   // the page's theme (www/theme.js): what was asked, if anything
let units = null;                   // the page's units (www/units.js)
let linkUnits = null;               // the units a link asked for, checked by the first widget
let linkView = null;                // { chapter, plots, controls }: what the opening link's widget shows
const reducedMotion = window.matchMedia("(prefers-reduced-motion: reduce)").matches;

function reportFailure(error) {
  const panel = document.getElementById("panic");
  if (!panel.textContent) panel.textContent = "The simulation stopped: " + String(error && error.message ? error.message : error);
  panel.hidden = false;
  console.error(error);
}

/** Creates the widget of `chapter` on first visit, applying `values` (from the URL) to it. */
function ensureWidget(chapter, values) {
  if (widgets.has(chapter)) return widgets.get(chapter);
  const root = document.querySelector(`[data-widget="${chapter}"]`);
  const described = page.chapters.find((c) => c.id === chapter);
  const view = linkView?.chapter === chapter ? linkView : { plots: "", controls: page.controlSets[0].name, xy: "" };
  root.append(document.getElementById("widget-template").content.cloneNode(true));
  buildControls(root, described, page, view.controls);
  if (view.plots) root.dataset.plots = view.plots; // the widget shows the plots a link names
  let widget;
  try {
    widget = new Widget(chapter, root);
  } catch (error) {
    // This chapter cannot run (its model is missing from this build, say): say so in place
    // of its widget and keep the rest of the page working.
    root.textContent = "This chapter's model cannot start: " + String(error && error.message ? error.message : error);
    root.classList.add("panic");
    widgets.set(chapter, null);
    return null;
  }
  widget.compute_apart(); // figures are computed between frames (www/slices.js)
  widget.set_theme(themeInEffect(theme.asked()));
  if (view.plots) linkIgnored.push(...[...plots_left_out(chapter, view.plots)].map(([value, reason]) => ({ name: "plots", value, reason })));
  if (view.xy) linkIgnored.push(...[...widget.set_xy(view.xy)].map(([value, reason]) => ({ name: "xy", value, reason })));
  if (linkUnits) linkIgnored.push(...unitsFromLink(widget));
  applyUnits(widget, units.current());
  const entry = { widget, root, controls: view.controls };
  widgets.set(chapter, entry);
  // What a link asked for and the widget refused is listed in the note (showIgnored): each
  // field keeps showing the value in use.
  const ignored = [...linkIgnored.splice(0), ...restoreValues(widget, values, described, page, menuChoices(root))];
  wireControls(root, widget, () => updateUrl("replace"));
  wireDrag(root, widget, () => updateUrl("replace"));
  wirePlots(root, widget, described, () => {
    render(root, widget); // a plot may have moved the cursor
    updateUrl("replace");
  });
  attachShare(root, widget, described, () => widgetState(chapter, widget, embedded, theme.asked(), units.current(), view.controls), embedded, page);
  showIgnored(root, ignored);
  if (!reducedMotion) widget.set_playing(true);
  render(root, widget);
  return entry;
}

/**
 * Takes the units the link asked for, checked by `widget`: a mass or spring constant it refuses
 * is left at 1 and listed (returned) with the widget's reason, like any ignored link value.
 */
function unitsFromLink(widget) {
  const ignored = [];
  let good = { system: linkUnits.system, mass: "", k: "" };
  for (const name of ["mass", "k"]) {
    if (!linkUnits[name]) continue;
    const trial = { ...good, [name]: linkUnits[name] };
    try {
      applyUnits(widget, trial);
      good = trial;
    } catch (error) {
      ignored.push({ name, value: linkUnits[name], reason: String(error.message ?? error) });
    }
  }
  units.choose(good, [widget]);
  linkUnits = null;
  return ignored;
}

/** The theme menu and the units switch, under the navigation. */
function displayMenus() {
  const menus = document.createElement("div");
  menus.className = "display-choices";
  const live = () => [...widgets.values()].filter(Boolean).map((entry) => entry.widget);
  menus.append(
    themeMenu(page.themes, theme, () => updateUrl("replace")),
    unitsMenu(page.units, units, (next) => {
      units.choose(next, live());
      updateUrl("replace");
    }),
  );
  return menus;
}

function updateUrl(mode) {
  if (!active) return;
  const entry = widgets.get(active);
  const asked = theme.asked();
  const query = toQuery(entry ? widgetState(active, entry.widget, embedded, asked, units.current(), entry.controls) : { chapter: active, embed: embedded, theme: asked, units: units.current(), values: {} });
  if (query === window.location.search) return;
  if (mode === "push") history.pushState(null, "", query);
  else history.replaceState(null, "", query);
}

/** Shows one chapter, pauses the others (their state is kept) and points the nav at it. */
function showChapter(chapter, values, mode) {
  for (const section of document.querySelectorAll("[data-chapter]")) {
    section.hidden = section.dataset.chapter !== chapter;
  }
  for (const link of document.querySelectorAll("[data-nav]")) {
    if (link.dataset.nav === chapter) link.setAttribute("aria-current", "page");
    else link.removeAttribute("aria-current");
  }
  if (active && active !== chapter && widgets.get(active)) {
    const { widget, root } = widgets.get(active);
    widget.set_playing(false);
    render(root, widget);
  }
  active = chapter;
  ensureWidget(chapter, values);
  updateUrl(mode);
}

/** Puts the scrub slider's thumb where the widget's cursor is. */
function loop(now) {
  if (widgets.get(active)) {
    const { widget, root } = widgets.get(active);
    try {
      widget.frame(now);
      render(root, widget);
      sliceAfterFrame(widget, reportFailure);
    } catch (error) {
      reportFailure(error);
      return; // a failed frame stops the loop instead of throwing sixty times a second
    }
  }
  requestAnimationFrame(loop);
}

// Keys the focused control uses itself: text fields, selects and sliders take arrows and
// space; a button takes space (it presses it) but not the arrows; a focused plot takes the
// arrows (its crosshair, see www/plots.js), and so does a focused scene handle (www/drag.js).
function ownsKey(target, key) {
  const control = key === " " ? "input, select, textarea, button" : "input, select, textarea, .layers, [data-handle]";
  return target.closest(control) !== null;
}

function onKey(event) {
  if (!widgets.get(active) || event.altKey || event.ctrlKey || event.metaKey) return;
  if (ownsKey(event.target, event.key)) return;
  const { widget, root } = widgets.get(active);
  if (event.key === " ") widget.press_play();
  else if (event.key === "ArrowRight") widget.step();
  else if (event.key === "ArrowLeft") widget.step_back();
  else return;
  event.preventDefault();
  render(root, widget);
}

function onVisibility() {
  if (!widgets.get(active)) return;
  const { widget, root } = widgets.get(active);
  if (document.hidden) {
    resumeOnVisible = widget.playing();
    widget.set_playing(false);
  } else if (resumeOnVisible) {
    widget.set_playing(true); // the widget resyncs its clock: no catch-up burst
    resumeOnVisible = false;
  }
  render(root, widget);
}

/** The chapters' links, from the page description. */
function buildNav(list) {
  for (const chapter of page.chapters) {
    const link = document.createElement("a");
    link.href = `?chapter=${encodeURIComponent(chapter.id)}`;
    link.dataset.nav = chapter.id;
    link.textContent = chapter.title;
    const item = document.createElement("li");
    item.append(link);
    list.append(item);
  }
}

async function main() {
  window.addEventListener("error", (event) => reportFailure(event.error || event.message));
  const wasm = await init();
  page = JSON.parse(page_description());
  buildNav(document.querySelector("nav .chapters"));
  const state = parseQuery(window.location.search, page);
  embedded = state.embed;
  linkIgnored = state.ignored;
  theme = startTheme(state.theme, (name) => {
    for (const entry of widgets.values()) entry?.widget.set_theme(name);
  });
  linkUnits = state.units;
  linkView = { chapter: state.chapter, ...state.view };
  units = startUnits(null);
  if (embedded) startEmbed(state.chapter);
  showChapter(state.chapter, state.values, "replace");
  if (!embedded) document.querySelector("nav").after(displayMenus());
  document.querySelector("nav").addEventListener("click", (event) => {
    const link = event.target.closest("[data-nav]");
    if (!link) return;
    event.preventDefault();
    showChapter(link.dataset.nav, {}, "push");
    document.getElementById("content").focus({ preventScroll: true });
  });
  window.addEventListener("popstate", () => {
    const next = parseQuery(window.location.search, page);
    if (chapterIds(page).includes(next.chapter)) showChapter(next.chapter, widgets.has(next.chapter) ? {} : next.values, "replace");
  });
  document.addEventListener("keydown", onKey);
  document.addEventListener("visibilitychange", onVisibility);
  requestAnimationFrame(loop);
  // A handle for the end-to-end tests and the benchmark (tests/e2e/bench-web.mjs): read only
  // what the page already shows; nothing on the page depends on it.
  window.relativisticSprings = {
    widget: (chapter) => widgets.get(chapter)?.widget ?? null,
    description: () => page,
    core_steps_per_second,
    memoryBytes: () => wasm.memory.buffer.byteLength, // the wasm linear memory (only grows)
  };
  document.body.dataset.ready = "1"; // the end-to-end tests wait for this
}

main().catch(reportFailure);
