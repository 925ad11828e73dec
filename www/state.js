// The page state as one plain object, and its query-string form.
// state = { chapter: "intro" | "1" | "2" | "3" | "closing", values: { name: "string value", ... } }
// The widget (Rust) owns the meaning of every value: it parses and validates them, and it says which
// of its settings differ from the defaults (widget.state_pairs()). This file only moves strings.

export const CHAPTERS = ["intro", "1", "2", "3", "closing"];

/** Reads a state object from a query string such as "?chapter=2&a=0.05". */
export function parseQuery(search) {
  const query = new URLSearchParams(search);
  const wanted = query.get("chapter");
  const chapter = CHAPTERS.includes(wanted) ? wanted : "intro";
  const values = {};
  for (const [name, value] of query) {
    if (name !== "chapter") values[name] = value;
  }
  return { chapter, values, unknownChapter: wanted !== null && wanted !== chapter ? wanted : null };
}

/** Writes a state object as a relative query string ("?chapter=...&..."). */
export function toQuery(state) {
  const query = new URLSearchParams();
  query.set("chapter", state.chapter);
  for (const [name, value] of Object.entries(state.values)) query.set(name, value);
  return "?" + query.toString();
}

/** The state of one chapter's widget, read back from the widget itself. */
export function widgetState(chapter, widget) {
  const values = {};
  for (const [name, value] of widget.state_pairs()) values[name] = value;
  return { chapter, values };
}
