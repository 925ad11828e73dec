//! The ghosts of kept runs in a plot (see `kept_runs.rs`): each kept run is built into the
//! panel's figure as one more run, so every kind of plot draws it as it draws a run, then its
//! series are set apart: thin and grey, never the run the axes clip (the axes are fitted to
//! the live runs and the ghosts together, since a comparison needs both in view), and listed
//! once each in the legend.

use crate::charts::{Figure, SeriesStyle, GHOST_COLOUR};

use super::chapter::PlotKind;
use super::kept_runs::KeptRuns;
use super::plot_figure::{figure_with, LegendEntry, PanelAsk, PanelFigure};
use super::runner::View;
use super::selection::Pick;

pub use super::selection::GHOST_ID;

/// Line width of a ghost (CSS px): thinner than any live run's curve.
pub const GHOST_WIDTH: f64 = 1.0;

/// The figure of one panel of a plot of `kind` showing `picks`, with the ghosts of the `kept`
/// runs: built with them, so each plot shows a kept run as it shows a run, then set apart.
pub fn ghosted_figure(
    kind: PlotKind,
    picks: &[Pick],
    kept: Option<&KeptRuns>,
    view: &View,
    ask: &PanelAsk,
) -> PanelFigure {
    let mut all = picks.to_vec();
    add_ghosts(&mut all, kept);
    figure_with(kind, &all, picks.len(), view, ask, mark_ghosts)
}

/// Whether the ghost of the `i`-th kept run (from 0) is dashed: every second one, so that
/// grey lines of several kept runs can be told apart.
fn dashed(i: usize) -> bool {
    i % 2 == 1
}

/// Adds the `kept` runs to `picks`, to build into a figure after the live ones.
pub fn add_ghosts<'a>(picks: &mut Vec<Pick<'a>>, kept: Option<&'a KeptRuns>) {
    for (i, k) in kept.into_iter().flat_map(KeptRuns::runs).enumerate() {
        picks.push(Pick {
            run: &k.run,
            id: GHOST_ID + i,
            // Built in the first colour (the plots derive others from it: mass 2, the
            // predictions after every run's), then made grey by `mark_ghosts`.
            colour: 0,
        });
    }
}

/// Restyles the ghosts' series in `fig` (those of runs from [`GHOST_ID`] on) thin and grey,
/// markers staying markers, every second kept run dashed to tell them apart, and unties them from their run id: the axes' clipping of a run
/// that buries the others (`charts::outliers`) then weighs live runs only, and fits the range
/// to the ghosts and live runs together.
pub fn mark_ghosts(fig: &mut Figure) {
    for s in fig.series.iter_mut() {
        let Some(id) = s.run.filter(|&id| id >= GHOST_ID) else {
            continue;
        };
        s.run = None;
        s.style.colour = GHOST_COLOUR;
        s.style.width = s.style.width.min(GHOST_WIDTH);
        s.style.dashed = dashed(id - GHOST_ID);
    }
}

