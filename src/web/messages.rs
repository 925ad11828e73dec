//! The page's error messages: one plain sentence about the field the reader sees, in its own
//! words ("Time step dτ must be a number from 0.00001 to 0.1, not 0."), naming what is
//! allowed and what was wrong with the value, never the core's notation ("a != x2",
//! "dt = 0: ..."). Built from the setting's description ([`SETTINGS`]) and the core's typed
//! error; the command line keeps the core's own one-line form.

use crate::error::SpringsError;
use crate::number::parse_decimal;

use super::setting_specs::{setting, setting_names, Input, SettingSpec};

/// A number as the page writes it: a Unicode minus, no exponent, thin spaces between the
/// thousands of a large whole number (`−20`, `0.00001`, `200 000`).
pub fn page_number(v: f64) -> String {
    let plain = format!("{}", v.abs());
    let grouped = match plain.split_once('.') {
        None if plain.len() > 4 => group_thousands(&plain),
        _ => plain,
    };
    if v < 0.0 {
        format!("\u{2212}{grouped}")
    } else {
        grouped
    }
}

fn group_thousands(digits: &str) -> String {
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push('\u{202f}');
        }
        out.push(c);
    }
    out
}

/// The name of the field as a sentence's subject: its label without the part in brackets.
fn subject(spec: &SettingSpec) -> &'static str {
    spec.label.split(" (").next().unwrap_or(spec.label)
}

/// What a setting allows, as the end of "… must be …".
pub fn allowed(spec: &SettingSpec) -> String {
    let (lo, hi) = (page_number(spec.min), page_number(spec.max));
    match spec.input {
        Input::Number { .. } if spec.open => {
            format!("a speed strictly between {lo} and {hi} (a fraction of light speed)")
        }
        Input::Number { .. } => format!("a number from {lo} to {hi}"),
        // Only the run length has a 0 that means something of its own.
        Input::Count if spec.name == "steps" => {
            format!("a whole number from {lo} to {hi} (0 runs open-ended)")
        }
        Input::Count => format!("a whole number from {lo} to {hi}"),
        Input::LogSlider { .. } => format!(
            "a number from {lo} to {hi} ({})",
            spec.unit.trim_matches(['(', ')'])
        ),
        Input::Choice(choices) => {
            let values: Vec<&str> = choices.iter().map(|(v, _)| *v).collect();
            format!("one of {}", values.join(", "))
        }
        Input::Preset => "one of this chapter's presets".to_string(),
    }
}

/// The name the core's errors give the value a setting sets (the page's `L` and `N` are the
/// core's `length` and `beads`; every other setting has the core's own name).
fn core_name(setting: &str) -> &str {
    match setting {
        "L" => "length",
        "N" => "beads",
        other => other,
    }
}

/// Whether the core's error `err` is about the value of the setting `spec` itself.
fn about(spec: &SettingSpec, err: &SpringsError) -> bool {
    matches!(err, SpringsError::InvalidParam { name, .. }
        if *name == spec.name || *name == core_name(spec.name))
}

/// Whether `v` is inside the setting's limits (the open ones exclude their ends).
fn within(spec: &SettingSpec, v: f64) -> bool {
    if spec.open {
        spec.min < v && v < spec.max
    } else {
        (spec.min..=spec.max).contains(&v)
    }
}

/// The setting whose value the core calls `name`, if the page has one.
fn setting_of(name: &str) -> Option<&'static SettingSpec> {
    let setting_name = match name {
        "length" => "L",
        "beads" => "N",
        other => other,
    };
    setting(setting_name)
}

