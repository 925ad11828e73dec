//! The table of experiments: every figure of the thesis (D. P. Clark, *Relativistic Springs*,
//! Reed College 2011; its figure numbers and parameters, described in this project's words) and
//! beside them the page's own presets. `springs figures` and the page's presets are both built
//! from it; nothing else states these parameters.
//!
//! Each entry says which method the thesis used and, for the page's presets, which one the page
//! runs: changing what the page shows is an edit of `page.method` here. The page runs every
//! figure with the accurate method, so a reader first sees what the physics does, and offers
//! the thesis's own scheme beside it (a companion button) where the thesis integrated one.

use super::chapter::Chapter;
use super::entry::{Erratum, Experiment, Length, Origin, PagePreset, Release};
use super::spring_body;
use crate::params::{Method, Model};

/// docs/physics.md §Erratum 3: the captions of figures 2.2 and 2.3 swap the labels (b) and (c).
pub const LABEL_SWAP: Erratum = Erratum {
    number: 3,
    text: "the thesis's captions of figures 2.2 and 2.3 list (a) a = 0.001, (b) a = 0.050, \
           (c) a = 0.01, but integrated accurately over 35 000 steps of 0.005 the a = 0.01 run \
           grows about fourfold and stays below light speed while the a = 0.05 run passes it \
           near τ = 48.5 and turns erratic: the labels (b) and (c) are swapped. Here (b) is \
           a = 0.01 and (c) is a = 0.05.",
};

/// docs/physics.md §Erratum 2: the retarded time as equation 3.2 prints it.
pub const RETARDED_TIME_SIGN: Erratum = Erratum {
    number: 2,
    text: "equation 3.2 of the thesis writes t_r = t − |x1(t) + x2(t_r)|/(2c); the model (and \
           the thesis's appendix code) uses t_r = t − |x1(t) − x2(t_r)|/c, which is what runs \
           here.",
};

const FIG_0_2: &[Release] = &[Release::new(Model::Classical, 1.0, "classical")];
const FIG_1_1: &[Release] = &[
    Release::new(Model::Relativistic, 0.3, "(a) a = 0.3"),
    Release::new(Model::Relativistic, 1.0, "(b) a = 1"),
    Release::new(Model::Relativistic, 1.7, "(c) a = 1.7"),
];
const fn swept(a: f64) -> Release {
    Release::new(Model::Relativistic, a, "")
}
/// Figure 1.2's measured points: a = 0.25, 0.5, ..., 5.
const FIG_1_2: &[Release] = &[
    swept(0.25),
    swept(0.5),
    swept(0.75),
    swept(1.0),
    swept(1.25),
    swept(1.5),
    swept(1.75),
    swept(2.0),
    swept(2.25),
    swept(2.5),
    swept(2.75),
    swept(3.0),
    swept(3.25),
    swept(3.5),
    swept(3.75),
    swept(4.0),
    swept(4.25),
    swept(4.5),
    swept(4.75),
    swept(5.0),
];
/// Figures 2.2 and 2.3: panels (a), (b), (c) in the corrected order (erratum 3).
const FIG_2_2: &[Release] = &[
    Release::new(Model::Delayed, 0.001, "(a) a = 0.001"),
    Release::new(Model::Delayed, 0.01, "(b) a = 0.01"),
    Release::new(Model::Delayed, 0.05, "(c) a = 0.05"),
];
const FIG_2_2_DT: f64 = 0.005;
const FIG_2_2_STEPS: Length = Length::Steps(35_000);
/// Figure 3.1: the delayed run of figure 2.2 (b), whose envelope feeds the thesis's recipe.
const FIG_3_1: &[Release] = &[Release::new(Model::Delayed, 0.01, "(b) a = 0.01")];
const FIG_3_2: &[Release] = &[Release::new(Model::Combined, 0.5, "plain stiffness")];
const FIG_3_2_DT: f64 = 0.001;
const FIG_3_2_STEPS: Length = Length::Steps(30_000);
/// Figures 3.4 and 3.5: figure 3.2's release with both stiffnesses.
const FIG_3_4: &[Release] = &[
    Release::new(Model::Combined, 0.5, "kappa = 1"),
    Release::new(Model::Combined, 0.5, "rest-frame kappa = sqrt(1 - v^2)").rest_frame(),
];
const ALL_FOUR: &[Release] = &[
    Release::new(Model::Classical, 0.5, "classical"),
    Release::new(Model::Relativistic, 0.5, "relativistic"),
    Release::new(Model::Delayed, 0.5, "delayed"),
    Release::new(Model::Combined, 0.5, "both"),
];

const fn preset(chapter: Chapter, method: Method) -> Option<PagePreset> {
    Some(PagePreset { chapter, method })
}

