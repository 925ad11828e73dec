//! The page's chapters: which model each runs, which controls and plots it shows, and the
//! thesis figures it can load as presets. Plain data, no browser: tested natively.

use std::str::FromStr;

use crate::error::SpringsError;
use crate::params::{Method, Model, Params, Stiffness};

/// One chapter of the page, named as in the `chapter` query parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Chapter {
    /// `intro`: the classical oscillator.
    Intro,
    /// `1`: relativistic momentum, with the classical run as overlay.
    Relativistic,
    /// `2`: the delayed (retarded) force between two masses.
    Delayed,
    /// `3`: both corrections, plain and rest-frame stiffness side by side.
    Combined,
    /// `closing`: all four models from one release.
    Closing,
}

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
}

/// A thesis figure the page can load: its amplitudes, step, length and scheme.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Preset {
    /// Identifier used in the URL (`preset=fig2.2`).
    pub id: &'static str,
    /// Button text.
    pub label: &'static str,
    /// One run per amplitude, in the figure's order.
    pub amplitudes: &'static [f64],
    /// Time step.
    pub dt: f64,
    /// Run length in steps.
    pub steps: u64,
    /// Integration scheme the figure used.
    pub method: Method,
    /// What the reader should know (errata included).
    pub note: &'static str,
}

const FIG_0_2: Preset = Preset {
    id: "fig0.2",
    label: "Introduction figure (a = 1, two periods)",
    amplitudes: &[1.0],
    dt: 0.01,
    steps: 1257,
    method: Method::Accurate,
    note: "The introduction's figure: released from rest at a = 1, position a cos τ and velocity \
           −a sin τ over two periods of 2π.",
};

const CLOSING_ALL: Preset = Preset {
    id: "all0.5",
    label: "All four models from a = 0.5 (30 000 steps)",
    amplitudes: &[0.5],
    dt: 0.001,
    steps: 30_000,
    method: Method::Accurate,
    note: "Figure 3.2's release (a = 0.5, dt = 0.001, 30 000 steps) for all four models: only \
           the delayed ones grow, only the relativistic ones slow down.",
};

const FIG_1_1: Preset = Preset {
    id: "fig1.1",
    label: "Figure 1.1 (a = 0.3, 1, 1.7)",
    amplitudes: &[0.3, 1.0, 1.7],
    dt: 0.01,
    steps: 3000,
    method: Method::Accurate,
    note:
        "Figure 1.1: three releases from the classical (a = 0.3) to the ultra-relativistic regime \
           (a = 1.7); the velocity turns into a square wave, the position into a triangle wave.",
};

const FIG_2_2: Preset = Preset {
    id: "fig2.2",
    label: "Figure 2.2 (a = 0.001, 0.01, 0.05)",
    amplitudes: &[0.001, 0.01, 0.05],
    dt: 0.005,
    steps: 35_000,
    method: Method::Thesis,
    note: "Figure 2.2, with the thesis's Verlet scheme: dt = 0.005, 35 000 steps. Erratum: the \
           thesis's captions swap (b) and (c); here (b) is a = 0.01 and (c) is a = 0.05. With the \
           accurate method (b) grows about fourfold and stays below light speed, and (c) passes \
           it near tau = 48.5. The thesis's scheme, shown here, runs away sooner ((b) near \
           tau = 113, (c) near tau = 40): its bisection accepts any grid index with |F| < 10 dt, \
           so for a = 0.01 its retarded time lags about 3.5 times the true delay, and the \
           amplitude grows that much faster. Switch Method to accurate to compare.",
};

const FIG_3_2: Preset = Preset {
    id: "fig3.2",
    label: "Figure 3.2 (a = 0.5)",
    amplitudes: &[0.5],
    dt: 0.001,
    steps: 30_000,
    method: Method::Thesis,
    note: "Figure 3.2 (and 3.5 with the other stiffness), with the thesis's momentum-Verlet \
           scheme: a = 0.5, dt = 0.001, 30 000 steps.",
};

impl FromStr for Chapter {
    type Err = SpringsError;

    fn from_str(s: &str) -> Result<Chapter, SpringsError> {
        match s {
            "intro" => Ok(Chapter::Intro),
            "1" => Ok(Chapter::Relativistic),
            "2" => Ok(Chapter::Delayed),
            "3" => Ok(Chapter::Combined),
            "closing" => Ok(Chapter::Closing),
            _ => Err(SpringsError::InvalidParam {
                name: "chapter",
                value: s.to_string(),
                allowed: "must be one of intro, 1, 2, 3, closing".to_string(),
            }),
        }
    }
}

