//! A widget's settings: the physics `Params` plus playback speed, run length and preset, set one
//! named value at a time from the strings the page's controls and URL carry.
//!
//! A value is parsed and the whole result validated before anything changes, so a bad input
//! ("abc", dt = 0, NaN from a URL) returns an error and the last good settings stay in force.

use crate::error::SpringsError;
use crate::experiment::{Experiment, RunSpec};
use crate::number::{compact, parse_decimal};
use crate::params::{Method, Model, Params, Stiffness};
use crate::steppers::adaptive_retarded::TWO_MASS_TOLERANCE;

use super::chapter::{other_stiffness, Chapter};
use super::setting_specs::{max_run_steps, setting_names, MAX_SPEED, MIN_SPEED, SETTINGS};

/// Everything a widget's controls set.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// The chapter whose defaults and runs these are.
    pub chapter: Chapter,
    /// Physics parameters of the main run.
    pub params: Params,
    /// Playback speed, tau per second of wall time.
    pub speed: f64,
    /// Run length in steps; 0 runs open-ended, live.
    pub steps: u64,
    /// The preset loaded from the table of experiments, if any: its releases replace
    /// `params.a`.
    pub preset: Option<&'static Experiment>,
    /// The beads of chapter 4's chain (its rest length is `params.length`, shared with model
    /// R); the other chapters have no chain.
    pub beads: usize,
}

fn invalid(name: &'static str, value: &str, allowed: &str) -> SpringsError {
    SpringsError::invalid(name, format!("\"{value}\""), allowed)
}

/// Parses a finite number as a person may type it (a Unicode minus, a leading "+", spaces, a
/// decimal comma: [`parse_decimal`]); "abc", "", "NaN", "1,000" are errors naming the control
/// and saying why (the page words them with `messages::field_message`).
pub fn parse_number(name: &'static str, text: &str) -> Result<f64, SpringsError> {
    parse_decimal(text).map_err(|why| invalid(name, text, why.reason()))
}

/// Formats a number for a control or a URL: the shortest text that reads back the same.
pub fn format_number(v: f64) -> String {
    format!("{v}")
}

impl Settings {
    /// The settings a first visit to `chapter` starts from.
    pub fn new(chapter: Chapter) -> Settings {
        Settings {
            chapter,
            params: chapter.default_params(),
            speed: 2.0,
            steps: 0,
            preset: None,
            beads: chapter.default_beads(),
        }
    }

    /// Sets one named value from text; the names are those of [`SETTINGS`]. On error nothing
    /// changes.
    pub fn set(&mut self, name: &str, text: &str) -> Result<(), SpringsError> {
        let mut next = self.clone();
        let p = &mut next.params;
        match name {
            "a" => {
                p.a = parse_number("a", text)?;
                next.preset = None;
            }
            "L" => {
                p.length = parse_number("L", text)?;
                next.preset = None;
            }
            "N" => {
                next.beads = parse_beads(text)?;
                next.preset = None;
            }
            "x2" if text.trim().is_empty() => p.x2 = None,
            "x2" => p.x2 = Some(parse_number("x2", text)?),
            "v1" => p.v1 = parse_number("v1", text)?,
            "v2" => p.v2 = parse_number("v2", text)?,
            "dt" => p.dt = parse_number("dt", text)?,
            "method" => p.method = text.trim().parse::<Method>()?,
            "stiffness" => p.stiffness = text.trim().parse::<Stiffness>()?,
            "speed" => next.speed = parse_speed(text)?,
            "steps" => next.steps = parse_steps(text)?,
            "preset" => return self.load_preset(text.trim()),
            _ => {
                let allowed = format!("must be one of {}", setting_names());
                return Err(invalid("parameter", name, &allowed));
            }
        }
        for spec in next.runs() {
            spec.params.validate()?;
        }
        *self = next;
        Ok(())
    }

    /// Loads a preset from the table of experiments: its first release, step, length and the
    /// method the page runs it with. Other values stay.
    pub fn load_preset(&mut self, id: &str) -> Result<(), SpringsError> {
        let preset = self.chapter.preset(id)?;
        let (Some(page), Some(first)) = (preset.page, preset.releases.first()) else {
            return Err(SpringsError::invalid(
                "preset",
                id,
                "is not offered by the page",
            ));
        };
        self.params.a = first.a;
        self.params.dt = preset.dt;
        self.params.method = page.method;
        self.params.x2 = None;
        self.params.v1 = 0.0;
        self.params.v2 = 0.0;
        // Chapter 4's presets set the spring too: its rest length, the chain's beads, a kick.
        let kicked = preset.params(first, page.method);
        self.params.length = kicked.length;
        (self.params.x2, self.params.v1) = (kicked.x2, kicked.v1);
        if let Some(beads) = preset.releases.iter().find_map(|r| r.beads) {
            self.beads = beads;
        }
        self.steps = preset.steps(first);
        // Play a figure in about 20 s of wall time (never slower than the default).
        self.speed = (self.steps as f64 * preset.dt / 20.0).clamp(2.0, 50.0);
        self.preset = Some(preset);
        Ok(())
    }

