//! The settings a widget's controls set, defined once: name (as the URL and `set_param` know
//! it), label, the kind of control and the limits. The page builds its controls from this list
//! (through [`super::description`]); `Settings::set` takes exactly these names.

use crate::analysis::chain_modes::BEADS;
use crate::params::{MAX_AMPLITUDE, MAX_DT, MAX_LENGTH, MAX_STEPS, MIN_DT};

/// Longest run the page computes eagerly (a fixed-length run is computed in one go).
pub const MAX_RUN_STEPS: u64 = 200_000;
/// Slowest playback speed, tau per second of wall time.
pub const MIN_SPEED: f64 = 0.01;
/// Fastest playback speed.
pub const MAX_SPEED: f64 = 1000.0;
/// Shortest rest length chapter 4 takes: the shortest chain that can take the smallest step
/// ([`crate::models::chain::Chain::shortest_length`] of [`MIN_DT`], which a test checks).
pub const MIN_CHAIN_LENGTH: f64 = 1.42e-5;
/// Longest value a link may carry for one setting; longer ones are garbage, not numbers.
pub const MAX_VALUE_CHARS: usize = 64;

/// The kind of control a setting has on the page.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Input {
    /// A number typed in a text field, with a slider over part of its range if `slider` is set
    /// (min, max, step); `placeholder` shows when the field is empty.
    Number {
        /// The slider's range and step, if there is one.
        slider: Option<(f64, f64, f64)>,
        /// Shown in an empty field.
        placeholder: &'static str,
    },
    /// A whole number typed in a text field.
    Count,
    /// One of a few values, as (value, text) pairs.
    Choice(&'static [(&'static str, &'static str)]),
    /// A slider on a log scale: its value is 10^x for x from `min` to `max` in steps of `step`.
    LogSlider {
        /// Lowest exponent.
        min: f64,
        /// Highest exponent.
        max: f64,
        /// Step of the exponent.
        step: f64,
    },
    /// Set by a chapter's preset buttons.
    Preset,
}

/// One setting of a widget.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SettingSpec {
    /// Its name in `set_param`, `param` and the URL.
    pub name: &'static str,
    /// Its label beside the control.
    pub label: &'static str,
    /// Its unit, shown after the label ("" for none).
    pub unit: &'static str,
    /// The control.
    pub input: Input,
    /// Smallest allowed value, for numbers (what `Settings::set` enforces, with the model's
    /// own checks).
    pub min: f64,
    /// Largest allowed value, for numbers.
    pub max: f64,
    /// Whether `min` and `max` themselves are excluded (the starting speeds stay below light
    /// speed).
    pub open: bool,
}

const fn number(name: &'static str, label: &'static str, min: f64, max: f64) -> SettingSpec {
    SettingSpec {
        name,
        label,
        unit: "",
        input: Input::Number {
            slider: None,
            placeholder: "",
        },
        min,
        max,
        open: false,
    }
}

const NO_LIMITS: (f64, f64) = (f64::NEG_INFINITY, f64::INFINITY);

/// Every setting, in the order a link applies them: the preset first (it sets several values),
/// then the values that may change what it set.
pub const SETTINGS: &[SettingSpec] = &[
    SettingSpec {
        name: "preset",
        label: "Presets",
        unit: "",
        input: Input::Preset,
        min: NO_LIMITS.0,
        max: NO_LIMITS.1,
        open: false,
    },
    SettingSpec {
        input: Input::Number {
            slider: Some((0.001, 2.5, 0.001)),
            placeholder: "",
        },
        ..number("a", "Amplitude a", -MAX_AMPLITUDE, MAX_AMPLITUDE)
    },
    SettingSpec {
        input: Input::Number {
            slider: None,
            placeholder: "−a",
        },
        ..number("x2", "Mass 2 start x₂", -MAX_AMPLITUDE, MAX_AMPLITUDE)
    },
    SettingSpec {
        open: true,
        ..number("v1", "Mass 1 start speed v₁", -1.0, 1.0)
    },
    SettingSpec {
        open: true,
        ..number("v2", "Mass 2 start speed v₂", -1.0, 1.0)
    },
    SettingSpec {
        input: Input::Number {
            slider: Some((0.05, 2.0, 0.05)),
            placeholder: "",
        },
        ..number("L", "Spring length L", MIN_CHAIN_LENGTH, MAX_LENGTH)
    },
    SettingSpec {
        input: Input::Count,
        ..number("N", "Beads N", *BEADS.start() as f64, *BEADS.end() as f64)
    },
    number("dt", "Time step dτ", MIN_DT, MAX_DT),
    SettingSpec {
        input: Input::Count,
        ..number(
            "steps",
            "Run length (steps, 0 = open)",
            0.0,
            MAX_RUN_STEPS as f64,
        )
    },
    SettingSpec {
        // "accurate" is each model's best method: the adaptive one for the delayed and
        // combined models (web::settings::page_method); fixed-step RK4 beside it.
        input: Input::Choice(&[
            ("accurate", "accurate"),
            ("rk4", "fixed-step RK4"),
            ("thesis", "thesis's scheme"),
        ]),
        ..number("method", "Method", NO_LIMITS.0, NO_LIMITS.1)
    },
    SettingSpec {
        input: Input::Choice(&[
            ("plain", "plain (κ = 1)"),
            ("rest-frame", "rest-frame (κ = √(1−v²))"),
        ]),
        ..number("stiffness", "Stiffness", NO_LIMITS.0, NO_LIMITS.1)
    },
    SettingSpec {
        unit: "(τ per second)",
        input: Input::LogSlider {
            min: -1.0,
            max: 2.0,
            step: 0.05,
        },
        ..number("speed", "Speed", MIN_SPEED, MAX_SPEED)
    },
];

/// The setting called `name`, if there is one.
pub fn setting(name: &str) -> Option<&'static SettingSpec> {
    SETTINGS.iter().find(|s| s.name == name)
}

/// Every setting's name, comma separated (for messages).
pub fn setting_names() -> String {
    let names: Vec<&str> = SETTINGS.iter().map(|s| s.name).collect();
    names.join(", ")
}

/// The step limit in force: the page's own and the core's, whichever is lower.
pub fn max_run_steps() -> u64 {
    MAX_RUN_STEPS.min(MAX_STEPS)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::Chapter;

    #[test]
    fn names_are_unique_and_every_chapter_field_is_one_of_them() {
        for (i, s) in SETTINGS.iter().enumerate() {
            assert!(SETTINGS[..i].iter().all(|o| o.name != s.name), "{}", s.name);
            assert!(s.min <= s.max, "{}", s.name);
        }
        assert_eq!(
            MIN_CHAIN_LENGTH,
            crate::models::chain::Chain::shortest_length(MIN_DT)
        );
        for chapter in Chapter::ALL {
            for field in chapter.fields() {
                assert!(
                    setting(field).is_some(),
                    "{chapter:?} shows unknown {field}"
                );
            }
        }
    }
}
