// The readouts and the events of one widget, drawn from its snapshot (see controls.js render):
// one run as a list of labelled values, several as a table with a row per run (its colour key
// and label first); the events up to the cursor as a list ordered by time, each a button that
// moves the cursor there. Every text comes from the snapshot; nothing here computes a value.
import { el } from "./dom.js";

/** A small swatch in a run's colour, dashed for a comparison run. */
function key(run) {
  const swatch = el("span", { class: run.dashed ? "key dashed" : "key", "aria-hidden": "true" });
  swatch.style.setProperty("--run-colour", run.css);
  return swatch;
}

/** The run that readout row `r` reads: the runs shown, then the kept runs. */
function rowRun(state, r) {
  return r < state.runs.length ? state.runs[r] : state.kept[r - state.runs.length];
}

function list(state) {
  const [cells] = state.readouts.rows;
  return el("dl", { class: "readout-list" }, state.readouts.columns.map((c, i) =>
    el("div", {}, [el("dt", { text: c.label }), el("dd", { "data-readout": c.name, text: cells[i] })])));
}

function table(state) {
  const head = el("tr", {}, [el("th", { scope: "col", text: "Run" }),
    ...state.readouts.columns.map((c) => el("th", { scope: "col", text: c.label }))]);
  const rows = state.readouts.rows.map((cells, r) => el("tr", r < state.runs.length ? { "data-run": String(r) } : { "data-readout-kept": String(r - state.runs.length) }, [
    el("th", { scope: "row" }, [key(rowRun(state, r)), rowRun(state, r).label]),
    ...cells.map((text, i) => el("td", { "data-readout": state.readouts.columns[i].name, "data-label": state.readouts.columns[i].label, text })),
  ]));
  return el("table", { class: "readout-table" }, [el("thead", {}, [head]), el("tbody", {}, rows)]);
}

/** The shape of the readouts: rebuilt when it changes, else only the texts are updated. */
function shape(state) {
  return `${state.readouts.columns.map((c) => `${c.name}:${c.label}`).join(",")}|${[...state.runs, ...(state.kept ?? [])].map((r) => r.label).join("|")}`;
}

/** Draws the readouts of `state` into `box`. */
export function renderReadouts(box, state) {
  if (!box) return;
  if (box.dataset.shape !== shape(state)) {
    box.dataset.shape = shape(state);
    box.replaceChildren(state.readouts.rows.length === 1 ? list(state) : table(state));
    return;
  }
  const cells = box.querySelectorAll("[data-readout]");
  const texts = state.readouts.rows.flat();
  cells.forEach((cell, i) => {
    if (cell.textContent !== texts[i]) cell.textContent = texts[i];
  });
}

/** Draws the events of `state` into `box` (a heading and an ordered list of buttons). */
export function renderEvents(box, state) {
  if (!box) return;
  const text = JSON.stringify(state.events);
  if (box.dataset.events === text) return;
  box.dataset.events = text;
  box.hidden = state.events.length === 0;
  const several = state.runs.length > 1;
  const items = state.events.map((e) => {
    const run = state.runs[e.run];
    const button = el("button", { type: "button", class: "event", "data-seek": String(e.tau),
      title: "Move the cursor to this moment" }, [key(run), several ? `${run.label}: ${e.text}` : e.text]);
    return el("li", {}, [button]);
  });
  box.replaceChildren(el("h3", { text: "What happened so far" }), el("ol", {}, items));
}