    /// What the reader should know about the loaded preset, run with the current method
    /// (parameters, note, erratum), or "".
    pub fn preset_note(&self) -> String {
        let Some(preset) = self.preset else {
            return String::new();
        };
        let mut note = preset.reader_note(self.params.method);
        let adaptive = |r: &RunSpec| r.params.method == Method::Adaptive;
        if self.params.method == Method::Accurate && self.runs().iter().any(adaptive) {
            let end = compact(self.steps as f64 * self.params.dt);
            let tol = compact(self.params.tol.unwrap_or(TWO_MASS_TOLERANCE));
            note.push_str(&format!(
                " Here the accurate method of the delayed and combined models is the adaptive \
                 one (error-controlled steps, tolerance {tol}): the steps above give the run's \
                 length, τ = {end}, and dτ its first step."
            ));
            if self.chapter.fields().contains(&"method") {
                note.push_str(" Fixed-step RK4 is in the method menu.");
            }
        }
        note
    }

    /// The current text of one named value, as a control shows it.
    pub fn get(&self, name: &str) -> String {
        let p = &self.params;
        match name {
            "a" => format_number(p.a),
            "x2" => p.x2.map(format_number).unwrap_or_default(),
            "v1" => format_number(p.v1),
            "v2" => format_number(p.v2),
            "dt" => format_number(p.dt),
            "method" => p.method.as_str().to_string(),
            "stiffness" => p.stiffness.as_str().to_string(),
            "speed" => format_number(self.speed),
            "steps" => self.steps.to_string(),
            "L" => format_number(p.length),
            "N" => self.beads.to_string(),
            "preset" => self.preset.map(|p| p.id).unwrap_or_default().to_string(),
            _ => String::new(),
        }
    }

    /// The values that differ from this chapter's defaults, as (name, text) pairs: the state a
    /// permalink needs. With a preset loaded, its own values are implied and left out.
    pub fn changed(&self) -> Vec<(&'static str, String)> {
        let defaults = Settings::new(self.chapter);
        let base = match self.preset {
            Some(preset) => {
                let mut with = defaults.clone();
                let _ = with.load_preset(preset.id);
                with
            }
            None => defaults,
        };
        SETTINGS
            .iter()
            .map(|s| s.name)
            .filter(|name| *name == "preset" || self.get(name) != base.get(name))
            .filter(|name| !self.get(name).is_empty())
            .map(|name| (name, self.get(name)))
            .collect()
    }

    /// The simulations this widget runs now, each with the method it is run with
    /// ([`page_method`]).
    pub fn runs(&self) -> Vec<RunSpec> {
        let mut specs = self.specs();
        for spec in &mut specs {
            spec.params.method = page_method(&spec.params);
        }
        specs
    }

    /// The simulations with the method as set.
    fn specs(&self) -> Vec<RunSpec> {
        let with = |model: Model, a: f64, label: String, comparison: bool| RunSpec {
            params: Params {
                model,
                a,
                ..self.params.clone()
            },
            label,
            comparison,
        };
        let a = self.params.a;
        if let Some(preset) = self.preset.filter(|p| p.releases.len() > 1) {
            return self.preset_runs(preset);
        }
        match self.chapter {
            Chapter::Intro => vec![with(Model::Classical, a, "classical".into(), false)],
            Chapter::Relativistic => vec![
                with(Model::Relativistic, a, "relativistic".into(), false),
                with(Model::Classical, a, "classical".into(), true),
            ],
            Chapter::Delayed => vec![with(Model::Delayed, a, "delayed".into(), false)],
            Chapter::Combined => self.stiffness_pair(a),
            Chapter::SpringBody => self.spring_pair(),
            Chapter::Closing => vec![
                with(Model::Classical, a, "classical".into(), false),
                with(Model::Relativistic, a, "relativistic".into(), false),
                with(Model::Delayed, a, "delayed".into(), false),
                with(Model::Combined, a, "both".into(), false),
            ],
        }
    }

    fn stiffness_pair(&self, a: f64) -> Vec<RunSpec> {
        let chosen = self.params.stiffness;
        [chosen, other_stiffness(chosen)]
            .into_iter()
            .enumerate()
            .map(|(i, stiffness)| RunSpec {
                params: Params {
                    model: Model::Combined,
                    a,
                    stiffness,
                    ..self.params.clone()
                },
                label: format!("{} stiffness", stiffness.as_str()),
                comparison: i == 1,
            })
            .collect()
    }

    /// Chapter 4: model R and the chain from the same release on the same spring (the chain
    /// always with its own integrator, velocity Verlet; the method chosen is model R's).
    fn spring_pair(&self) -> Vec<RunSpec> {
        let chain = Params {
            model: Model::Chain,
            beads: Some(self.beads),
            method: Method::Accurate,
            tol: None,
            ..self.params.clone()
        };
        vec![
            RunSpec::new(self.params.clone(), "model R (delayed force)"),
            RunSpec::new(chain, format!("model C (the chain, N = {})", self.beads)),
        ]
    }