/// The message for `text` refused as the value of the setting `name` with the error `err`.
pub fn field_message(name: &str, text: &str, err: &SpringsError) -> String {
    let Some(spec) = setting(name) else {
        return format!(
            "There is no setting “{name}”; the settings are {}.",
            setting_names()
        );
    };
    let who = subject(spec);
    let must = format!("{who} must be {}", allowed(spec));
    let shown = text.trim();
    match (spec.input, err) {
        (Input::Preset, SpringsError::InvalidParam { allowed, .. }) => {
            preset_message(shown, allowed)
        }
        (_, SpringsError::NothingMoves { two_mass, a, x2 }) => {
            nothing_moves(spec, *two_mass, *a, *x2)
        }
        (Input::Number { .. } | Input::LogSlider { .. }, _) => match parse_decimal(text) {
            Err(why) => format!("{must}; “{shown}” {why}."),
            Ok(v) if about(spec, err) && within(spec, v) => {
                // In range, refused by the model: the core's reason says why.
                match chain_step(err) {
                    Some(largest) => format!(
                        "{who} must be at most {largest} for this chain, not {}: a larger \
                         step is unstable (use fewer beads or a longer spring for larger \
                         steps).",
                        page_number(v)
                    ),
                    None => format!("{who}: {}.", other_words(err)),
                }
            }
            Ok(v) if about(spec, err) => format!("{must}, not {}.", page_number(v)),
            Ok(_) => format!("{who}: {}.", other_words(err)),
        },
        (Input::Count, _) => match shown.parse::<u64>() {
            Err(_) => format!("{must}; “{shown}” is not a whole number."),
            Ok(n) if about(spec, err) => format!("{must}, not {}.", page_number(n as f64)),
            Ok(_) => format!("{who}: {}.", other_words(err)),
        },
        (Input::Choice(_), SpringsError::InvalidParam { name: n, .. }) if *n == spec.name => {
            format!("{must}; “{shown}” is not one of them.")
        }
        (_, other) => format!("{who}: {}.", other_words(other)),
    }
}

/// A preset that is not one of the chapter's (`allowed` is the chapter's own list, from
/// `Chapter::preset`).
fn preset_message(id: &str, allowed: &str) -> String {
    match allowed.strip_prefix("must be one of ") {
        Some(ids) => format!("There is no preset “{id}” in this chapter; it offers {ids}."),
        None => format!("This chapter offers no presets, so “{id}” cannot be loaded."),
    }
}

/// The release at rest with the spring unstretched, said about the field just changed.
fn nothing_moves(spec: &SettingSpec, two_mass: bool, a: f64, x2: f64) -> String {
    let who = subject(spec);
    let never = "unstretched and at rest, the spring would never move anything";
    match (spec.name, two_mass) {
        ("a", true) => format!(
            "{who} must differ from where mass 2 starts (x₂ = {}) while both masses start at \
             rest: {never}.",
            page_number(x2)
        ),
        ("x2", _) => format!(
            "{who} must differ from the amplitude a = {} while both masses start at rest: \
             {never}.",
            page_number(a)
        ),
        ("a", false) => {
            format!("{who} must not be 0 while the mass starts at rest: {never}.")
        }
        _ => format!(
            "{who} must not be 0 while the spring starts unstretched (a = {}) and the other \
             speeds are 0: {never}.",
            page_number(a)
        ),
    }
}

/// The largest step the chain can take, when `err` refuses a step above its stability limit
/// (the core's message names it: "… the largest allowed dt is 0.0019455 (…").
fn chain_step(err: &SpringsError) -> Option<String> {
    let SpringsError::InvalidParam {
        name: "dt",
        allowed,
        ..
    } = err
    else {
        return None;
    };
    let rest = allowed.split("the largest allowed dt is ").nth(1)?;
    let number: f64 = rest.split([' ', ',', ')']).next()?.parse().ok()?;
    Some(page_number(number))
}

