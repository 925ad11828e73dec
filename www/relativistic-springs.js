// The inline widget for course notes: <relativistic-springs chapter="2" a="0.05"
// plots="position,energy" controls="basic" xy="x1,p1"></relativistic-springs>, placed by
// <script type="module" src="…/www/relativistic-springs.js"></script>, with no iframe.
//
// Each element draws one chapter's widget in its own shadow root, so the host page's CSS and
// the widget's do not mix. Everything is fetched relative to this script's own URL
// (import.meta.url), from the site that serves it: the wasm (by its glue, once for every
// element on the page: one module, one instance), the page description, the widget template
// and stylesheets of the site's index.html. The widget is the page's own code given a root
// node (controls.js, plots.js, drag.js take one); the settings an element's attributes name
// are checked by the widget as a link's are, and what it refused is listed in its note.
// One requestAnimationFrame loop drives every element, each element's frame and each slice of
// a long computation in a task of its own (www/slices.js; no Worker, which a script from
// another origin could not start).
import init, { Widget, page_description } from "../pkg/relativistic_springs.js";
import { buildControls, render, wireControls } from "./controls.js";
import { wirePlots } from "./plots.js";
import { wireDrag } from "./drag.js";
import { restoreValues } from "./state.js";
import { showIgnored } from "./share.js";
import { themeInEffect } from "./theme.js";
import { apart, sliceAfterFrame } from "./slices.js";

const site = new URL("..", import.meta.url); // the site's root: this file is in its www/
const live = new Set(); // the elements whose widgets are running
let shared = null; // what every element shares, loaded once (see `start`)

/**
 * The site's stylesheets for a shadow root: the page's `:root` rules (its colours, the themes
 * keyed on html[data-theme]) apply to the element itself instead.
 */
function forShadow(css) {
  return ":host { display: block; }\n" + css
    .replace(/:root:not\((\[[^\]]*\])\)/g, ":host(:not($1))")
    .replace(/:root(\[[^\]]*\])/g, ":host($1)")
    .replaceAll(":root", ":host");
}

/** The wasm, the page description, the widget template and one stylesheet for every element. */
function start() {
  shared ??= (async () => {
    await init(); // the glue fetches its .wasm beside itself, on this script's origin
    const page = JSON.parse(page_description());
    const html = await (await fetch(new URL("index.html", site))).text();
    const doc = new DOMParser().parseFromString(html, "text/html");
    const links = [...doc.querySelectorAll('link[rel="stylesheet"]')];
    const texts = await Promise.all(links.map(async (l) => (await fetch(new URL(l.getAttribute("href"), site))).text()));
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(forShadow(texts.join("\n")));
    return { page, template: doc.getElementById("widget-template"), sheet };
  })();
  return shared;
}

/** One frame of `element`'s widget at `now`, then a slice of its figure after it. */
function frameOf(element, now) {
  if (!live.has(element)) return; // taken off the page since the frame was asked for
  try {
    element.widget.frame(now);
    render(element.root, element.widget);
    sliceAfterFrame(element.widget, (error) => element.fail(error));
  } catch (error) {
    element.fail(error); // this widget stops; the others carry on
  }
}

/**
 * The first element's frame in the animation frame, every other one's in a task of its own
 * after it (www/slices.js): two widgets of figure 2.2 and the closing chapter drawn in one
 * task made it 51-76 ms long at 1x with 38-59 ms of CPU (the long-task e2e, load 2.7).
 */
function loop(now) {
  let first = true;
  for (const element of live) {
    if (first) frameOf(element, now);
    else apart(() => frameOf(element, now));
    first = false;
  }
  if (live.size) requestAnimationFrame(loop);
}

class RelativisticSprings extends HTMLElement {
  async connectedCallback() {
    if (this.shadowRoot) {
      this.resume();
      return;
    }
    const shadow = this.attachShadow({ mode: "open" });
    try {
      const { page, template, sheet } = await start();
      shadow.adoptedStyleSheets = [sheet];
      this.mount(shadow, page, template);
    } catch (error) {
      this.fail(error);
    }
  }

  /** Builds the widget of the element's chapter in `shadow`, with the attributes' settings. */
  mount(shadow, page, template) {
    const asked = this.getAttribute("chapter");
    const described = page.chapters.find((c) => c.id === asked) ?? page.chapters[0];
    const sets = page.controlSets.map((c) => c.name);
    const controls = sets.includes(this.getAttribute("controls")) ? this.getAttribute("controls") : sets[0];
    const root = document.createElement("div");
    root.className = "widget";
    root.dataset.widget = described.id;
    if (this.hasAttribute("plots")) root.dataset.plots = this.getAttribute("plots");
    root.append(document.importNode(template.content, true));
    shadow.append(root);
    buildControls(root, described, page, controls);
    const widget = new Widget(described.id, root);
    widget.compute_apart();
    widget.set_theme(themeInEffect(this.getAttribute("theme")));
    const ignored = [];
    if (asked !== null && asked !== described.id) ignored.push({ name: "chapter", value: asked, reason: `must be one of ${page.chapters.map((c) => c.id).join(", ")}` });
    if (this.hasAttribute("xy")) ignored.push(...[...widget.set_xy(this.getAttribute("xy"))].map(([value, reason]) => ({ name: "xy", value, reason })));
    const values = {};
    for (const name of described.settings) if (this.hasAttribute(name)) values[name] = this.getAttribute(name);
    ignored.push(...restoreValues(widget, values, described, page));
    wireControls(root, widget, () => {});
    wireDrag(root, widget, () => {});
    wirePlots(root, widget, described, () => render(root, widget));
    showIgnored(root, ignored, "of this element");
    this.root = root;
    this.widget = widget;
    if (!window.matchMedia("(prefers-reduced-motion: reduce)").matches) widget.set_playing(true);
    render(root, widget);
    this.resume();
  }

  /** Drives the widget from the shared animation loop. */
  resume() {
    if (!this.widget || live.has(this)) return;
    live.add(this);
    if (live.size === 1) requestAnimationFrame(loop);
  }

  /** Taken off the page: the widget pauses and leaves the loop (it resumes if put back). */
  disconnectedCallback() {
    live.delete(this);
    this.widget?.set_playing(false);
  }

  /** Says in place of the widget why it stopped. */
  fail(error) {
    live.delete(this);
    const note = document.createElement("p");
    note.className = "panic";
    note.setAttribute("role", "alert");
    note.textContent = "The simulation stopped: " + String(error && error.message ? error.message : error);
    (this.shadowRoot ?? this).append(note);
    console.error(error);
  }
}

if (!customElements.get("relativistic-springs")) customElements.define("relativistic-springs", RelativisticSprings);
