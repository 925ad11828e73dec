// What a reader does on a widget's plots, forwarded to the widget (Rust), which keeps every
// bit of state (runs shown, panels or overlaid, zoom, crosshair) and redraws: legend buttons
// show and hide runs, the plot tools toggle the log scale and reset the zoom, and on a time
// plot a click moves the playback cursor, a drag zooms to a box (Shift+drag pans), the wheel
// zooms in time once the plot has focus (or with Ctrl, which is how a trackpad pinches), two
// fingers pinch and one drags sideways, and the keys of `src/web/plot_nav.rs` work on a
// focused plot. Only the gesture in progress lives here, and only until the pointer is up.

/** The plot and panel indices of a `.layers` element, and the pointer's CSS px on it. */
function where(layers, event) {
  const box = layers.getBoundingClientRect();
  return {
    plot: Number(layers.dataset.plot),
    panel: Number(layers.dataset.panel),
    x: event.clientX - box.left,
    y: event.clientY - box.top,
  };
}

/** Runs `call` on the widget, and shows a refusal (hiding the last run) in the widget's status. */
function attempt(root, call) {
  try {
    call();
    return true;
  } catch (error) {
    const status = root.querySelector("[data-plots-status]");
    if (status) status.textContent = String(error && error.message ? error.message : error);
    return false;
  }
}

/**
 * Puts two menus (across, up) in the tools of each plot of `described` (the chapter's entry in
 * the page description) that lists `quantities`: its [name, axis title] pairs. The menus show
 * the widget's choice, from its snapshot (see `showAxes`).
 */
function axisMenus(root, described) {
  for (const plot of described.plots.filter((p) => p.quantities)) {
    const tools = root.querySelector(`figure[data-plot-kind="${plot.name}"] .plot-tools`);
    if (!tools) continue; // a compact embed may leave the graph out
    const menus = [["x", "Across"], ["y", "Up"]].map(([axis, text]) => {
      const menu = document.createElement("select");
      menu.dataset.plotAxis = axis;
      menu.setAttribute("aria-label", `Quantity ${text.toLowerCase()}`);
      for (const [name, title] of plot.quantities) menu.append(new Option(title, name));
      const label = document.createElement("label");
      label.className = "plot-axis";
      label.append(text, menu);
      return label;
    });
    tools.prepend(...menus);
  }
}

/** Sets the graph's menus to the snapshot's `xy` ([across, up] names, or null). */
function showAxes(root, xy) {
  if (!xy) return;
  for (const menu of root.querySelectorAll("select[data-plot-axis]")) {
    const name = xy[menu.dataset.plotAxis === "x" ? 0 : 1];
    if (menu.value !== name) menu.value = name;
  }
}

/**
 * Wires the plots of the widget in `root` (chapter `described` of the page description).
 * `onCursor()` runs after the playback cursor moved or the graph's axes changed (so the
 * controls and the link can show it).
 */
