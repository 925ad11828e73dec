#![cfg(not(target_arch = "wasm32"))]
//! The page's themes meet WCAG 2 AA: every text colour of www/style.css (light) and
//! www/themes.css (dark, projector) against every background it is used on has a contrast ratio
//! of at least 4.5:1, borders and the focus ring at least 3:1 (non-text contrast); the dark
//! theme a link asks for is the one prefers-color-scheme gives; and each theme's canvas
//! background is the charts' own (charts::Theme), so a plot and its page agree.

use std::collections::HashMap;
use std::path::Path;

use plotters::style::RGBColor;
use relativistic_springs::charts::{contrast_ratio, Theme, THEMES};

fn read(file: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The custom properties declared in the block that opens with `selector {` in `css`.
fn block(css: &str, selector: &str) -> HashMap<String, String> {
    let start = css
        .find(&format!("{selector} {{"))
        .unwrap_or_else(|| panic!("no block {selector}"));
    let body = &css[start..];
    let body = &body[body.find('{').unwrap_or(0) + 1..body.find('}').unwrap_or(body.len())];
    body.split(';')
        .filter_map(|decl| {
            let decl = decl.split("*/").last().unwrap_or(decl).trim();
            let (name, value) = decl.split_once(':')?;
            let name = name.trim();
            name.starts_with("--")
                .then(|| (name.to_string(), value.trim().to_string()))
        })
        .collect()
}

fn colour(vars: &HashMap<String, String>, name: &str) -> RGBColor {
    let hex = vars
        .get(name)
        .unwrap_or_else(|| panic!("{name} is not declared"));
    let hex = hex.trim_start_matches('#');
    let digits: Vec<u8> = match hex.len() {
        3 => hex
            .chars()
            .map(|c| c.to_digit(16).unwrap_or(0) as u8 * 17)
            .collect(),
        6 => (0..3)
            .map(|i| u8::from_str_radix(&hex[2 * i..2 * i + 2], 16).unwrap_or(0))
            .collect(),
        _ => panic!("{name}: {hex} is not a #rgb or #rrggbb colour"),
    };
    RGBColor(digits[0], digits[1], digits[2])
}

/// The three themes' variables: light from style.css's :root, the others from themes.css.
fn themes() -> Vec<(&'static str, HashMap<String, String>)> {
    let (style, themes) = (read("www/style.css"), read("www/themes.css"));
    vec![
        ("light", block(&style, ":root")),
        ("dark", block(&themes, ":root[data-theme=\"dark\"]")),
        (
            "projector",
            block(&themes, ":root[data-theme=\"projector\"]"),
        ),
    ]
}

/// (foreground, background) pairs of text as the stylesheets use them.
const TEXT: &[(&str, &str)] = &[
    ("--ink", "--paper"),
    ("--ink", "--panel"),
    ("--ink", "--field"),
    ("--ink", "--hover"),
    ("--ink", "--alert"),
    ("--ink", "--canvas"),
    ("--muted", "--paper"),
    ("--muted", "--panel"),
    ("--muted", "--field"),
    ("--accent", "--paper"),
    ("--accent", "--field"),
    ("--on-accent", "--accent"),
    ("--warn", "--paper"),
    ("--warn", "--panel"),
    ("--warn", "--alert"),
];

/// Borders of controls and the focus ring against what they sit on.
const GRAPHICS: &[(&str, &str)] = &[
    ("--line", "--field"),
    ("--line", "--panel"),
    ("--focus", "--paper"),
    ("--focus", "--panel"),
];

#[test]
fn every_theme_meets_wcag_aa() {
    let mut bad = Vec::new();
    for (name, vars) in themes() {
        for (pairs, least) in [(TEXT, 4.5), (GRAPHICS, 3.0)] {
            for &(fg, bg) in pairs {
                let ratio = contrast_ratio(colour(&vars, fg), colour(&vars, bg));
                if ratio < least {
                    bad.push(format!(
                        "{name}: {fg} on {bg} is {ratio:.2}:1, below {least}:1"
                    ));
                }
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn the_dark_preference_and_a_dark_link_give_the_same_theme() {
    let css = read("www/themes.css");
    let asked = block(&css, ":root[data-theme=\"dark\"]");
    let preferred = block(&css, ":root:not([data-theme])");
    assert!(asked.len() >= 14, "{} variables", asked.len());
    assert_eq!(asked, preferred);
    assert!(css.contains("@media (prefers-color-scheme: dark)"));
    // Every theme declares every variable the light one does.
    let all = themes();
    for (name, vars) in &all[1..] {
        for key in all[0].1.keys() {
            assert!(vars.contains_key(key), "{name} lacks {key}");
        }
    }
}

#[test]
fn each_theme_canvas_is_the_charts_background() {
    let names: Vec<&str> = themes().iter().map(|(n, _)| *n).collect();
    assert_eq!(
        names,
        THEMES.to_vec(),
        "the page and the charts name the same themes"
    );
    for (name, vars) in themes() {
        let chart = Theme::named(name).expect("a chart theme of that name");
        assert_eq!(colour(&vars, "--canvas"), chart.background, "{name}");
    }
}