impl Chapter {
    /// Every chapter, in reading order.
    pub const ALL: [Chapter; 5] = [
        Chapter::Intro,
        Chapter::Relativistic,
        Chapter::Delayed,
        Chapter::Combined,
        Chapter::Closing,
    ];

    /// The name used in the `chapter` query parameter.
    pub fn as_str(self) -> &'static str {
        match self {
            Chapter::Intro => "intro",
            Chapter::Relativistic => "1",
            Chapter::Delayed => "2",
            Chapter::Combined => "3",
            Chapter::Closing => "closing",
        }
    }

    /// The model this chapter is about.
    pub fn model(self) -> Model {
        match self {
            Chapter::Intro => Model::Classical,
            Chapter::Relativistic => Model::Relativistic,
            Chapter::Delayed => Model::Delayed,
            Chapter::Combined | Chapter::Closing => Model::Combined,
        }
    }

    /// The parameters a first visit starts from.
    pub fn default_params(self) -> Params {
        let (a, dt) = match self {
            Chapter::Intro => (1.2, 0.01),
            Chapter::Relativistic => (1.0, 0.01),
            Chapter::Delayed => (0.05, 0.005),
            Chapter::Combined => (0.5, 0.002),
            Chapter::Closing => (0.5, 0.005),
        };
        Params {
            model: self.model(),
            a,
            dt,
            x2: None,
            ..Params::default()
        }
    }

    /// The parameter controls shown, as the names `Settings::set` takes.
    pub fn fields(self) -> &'static [&'static str] {
        match self {
            Chapter::Intro | Chapter::Relativistic => &["a", "v1", "dt", "steps", "method"],
            Chapter::Delayed => &["a", "x2", "v1", "v2", "dt", "steps", "method"],
            Chapter::Combined => &["a", "x2", "v1", "v2", "dt", "steps", "method", "stiffness"],
            Chapter::Closing => &["a", "dt", "steps"],
        }
    }

    /// The thesis figures this chapter can load.
    pub fn presets(self) -> &'static [Preset] {
        match self {
            Chapter::Relativistic => std::slice::from_ref(&FIG_1_1),
            Chapter::Delayed => std::slice::from_ref(&FIG_2_2),
            Chapter::Combined => std::slice::from_ref(&FIG_3_2),
            Chapter::Intro => std::slice::from_ref(&FIG_0_2),
            Chapter::Closing => std::slice::from_ref(&CLOSING_ALL),
        }
    }

    /// Looks up one of this chapter's presets by its URL name.
    pub fn preset(self, id: &str) -> Result<&'static Preset, SpringsError> {
        let presets = self.presets();
        presets
            .iter()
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
            Chapter::Intro => &[Position, Velocity, Energy, Phase],
            Chapter::Relativistic => &[Position, Velocity, Energy, Phase, PeriodAmplitude],
            Chapter::Delayed => &[
                Position, Velocity, Energy, Envelope, Spectrum, Delay, Spacetime,
            ],
            Chapter::Combined => &[
                Position, Velocity, Energy, HalfPeriod, Delay, Spacetime, Phase,
            ],
            Chapter::Closing => &[Position, Velocity, Energy],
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
    fn chapter_names_round_trip_and_unknown_is_an_error() {
        for name in ["intro", "1", "2", "3", "closing"] {
            let chapter: Chapter = name.parse().expect("known chapter");
            assert_eq!(chapter.as_str(), name);
        }
        let err = "4".parse::<Chapter>().expect_err("no chapter 4");
        assert!(err.to_string().contains("chapter"), "{err}");
    }

    #[test]
    fn default_params_are_valid_and_match_the_model() {
        for chapter in Chapter::ALL {
            let params = chapter.default_params();
            assert!(params.validate().is_ok(), "{chapter:?}");
            assert_eq!(params.model, chapter.model());
        }
    }

    #[test]
    fn presets_carry_the_thesis_figures_parameters() {
        let fig = Chapter::Delayed.preset("fig2.2").expect("figure 2.2");
        assert_eq!(fig.amplitudes, &[0.001, 0.01, 0.05]);
        assert_eq!((fig.dt, fig.steps), (0.005, 35_000));
        let fig = Chapter::Combined.preset("fig3.2").expect("figure 3.2");
        assert_eq!((fig.amplitudes[0], fig.dt, fig.steps), (0.5, 0.001, 30_000));
        let fig = Chapter::Relativistic.preset("fig1.1").expect("figure 1.1");
        assert_eq!(fig.amplitudes, &[0.3, 1.0, 1.7]);
        assert!(Chapter::Intro.preset("fig1.1").is_err());
        assert!(Chapter::Intro.preset("fig0.2").is_ok());
    }
}