    /// A preset's releases, one run each, with the other settings as they are now (a chain
    /// runs with its own method, velocity Verlet).
    fn preset_runs(&self, preset: &Experiment) -> Vec<RunSpec> {
        preset
            .releases
            .iter()
            .map(|r| {
                let chain = r.model == Model::Chain;
                RunSpec {
                    params: Params {
                        model: r.model,
                        stiffness: r.stiffness,
                        a: r.a,
                        length: r.length,
                        beads: r.beads,
                        method: if chain {
                            Method::Accurate
                        } else {
                            self.params.method
                        },
                        tol: if chain { None } else { self.params.tol },
                        ..self.params.clone()
                    },
                    label: Experiment::label(r),
                    comparison: false,
                }
            })
            .collect()
    }
}

/// The method the page runs `params` with: "accurate" is the adaptive method (error-controlled
/// Dormand–Prince 5(4), dt its first step) for the delayed and combined models, whose fixed
/// step stops being accurate once the amplitude has grown (issue 12); fixed-step RK4 stays in
/// the method menu. Every other choice is taken as it is.
pub fn page_method(params: &Params) -> Method {
    if params.method == Method::Accurate && params.model.is_retarded() {
        Method::Adaptive
    } else {
        params.method
    }
}

fn parse_speed(text: &str) -> Result<f64, SpringsError> {
    match parse_number("speed", text) {
        Ok(v) if (MIN_SPEED..=MAX_SPEED).contains(&v) => Ok(v),
        _ => Err(invalid(
            "speed",
            text,
            &format!("must be a number in [{MIN_SPEED}, {MAX_SPEED}] (tau per second)"),
        )),
    }
}

/// The chain's beads: a whole number in the core's range.
fn parse_beads(text: &str) -> Result<usize, SpringsError> {
    let range = crate::analysis::chain_modes::BEADS;
    match text.trim().parse::<usize>() {
        Ok(n) if range.contains(&n) => Ok(n),
        _ => Err(invalid(
            "N",
            text,
            &format!("must be {}", crate::analysis::chain_modes::BEADS_ALLOWED),
        )),
    }
}

fn parse_steps(text: &str) -> Result<u64, SpringsError> {
    let limit = max_run_steps();
    match text.trim().parse::<u64>() {
        Ok(v) if v <= limit => Ok(v),
        _ => Err(invalid(
            "steps",
            text,
            &format!("must be a whole number in [0, {limit}] (0 = open-ended)"),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_values_are_rejected_and_leave_settings_unchanged() {
        let mut s = Settings::new(Chapter::Delayed);
        let before = s.clone();
        for (name, value) in [
            ("a", "abc"),
            ("dt", "0"),
            ("a", "NaN"),
            ("steps", "-3"),
            ("speed", "0"),
        ] {
            let err = s.set(name, value).expect_err(name);
            assert!(err.to_string().contains(name), "{err}");
            assert_eq!(s, before, "{name} = {value} changed the settings");
        }
        assert!(s.set("colour", "red").is_err());
    }

    #[test]
    fn good_values_are_taken_and_read_back() {
        let mut s = Settings::new(Chapter::Delayed);
        s.set("a", "0.02").expect("a");
        s.set("dt", " 0.004 ").expect("dt");
        s.set("x2", "-0.03").expect("x2");
        s.set("steps", "1000").expect("steps");
        assert_eq!(
            (s.params.a, s.params.dt, s.params.x2),
            (0.02, 0.004, Some(-0.03))
        );
        assert_eq!(s.get("dt"), "0.004");
        assert_eq!(s.get("steps"), "1000");
        s.set("x2", "").expect("symmetric release");
        assert_eq!(s.params.x2, None);
    }

    #[test]
    fn changed_lists_only_non_defaults_and_round_trips() {
        let mut s = Settings::new(Chapter::Delayed);
        assert!(s.changed().is_empty());
        s.set("a", "0.03").expect("a");
        s.set("method", "thesis").expect("method");
        let pairs = s.changed();
        assert_eq!(
            pairs,
            vec![("a", "0.03".to_string()), ("method", "thesis".to_string())]
        );
        let mut back = Settings::new(Chapter::Delayed);
        for (name, value) in &pairs {
            back.set(name, value).expect("round trip");
        }
        assert_eq!(back, s);
    }

    #[test]
    fn a_preset_is_the_only_changed_value_and_a_new_amplitude_leaves_it() {
        let mut s = Settings::new(Chapter::Delayed);
        s.set("preset", "fig2.2").expect("preset");
        assert_eq!(s.changed(), vec![("preset", "fig2.2".to_string())]);
        s.set("dt", "0.004").expect("dt");
        assert_eq!(s.runs().len(), 3, "other values keep the preset");
        s.set("a", "0.02").expect("a");
        assert_eq!(s.preset, None);
        assert_eq!(s.runs().len(), 1);
    }

    #[test]
    fn chapter_three_runs_both_stiffnesses() {
        let s = Settings::new(Chapter::Combined);
        let runs = s.runs();
        assert_eq!(runs.len(), 2);
        assert_ne!(runs[0].params.stiffness, runs[1].params.stiffness);
        assert!(runs[1].comparison && !runs[0].comparison);
    }
}
