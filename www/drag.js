// Setting a release by hand on the scene (the widget's drag methods, src/web/widget_drag.rs):
// a press on a mass or on the tip of its velocity arrow (mouse, pen or touch; a ring stands
// for the arrow of a mass released at rest) drags it, the fields follow from the widget's
// snapshot, and letting go releases the run from there. For the keyboard, one button per
// handle under the scene: Tab to it, the arrow keys move the mass (Shift: ten steps), Enter
// releases, Escape drops the drag. Which handles there are, and what every pixel means, is the
// widget's: this file only forwards events and shows the widget's refusal in the usual place.
import { render, showError } from "./controls.js";

const reducedMotion = window.matchMedia("(prefers-reduced-motion: reduce)").matches;

/** The keyboard buttons of the scene's handles ([{ id, setting, label }] from the widget). */
function handleButtons(handles) {
  const box = document.createElement("div");
  box.className = "scene-handles";
  box.setAttribute("role", "group");
  box.setAttribute("aria-label", "Set the release on the scene");
  for (const h of handles) {
    const button = document.createElement("button");
    button.type = "button";
    button.dataset.handle = h.id;
    button.dataset.setting = h.setting;
    button.textContent = `${h.label}: ← → move it (Shift: faster), Enter releases, Escape cancels`;
    box.append(button);
  }
  return box;
}

/**
 * Wires dragging on the scene of the widget in `root`; `onRelease()` runs after a drag set a
 * new release (so the link follows, as for a typed value).
 */
export function wireDrag(root, widget, onRelease) {
  const canvas = root.querySelector("canvas.scene");
  const fields = [...root.querySelectorAll(".params [data-param]")].map((input) => input.dataset.param);
  const handles = JSON.parse(widget.offer_handles(fields.join(",")));
  if (handles.length) canvas.after(handleButtons(handles));
  let pointer = null; // the pointer holding a handle, while it is down

  const at = (event) => {
    const box = canvas.getBoundingClientRect();
    return [event.clientX - box.left, event.clientY - box.top];
  };
  // The setting being dragged, from the widget's snapshot ("" when none).
  const dragged = () => JSON.parse(widget.snapshot()).drag?.setting ?? "";
  const release = () => {
    const setting = dragged();
    if (!setting) return;
    try {
      const changed = widget.drag_end(!reducedMotion, true);
      showError(root, setting, "");
      render(root, widget);
      if (changed) onRelease();
    } catch (error) {
      render(root, widget);
      showError(root, setting, String(error && error.message ? error.message : error));
    }
  };
  const cancel = () => {
    const setting = dragged();
    if (!setting) return;
    widget.drag_end(false, false);
    showError(root, setting, "");
    render(root, widget);
  };

  canvas.addEventListener("pointerdown", (event) => {
    if (pointer !== null || event.button > 0) return;
    const [x, y] = at(event);
    if (!widget.grab(x, y, event.pointerType === "touch", true)) return;
    pointer = event.pointerId;
    canvas.setPointerCapture(event.pointerId);
    canvas.classList.add("dragging");
    event.preventDefault();
    render(root, widget);
  });
  canvas.addEventListener("pointermove", (event) => {
    const [x, y] = at(event);
    if (pointer === event.pointerId) {
      widget.drag_move(x, y);
      render(root, widget);
    } else if (pointer === null && event.pointerType !== "touch") {
      canvas.classList.toggle("grab", widget.grab(x, y, false, false));
    }
  });
  const up = (event) => {
    if (pointer !== event.pointerId) return;
    pointer = null;
    canvas.classList.remove("dragging");
    if (event.type === "pointercancel") cancel();
    else release();
    widget.scene_focus(document.activeElement?.closest?.("[data-handle]") && root.contains(document.activeElement) ? document.activeElement.dataset.handle : "");
  };
  canvas.addEventListener("pointerup", up);
  canvas.addEventListener("pointercancel", up);

  root.addEventListener("keydown", (event) => {
    const id = event.target.closest?.("[data-handle]")?.dataset.handle;
    if (!id || event.altKey || event.ctrlKey || event.metaKey) return;
    const step = { ArrowRight: 1, ArrowUp: 1, ArrowLeft: -1, ArrowDown: -1 }[event.key];
    if (step) widget.drag_key(id, event.shiftKey ? 10 * step : step);
    else if (event.key === "Enter") {
      release();
      widget.scene_focus(id); // still focused: still ringed
    }
    else if (event.key === "Escape") {
      cancel();
      widget.scene_focus(id);
    }
    else return;
    event.preventDefault();
    render(root, widget);
  });
  root.addEventListener("focusin", (event) => {
    const id = event.target.closest?.("[data-handle]")?.dataset.handle;
    if (id) widget.scene_focus(id);
  });
  root.addEventListener("focusout", (event) => {
    if (!event.target.closest?.("[data-handle]")) return;
    if (pointer === null) cancel(); // moved by keys and left without Enter: nothing changes
    widget.scene_focus("");
  });
}