/// Every experiment: the thesis's figures in order, this project's chapter 4 figures, then the
/// page's own presets.
pub const EXPERIMENTS: &[Experiment] = &[
    Experiment {
        id: "fig0.2",
        origin: Origin::ThesisFigure("0.2"),
        title: "the classical oscillator",
        caption: "One mass on a wall spring released from rest: a cosine and a sine (the \
                  thesis draws the exact solution; here the accurate method runs it).",
        releases: FIG_0_2,
        dt: 0.01,
        length: Length::Steps(1257),
        thesis_method: None,
        page: preset(Chapter::Intro, Method::Accurate),
        erratum: None,
        note: "Position a cos τ and velocity −a sin τ over two periods of 2π.",
    },
    Experiment {
        id: "fig1.1",
        origin: Origin::ThesisFigure("1.1"),
        title: "position and velocity of the relativistic oscillator",
        caption: "Relativistic momentum, one mass, three releases from the classical to the \
                  ultra-relativistic regime (the thesis integrated them with Mathematica's \
                  NDSolve, which the thesis method stands in for with adaptive Dormand-Prince).",
        releases: FIG_1_1,
        dt: 0.01,
        length: Length::Steps(3000),
        thesis_method: Some(Method::Thesis),
        page: preset(Chapter::Relativistic, Method::Accurate),
        erratum: None,
        note: "The velocity turns into a square wave and the position into a triangle wave as \
               the amplitude grows.",
    },
    Experiment {
        id: "fig1.2",
        origin: Origin::ThesisFigure("1.2"),
        title: "period against amplitude of the relativistic oscillator",
        caption: "The period against the release amplitude, from the classical 2π to the 4a of \
                  a photon between mirrors, with periods measured from runs.",
        releases: FIG_1_2,
        dt: 0.01,
        length: Length::Periods(3.2),
        thesis_method: Some(Method::Thesis),
        page: None,
        erratum: None,
        note: "Each run lasts a little over three periods, so that two full periods can be \
               measured from its zero crossings.",
    },
    Experiment {
        id: "fig2.2",
        origin: Origin::ThesisFigure("2.2"),
        title: "trajectories under the delayed force",
        caption: "Two masses with a retarded Hooke force and Newtonian momentum, released \
                  symmetrically, integrated with Verlet steps and a retarded time rounded to \
                  the grid.",
        releases: FIG_2_2,
        dt: FIG_2_2_DT,
        length: FIG_2_2_STEPS,
        thesis_method: Some(Method::Thesis),
        page: preset(Chapter::Delayed, Method::Accurate),
        erratum: Some(&LABEL_SWAP),
        note: "With the accurate method (b) grows about fourfold and stays below light speed, \
               and (c) passes it near τ = 48.5. The thesis's scheme runs away sooner ((b) near \
               τ = 113, (c) near τ = 40): its bisection accepts any grid index with |F| < 10 dt, \
               so for a = 0.01 its retarded time lags about 3.5 times the true delay, and the \
               amplitude grows that much faster. The preset's two buttons run it either way.",
    },
    Experiment {
        id: "fig2.3",
        origin: Origin::ThesisFigure("2.3"),
        title: "spectra of the delayed runs",
        caption: "The power spectra of x1 of figure 2.2's three runs.",
        releases: FIG_2_2,
        dt: FIG_2_2_DT,
        length: FIG_2_2_STEPS,
        thesis_method: Some(Method::Thesis),
        page: None,
        erratum: Some(&LABEL_SWAP),
        note: "The peaks stay at the undelayed frequency √2/2π whatever the growth.",
    },
    Experiment {
        id: "fig3.1",
        origin: Origin::ThesisFigure("3.1"),
        title: "predicted period growth of the combined model",
        caption: "The growth envelope of chapter 2 fed into the period law of chapter 1; \
                  the second panel applies the recipe to figure 3.2's release.",
        releases: FIG_3_1,
        dt: FIG_2_2_DT,
        length: FIG_2_2_STEPS,
        thesis_method: Some(Method::Thesis),
        page: None,
        erratum: None,
        note: "The predictions are computed, not integrated; the run is the one whose \
               envelope the recipe reads, as in the thesis.",
    },
    Experiment {
        id: "fig3.2",
        origin: Origin::ThesisFigure("3.2"),
        title: "trajectories of the combined model",
        caption: "Both corrections together, integrated with the thesis's momentum Verlet.",
        releases: FIG_3_2,
        dt: FIG_3_2_DT,
        length: FIG_3_2_STEPS,
        thesis_method: Some(Method::Thesis),
        page: preset(Chapter::Combined, Method::Accurate),
        erratum: Some(&RETARDED_TIME_SIGN),
        note: "Amplitude and period both grow and the sinusoid turns into a triangle wave; \
               figure 3.5 is the same release with the other stiffness, drawn dashed here.",
    },
    Experiment {
        id: "fig3.3",
        origin: Origin::ThesisFigure("3.3"),
        title: "predicted against measured period growth",
        caption: "The predictions of figure 3.1 against the period of the run of figure 3.2.",
        releases: FIG_3_2,
        dt: FIG_3_2_DT,
        length: FIG_3_2_STEPS,
        thesis_method: Some(Method::Thesis),
        page: None,
        erratum: None,
        note: "The periods are measured from successive zero crossings.",
    },
    Experiment {
        id: "fig3.4",
        origin: Origin::ThesisFigure("3.4"),
        title: "period growth before and after the rest-frame stiffness",
        caption: "Figure 3.2's release with kappa = 1 and with the stiffness constant in the \
                  test mass's rest frame.",
        releases: FIG_3_4,
        dt: FIG_3_2_DT,
        length: FIG_3_2_STEPS,
        thesis_method: Some(Method::Thesis),
        page: None,
        erratum: None,
        note: "The rest-frame stiffness slows the growth.",
    },
    Experiment {
        id: "fig3.5",
        origin: Origin::ThesisFigure("3.5"),
        title: "trajectories before and after the rest-frame stiffness",
        caption: "x1 of figure 3.4's two runs.",
        releases: FIG_3_4,
        dt: FIG_3_2_DT,
        length: FIG_3_2_STEPS,
        thesis_method: Some(Method::Thesis),
        page: None,
        erratum: None,
        note: "The rest-frame run stays closer to a sinusoid for longer.",
    },
    spring_body::FIG_4_1,
    spring_body::FIG_4_2,
    spring_body::FIG_4_3,
    spring_body::FIG_4_4,
    spring_body::SHORT_SPRING,
    spring_body::LONG_SPRING,
    spring_body::KICK,
    Experiment {
        id: "all0.5",
        origin: Origin::PagePreset,
        title: "All four models from one release",
        caption: "Figure 3.2's release for every model of the thesis.",
        releases: ALL_FOUR,
        dt: FIG_3_2_DT,
        length: FIG_3_2_STEPS,
        thesis_method: None,
        page: preset(Chapter::Closing, Method::Accurate),
        erratum: None,
        note: "Only the delayed models grow, only the relativistic ones slow down.",
    },
];

