// The page's theme: the one a link or the theme menu asks for (light, dark or projector, as the
// page description lists them), else the reader's prefers-color-scheme. An asked theme sets
// html[data-theme] (www/themes.css); without one the stylesheet follows the preference by itself.
// Every widget is told the theme in effect, since Rust draws its canvases (charts::Theme).

const darkScheme = window.matchMedia("(prefers-color-scheme: dark)");

/** The theme in effect: `asked` if there is one, else what the colour scheme prefers. */
export function themeInEffect(asked, prefersDark = darkScheme.matches) {
  return asked || (prefersDark ? "dark" : "light");
}

/**
 * Starts the page's theme at `asked` (null: follow the preference). `onChange(theme)` runs now
 * and whenever the theme in effect changes (the menu, or the preference while none is asked).
 * Returns { asked(), choose(name) } for the page (the URL keeps what was asked).
 */
export function startTheme(asked, onChange) {
  let current = asked;
  const apply = () => {
    if (current) document.documentElement.dataset.theme = current;
    else delete document.documentElement.dataset.theme;
    onChange(themeInEffect(current));
  };
  darkScheme.addEventListener("change", () => { if (!current) apply(); });
  apply();
  return {
    asked: () => current,
    choose(name) {
      current = name || null;
      apply();
    },
  };
}

/** The theme menu ("Theme: as the system, light, dark, projector") for the page's `themes`. */
export function themeMenu(themes, theme, onChoose) {
  const label = document.createElement("label");
  label.className = "theme-choice";
  label.append("Theme ");
  const menu = document.createElement("select");
  menu.dataset.theme = "menu";
  for (const [value, text] of [["", "as the system"], ...themes.map((t) => [t, t])]) {
    const option = document.createElement("option");
    option.value = value;
    option.textContent = text;
    menu.append(option);
  }
  menu.value = theme.asked() ?? "";
  menu.addEventListener("change", () => {
    theme.choose(menu.value);
    onChoose();
  });
  label.append(menu);
  return label;
}
