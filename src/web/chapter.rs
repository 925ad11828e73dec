//! The page's side of each chapter: which controls and plots it shows, the settings a first
//! visit starts from, and the presets (from the table of experiments) it offers. Plain data, no
//! browser: tested natively.

use crate::error::SpringsError;
use crate::experiment::table;
use crate::experiment::Experiment;
use crate::params::{Params, Stiffness};

pub use crate::experiment::Chapter;

/// A live plot a chapter shows (one canvas pair each).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotKind {
    /// Positions against time.
    Position,
    /// Velocities against time, with the light-speed lines.
    Velocity,
    /// Energy against time.
    Energy,
    /// Phase portrait (x, v) or, with relativistic momentum, (x, p).
    Phase,
    /// Period against amplitude: exact T1(a), both limits, the current run.
    PeriodAmplitude,
    /// Amplitude envelope with the growth law and its blow-up time.
    Envelope,
    /// Spectrum of x1 with the undelayed frequency sqrt(2)/(2 pi).
    Spectrum,
    /// The delay tau - r against tau.
    Delay,
    /// Half periods against time with the thesis's and the adiabatic prediction.
    HalfPeriod,
    /// World lines of both masses and the light signals between them.
    Spacetime,
    /// Where each run's energy sits against time: the masses, the spring, the total.
    EnergySplit,
    /// Model R's swing against its exponential law, the chain's beside it (log scale).
    Growth,
    /// Graph anything: one of the run's quantities against another, as the reader picks.
    Xy,
}

impl PlotKind {
    /// A short name for the plot, for file names and the page's description: "position",
    /// "period-amplitude", ...
    pub fn name(self) -> &'static str {
        match self {
            PlotKind::Position => "position",
            PlotKind::Velocity => "velocity",
            PlotKind::Energy => "energy",
            PlotKind::Phase => "phase",
            PlotKind::PeriodAmplitude => "period-amplitude",
            PlotKind::Envelope => "envelope",
            PlotKind::Spectrum => "spectrum",
            PlotKind::Delay => "delay",
            PlotKind::HalfPeriod => "half-period",
            PlotKind::Spacetime => "spacetime",
            PlotKind::EnergySplit => "energy-split",
            PlotKind::Growth => "growth",
            PlotKind::Xy => "graph",
        }
    }
}

/// The page's side of a chapter (its id, title and model are the experiment layer's).
impl Chapter {
    /// The parameters a first visit starts from.
    pub fn default_params(self) -> Params {
        let (a, dt) = match self {
            Chapter::Intro => (1.2, 0.01),
            Chapter::Relativistic => (1.0, 0.01),
            Chapter::Delayed => (0.05, 0.005),
            Chapter::Combined => (0.5, 0.002),
            // Half the stability limit of the default chain (L = 0.5, 64 beads: about 0.0077)
            // and a fifth of it at 256 beads, so N can be raised without touching dτ.
            Chapter::SpringBody => (0.01, 0.001),
            Chapter::Closing => (0.5, 0.005),
        };
        Params {
            model: self.model(),
            a,
            dt,
            x2: None,
            length: self.default_length(),
            ..Params::default()
        }
    }

    /// The spring's rest length a first visit starts from: 0 (the thesis's zero-length
    /// spring) except in chapter 4.
    pub fn default_length(self) -> f64 {
        match self {
            Chapter::SpringBody => 0.5,
            _ => 0.0,
        }
    }

    /// The chain's beads a first visit starts from (chapter 4's chain; unused elsewhere).
    pub fn default_beads(self) -> usize {
        64
    }

    /// The parameter controls shown, as the names `Settings::set` takes.
    pub fn fields(self) -> &'static [&'static str] {
        match self {
            Chapter::Intro | Chapter::Relativistic => &["a", "v1", "dt", "steps", "method"],
            Chapter::Delayed => &["a", "x2", "v1", "v2", "dt", "steps", "method"],
            Chapter::Combined => &["a", "x2", "v1", "v2", "dt", "steps", "method", "stiffness"],
            Chapter::SpringBody => &["a", "L", "N", "dt", "steps", "method"],
            Chapter::Closing => &["a", "dt", "steps"],
        }
    }

    /// The values a menu offers in this chapter where they differ from the setting's own
    /// list: chapter 4's method is model R's (the chain always runs velocity Verlet), and the
    /// thesis's schemes know no rest length. "accurate" runs model R adaptively, as it runs
    /// every delayed model on the page (`web::settings::page_method`).
    pub fn choices(self, name: &str) -> Option<&'static [(&'static str, &'static str)]> {
        match (self, name) {
            (Chapter::SpringBody, "method") => Some(&[
                ("accurate", "accurate (model R: adaptive Dormand–Prince)"),
                ("rk4", "fixed-step RK4 (model R)"),
            ]),
            _ => None,
        }
    }

    /// The presets this chapter offers: the table's experiments whose page preset is here.
    pub fn presets(self) -> Vec<&'static Experiment> {
        table::presets(self).collect()
    }

    /// Looks up one of this chapter's presets by its URL name.
    pub fn preset(self, id: &str) -> Result<&'static Experiment, SpringsError> {
        let presets = self.presets();
        presets
            .iter()
            .copied()
            .find(|p| p.id == id)
            .ok_or_else(|| SpringsError::InvalidParam {
                name: "preset",
                value: id.to_string(),
                allowed: if presets.is_empty() {
                    "this chapter has no presets".to_string()
                } else {
                    let ids: Vec<&str> = presets.iter().map(|p| p.id).collect();
                    format!("must be one of {}", ids.join(", "))
                },
            })
    }

    /// The live plots, in page order.
    pub fn plots(self) -> &'static [PlotKind] {
        use PlotKind::*;
        match self {
            Chapter::Intro => &[Position, Velocity, Energy, Phase, Xy],
            Chapter::Relativistic => &[Position, Velocity, Energy, Phase, PeriodAmplitude, Xy],
            Chapter::Delayed => &[
                Position, Velocity, Energy, Envelope, Spectrum, Delay, Spacetime, Xy,
            ],
            Chapter::Combined => &[
                Position, Velocity, Energy, HalfPeriod, Delay, Spacetime, Phase, Xy,
            ],
            Chapter::SpringBody => &[Position, EnergySplit, Growth, Xy],
            Chapter::Closing => &[Position, Velocity, Energy, Xy],
        }
    }
}

/// The stiffness a chapter-3 overlay runs: the one not chosen.
pub fn other_stiffness(s: Stiffness) -> Stiffness {
    match s {
        Stiffness::Plain => Stiffness::RestFrame,
        Stiffness::RestFrame => Stiffness::Plain,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_params_are_valid_and_match_the_model() {
        for chapter in Chapter::ALL {
            let params = chapter.default_params();
            assert!(params.validate().is_ok(), "{chapter:?}");
            assert_eq!(params.model, chapter.model());
        }
    }

    #[test]
    fn a_chapter_finds_its_own_presets_only() {
        assert!(Chapter::Delayed.preset("fig2.2").is_ok());
        assert!(Chapter::Intro.preset("fig1.1").is_err());
        assert!(Chapter::Intro.preset("fig0.2").is_ok());
        let e = Chapter::Relativistic.preset("nope").expect_err("unknown");
        assert_eq!(e.to_string(), "preset = nope: must be one of fig1.1");
    }
}