/// The experiment with id `id`, if any.
pub fn find(id: &str) -> Option<&'static Experiment> {
    EXPERIMENTS.iter().find(|e| e.id == id)
}

/// The thesis figure with number `number` (`"2.2"`), if the table has it.
pub fn figure(number: &str) -> Option<&'static Experiment> {
    EXPERIMENTS
        .iter()
        .find(|e| e.figure_number() == Some(number))
}

/// The presets the page offers in `chapter`, in table order.
pub fn presets(chapter: Chapter) -> impl Iterator<Item = &'static Experiment> {
    EXPERIMENTS
        .iter()
        .filter(move |e| e.page.is_some_and(|p| p.chapter == chapter))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::entry::Origin;

    #[test]
    fn every_entry_is_unique_runs_and_has_what_its_origin_needs() {
        for (i, e) in EXPERIMENTS.iter().enumerate() {
            assert!(
                EXPERIMENTS[..i].iter().all(|o| o.id != e.id),
                "{} twice",
                e.id
            );
            assert!(!e.releases.is_empty() && !e.note.is_empty(), "{}", e.id);
            match e.origin {
                Origin::ThesisFigure(n) => assert_eq!(e.id, format!("fig{n}")),
                Origin::ProjectFigure(n) => {
                    assert!(
                        e.id == format!("fig{n}") && e.thesis_method.is_none(),
                        "{}",
                        e.id
                    )
                }
                Origin::PagePreset => assert!(e.page.is_some() && e.thesis_method.is_none()),
            }
            let method = e.page.map_or(Method::Accurate, |p| p.method);
            for spec in e.run_specs(method) {
                assert_eq!(spec.params.validate(), Ok(()), "{}", e.id);
            }
            if let Some(p) = e.page {
                // The page computes a preset in one go: it needs a fixed length; and the
                // chapter's own model is among its runs.
                assert!(matches!(e.length, Length::Steps(_)), "{}", e.id);
                assert!(
                    e.releases.iter().any(|r| r.model == p.chapter.model()),
                    "{}",
                    e.id
                );
            }
        }
    }

    #[test]
    fn lookups() {
        assert_eq!(figure("2.2").map(|e| e.id), Some("fig2.2"));
        assert_eq!(find("all0.5").map(|e| e.origin), Some(Origin::PagePreset));
        assert!(figure("9.9").is_none() && find("fig9").is_none());
        let ids: Vec<&str> = presets(Chapter::Delayed).map(|e| e.id).collect();
        assert_eq!(ids, ["fig2.2"]);
    }
}
