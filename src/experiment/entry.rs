//! One entry of the table of experiments: a thesis figure or one of the page's own presets, with
//! its releases, step, length and methods, and the runs it makes. The entries themselves are in
//! [`super::table`].

use super::chapter::Chapter;
use super::run::RunSpec;
use crate::analysis::reference::reference_period;
use crate::params::{Method, Model, Params, Stiffness};

/// Where an experiment comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Origin {
    /// A figure of the thesis, by its number (`"2.2"`).
    ThesisFigure(&'static str),
    /// A figure of this project beyond the thesis (chapter 4, a spring with a body), by its
    /// number (`"4.1"`).
    ProjectFigure(&'static str),
    /// One of the page's own presets, not a figure of the thesis.
    PagePreset,
}

/// One release of an experiment: a mass pair (or one mass) let go from rest at `a`, or kicked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Release {
    /// The model.
    pub model: Model,
    /// The stiffness (relativistic models).
    pub stiffness: Stiffness,
    /// Release position of mass 1 (mass 2 at -a for two masses, unless kicked).
    pub a: f64,
    /// Legend label; empty for `a = ...`.
    pub label: &'static str,
    /// Rest length L of the spring (0: the thesis's zero-length spring).
    pub length: f64,
    /// The chain's beads (the chain model only).
    pub beads: Option<usize>,
    /// Mass 1's velocity at tau = 0 for a kick (a = x2 = 0; 0 for a release from rest).
    pub kick: f64,
}

impl Release {
    /// A release with plain stiffness.
    pub const fn new(model: Model, a: f64, label: &'static str) -> Release {
        Release {
            model,
            stiffness: Stiffness::Plain,
            a,
            label,
            length: 0.0,
            beads: None,
            kick: 0.0,
        }
    }

    /// The same release on a spring of rest length `length` (model R for the delayed models).
    pub const fn rest_length(self, length: f64) -> Release {
        Release { length, ..self }
    }

    /// The same release on the chain of rest length `length` with `beads` beads.
    pub const fn chain(self, length: f64, beads: usize) -> Release {
        Release {
            model: Model::Chain,
            length,
            beads: Some(beads),
            ..self
        }
    }

    /// Mass 1 kicked to velocity `v1` at tau = 0, everything at rest at its place (a = x2 = 0).
    pub const fn kicked(self, v1: f64) -> Release {
        Release {
            a: 0.0,
            kick: v1,
            ..self
        }
    }

    /// The same release with the rest-frame stiffness.
    pub const fn rest_frame(self) -> Release {
        Release {
            stiffness: Stiffness::RestFrame,
            ..self
        }
    }
}

/// How long each run of an experiment is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Length {
    /// A fixed number of steps (0: nothing is integrated, the figure is computed).
    Steps(u64),
    /// This many reference periods of each release (see [`reference_period`]).
    Periods(f64),
}

/// An erratum of the thesis that an experiment corrects, numbered as in the physics notes
/// (docs/physics.md §Erratum 1, §Erratum 2, §Erratum 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Erratum {
    /// Its number in docs/physics.md.
    pub number: u8,
    /// What is wrong and what is done here, in plain words.
    pub text: &'static str,
}

/// How the page offers an experiment as a preset.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PagePreset {
    /// The chapter whose widget offers it.
    pub chapter: Chapter,
    /// The method the page runs it with (the thesis's own is in [`Experiment::thesis_method`]).
    pub method: Method,
}

/// One experiment: a thesis figure or a page preset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    /// Its id, unique in the table; a page preset's `preset=` value (`"fig2.2"`).
    pub id: &'static str,
    /// A thesis figure, or the page's own.
    pub origin: Origin,
    /// Short title.
    pub title: &'static str,
    /// What it shows, in this project's words.
    pub caption: &'static str,
    /// The releases, one run each.
    pub releases: &'static [Release],
    /// Time step.
    pub dt: f64,
    /// Length of each run.
    pub length: Length,
    /// The method the thesis integrated it with (`None` for the page's own presets and for
    /// what the thesis drew from an exact solution).
    pub thesis_method: Option<Method>,
    /// How the page offers it, if it does.
    pub page: Option<PagePreset>,
    /// The erratum that applies, if any.
    pub erratum: Option<&'static Erratum>,
    /// What a reader should know about it.
    pub note: &'static str,
}

/// "the thesis's scheme", "the accurate method", ...: a method in a sentence.
pub fn method_words(m: Method) -> String {
    match m {
        Method::Thesis => "the thesis's scheme".to_string(),
        other => format!("the {other} method"),
    }
}

/// A count with thin-space thousands (35 000).
fn count(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push('\u{202f}');
        }
        out.push(c);
    }
    out
}

