// DOM controls of one chapter's widget: buttons, parameter fields, presets, readouts, events.
// The fields and the speed slider are built from the page description (Rust's
// page_description(): names, labels, kinds of control, slider ranges), so this file names none
// of them. Every value goes to the widget as the string the reader typed; the widget validates
// it and either takes it or returns an error whose message is shown beside the control.
// Everything a control shows (the play button's label, the scrub thumb, each field's value,
// the presets, the note, the kept runs, the readouts, the events) is drawn by render() from the widget's one
// snapshot (widget.snapshot(), JSON), so no control keeps a state of its own.
import { el, setAttr, setHidden, setProp } from "./dom.js";
import { keptAction, renderKept } from "./kept.js";
import { renderEvents, renderReadouts } from "./readouts.js";

function rangeAttrs(slider) {
  return { min: String(slider.min), max: String(slider.max), step: String(slider.step) };
}

/**
 * The control of one parameter setting: a text field (and slider) or a menu, with its error
 * slot. `choices`, when given, are the chapter's own values for the menu.
 */
function field(setting, choices = setting.choices) {
  const { name, label } = setting;
  let control;
  if (setting.input === "choice") {
    control = el("select", { "data-param": name }, choices.map(([value, text]) => el("option", { value, text })));
  } else {
    const attrs = { type: "text", inputmode: setting.input === "count" ? "numeric" : "decimal", "data-param": name, size: "7" };
    if (setting.placeholder) attrs.placeholder = setting.placeholder;
    control = el("input", attrs);
  }
  const parts = [el("label", {}, [`${label}\n`, control])];
  if (setting.slider) {
    parts.push(el("input", { type: "range", "data-slider": name, ...rangeAttrs(setting.slider), "aria-label": `${label} (slider)` }));
  }
  parts.push(el("span", { class: "err", "data-error-for": name, role: "alert" }));
  return el("div", { class: "field", "data-field": name }, parts);
}

/** A setting on a log slider (the playback speed): label, unit, slider and the value shown. */
function logSlider(setting) {
  const { name, label, unit } = setting;
  const input = el("input", { type: "range", "data-param": name, ...rangeAttrs(setting.slider), "data-log": "1" });
  return el("label", { class: "field speed" }, [`${label} `, el("span", { class: "unit", text: unit }), "\n", input, el("output", { "data-value-of": name })]);
}

/**
 * Builds the widget's settings controls in `root` (a copy of the page's widget template) for
 * `chapter`, its entry in the page description `page`, keeping only those of the control set
 * called `controls` (the description's `controlSets`: "basic" keeps play, reset, the
 * amplitude and the presets, for a compact embed). The readouts, events, presets and the note
 * are drawn from the widget's snapshot by render().
 */
export function buildControls(root, chapter, page, controls = "full") {
  const keeps = page.controlSets.find((c) => c.name === controls)?.keeps;
  const shown = (name) => !keeps || keeps.includes(name);
  root.classList.toggle("compact", Boolean(keeps));
  const settings = new Map(page.settings.map((s) => [s.name, s]));
  const params = root.querySelector(".params");
  for (const name of chapter.fields.filter(shown)) params.append(field(settings.get(name), chapter.choices?.[name]));
  const transport = root.querySelector(".transport");
  for (const button of transport.querySelectorAll("[data-action]")) button.hidden = !shown(button.dataset.action);
  for (const part of root.querySelectorAll("[data-control]")) part.hidden = !shown(part.dataset.control);
  for (const name of chapter.settings.filter(shown)) {
    const setting = settings.get(name);
    if (setting.input === "log-slider") transport.append(logSlider(setting));
  }
}

/**
 * Shows `message` beside the control named `name` (empty message clears it); the field is
 * marked invalid unless `invalid` says otherwise (a drag stopped at a limit holds a good value).
 */
export function showError(root, name, message, invalid = Boolean(message)) {
  const slot = root.querySelector(`[data-error-for="${name}"]`);
  const input = root.querySelector(`[data-param="${name}"]`);
  if (slot && slot.textContent !== message) slot.textContent = message;
  if (input) setAttr(input, "aria-invalid", invalid ? "true" : "false");
}

function clearErrors(root) {
  for (const input of root.querySelectorAll("[data-param]")) showError(root, input.dataset.param, "");
}

/** Tries to set one parameter; returns true when the widget accepted it. */
export function applyValue(root, widget, name, value) {
  try {
    widget.set_param(name, value);
    showError(root, name, "");
    return true;
  } catch (err) {
    showError(root, name, String(err && err.message ? err.message : err));
    return false;
  }
}

function setText(node, text) {
  if (node && node.textContent !== text) node.textContent = text;
}

function setTitle(node, title) {
  if (node && node.title !== title) node.title = title;
}

/** The progress bar of a figure being computed: hidden when nothing is. */
function renderProgress(box, progress) {
  if (!box) return;
  setHidden(box, progress === null);
  if (progress === null) return;
  setProp(box.querySelector("progress"), "value", progress.value);
  setText(box.querySelector('[data-show="progress"]'), progress.text);
}

/** The preset buttons, rebuilt only when the chapter's list changes (never, in practice). */
function renderPresets(root, state) {
  const box = root.querySelector(".presets");
  const key = state.presets.map((p) => `${p.id}/${p.method}`).join(" ");
  if (box.dataset.key !== key) {
    box.dataset.key = key;
    box.replaceChildren(...state.presets.map((p) => el("button", {
      type: "button", "data-preset": p.id, "data-method": p.method, "aria-label": p.name,
      class: p.label === p.name ? "preset-main" : "preset-main companion", text: p.label,
    })));
  }
  state.presets.forEach((p, i) => setAttr(box.children[i], "aria-pressed", String(p.pressed)));
}