/// An error about something other than the field itself, in words.
fn other_words(err: &SpringsError) -> String {
    if let Some(largest) = chain_step(err) {
        return format!(
            "with this value the chain cannot take the time step dτ; the largest it can take \
             is {largest} (lower dτ first)"
        );
    }
    match err {
        SpringsError::InvalidParam {
            name,
            value,
            allowed,
        } => {
            let other = setting_of(name).map_or(*name, subject);
            format!("with this value {other} ({value}) {allowed}")
        }
        SpringsError::UnsupportedMethod {
            model,
            method,
            allowed,
        } => {
            format!("the {method} method is not available for the {model} model (it has {allowed})")
        }
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::web::chapter::Chapter;
    use crate::web::settings::Settings;

    /// The page's message for setting `name` to `text` in a fresh widget of `chapter`.
    fn refused(chapter: Chapter, name: &str, text: &str) -> String {
        let mut s = Settings::new(chapter);
        let err = s.set(name, text).expect_err(text);
        field_message(name, text, &err)
    }

    #[test]
    fn numbers_are_written_for_people() {
        assert_eq!(page_number(-20.0), "\u{2212}20");
        assert_eq!(page_number(1e-5), "0.00001");
        assert_eq!(page_number(200_000.0), "200\u{202f}000");
        assert_eq!(page_number(1000.0), "1000");
        assert_eq!(page_number(0.05), "0.05");
    }

    #[test]
    fn each_message_is_a_sentence_about_the_field_naming_what_is_allowed() {
        let m = refused(Chapter::Delayed, "a", "abc");
        assert_eq!(
            m,
            "Amplitude a must be a number from \u{2212}20 to 20; “abc” is not a number."
        );
        let m = refused(Chapter::Delayed, "dt", "0");
        assert_eq!(
            m,
            "Time step dτ must be a number from 0.00001 to 0.1, not 0."
        );
        let m = refused(Chapter::Delayed, "a", "1,000");
        assert!(
            m.starts_with("Amplitude a must be a number from")
                && m.contains("“1,000” is ambiguous"),
            "{m}"
        );
        let m = refused(Chapter::Delayed, "v1", "1");
        assert!(
            m.contains("strictly between \u{2212}1 and 1") && m.ends_with(", not 1."),
            "{m}"
        );
        let m = refused(Chapter::Delayed, "steps", "-3");
        assert!(
            m.starts_with("Run length must be a whole number from 0 to 200")
                && m.contains("“-3” is not a whole number"),
            "{m}"
        );
        let m = refused(Chapter::Delayed, "speed", "0");
        assert_eq!(
            m,
            "Speed must be a number from 0.01 to 1000 (τ per second), not 0."
        );
        let m = refused(Chapter::Delayed, "method", "rk9");
        assert_eq!(
            m,
            "Method must be one of accurate, rk4, thesis; “rk9” is not one of them."
        );
        let m = refused(Chapter::Delayed, "preset", "fig9");
        assert_eq!(
            m,
            "There is no preset “fig9” in this chapter; it offers fig2.2."
        );
        let m = refused(Chapter::Delayed, "colour", "red");
        assert!(m.starts_with("There is no setting “colour”"), "{m}");
        for m in [m, refused(Chapter::Intro, "a", "NaN")] {
            assert!(
                !m.contains(" = \"") && !m.contains("!=") && m.ends_with('.'),
                "{m}"
            );
        }
    }

    /// Chapter 4's settings: the beads read as a plain whole number (no "open-ended"), a step
    /// the chain cannot take is said about the field changed with the largest allowed step,
    /// a rest length the chain refuses says why.
    #[test]
    fn chapter_four_messages_name_the_beads_range_and_the_chains_step_limit() {
        let m = refused(Chapter::SpringBody, "N", "2000");
        assert_eq!(
            m,
            "Beads N must be a whole number from 1 to 1024, not 2000."
        );
        let m = refused(Chapter::SpringBody, "N", "many");
        assert_eq!(
            m,
            "Beads N must be a whole number from 1 to 1024; “many” is not a whole number."
        );
        // 1024 beads on L = 0.5: the limit 2/omega_max is about 0.5/1025 (the core's
        // chain_modes), below the step 0.001.
        let m = refused(Chapter::SpringBody, "N", "1024");
        let largest = page_number(
            crate::models::chain::Chain::checked(0.5, 1024)
                .expect("chain")
                .largest_step(),
        );
        assert_eq!(
            m,
            format!(
                "Beads N: with this value the chain cannot take the time step dτ; the largest \
                 it can take is {largest} (lower dτ first)."
            )
        );
        assert!(largest.starts_with("0.00048"), "{largest}");
        let m = refused(Chapter::SpringBody, "dt", "0.05");
        assert!(
            m.starts_with("Time step dτ must be at most 0.00")
                && m.ends_with(
                    "not 0.05: a larger \
                 step is unstable (use fewer beads or a longer spring for larger steps)."
                ),
            "{m}"
        );
        let m = refused(Chapter::SpringBody, "L", "0");
        assert_eq!(
            m,
            "Spring length L must be a number from 0.0000142 to 20, not 0."
        );
        let m = refused(Chapter::SpringBody, "L", "abc");
        assert!(m.ends_with("“abc” is not a number."), "{m}");
        let m = refused(Chapter::Delayed, "steps", "-1");
        assert!(m.contains("(0 runs open-ended)"), "{m}");
    }

    #[test]
    fn the_unmoving_release_is_said_about_the_field_just_changed() {
        let mut s = Settings::new(Chapter::Delayed);
        s.set("a", "0.05").expect("a");
        let err = s.set("x2", "0.05").expect_err("x2 = a at rest");
        let m = field_message("x2", "0.05", &err);
        assert!(
            m.starts_with("Mass 2 start x₂ must differ from the amplitude a = 0.05"),
            "{m}"
        );
        assert!(!m.contains("a = 0.05:") && !m.contains("!="), "{m}");
        let m = refused(Chapter::Intro, "a", "0");
        assert!(
            m.starts_with("Amplitude a must not be 0 while the mass starts at rest"),
            "{m}"
        );
    }
}
