// The kept runs of one widget (issue 11, point 2): "Keep this run" (with a menu of the runs
// when several are shown), one line per kept run with its grey key (dashed as its ghost is),
// its label and its Remove button, and "Clear kept runs". Drawn from the snapshot's `kept` and
// `runs` (see controls.js render); the store, the labels and the limit are the widget's.
import { el, setHidden } from "./dom.js";

/** What keeping does and how long a kept run lasts (the keep button's title). */
const KEEP_TITLE = "Pins this run's parameters and recorded trace as a thin grey ghost in the scene and every plot, "
  + "to compare with the next runs (up to four). Kept runs stay through parameter changes and reruns in this "
  + "chapter; they are not carried to another chapter, nor into the link.";

/** The parts that stay: the run menu, the keep button, the message slot, the list, clear. */
function build(box) {
  const menu = el("select", { "data-kept-run": "", "aria-label": "Run to keep" });
  const keep = el("button", { type: "button", "data-kept": "keep", title: KEEP_TITLE, text: "Keep this run" });
  const clear = el("button", { type: "button", "data-kept": "clear", text: "Clear kept runs" });
  const message = el("span", { class: "err", "data-kept-error": "", role: "alert" });
  box.replaceChildren(el("div", { class: "kept-bar" }, [keep, menu, clear, message]), el("ul", { class: "kept-list" }));
}

/** The line of kept run `k` (the `i`-th): its grey key, label and Remove button. */
function line(k, i) {
  const key = el("span", { class: k.dashed ? "key dashed" : "key", "aria-hidden": "true" });
  key.style.setProperty("--run-colour", k.css);
  const remove = el("button", { type: "button", "data-kept": "remove", "data-index": String(i),
    "aria-label": `Remove ${k.label}`, text: "Remove" });
  return el("li", {}, [key, el("span", { class: "kept-label", text: k.label }), " ", remove]);
}

/** Draws the kept runs of snapshot `state` into `box`. */
export function renderKept(box, state) {
  if (!box) return;
  const kept = state.kept;
  if (!box.firstChild) build(box);
  const menu = box.querySelector("[data-kept-run]");
  const labels = state.runs.map((r) => r.label);
  if (menu.dataset.labels !== labels.join("|")) {
    menu.dataset.labels = labels.join("|");
    const chosen = Math.min(Number(menu.value) || 0, labels.length - 1);
    menu.replaceChildren(...labels.map((label, i) => el("option", { value: String(i), text: label })));
    menu.value = String(Math.max(0, chosen));
  }
  setHidden(menu, labels.length < 2);
  setHidden(box.querySelector('[data-kept="clear"]'), kept.length === 0);
  const list = box.querySelector(".kept-list");
  const shape = kept.map((k) => `${k.label}|${k.css}`).join("\n");
  if (list.dataset.shape !== shape) {
    list.dataset.shape = shape;
    list.replaceChildren(...kept.map(line));
  }
  setHidden(list, kept.length === 0);
}

/** What a kept-runs button does (`button` has `data-kept`): keep, remove or clear. */
export function keptAction(root, widget, button) {
  const box = button.closest(".kept");
  const message = box?.querySelector("[data-kept-error]");
  try {
    if (button.dataset.kept === "keep") widget.keep_run(Number(box.querySelector("[data-kept-run]").value) || 0);
    else if (button.dataset.kept === "remove") widget.remove_kept(Number(button.dataset.index));
    else if (button.dataset.kept === "clear") widget.clear_kept();
    if (message) message.textContent = "";
  } catch (err) {
    if (message) message.textContent = String(err && err.message ? err.message : err);
  }
}
