//! The page's description: every name the page shows or sends, defined in Rust and read by the
//! JavaScript once at start (`page_description()`, a JSON text): the chapters (id, title, the
//! settings each takes, its parameter controls and plots, with the quantities its graph offers
//! by the CSV's column names), every setting with its control and
//! limits, the readouts, the display themes, and the limit on a link's values. The page builds
//! its navigation, controls and readouts from it; `www/` and `index.html` hold no second list.

use crate::charts::THEMES;

use super::chapter::{Chapter, PlotKind};
use super::display_units::UnitSystem;
use super::figures::caption;
use super::json::{array, object, text};
use super::readout::Readout;
use super::setting_specs::{Input, SettingSpec, MAX_VALUE_CHARS, SETTINGS};
use super::view_choice::{ControlSet, PLOT_KINDS};
use super::xy_choice::{label, offered};

/// The name a chapter's files carry: `intro`, `ch2`, ...
fn file_part(c: Chapter) -> String {
    let id = c.as_str();
    if id.chars().all(|ch| ch.is_ascii_digit()) {
        format!("ch{id}")
    } else {
        id.to_string()
    }
}

/// The settings a chapter's widget takes, in the order a link applies them.
pub fn chapter_settings(c: Chapter) -> Vec<&'static str> {
    let fields = c.fields();
    SETTINGS
        .iter()
        .map(|s| s.name)
        .filter(|n| matches!(*n, "preset" | "speed") || fields.contains(n))
        .collect()
}

fn chapter(c: Chapter) -> String {
    // The graph's entry also lists what its menus offer: the CSV's column names and more.
    let plots = c.plots().iter().map(|&k| {
        let mut fields = vec![("name", text(k.name())), ("caption", text(caption(k)))];
        if k == PlotKind::Xy {
            fields.push(("quantities", quantities(c)));
        }
        object(&fields)
    });
    // A menu whose values differ in this chapter: {"method": [["accurate", "…"], …]}.
    let choices: Vec<(&str, String)> = c
        .fields()
        .iter()
        .filter_map(|&f| c.choices(f).map(|list| (f, pairs(list))))
        .collect();
    object(&[
        ("id", text(c.as_str())),
        ("title", text(c.title())),
        ("file", text(&file_part(c))),
        ("settings", array(chapter_settings(c).into_iter().map(text))),
        ("fields", array(c.fields().iter().map(|f| text(f)))),
        ("choices", object(&choices)),
        ("plots", array(plots)),
    ])
}

/// The quantities a chapter's graph offers, as [name, axis title] pairs.
fn quantities(c: Chapter) -> String {
    array(
        offered(c)
            .into_iter()
            .map(|q| array([text(q.name()), text(label(q))])),
    )
}

/// A menu's (value, text) pairs as a JSON array of pairs.
fn pairs(choices: &[(&str, &str)]) -> String {
    array(choices.iter().map(|(v, t)| array([text(v), text(t)])))
}

fn number(v: f64) -> Option<String> {
    v.is_finite().then(|| super::json::number(v))
}

fn slider(min: f64, max: f64, step: f64) -> String {
    let n = super::json::number;
    object(&[("min", n(min)), ("max", n(max)), ("step", n(step))])
}

fn setting(s: &SettingSpec) -> String {
    let mut fields = vec![
        ("name", text(s.name)),
        ("label", text(s.label)),
        ("unit", text(s.unit)),
    ];
    let kind = match s.input {
        Input::Number {
            slider: range,
            placeholder,
        } => {
            if let Some((lo, hi, step)) = range {
                fields.push(("slider", slider(lo, hi, step)));
            }
            fields.push(("placeholder", text(placeholder)));
            "number"
        }
        Input::Count => "count",
        Input::Choice(choices) => {
            fields.push(("choices", pairs(choices)));
            "choice"
        }
        Input::LogSlider { min, max, step } => {
            fields.push(("slider", slider(min, max, step)));
            "log-slider"
        }
        Input::Preset => "preset-buttons",
    };
    fields.push(("input", text(kind)));
    fields.extend(number(s.min).map(|v| ("min", v)));
    fields.extend(number(s.max).map(|v| ("max", v)));
    object(&fields)
}

/// The whole description as JSON.
pub fn page_description() -> String {
    let readouts = Readout::ALL.iter().map(|r| {
        object(&[
            ("name", text(r.name())),
            ("label", text(r.label())),
            ("initial", text(r.initial())),
        ])
    });
    object(&[
        ("chapters", array(Chapter::ALL.into_iter().map(chapter))),
        ("settings", array(SETTINGS.iter().map(setting))),
        ("readouts", array(readouts)),
        ("themes", array(THEMES.iter().map(|t| text(t)))),
        ("units", array(UnitSystem::NAMES.iter().map(|t| text(t)))),
        ("maxValueChars", MAX_VALUE_CHARS.to_string()),
        (
            "plotKinds",
            array(PLOT_KINDS.iter().map(|k| text(k.name()))),
        ),
        (
            "controlSets",
            array(ControlSet::ALL.iter().map(|&c| control_set(c))),
        ),
    ])
}

/// A control set for a compact embed: its name and the controls it keeps (absent: all).
fn control_set(c: ControlSet) -> String {
    let mut fields = vec![("name", text(c.name()))];
    if let Some(keeps) = c.keeps() {
        fields.push(("keeps", array(keeps.iter().map(|k| text(k)))));
    }
    object(&fields)
}

#[cfg(target_arch = "wasm32")]
mod wasm {
    use wasm_bindgen::prelude::*;

    /// The page's description (see the module): chapters, settings, readouts, as JSON.
    #[wasm_bindgen]
    pub fn page_description() -> String {
        super::page_description()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_description_names_every_chapter_setting_and_readout() {
        let d = page_description();
        for c in Chapter::ALL {
            assert!(
                d.contains(&format!("{{\"id\":{}", text(c.as_str()))),
                "{c:?}"
            );
        }
        for s in SETTINGS {
            assert!(
                d.contains(&format!("{{\"name\":{}", text(s.name))),
                "{}",
                s.name
            );
        }
        for r in Readout::ALL {
            assert!(
                d.contains(&format!("{{\"name\":{}", text(r.name()))),
                "{r:?}"
            );
        }
        assert_eq!(
            chapter_settings(Chapter::Closing),
            ["preset", "a", "dt", "steps", "speed"]
        );
        assert!(d.contains("\"themes\":[\"light\",\"dark\",\"projector\"]"));
        assert!(d.contains("\"units\":[\"natural\",\"si\"]"));
        assert!(d.contains(
            "\"controlSets\":[{\"name\":\"full\"},{\"name\":\"basic\",\"keeps\":[\"play\",\"reset\",\"a\",\"preset\"]}]"
        ));
        assert!(d.contains("\"plotKinds\":[\"position\",\"velocity\","));
        assert_eq!(file_part(Chapter::Delayed), "ch2");
        assert_eq!(file_part(Chapter::Closing), "closing");
    }
}