/** Every field shows the value in use (a field holding a refused value the reader typed keeps it, with its message). */
function renderValues(root, state) {
  for (const input of root.querySelectorAll("[data-param]")) {
    const name = input.dataset.param;
    const value = state.values[name];
    const dragged = state.drag?.setting === name; // a release set on the scene: shown live
    if (value === undefined || (input.getAttribute("aria-invalid") === "true" && !dragged)) continue;
    if (input.dataset.log) {
      const exponent = String(Math.log10(Number(value)));
      if (document.activeElement !== input) setProp(input, "value", exponent);
      setAttr(input, "aria-valuetext", state.speedText);
    } else if (input.value !== value && document.activeElement !== input) {
      input.value = value;
    }
    const slider = root.querySelector(`[data-slider="${name}"]`);
    if (slider && document.activeElement !== slider) setProp(slider, "value", value);
  }
  for (const shown of root.querySelectorAll("[data-value-of]")) setText(shown, state.values[shown.dataset.valueOf] ?? "");
}

/** The snapshot version each widget root last drew (kept off the DOM: no write a frame). */
const drawnVersion = new WeakMap();

/**
 * The scrub thumb and its spoken value at the widget's cursor: every frame, since between
 * readouts the widget writes its snapshot again only when more than the cursor changed.
 */
function followCursor(root, widget) {
  const scrub = root.querySelector('[data-action="scrub"]');
  if (!scrub) return;
  setProp(scrub, "value", String(Math.round(widget.scrub_position() * Number(scrub.max))));
  setAttr(scrub, "aria-valuetext", `τ = ${widget.tau().toFixed(3)}`);
}

/**
 * Draws every control of the widget in `root` from its snapshot, if it changed since the
 * last drawing (or always, with `force`); the scrub thumb follows the cursor either way.
 * Returns the snapshot drawn, or null.
 */
export function render(root, widget, force = false) {
  followCursor(root, widget);
  const version = widget.snapshot_version();
  if (!force && drawnVersion.get(root) === version) return null;
  drawnVersion.set(root, version);
  const state = JSON.parse(widget.snapshot());
  const play = root.querySelector('[data-action="play"]');
  setText(play, state.play);
  if (play.hasAttribute("aria-pressed")) play.removeAttribute("aria-pressed"); // its label says what it does
  const scrub = root.querySelector('[data-action="scrub"]');
  setProp(scrub, "max", String(state.scrubMax));
  setProp(scrub, "value", String(state.scrub));
  setTitle(root.querySelector('[data-action="step"]'), state.stepTitle);
  renderProgress(root.querySelector(".computing"), state.progress);
  setAttr(scrub, "aria-valuetext", `τ = ${state.tau.toFixed(3)}`);
  renderValues(root, state);
  if (state.drag) showError(root, state.drag.setting, state.drag.message, !state.drag.releasable);
  renderPresets(root, state);
  setText(root.querySelector('[data-show="note"]'), state.note);
  renderKept(root.querySelector(".kept"), state);
  renderReadouts(root.querySelector(".readouts"), state);
  renderEvents(root.querySelector(".events"), state);
  root.dispatchEvent(new CustomEvent("snapshot", { detail: state }));
  return state;
}

function runAction(root, widget, action) {
  if (action === "play") widget.press_play();
  else if (action === "back") widget.step_back();
  else if (action === "step") widget.step();
  else if (action === "frame") widget.one_frame();
  else if (action === "reset") {
    widget.reset();
    clearErrors(root);
  }
}

/** Wires every control of the widget in `root`; `onChange` runs after each change. */
export function wireControls(root, widget, onChange) {
  const done = () => {
    render(root, widget);
    onChange();
  };
  root.addEventListener("click", (event) => {
    const button = event.target.closest("button");
    if (!button || !root.contains(button)) return;
    if (button.dataset.action) runAction(root, widget, button.dataset.action);
    else if (button.dataset.preset) {
      widget.load_preset_with(button.dataset.preset, button.dataset.method);
      clearErrors(root);
    } else if (button.dataset.seek) widget.seek(Number(button.dataset.seek));
    else if (button.dataset.kept) keptAction(root, widget, button);
    else return;
    done();
  });
  root.addEventListener("change", (event) => {
    const input = event.target;
    if (!input.dataset.param) return;
    const value = input.dataset.log ? String(10 ** Number(input.value)) : input.value;
    applyValue(root, widget, input.dataset.param, value);
    done();
  });
  root.addEventListener("input", (event) => {
    const input = event.target;
    if (input.dataset.slider) {
      const name = input.dataset.slider;
      root.querySelector(`[data-param="${name}"]`).value = input.value;
      applyValue(root, widget, name, input.value);
      done();
    } else if (input.dataset.action === "scrub") {
      widget.scrub(Number(input.value) / Number(input.max)); // a place in time
      render(root, widget);
    } else if (input.dataset.log) {
      const shown = root.querySelector(`[data-value-of="${input.dataset.param}"]`);
      const speed = (10 ** Number(input.value)).toPrecision(2);
      if (shown) shown.textContent = speed;
      input.setAttribute("aria-valuetext", `${Number(speed)} τ per second`);
    }
  });
  render(root, widget, true);
}