export function wirePlots(root, widget, described, onCursor) {
  axisMenus(root, described);
  root.addEventListener("snapshot", (event) => showAxes(root, event.detail.xy));
  const plots = root.querySelector(".plots");
  const status = document.createElement("p");
  status.className = "plots-status";
  status.dataset.plotsStatus = "";
  status.setAttribute("role", "status");
  plots.before(status);

  // The graph's axis menus: the widget checks the name and keeps the choice (and the link follows).
  plots.addEventListener("change", (event) => {
    const menu = event.target.closest?.("select[data-plot-axis]");
    if (!menu) return;
    status.textContent = "";
    const [across, up] = [...menu.closest(".plot-tools").querySelectorAll("select[data-plot-axis]")].map((m) => m.value);
    widget.set_xy(`${across},${up}`); // names the menus offer: nothing is left out
    onCursor();
  });

  plots.addEventListener("click", (event) => {
    const target = event.target.closest("button");
    if (!target || !plots.contains(target)) return;
    status.textContent = "";
    const figure = target.closest("[data-plot-index]");
    const plot = figure ? Number(figure.dataset.plotIndex) : -1;
    if (target.dataset.run !== undefined) attempt(root, () => widget.toggle_run(Number(target.dataset.run)));
    else if (target.dataset.layout) attempt(root, () => widget.set_layout(target.dataset.layout));
    else if (target.dataset.plotAction === "log") attempt(root, () => widget.toggle_log(plot));
    else if (target.dataset.plotAction === "recent") attempt(root, () => widget.toggle_recent(plot));
    else if (target.dataset.plotAction === "reset") attempt(root, () => widget.reset_zoom(plot));
  });

  // Pointers down on a panel: id -> {x, y, startX, startY, shift, touch}.
  const down = new Map();
  let pinch = null; // {distance} while two touches are down

  const layersOf = (event) => event.target.closest?.(".layers");

  plots.addEventListener("pointerdown", (event) => {
    const layers = layersOf(event);
    if (!layers || event.button > 0) return;
    const p = where(layers, event);
    down.set(event.pointerId, { ...p, startX: p.x, startY: p.y, shift: event.shiftKey, touch: event.pointerType === "touch", layers });
    layers.setPointerCapture(event.pointerId);
    if (down.size === 2) {
      const [a, b] = [...down.values()];
      pinch = { distance: Math.hypot(a.x - b.x, a.y - b.y) };
    }
  });

  plots.addEventListener("pointermove", (event) => {
    const layers = layersOf(event);
    const held = down.get(event.pointerId);
    if (!held) {
      if (layers && event.pointerType !== "touch") {
        const p = where(layers, event);
        widget.plot_hover(p.plot, p.panel, p.x, p.y);
      }
      return;
    }
    const p = where(held.layers, event);
    if (pinch && down.size === 2) {
      held.x = p.x;
      held.y = p.y;
      const [a, b] = [...down.values()];
      const distance = Math.hypot(a.x - b.x, a.y - b.y);
      if (distance > 0 && pinch.distance > 0) {
        widget.plot_zoom(p.plot, p.panel, (a.x + b.x) / 2, (a.y + b.y) / 2, pinch.distance / distance);
      }
      pinch.distance = distance;
      return;
    }
    if (held.touch || held.shift) {
      widget.plot_pan(p.plot, p.panel, p.x - held.x);
      if (held.touch) widget.plot_hover(p.plot, p.panel, p.x, p.y);
    } else {
      widget.plot_drag(p.plot, p.panel, held.startX, held.startY, p.x, p.y);
    }
    held.x = p.x;
    held.y = p.y;
  });

  const release = (event, cancelled) => {
    const held = down.get(event.pointerId);
    if (!held) return;
    down.delete(event.pointerId);
    if (pinch) {
      if (down.size < 2) pinch = null;
      return;
    }
    const p = where(held.layers, event);
    const moved = Math.hypot(p.x - held.startX, p.y - held.startY);
    if (cancelled) {
      widget.plot_leave(p.plot);
    } else if (moved < 4) {
      if (widget.plot_click(p.plot, p.panel, p.x, p.y)) onCursor();
    } else if (!held.touch && !held.shift) {
      widget.plot_box(p.plot, p.panel, held.startX, held.startY, p.x, p.y);
    }
  };
  plots.addEventListener("pointerup", (event) => release(event, false));
  plots.addEventListener("pointercancel", (event) => release(event, true));
  plots.addEventListener("pointerout", (event) => {
    const layers = layersOf(event);
    if (layers && !down.has(event.pointerId) && !layers.contains(event.relatedTarget)) {
      widget.plot_leave(Number(layers.dataset.plot));
    }
  });

  plots.addEventListener("dblclick", (event) => {
    const layers = layersOf(event);
    if (layers) widget.reset_zoom(Number(layers.dataset.plot));
  });

  plots.addEventListener("wheel", (event) => {
    const layers = layersOf(event);
    // Scrolling the page over a plot stays scrolling: the wheel zooms a plot that has focus,
    // or with Ctrl held (a trackpad's pinch arrives as Ctrl+wheel).
    // (The focus is read where the plot lives: the page, or an inline widget's shadow root.)
    if (!layers || !(event.ctrlKey || layers.getRootNode().activeElement === layers)) return;
    event.preventDefault();
    const p = where(layers, event);
    if (event.shiftKey || Math.abs(event.deltaX) > Math.abs(event.deltaY)) {
      widget.plot_pan(p.plot, p.panel, -(event.deltaX || event.deltaY));
    } else {
      widget.plot_zoom(p.plot, p.panel, p.x, p.y, Math.exp(event.deltaY * 0.002));
    }
  }, { passive: false });

  plots.addEventListener("keydown", (event) => {
    const layers = event.target.closest?.(".layers");
    if (!layers || event.altKey || event.ctrlKey || event.metaKey) return;
    const plot = Number(layers.dataset.plot);
    const panel = Number(layers.dataset.panel);
    if (widget.plot_key(plot, panel, event.key, event.shiftKey)) {
      event.preventDefault();
      event.stopPropagation();
      if (event.key === "Enter") onCursor();
    }
  });
}
