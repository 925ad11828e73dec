//! The table's chapter 4 entries: this project's own figures beyond the thesis, the spring given
//! a body (docs/physics.md §Spring with a body): model R, the delayed force with a rest length,
//! beside model C, the chain.

use super::chapter::Chapter;
use super::entry::{Experiment, Length, Origin, PagePreset, Release};
use crate::params::{Method, Model};

/// How the page's chapter 4 offers an entry: the accurate methods (RK4 for model R, velocity
/// Verlet for the chain).
const ON_PAGE: Option<PagePreset> = Some(PagePreset {
    chapter: Chapter::SpringBody,
    method: Method::Accurate,
});

/// Chapter 4 (this project's figures, beyond the thesis): the spring with a body. Figure 4.1:
/// model R and the chain from one release at L = 0.5 (dt half the chain's stability limit).
const RELEASES_4_1: &[Release] = &[
    Release::new(Model::Delayed, 0.01, "model R (delayed force, L = 0.5)").rest_length(0.5),
    Release::new(Model::Delayed, 0.01, "model C (the chain, N = 256)").chain(0.5, 256),
];
/// Figure 4.2: model R from a = 1e-4 at three rest lengths.
const RELEASES_4_2: &[Release] = &[
    Release::new(Model::Delayed, 1e-4, "L = 0.2").rest_length(0.2),
    Release::new(Model::Delayed, 1e-4, "L = 0.5").rest_length(0.5),
    Release::new(Model::Delayed, 1e-4, "L = 1").rest_length(1.0),
];
/// Figure 4.3: the chains whose frequencies are computed (N = 16 to 1024; the one given here
/// is the largest, which sets the step).
const RELEASES_4_3: &[Release] = &[
    Release::new(Model::Chain, 0.01, "L = 0.2").chain(0.2, 1024),
    Release::new(Model::Chain, 0.01, "L = 0.5").chain(0.5, 1024),
    Release::new(Model::Chain, 0.01, "L = 1").chain(1.0, 1024),
];
/// Figure 4.4: mass 1 kicked to v1 = 0.01 on a spring of length 1, both models.
const RELEASES_4_4: &[Release] = &[
    Release::new(Model::Delayed, 0.0, "model R")
        .rest_length(1.0)
        .kicked(0.01),
    Release::new(Model::Chain, 0.0, "the chain, N = 256")
        .chain(1.0, 256)
        .kicked(0.01),
];

/// Figure 4.1.
pub const FIG_4_1: Experiment = Experiment {
    id: "fig4.1",
    origin: Origin::ProjectFigure("4.1"),
    title: "model R and the chain from one release",
    caption: "The delayed force with the spring's rest length (model R) \
              beside a spring with a body, 256 beads carrying the pull at light speed \
              (model C), both released from x1 = 0.01, x2 = -0.01 at L = 0.5.",
    releases: RELEASES_4_1,
    dt: 0.001,
    length: Length::Steps(18_000),
    thesis_method: None,
    page: ON_PAGE,
    erratum: None,
    note: "Model R's amplitude and energy grow exponentially; the chain's total energy \
           stays, passing between the masses and the spring.",
};

/// Figure 4.2.
pub const FIG_4_2: Experiment = Experiment {
    id: "fig4.2",
    origin: Origin::ProjectFigure("4.2"),
    title: "model R's exponential growth",
    caption: "At amplitudes small against L the delay is nearly the \
              constant L, and the amplitude grows as e^(στ) with σ the real part of the \
              root of s² + 1 + e^(−sL) = 0 near i√2.",
    releases: RELEASES_4_2,
    dt: 0.001,
    length: Length::Steps(30_000),
    thesis_method: None,
    page: None,
    erratum: None,
    note: "At L = 0 the rate was proportional to the amplitude; with a rest length it is \
           a constant of the spring.",
};

/// Figure 4.3.
pub const FIG_4_3: Experiment = Experiment {
    id: "fig4.3",
    origin: Origin::ProjectFigure("4.3"),
    title: "the chain's lowest frequency against the continuum limit",
    caption: "The lowest nonzero eigenfrequency of the chain's mass and \
              stiffness matrices for N = 16 to 1024 beads, against the root of \
              ω tan(ωL/2) = L; computed, not integrated.",
    releases: RELEASES_4_3,
    dt: 1e-4,
    length: Length::Steps(0),
    thesis_method: None,
    page: None,
    erratum: None,
    note: "First order in 1/N: the beads carry N/(N+1) of the rod's mass.",
};

