// The page's units: nondimensional (c = m = k = 1) or SI for a chosen mass and spring constant
// (1 kg and 1 N/m by default, with the real c), for every widget's readouts, plots and scene.
// A link asks for them with &units=si&mass=2&k=0.5; the widget (Rust, Widget::set_units)
// parses and checks the values, so a bad one is refused with its message and the units stay.

/**
 * The units asked for: { system, mass, k } as strings (mass and k "" for 1). `asked` comes from
 * the link (state.units) and may be null.
 */
export function startUnits(asked) {
  let current = { system: "natural", mass: "", k: "", ...(asked ?? {}) };
  return {
    current: () => ({ ...current }),
    /** Tries `next` on `widgets` (the first refusal is thrown, the units stay); then keeps it. */
    choose(next, widgets) {
      const candidate = { ...current, ...next };
      for (const widget of widgets) applyUnits(widget, candidate);
      current = candidate;
    },
  };
}

/** Shows `widget` in `units` ({ system, mass, k }); throws the widget's message if refused. */
export function applyUnits(widget, units) {
  widget.set_units(units.system, units.mass, units.k);
}

function field(name, text, value) {
  const label = document.createElement("label");
  label.append(text + " ");
  const input = document.createElement("input");
  Object.assign(input, { type: "text", inputMode: "decimal", size: 6, value, placeholder: "1" });
  input.dataset.units = name;
  label.append(input);
  return label;
}

/**
 * The units switch ("Units: nondimensional / SI", with mass and spring constant for SI) for
 * `systems` (the page description's list). `onChoose(next)` tries a choice and throws if a
 * widget refuses it; the message shows beside the switch.
 */
export function unitsMenu(systems, units, onChoose) {
  const box = document.createElement("div");
  box.className = "units-choice";
  const label = document.createElement("label");
  label.append("Units ");
  const menu = document.createElement("select");
  menu.dataset.units = "system";
  const names = { natural: "nondimensional (c = m = k = 1)", si: "SI (metres, seconds, joules)" };
  for (const system of systems) {
    const option = document.createElement("option");
    option.value = system;
    option.textContent = names[system] ?? system;
    menu.append(option);
  }
  label.append(menu);
  const { system, mass, k } = units.current();
  menu.value = system;
  const si = document.createElement("span");
  si.className = "units-si";
  si.append(field("mass", "mass m (kg)", mass), field("k", "spring k (N/m)", k));
  const note = document.createElement("span");
  note.className = "units-note";
  note.setAttribute("role", "status");
  box.append(label, si, note);
  const show = () => { si.hidden = menu.value !== "si"; };
  const choose = (next, control) => {
    try {
      onChoose(next);
      note.textContent = "";
      control?.removeAttribute("aria-invalid");
    } catch (error) {
      note.textContent = error.message;
      control?.setAttribute("aria-invalid", "true");
    }
  };
  menu.addEventListener("change", () => { show(); choose({ system: menu.value }, null); });
  for (const input of si.querySelectorAll("input")) {
    input.addEventListener("change", () => choose({ [input.dataset.units]: input.value }, input));
  }
  show();
  return box;
}
