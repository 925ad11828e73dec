// The page state and its query string, in one place: reading a link, writing one, and saying
// which parts of a link were ignored and why.
//
// state = { chapter: one of the page description's chapter ids, embed: boolean,
//           theme: one of the description's themes or null (follow the reader's preference),
//           units: null (nondimensional) or { system, mass, k } as the link gives them,
//           view: { plots: "" or the plots a link names, controls: a control set's name,
//                   xy: "" or the graph's axes a link names ("x1,p1": across, then up) },
//           values: { name: "string value", ... } }
// The widget (Rust) owns the meaning of every value: it parses and validates each one
// (widget.set_param throws an Error with a readable message) and says which of its settings
// differ from the defaults (widget.state_pairs()). The page description (Rust's
// page_description(), read once at start) names the chapters, the settings each one takes and
// the longest value a link may carry. This file only moves strings and collects what was
// refused. It never touches the DOM: the page shows `ignored` with textContent.

/** One part of a link that was not used: { name, value, reason }. */
function ignoredItem(name, value, reason) {
  return { name, value, reason };
}

/** The chapter ids of the page description `page`, in reading order. */
export function chapterIds(page) {
  return page.chapters.map((c) => c.id);
}

/**
 * Reads a state from a query string such as "?chapter=2&a=0.05&embed=1", against the page
 * description `page`. Returns { chapter, embed, theme, units, view, values, ignored,
 * unknownChapter }: `units` is null or { system, mass, k } (strings; the widget checks mass
 * and k); `view` is what a compact embed shows (the widget checks the plot names); `values`
 * holds every other parameter as given (the widget validates them, see restoreValues);
 * `ignored` lists what was refused here (an unknown chapter, a bad embed flag, a repeated or
 * overlong parameter).
 */
export function parseQuery(search, page) {
  const chapters = chapterIds(page);
  const first = page.chapters[0];
  const query = new URLSearchParams(search);
  const ignored = [];
  const values = {};
  const seen = new Set();
  let chapter = first.id;
  let embed = false;
  let theme = null;
  let unitsAsked = null; // what the link says of the units, field by field
  let unknownChapter = null;
  const view = { plots: "", controls: page.controlSets[0].name, xy: "" };
  const controlSets = page.controlSets.map((c) => c.name);
  for (const [name, value] of query) {
    if (seen.has(name)) {
      ignored.push(ignoredItem(name, value, "given more than once; the first value is used"));
      continue;
    }
    seen.add(name);
    if (name === "chapter") {
      if (chapters.includes(value)) chapter = value;
      else {
        unknownChapter = value;
        ignored.push(ignoredItem(name, value, `must be one of ${chapters.join(", ")}; showing the ${first.title.toLowerCase()}`));
      }
    } else if (name === "embed") {
      if (value === "1" || value === "0") embed = value === "1";
      else ignored.push(ignoredItem(name, value, "must be 1 (embedded widget) or 0"));
    } else if (name === "theme") {
      if (page.themes.includes(value)) theme = value;
      else ignored.push(ignoredItem(name, value, `must be one of ${page.themes.join(", ")}; following the system's light or dark setting`));
    } else if (name === "units") {
      if (page.units.includes(value)) unitsAsked = { ...unitsAsked, system: value };
      else ignored.push(ignoredItem(name, value, `must be one of ${page.units.join(", ")}; showing nondimensional values`));
    } else if (name === "controls") {
      if (controlSets.includes(value)) view.controls = value;
      else ignored.push(ignoredItem(name, value, `must be one of ${controlSets.join(", ")}; showing every control`));
    } else if (name === "plots" && value.length <= 4 * page.maxValueChars) {
      view.plots = value; // the widget keeps the names of its chapter's plots (Widget::new reads them from its root)
    } else if (name === "xy" && value.length <= page.maxValueChars) {
      view.xy = value; // the widget checks the names against its chapter's columns (widget.set_xy)
    } else if ((name === "mass" || name === "k") && value.length <= page.maxValueChars) {
      unitsAsked = { ...unitsAsked, [name]: value };
    } else if (value.length > page.maxValueChars) {
      ignored.push(ignoredItem(name, value, `longer than ${page.maxValueChars} characters`));
    } else {
      values[name] = value;
    }
  }
  const units = unitsAsked && { system: "natural", mass: "", k: "", ...unitsAsked };
  return { chapter, embed, theme, units, view, values, ignored, unknownChapter };
}