/// Figure 4.4.
pub const FIG_4_4: Experiment = Experiment {
    id: "fig4.4",
    origin: Origin::ProjectFigure("4.4"),
    title: "causality after a kick",
    caption: "Mass 1 kicked to v1 = 0.01 with everything at rest before; \
              mass 2 of either model stays put until light has crossed the spring, τ = L.",
    releases: RELEASES_4_4,
    dt: 5e-4,
    length: Length::Steps(2_600),
    thesis_method: None,
    page: None,
    erratum: None,
    note: "The chain's front has exponentially small precursors; model R's news arrives \
           exactly at τ = L.",
};

/// The page's short spring: L = 0.2 (its step a third of the chain's stability limit, about
/// 0.2/65).
const RELEASES_SHORT: &[Release] = &[
    Release::new(Model::Delayed, 0.01, "model R (delayed force, L = 0.2)").rest_length(0.2),
    Release::new(Model::Delayed, 0.01, "model C (the chain, N = 64)").chain(0.2, 64),
];
/// The page's long spring: L = 1 (step about half the limit 1/257).
const RELEASES_LONG: &[Release] = &[
    Release::new(Model::Delayed, 0.01, "model R (delayed force, L = 1)").rest_length(1.0),
    Release::new(Model::Delayed, 0.01, "model C (the chain, N = 256)").chain(1.0, 256),
];
/// The page's kick: figure 4.4's release, run long enough to see the wave come back.
const RELEASES_KICK: &[Release] = &[
    Release::new(Model::Delayed, 0.0, "model R (delayed force, L = 1)")
        .rest_length(1.0)
        .kicked(0.01),
    Release::new(Model::Delayed, 0.0, "model C (the chain, N = 256)")
        .chain(1.0, 256)
        .kicked(0.01),
];

/// This app's preset (not a thesis figure): both models on a short spring.
pub const SHORT_SPRING: Experiment = Experiment {
    id: "spring0.2",
    origin: Origin::PagePreset,
    title: "Short spring, L = 0.2",
    caption: "Model R and the chain from x1 = 0.01, x2 = -0.01 on a spring of rest length 0.2.",
    releases: RELEASES_SHORT,
    dt: 0.001,
    length: Length::Steps(40_000),
    thesis_method: None,
    page: ON_PAGE,
    erratum: None,
    note: "This app's preset, beyond the thesis. Model R grows slowly here (rate about L/2, \
           0.097 per unit of τ); the chain's total energy stays.",
};

/// This app's preset: both models on a long spring.
pub const LONG_SPRING: Experiment = Experiment {
    id: "spring1",
    origin: Origin::PagePreset,
    title: "Long spring, L = 1",
    caption: "Model R and the chain from x1 = 0.01, x2 = -0.01 on a spring of rest length 1.",
    releases: RELEASES_LONG,
    dt: 0.002,
    length: Length::Steps(10_000),
    thesis_method: None,
    page: ON_PAGE,
    erratum: None,
    note: "This app's preset, beyond the thesis. Model R grows fast (rate 0.293 per unit of τ) \
           until its swing is no longer small against L; the chain's masses swing at its lowest \
           mode, their energy passing into the spring and back.",
};

/// This app's preset: mass 1 kicked on a long spring.
pub const KICK: Experiment = Experiment {
    id: "kick1",
    origin: Origin::PagePreset,
    title: "Kick, L = 1",
    caption: "Mass 1 kicked to v1 = 0.01 at τ = 0, everything at rest before, on a spring of \
              rest length 1.",
    releases: RELEASES_KICK,
    dt: 0.002,
    length: Length::Steps(6_000),
    thesis_method: None,
    page: ON_PAGE,
    erratum: None,
    note: "This app's preset, beyond the thesis. Mass 2 of either model stays put until light \
           has crossed the spring at τ = 1; in the chain a compression wave runs to mass 2 and \
           back.",
};