/// The legend entries of the kept runs: a grey line and the kept run's label each, after
/// `entries` (which lose whatever entries the figures made for the kept runs' own curves), when
/// the figures `figs` draw ghosts at all.
pub fn ghost_entries(entries: &mut Vec<LegendEntry>, kept: &KeptRuns, figs: &[&Figure]) {
    // A plot may name a ghost's curves after its run and what they show ("kept 1: …: spring");
    // the one grey entry below stands for all of them.
    entries.retain(|e| !kept.runs().any(|k| e.label.starts_with(k.label.as_str())));
    let drawn = figs
        .iter()
        .any(|f| f.series.iter().any(|s| s.style.colour == GHOST_COLOUR));
    if !drawn {
        return;
    }
    for (i, k) in kept.runs().enumerate() {
        let style = SeriesStyle::solid(GHOST_COLOUR).with_width(GHOST_WIDTH);
        entries.push(LegendEntry {
            label: k.label.clone(),
            style: Some(SeriesStyle {
                dashed: dashed(i),
                ..style
            }),
            run: None,
            shown: true,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::charts::CLIPPED_NOTE;
    use crate::trace::Column;
    use crate::web::chapter::{Chapter, PlotKind};
    use crate::web::plot_figure::legend;
    use crate::web::runner::Runner;
    use crate::web::selection::{all, Layout, Selection};
    use crate::web::settings::Settings;

    /// Chapter 1's runs at amplitude `a`, advanced `steps` steps of dτ = 0.01.
    fn runner(a: &str, steps: u64) -> Runner {
        let mut s = Settings::new(Chapter::Relativistic);
        s.set("a", a).expect("amplitude");
        let mut r = Runner::new(s.runs(), 0).expect("runs");
        r.advance_live(steps);
        r
    }

    #[test]
    fn a_ghost_is_the_kept_trace_thin_and_grey_and_in_the_fitted_range() {
        let old = runner("0.5", 400);
        let mut kept = KeptRuns::new();
        kept.keep(&old.runs()[0]).expect("kept");
        let live = runner("0.3", 400);
        let view = live.view();
        let picks = all(live.runs());
        let pf = ghosted_figure(
            PlotKind::Position,
            &picks,
            Some(&kept),
            &view,
            &PanelAsk::default(),
        );
        let ghosts: Vec<_> = pf
            .fig
            .series
            .iter()
            .filter(|s| s.style.colour == GHOST_COLOUR)
            .collect();
        let line = ghosts.iter().find(|s| s.style.line).expect("its curve");
        assert_eq!(line.label, "kept 1: a = 0.5, relativistic");
        assert!(ghosts
            .iter()
            .all(|s| s.run.is_none() && s.style.width <= GHOST_WIDTH));
        // Its points are the kept trace's (τ, x₁) in the window up to the cursor, exactly.
        let trace = old.runs()[0].trace();
        let rows: Vec<(f64, f64)> = trace
            .column(Column::Tau)
            .iter()
            .copied()
            .zip(trace.column(Column::X1).iter().copied())
            .filter(|p| p.0 <= view.tau)
            .collect();
        assert_eq!(line.points, rows);
        // The live runs swing to ±0.3, the ghost to ±0.5: the range is fitted to both.
        let (lo, hi) = pf.fit_bounds().expect("bounds");
        assert!(lo <= -0.45 && hi >= 0.5, "{lo}..{hi}");
        // A live run's series keep their colour and run.
        assert!(pf
            .fig
            .series
            .iter()
            .any(|s| s.run == Some(0) && s.style.colour == 0));
    }

    #[test]
    fn a_ghost_that_would_bury_the_live_runs_is_never_the_one_clipped() {
        let old = runner("1.5", 400);
        let mut kept = KeptRuns::new();
        kept.keep(&old.runs()[0]).expect("kept");
        let live = runner("0.02", 400);
        let picks = all(live.runs());
        let ask = PanelAsk::default();
        let pf = ghosted_figure(PlotKind::Position, &picks, Some(&kept), &live.view(), &ask);
        assert!(
            pf.clipped.is_none_or(|id| id < picks.len()),
            "{:?}",
            pf.clipped
        );
        let (lo, hi) = pf.fit_bounds().expect("bounds");
        assert!(hi >= 1.5 && lo <= -1.0, "the ghost is in view: {lo}..{hi}");
    }

    #[test]
    fn every_plot_of_every_chapter_draws_a_ghost_and_the_legend_lists_it_once() {
        for chapter in Chapter::ALL {
            let mut r = Runner::new(Settings::new(chapter).runs(), 0).expect("runs");
            r.advance_live_until(20.0, 100_000);
            let mut kept = KeptRuns::new();
            kept.keep(&r.runs()[0]).expect("kept");
            kept.keep(&r.runs()[0]).expect("kept twice");
            let sel = Selection::new(r.runs().len(), Layout::Overlay);
            for &kind in chapter.plots() {
                let picks = all(r.runs());
                let ask = PanelAsk::default();
                let pf = ghosted_figure(kind, &picks, Some(&kept), &r.view(), &ask);
                let grey: Vec<_> = pf
                    .fig
                    .series
                    .iter()
                    .filter(|s| s.style.colour == GHOST_COLOUR)
                    .collect();
                assert!(
                    grey.iter().any(|s| !s.points.is_empty()),
                    "{chapter:?} {kind:?}: no ghost in {:?}",
                    pf.fig
                        .series
                        .iter()
                        .map(|s| (s.label.clone(), s.style.colour, s.run, s.points.len()))
                        .collect::<Vec<_>>()
                );
                // The second kept run is dashed, the first solid.
                let mut entries = legend(&[&pf.fig], r.runs(), &sel, None);
                ghost_entries(&mut entries, &kept, &[&pf.fig]);
                let labels: Vec<&str> = entries.iter().map(|e| e.label.as_str()).collect();
                for (i, k) in kept.runs().enumerate() {
                    // Listed once, under its own label, and in no other entry either.
                    let found: Vec<_> = entries
                        .iter()
                        .filter(|e| e.label.contains(k.label.as_str()))
                        .collect();
                    assert_eq!(found.len(), 1, "{chapter:?} {kind:?}: {labels:?}");
                    assert_eq!(found[0].label, k.label);
                    assert_eq!(found[0].style.map(|s| s.dashed), Some(i == 1));
                    assert!(found[0].run.is_none());
                }
                assert!(!labels
                    .iter()
                    .any(|l| l.ends_with(CLIPPED_NOTE) && l.starts_with("kept")));
            }
        }
    }
}
