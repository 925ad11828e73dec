//! Which runs the plots show and how: each run shown or hidden (from its legend entry), and
//! several runs either overlaid in one plot or side by side in panels, one run each, as the
//! thesis draws its figures 2.2, 2.3 and 3.1 to 3.5. Plain data, no browser: tested natively.

use crate::error::SpringsError;
use crate::experiment::{Experiment, Run};

use super::chapter::{Chapter, PlotKind};

/// The thesis figures drawn as panels of one run each (D. P. Clark, *Relativistic Springs*:
/// figures 2.2 and 2.3 have panels (a) to (c), and the page shows the runs of 3.1 to 3.5 the
/// same way), by figure number.
pub const PANEL_FIGURES: &[&str] = &["2.2", "2.3", "3.1", "3.2", "3.3", "3.4", "3.5"];

/// How a plot shows several runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// All shown runs in one plot, each in its colour.
    Overlay,
    /// One panel per shown run, side by side, each drawn as if it were the only run.
    Panels,
}

impl Layout {
    /// Its name in the page ("overlay", "panels").
    pub fn name(self) -> &'static str {
        match self {
            Layout::Overlay => "overlay",
            Layout::Panels => "panels",
        }
    }

    /// Parses a name; anything else is an error saying what is allowed.
    pub fn parse(text: &str) -> Result<Layout, SpringsError> {
        match text.trim() {
            "overlay" => Ok(Layout::Overlay),
            "panels" => Ok(Layout::Panels),
            other => Err(SpringsError::invalid(
                "layout",
                format!("\"{other}\""),
                "must be overlay or panels",
            )),
        }
    }

    /// The layout a widget starts with: panels for a preset that reproduces a figure the
    /// thesis drew in panels (when it has several runs), else overlay.
    pub fn default_for(preset: Option<&Experiment>, runs: usize) -> Layout {
        let panelled = preset
            .and_then(Experiment::figure_number)
            .is_some_and(|n| PANEL_FIGURES.contains(&n));
        if panelled && runs > 1 {
            Layout::Panels
        } else {
            Layout::Overlay
        }
    }
}

impl Layout {
    /// The layout a chapter's widget starts with: chapter 4's two models side by side (model
    /// R's swing soon dwarfs the chain's), else [`Layout::default_for`] its preset.
    pub fn for_widget(chapter: Chapter, preset: Option<&Experiment>, runs: usize) -> Layout {
        if chapter == Chapter::SpringBody && runs > 1 {
            Layout::Panels
        } else {
            Layout::default_for(preset, runs)
        }
    }
}

/// What the plots of a kind can do.
impl PlotKind {
    /// Whether time runs along its x axis (zoom, pan, crosshair and a click to move the
    /// cursor apply).
    pub fn is_time_plot(self) -> bool {
        matches!(
            self,
            PlotKind::Position
                | PlotKind::Velocity
                | PlotKind::Energy
                | PlotKind::Envelope
                | PlotKind::Delay
                | PlotKind::HalfPeriod
        )
    }

    /// Whether it offers a log y axis (quantities that grow or shrink by decades).
    pub fn offers_log(self) -> bool {
        matches!(
            self,
            PlotKind::Energy | PlotKind::Envelope | PlotKind::Delay | PlotKind::EnergySplit
        )
    }

    /// Whether several runs may be split into panels (the period-against-amplitude plot
    /// shows each run as one point on the exact law: always together).
    pub fn splits_into_panels(self) -> bool {
        // The growth plot's log scale holds model R's runaway and the chain's steady swing
        // at once, which is the comparison it is for.
        !matches!(self, PlotKind::PeriodAmplitude | PlotKind::Growth)
    }
}

/// The id the first kept run carries as a pick (the next ones follow): far past any widget's
/// runs, so no legend, selection or clipping takes a kept run's ghost for a live run
/// (`web::ghosts` builds and restyles them).
pub const GHOST_ID: usize = 1 << 20;

/// One run as a plot draws it: the run, its index in the widget (what legends and readouts
/// call it) and the palette colour it is drawn in.
#[derive(Clone, Copy)]
pub struct Pick<'a> {
    /// The run.
    pub run: &'a Run,
    /// Its index among the widget's runs.
    pub id: usize,
    /// Its palette colour here (its index overlaid; 0 alone in a panel).
    pub colour: usize,
}

/// The runs shown and the layout: the widget's one copy, which every plot draws from.
#[derive(Debug, Clone, PartialEq)]
pub struct Selection {
    shown: Vec<bool>,
    /// How several runs are shown.
    pub layout: Layout,
}

impl Selection {
    /// Every one of `runs` runs shown, in `layout`.
    pub fn new(runs: usize, layout: Layout) -> Selection {
        Selection {
            shown: vec![true; runs],
            layout,
        }
    }

    /// Whether run `id` is shown (an unknown run is not).
    pub fn is_shown(&self, id: usize) -> bool {
        self.shown.get(id).copied().unwrap_or(false)
    }

    /// How many runs there are, shown or not.
    pub fn runs(&self) -> usize {
        self.shown.len()
    }