impl Experiment {
    /// The thesis's figure number, for a thesis figure.
    pub fn figure_number(&self) -> Option<&'static str> {
        match self.origin {
            Origin::ThesisFigure(n) | Origin::ProjectFigure(n) => Some(n),
            Origin::PagePreset => None,
        }
    }

    /// A run's label: the release's own, or `a = ...`.
    pub fn label(release: &Release) -> String {
        if release.label.is_empty() {
            format!("a = {}", release.a)
        } else {
            release.label.to_string()
        }
    }

    /// The parameters of a release, run with `method`.
    pub fn params(&self, release: &Release, method: Method) -> Params {
        let kicked = release.kick != 0.0;
        Params {
            model: release.model,
            stiffness: release.stiffness,
            a: release.a,
            dt: self.dt,
            method,
            length: release.length,
            beads: release.beads,
            v1: release.kick,
            x2: kicked.then_some(0.0),
            ..Params::default()
        }
    }

    /// The runs of the experiment with `method`, in the table's order.
    pub fn run_specs(&self, method: Method) -> Vec<RunSpec> {
        self.releases
            .iter()
            .map(|r| RunSpec::new(self.params(r, method), Experiment::label(r)))
            .collect()
    }

    /// Steps of the run of a release (for [`Length::Periods`]: the reference period of its
    /// model at its amplitude, divided by dt and rounded).
    pub fn steps(&self, release: &Release) -> u64 {
        match self.length {
            Length::Steps(n) => n,
            Length::Periods(periods) => {
                let p = self.params(release, Method::Accurate);
                let period = reference_period(&p, release.a.abs()).0;
                (periods * period / self.dt).round() as u64
            }
        }
    }

    /// The amplitudes, as `0.001, 0.01, 0.05` (one release's repeated as it is, once:
    /// several models from one release say it once).
    pub fn amplitudes(&self) -> String {
        let mut a: Vec<String> = self
            .releases
            .iter()
            .map(|r| match r.kick {
                0.0 => r.a.to_string(),
                v1 => format!("0 (kick v1 = {v1})"),
            })
            .collect();
        a.dedup();
        a.join(", ")
    }

    /// The button text of a page preset: `Figure 2.2 (a = 0.001, 0.01, 0.05)`.
    pub fn button_label(&self) -> String {
        match self.origin {
            Origin::ThesisFigure(n) | Origin::ProjectFigure(n) => {
                format!("Figure {n} (a = {})", self.amplitudes())
            }
            Origin::PagePreset => format!("{} (a = {})", self.title, self.amplitudes()),
        }
    }

    /// The parameters in one phrase: `a = 0.001, 0.01, 0.05, dt = 0.005, 35 000 steps`.
    pub fn parameters(&self) -> String {
        let length = match self.length {
            // A figure computed from the models' matrices, with nothing integrated.
            Length::Steps(0) => return "computed, no run".to_string(),
            Length::Steps(n) => format!("{} steps", count(n)),
            Length::Periods(p) => format!("{p} reference periods each"),
        };
        format!("a = {}, dt = {}, {length}", self.amplitudes(), self.dt)
    }

    /// What a reader of the page should know about the preset run with `method`: title,
    /// parameters, method, the note and the erratum.
    pub fn reader_note(&self, method: Method) -> String {
        let name = self.figure_number().map_or(self.title.to_string(), |n| {
            format!("Figure {n} — {}", self.title)
        });
        let mut out = format!(
            "{name}: {}, with {}. {}",
            self.parameters(),
            method_words(method),
            self.note
        );
        if let Some(e) = self.erratum {
            out.push_str(" Erratum: ");
            out.push_str(e.text);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RELEASES: &[Release] = &[
        Release::new(Model::Relativistic, 0.3, ""),
        Release::new(Model::Relativistic, 1.7, "(b) fast"),
    ];
    const ENTRY: Experiment = Experiment {
        id: "x",
        origin: Origin::ThesisFigure("9.9"),
        title: "a test",
        caption: "",
        releases: RELEASES,
        dt: 0.01,
        length: Length::Periods(2.0),
        thesis_method: Some(Method::Thesis),
        page: None,
        erratum: None,
        note: "Note.",
    };

    #[test]
    fn runs_carry_the_entry_parameters_and_periods_become_steps() {
        let runs = ENTRY.run_specs(Method::Rk4);
        assert_eq!(runs.len(), 2);
        assert_eq!(
            (runs[0].label.as_str(), runs[1].label.as_str()),
            ("a = 0.3", "(b) fast")
        );
        let p = &runs[1].params;
        assert_eq!(
            (p.model, p.a, p.dt, p.method),
            (Model::Relativistic, 1.7, 0.01, Method::Rk4)
        );
        // Two exact periods T1(0.3) = 6.38847817729 (docs/physics.md §Relativistic oscillator).
        assert_eq!(
            ENTRY.steps(&RELEASES[0]),
            (2.0 * 6.388_478_177_29_f64 / 0.01).round() as u64
        );
    }

    #[test]
    fn labels_and_sentences() {
        assert_eq!(ENTRY.button_label(), "Figure 9.9 (a = 0.3, 1.7)");
        let note = ENTRY.reader_note(Method::Thesis);
        assert!(
            note.starts_with("Figure 9.9 — a test: a = 0.3, 1.7, dt = 0.01"),
            "{note}"
        );
        assert!(note.contains("with the thesis's scheme. Note."), "{note}");
        assert_eq!(count(35_000), "35\u{202f}000");
        assert_eq!(count(999), "999");
    }
}
