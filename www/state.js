// The page state and its query string, in one place: reading a link, writing one, and saying
// which parts of a link were ignored and why.
//
// state = { chapter: "intro" | "1" | "2" | "3" | "closing", embed: boolean,
//           values: { name: "string value", ... } }
// The widget (Rust) owns the meaning of every value: it parses and validates each one
// (widget.set_param throws an Error with a readable message) and says which of its settings
// differ from the defaults (widget.state_pairs()). This file only moves strings and collects
// what was refused. It never touches the DOM: the page shows `ignored` with textContent.

export const CHAPTERS = ["intro", "1", "2", "3", "closing"];

/** Settings every chapter's widget has besides its parameter fields (widget.fields()). */
const ALWAYS = ["preset", "speed"];
/** Longest value a link may carry for one setting; longer ones are garbage, not numbers. */
const MAX_VALUE_CHARS = 64;

/** One part of a link that was not used: { name, value, reason }. */
function ignoredItem(name, value, reason) {
  return { name, value, reason };
}

/**
 * Reads a state from a query string such as "?chapter=2&a=0.05&embed=1".
 * Returns { chapter, embed, values, ignored, unknownChapter }: `values` holds every other
 * parameter as given (the widget validates them, see restoreValues); `ignored` lists what was
 * refused here (an unknown chapter, a bad embed flag, a repeated or overlong parameter).
 */
export function parseQuery(search) {
  const query = new URLSearchParams(search);
  const ignored = [];
  const values = {};
  const seen = new Set();
  let chapter = "intro";
  let embed = false;
  let unknownChapter = null;
  for (const [name, value] of query) {
    if (seen.has(name)) {
      ignored.push(ignoredItem(name, value, "given more than once; the first value is used"));
      continue;
    }
    seen.add(name);
    if (name === "chapter") {
      if (CHAPTERS.includes(value)) chapter = value;
      else {
        unknownChapter = value;
        ignored.push(ignoredItem(name, value, `must be one of ${CHAPTERS.join(", ")}; showing the introduction`));
      }
    } else if (name === "embed") {
      if (value === "1" || value === "0") embed = value === "1";
      else ignored.push(ignoredItem(name, value, "must be 1 (embedded widget) or 0"));
    } else if (value.length > MAX_VALUE_CHARS) {
      ignored.push(ignoredItem(name, value, `longer than ${MAX_VALUE_CHARS} characters`));
    } else {
      values[name] = value;
    }
  }
  return { chapter, embed, values, ignored, unknownChapter };
}

/** Writes a state as a relative query string ("?chapter=...&...", plus "&embed=1" if embedded). */
export function toQuery(state) {
  const query = new URLSearchParams();
  query.set("chapter", state.chapter);
  for (const [name, value] of Object.entries(state.values)) query.set(name, value);
  if (state.embed) query.set("embed", "1");
  return "?" + query.toString();
}

/** The absolute link to `state` from the page at `href` (the location, by default). */
export function linkTo(state, href = window.location.href) {
  const url = new URL(href);
  url.search = toQuery(state);
  url.hash = "";
  return url.href;
}

/** The state of one chapter's widget, read back from the widget itself. */
export function widgetState(chapter, widget, embed = false) {
  const values = {};
  for (const [name, value] of widget.state_pairs()) values[name] = value;
  return { chapter, embed, values };
}

/** The names a chapter's widget takes from a link: its fields, its presets, the speed. */
export function settingNames(widget) {
  return [...widget.fields().split(" ").filter(Boolean), ...ALWAYS];
}

/**
 * Applies a link's `values` to a fresh widget: the preset first (it sets several values),
 * then the rest, each validated by the widget. Returns what was refused, as
 * [{ name, value, reason, control }] where `control` says whether the chapter has a control of
 * that name (so the page can also show the reason beside it). `offered(name)` may return the
 * only values a control can show (a menu's options): others are refused, since the control
 * would not show the state.
 */
export function restoreValues(widget, values, offered = () => null) {
  const known = settingNames(widget);
  const names = Object.keys(values);
  const order = [...names.filter((n) => n === "preset"), ...names.filter((n) => n !== "preset")];
  const ignored = [];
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
      const reason = String(err && err.message ? err.message : err);
      ignored.push({ ...ignoredItem(name, value, reason), control: name !== "preset" });
    }
  }
  return ignored;
}

/** One line of text for an ignored item, safe to show with textContent (never as HTML). */
export function describeIgnored(item) {
  const shown = item.value.length > 40 ? `${item.value.slice(0, 40)}…` : item.value;
  // The widget's messages already start with the name and value ("dt = 0: must be ...").
  if (item.reason.startsWith(`${item.name} =`)) return item.reason;
  return `${item.name} = "${shown}": ${item.reason}`;
}
