// DOM controls of one chapter's widget: buttons, parameter fields, presets.
// Every value goes to the widget as the string the reader typed; the widget validates it and
// either takes it or returns an error whose message is shown beside the control.

/** Shows `message` beside the control named `name` (empty message clears it). */
function showError(root, name, message) {
  const slot = root.querySelector(`[data-error-for="${name}"]`);
  const input = root.querySelector(`[data-param="${name}"]`);
  if (slot) slot.textContent = message;
  if (input) input.setAttribute("aria-invalid", message ? "true" : "false");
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

/** Copies the widget's current values into the controls (after a preset, a reset or a URL). */
export function refreshControls(root, widget) {
  for (const input of root.querySelectorAll("[data-param]")) {
    if (input.getAttribute("aria-invalid") === "true") continue;
    const name = input.dataset.param;
    const value = widget.param(name);
    if (input.dataset.log) input.value = String(Math.log10(Number(value)));
    else input.value = value;
    const slider = root.querySelector(`[data-slider="${name}"]`);
    if (slider) slider.value = value;
  }
  const speed = root.querySelector('[data-show="speed"]');
  if (speed) speed.textContent = widget.param("speed");
  root.querySelector('[data-show="note"]').textContent = widget.note();
  const preset = widget.preset();
  for (const button of root.querySelectorAll("[data-preset]")) {
    button.setAttribute("aria-pressed", String(button.dataset.preset === preset));
  }
  syncPlayButton(root, widget);
}

/** Keeps the play button's label and pressed state in step with the widget. */
export function syncPlayButton(root, widget) {
  const button = root.querySelector('[data-action="play"]');
  const playing = widget.playing();
  button.textContent = playing ? "Pause" : "Play";
  button.setAttribute("aria-pressed", String(playing));
}

function runAction(root, widget, action, onChange) {
  if (action === "play") widget.set_playing(!widget.playing());
  else if (action === "back") widget.step_back();
  else if (action === "step") widget.step();
  else if (action === "frame") widget.one_frame();
  else if (action === "reset") widget.reset();
  refreshControls(root, widget);
  onChange();
}

/** Fills the widget's template copy and wires every control; `onChange` runs after each change. */
export function wireControls(root, widget, onChange) {
  const fields = new Set(widget.fields().split(" "));
  for (const field of root.querySelectorAll("[data-field]")) {
    field.hidden = !fields.has(field.dataset.field);
  }
  const presets = root.querySelector(".presets");
  for (const [id, label] of widget.presets()) {
    const button = document.createElement("button");
    button.type = "button";
    button.dataset.preset = id;
    button.textContent = label;
    presets.append(button);
  }
  root.addEventListener("click", (event) => {
    const button = event.target.closest("button");
    if (!button || !root.contains(button)) return;
    if (button.dataset.action) runAction(root, widget, button.dataset.action, onChange);
    if (button.dataset.preset) {
      widget.load_preset(button.dataset.preset);
      for (const input of root.querySelectorAll("[data-param]")) showError(root, input.dataset.param, "");
      refreshControls(root, widget);
      onChange();
    }
  });
  root.addEventListener("change", (event) => {
    const input = event.target;
    if (!input.dataset.param) return;
    const value = input.dataset.log ? String(10 ** Number(input.value)) : input.value;
    if (applyValue(root, widget, input.dataset.param, value)) refreshControls(root, widget);
    onChange();
  });
  root.addEventListener("input", (event) => {
    const input = event.target;
    if (input.dataset.slider) {
      const name = input.dataset.slider;
      root.querySelector(`[data-param="${name}"]`).value = input.value;
      if (applyValue(root, widget, name, input.value)) refreshControls(root, widget);
      onChange();
    } else if (input.dataset.action === "scrub") {
      widget.scrub(Number(input.value) / Number(input.max));
      syncPlayButton(root, widget);
    } else if (input.dataset.log) {
      root.querySelector('[data-show="speed"]').textContent = (10 ** Number(input.value)).toPrecision(2);
    }
  });
  refreshControls(root, widget);
}