/**
 * Writes a state as a relative query string ("?chapter=...&...", plus "&embed=1" if embedded and
 * "&theme=..." if a theme was asked for, "&units=si&mass=...&k=..." for SI units, "&plots=..."
 * and "&controls=..." for a widget that shows less than all of it, "&xy=..." for the graph's
 * axes when not the chapter's own).
 */
export function toQuery(state) {
  const query = new URLSearchParams();
  query.set("chapter", state.chapter);
  for (const [name, value] of Object.entries(state.values)) query.set(name, value);
  if (state.view?.plots) query.set("plots", state.view.plots);
  if (state.view?.controls && state.view.controls !== "full") query.set("controls", state.view.controls);
  if (state.view?.xy) query.set("xy", state.view.xy);
  if (state.embed) query.set("embed", "1");
  if (state.theme) query.set("theme", state.theme);
  if (state.units?.system === "si") {
    query.set("units", "si");
    for (const name of ["mass", "k"]) if (state.units[name]) query.set(name, state.units[name]);
  }
  return "?" + query.toString();
}

/** The absolute link to `state` from the page at `href` (the location, by default). */
export function linkTo(state, href = window.location.href) {
  const url = new URL(href);
  url.search = toQuery(state);
  url.hash = "";
  return url.href;
}

/**
 * The state of one chapter's widget, read back from the widget itself (and the page's theme,
 * units and the widget's control set).
 */
export function widgetState(chapter, widget, embed = false, theme = null, units = null, controls = "full") {
  const values = {};
  for (const [name, value] of widget.state_pairs()) values[name] = value;
  return { chapter, embed, theme, units, view: { plots: widget.plots_value(), controls, xy: widget.xy_value() }, values };
}

/**
 * Applies a link's `values` to a fresh widget of `chapter` (its entry in the page description
 * `page`): the presets first (a preset sets several values), then the rest in the link's
 * order, each validated by the widget. Returns what was refused, as
 * [{ name, value, reason, control }] where `control` says whether the chapter has a control of
 * that name (so the page can also show the reason beside it). `offered(name)` may return the
 * only values a control can show (a menu's options): others are refused, since the control
 * would not show the state.
 */
export function restoreValues(widget, values, chapter, page, offered = () => null) {
  const known = chapter.settings;
  const presets = new Set(page.settings.filter((s) => s.input === "preset-buttons").map((s) => s.name));
  const names = Object.keys(values);
  const order = [...names.filter((n) => presets.has(n)), ...names.filter((n) => !presets.has(n))];
  const ignored = [];
  const refused = [];
  for (const name of order) {
    const value = values[name];
    if (!known.includes(name)) {
      ignored.push({ ...ignoredItem(name, value, `not a setting of this chapter (it has ${known.join(", ")})`), control: false });
      continue;
    }
    const choices = offered(name);
    if (choices && !choices.includes(value)) {
      // The widget might take it, but the control could not show it: the state would be hidden.
      ignored.push({ ...ignoredItem(name, value, `the page offers ${choices.join(", ")}`), control: false });
      continue;
    }
    try {
      widget.set_param(name, value);
    } catch (err) {
      refused.push({ name, slot: ignored.length });
      ignored.push(null); // kept in the link's order, filled in below if it stays refused
    }
  }
  // A value may need one given after it (more beads need the smaller step that follows them):
  // each refused value is tried once more, after all the others.
  for (const { name, slot } of refused) {
    const value = values[name];
    try {
      widget.set_param(name, value);
    } catch (err) {
      const reason = String(err && err.message ? err.message : err);
      // The widget's refusal is a whole sentence about the field (what was wrong, what is allowed).
      ignored[slot] = { ...ignoredItem(name, value, reason), control: !presets.has(name), sentence: true };
    }
  }
  return ignored.filter((item) => item !== null);
}

/** One line of text for an ignored item, safe to show with textContent (never as HTML). */
export function describeIgnored(item) {
  const shown = item.value.length > 40 ? `${item.value.slice(0, 40)}…` : item.value;
  // The widget's messages are sentences that name the field and the refused text already.
  if (item.sentence) return item.reason;
  return `${item.name} = "${shown}": ${item.reason}`;
}