    /// Shows or hides run `id`. The last shown run cannot be hidden (a plot of nothing tells
    /// nothing): that, or an unknown run, is an error saying so, and nothing changes.
    pub fn set_shown(&mut self, id: usize, shown: bool) -> Result<(), SpringsError> {
        let count = self.shown.len();
        let Some(slot) = self.shown.get_mut(id) else {
            return Err(SpringsError::invalid(
                "run",
                id.to_string(),
                format!("must be below {count}, the number of runs"),
            ));
        };
        if !shown && *slot && self.shown.iter().filter(|s| **s).count() == 1 {
            return Err(SpringsError::invalid(
                "run",
                id.to_string(),
                "is the only run shown: show another before hiding it",
            ));
        }
        self.shown[id] = shown;
        Ok(())
    }

    /// The panels of a plot of `kind` over `runs`: one list of picks per panel. Panels only
    /// with several runs shown, a kind that splits, and the panels layout.
    pub fn panels<'a>(&self, kind: PlotKind, runs: &'a [Run]) -> Vec<Vec<Pick<'a>>> {
        let shown: Vec<(usize, &Run)> = runs
            .iter()
            .enumerate()
            .filter(|(id, _)| self.is_shown(*id))
            .collect();
        if self.layout == Layout::Panels && shown.len() > 1 && kind.splits_into_panels() {
            return shown
                .into_iter()
                .map(|(id, run)| vec![Pick { run, id, colour: 0 }])
                .collect();
        }
        vec![shown
            .into_iter()
            .map(|(id, run)| Pick {
                run,
                id,
                colour: id,
            })
            .collect()]
    }
}

/// Every run of `runs`, each in its own colour: what a plot shows with nothing hidden.
pub fn all(runs: &[Run]) -> Vec<Pick<'_>> {
    runs.iter()
        .enumerate()
        .map(|(id, run)| Pick {
            run,
            id,
            colour: id,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::table;
    use crate::web::chapter::Chapter;
    use crate::web::runner::Runner;
    use crate::web::settings::Settings;

    fn runner(preset: &str, chapter: Chapter) -> (Settings, Runner) {
        let mut s = Settings::new(chapter);
        s.set("preset", preset).expect("preset");
        s.set("steps", "200").expect("short");
        let r = Runner::new(s.runs(), s.steps).expect("runs");
        (s, r)
    }

    #[test]
    fn thesis_panel_figures_start_in_panels_and_others_overlaid() {
        let fig22 = table::figure("2.2");
        assert_eq!(Layout::default_for(fig22, 3), Layout::Panels);
        assert_eq!(
            Layout::default_for(fig22, 1),
            Layout::Overlay,
            "one run: nothing to split"
        );
        assert_eq!(Layout::default_for(table::figure("3.2"), 2), Layout::Panels);
        assert_eq!(
            Layout::default_for(table::figure("1.1"), 3),
            Layout::Overlay,
            "the thesis overlays 1.1"
        );
        assert_eq!(
            Layout::default_for(table::find("all0.5"), 4),
            Layout::Overlay
        );
        assert_eq!(Layout::default_for(None, 2), Layout::Overlay);
        assert_eq!(
            Layout::for_widget(Chapter::SpringBody, None, 2),
            Layout::Panels
        );
        assert_eq!(
            Layout::for_widget(Chapter::Delayed, None, 1),
            Layout::Overlay
        );
        assert_eq!(Layout::parse(" panels ").expect("ok"), Layout::Panels);
        let e = Layout::parse("grid").expect_err("unknown");
        assert!(e.to_string().contains("overlay or panels"), "{e}");
    }

    #[test]
    fn panels_hold_one_shown_run_each_in_the_first_colour() {
        let (_, r) = runner("fig2.2", Chapter::Delayed);
        let mut sel = Selection::new(3, Layout::Panels);
        let panels = sel.panels(PlotKind::Position, r.runs());
        assert_eq!(panels.len(), 3);
        assert!(panels
            .iter()
            .enumerate()
            .all(|(i, p)| p.len() == 1 && p[0].id == i && p[0].colour == 0));
        assert_eq!(sel.panels(PlotKind::PeriodAmplitude, r.runs()).len(), 1);
        sel.set_shown(1, false).expect("hide (b)");
        let ids: Vec<usize> = sel
            .panels(PlotKind::Position, r.runs())
            .iter()
            .map(|p| p[0].id)
            .collect();
        assert_eq!(ids, vec![0, 2]);
        sel.layout = Layout::Overlay;
        let one = sel.panels(PlotKind::Position, r.runs());
        assert_eq!(one.len(), 1);
        let picks: Vec<(usize, usize)> = one[0].iter().map(|p| (p.id, p.colour)).collect();
        assert_eq!(
            picks,
            vec![(0, 0), (2, 2)],
            "overlaid: each run in its own colour"
        );
    }

    #[test]
    fn the_last_shown_run_stays_and_unknown_runs_are_refused() {
        let mut sel = Selection::new(2, Layout::Overlay);
        sel.set_shown(0, false).expect("hide one of two");
        let e = sel.set_shown(1, false).expect_err("the last one");
        assert!(e.to_string().contains("only run shown"), "{e}");
        assert!(sel.is_shown(1) && !sel.is_shown(0));
        assert!(sel.set_shown(5, true).is_err());
        assert!(!sel.is_shown(5));
        sel.set_shown(0, true).expect("show again");
        assert!(sel.is_shown(0));
    }
}
