//! The figure one panel of a plot draws, whether on the page or in an SVG export: built for
//! its runs, titled after its run when it is one of several panels, shown over the zoomed time
//! range when there is one, with the run that would bury the others (if any) set aside to be
//! clipped; and the legend a plot shows beside its canvases. Plain data: tested natively.

use super::display_units::{Dimension, UnitSystem};
use super::plot_units::in_units;
use crate::charts::{
    bounds_without, outlier_run, scientific, AxisRange, Figure, SeriesStyle, CLIPPED_NOTE,
};
use crate::experiment::Run;

use super::chapter::PlotKind;
use super::figures::{build, Options};
use super::recording::run_style;
use super::runner::View;
use super::selection::{Layout, Pick, Selection};

/// How one plot is asked to look: options, zoom, and whether it is one of several panels.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PanelAsk {
    /// Log scale and the spacetime diagram's window.
    pub options: Options,
    /// The zoomed time range of a time plot.
    pub zoom_x: Option<AxisRange>,
    /// The zoomed y range of this panel (a dragged box), in the figure's y units.
    pub zoom_y: Option<AxisRange>,
    /// Whether the panel is one of several (its title then names its run).
    pub panelled: bool,
    /// The units the page shows; the zoomed ranges are in them.
    pub units: UnitSystem,
}

/// A panel's figure and the run it draws clipped.
pub struct PanelFigure {
    /// The figure, ranges not yet fitted where automatic.
    pub fig: Figure,
    /// The run whose range is more than ten times the others': the y axis is fitted without
    /// it and it is drawn clipped with edge markers (see `charts::outliers`).
    pub clipped: Option<usize>,
}

impl PanelFigure {
    /// The y bounds the axis is fitted to: the data in the x range without the clipped run.
    pub fn fit_bounds(&self) -> Option<AxisRange> {
        fit_bounds(&self.fig, self.clipped)
    }
}

/// The y bounds of `fig`'s data in its x range, without run `clipped` (if any).
pub fn fit_bounds(fig: &Figure, clipped: Option<usize>) -> Option<AxisRange> {
    match clipped {
        Some(run) => bounds_without(fig, fig.x_range, run),
        None => crate::charts::data_bounds(fig, fig.x_range).1,
    }
}

/// The figure of one panel of a plot of `kind` showing `picks`.
pub fn panel_figure(kind: PlotKind, picks: &[Pick], view: &View, ask: &PanelAsk) -> PanelFigure {
    figure_with(kind, picks, picks.len(), view, ask, |_| {})
}

/// The figure of one panel showing `all`, of which the first `live` are the runs shown (the
/// others, kept runs, are set apart by `apart` before the axes choose a run to clip: see
/// `ghosts::ghosted_figure`). Titled and styled after the live runs.
pub fn figure_with(
    kind: PlotKind,
    all: &[Pick],
    live: usize,
    view: &View,
    ask: &PanelAsk,
    apart: fn(&mut Figure),
) -> PanelFigure {
    let picks = &all[..live.min(all.len())];
    let zoom = ask.zoom_x.filter(|_| kind.is_time_plot());
    // A zoom is in the units shown; the window it asks of the runs is in τ.
    let per_tau = ask.units.factor(Dimension::Time);
    let window = match zoom {
        Some((from, to)) => View {
            tau: view.tau,
            from: from / per_tau,
            to: to / per_tau,
        },
        None => *view,
    };
    let mut fig = build(kind, all, &window, ask.options);
    apart(&mut fig);
    in_units(&mut fig, kind, ask.options.xy, &ask.units);
    if let Some(z) = zoom {
        fig.x_range = Some(z);
        fig.soft_ranges.0 = false;
    }
    if let Some(z) = ask.zoom_y {
        fig.y_range = Some(z);
        fig.soft_ranges.1 = false;
    }
    if let (true, [pick]) = (ask.panelled, picks) {
        fig.title = format!("{}: {}", fig.title, pick.run.spec().label);
        // Alone in its panel, a comparison run needs no dashes to tell it from the others:
        // drawn as the main run is, the panels read alike and match the legend's key.
        let dashed = run_style(pick.colour, pick.run);
        for s in fig.series.iter_mut() {
            if s.run == Some(pick.id) && dashed.dashed && s.style == dashed {
                s.style.dashed = false;
            }
        }
    }
    let clipped = (picks.len() > 1 && !fig.y_log && fig.y_range.is_none())
        .then(|| outlier_run(&fig, fig.x_range))
        .flatten();
    PanelFigure { fig, clipped }
}

/// A value as the crosshair shows it: four significant digits, scientific when tiny or huge.
pub fn readout_number(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-3..1e5).contains(&a) {
        scientific(v, 3)
    } else {
        let decimals = if a == 0.0 {
            0
        } else {
            (3 - a.log10().floor() as i32).clamp(0, 6)
        };
        format!("{v:.*}", decimals as usize).replace('-', "−")
    }
}

/// One entry of a plot's legend.
#[derive(Debug, Clone, PartialEq)]
pub struct LegendEntry {
    /// What it says.
    pub label: String,
    /// How its sample is drawn; `None`: no sample (a run drawn in panels, by itself).
    pub style: Option<SeriesStyle>,
    /// The run it shows and hides, if it is a run's entry (a button then).
    pub run: Option<usize>,
    /// Whether that run is shown.
    pub shown: bool,
}

/// The legend of a plot whose panels drew `figs` over `runs`: with several runs, one entry per
/// run (shown or not: a hidden run's entry brings it back), then every other labelled series
/// once. Overlaid, a run's entry carries its colour (and says when the run is clipped); in
/// panels the runs' own parts (mass 1, mass 2) are keys and the run entries have no sample.
pub fn legend(
    figs: &[&Figure],
    runs: &[Run],
    selection: &Selection,
    clipped: Option<usize>,
) -> Vec<LegendEntry> {
    let several = runs.len() > 1;
    let overlaid = selection.layout == Layout::Overlay;
    let mut out: Vec<LegendEntry> = Vec::new();
    if several {
        for (id, run) in runs.iter().enumerate() {
            let mut label = run.spec().label.clone();
            if clipped == Some(id) {
                label = format!("{label} {CLIPPED_NOTE}");
            }
            let style = overlaid.then(|| run_style(id, run));
            out.push(LegendEntry {
                label,
                style,
                run: Some(id),
                shown: selection.is_shown(id),
            });
        }
    }
    // A run's own curves are its entry when runs are overlaid; what else it carries (the
    // first run's growth law, say) is a key.
    let own = |s: &&crate::charts::Series| {
        let run = s.run.and_then(|id| runs.get(id));
        several && overlaid && run.is_some_and(|r| s.label.starts_with(&r.spec().label))
    };
    let keys = figs
        .iter()
        .filter(|f| f.legend)
        .flat_map(|f| f.legend_entries());
    for s in keys.filter(|s| !own(s)) {
        let label = s.label.trim_end_matches(CLIPPED_NOTE).trim_end();
        if !out.iter().any(|e| e.run.is_none() && e.label == label) {
            out.push(LegendEntry {
                label: label.to_string(),
                style: Some(s.style),
                run: None,
                shown: true,
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::web::chapter::Chapter;
    use crate::web::runner::Runner;
    use crate::web::settings::Settings;

    fn fig22() -> Runner {
        let mut s = Settings::new(Chapter::Delayed);
        s.set("preset", "fig2.2").expect("preset");
        s.set("method", "accurate").expect("accurate");
        Runner::new(s.runs(), 12_000).expect("runs") // τ = 60: (c) has passed light speed
    }

    #[test]
    fn a_time_zoom_is_in_the_units_shown_and_asks_the_runs_for_tau() {
        use crate::analysis::units::{Units, SPEED_OF_LIGHT};
        use crate::web::selection::all;
        let runner = Runner::new(Settings::new(Chapter::Intro).runs(), 2000).expect("runs");
        // 4 kg on 1 N/m: t0 = 2 s, so seconds 2 to 4 are τ 1 to 2.
        let ask = PanelAsk {
            zoom_x: Some((2.0, 4.0)),
            units: UnitSystem::Si(Units::new(4.0, 1.0).expect("valid units")),
            ..PanelAsk::default()
        };
        let pf = panel_figure(
            PlotKind::Position,
            &all(runner.runs()),
            &runner.view(),
            &ask,
        );
        assert_eq!(pf.fig.x_range, Some((2.0, 4.0)));
        let xs: Vec<f64> = pf.fig.series[0].points.iter().map(|p| p.0).collect();
        assert!(xs.len() > 10, "the window holds data: {}", xs.len());
        // The runs are asked from τ = 1 (the chart clips what lies past the zoom's end).
        assert!((xs[0] - 2.0).abs() < 0.03, "starts at 2 s: {}", xs[0]);
        assert!(xs.iter().all(|x| *x >= 1.97), "nothing before the window");
        // x = a cos τ classically: its value at 2 s (τ = 1) is a cos 1 × x0, x0 = 2 c metres.
        let a = runner.runs()[0].params().a;
        let first = pf.fig.series[0].points[0];
        let exact = a * (first.0 / 2.0).cos() * 2.0 * SPEED_OF_LIGHT;
        assert!(
            (first.1 - exact).abs() < 1e-3 * 2.0 * SPEED_OF_LIGHT,
            "{first:?} against {exact}"
        );
    }

    #[test]
    fn overlaid_runs_of_figure_2_2_clip_the_runaway_run_and_fit_the_others() {
        let r = fig22();
        let sel = Selection::new(3, Layout::Overlay);
        let panels = sel.panels(PlotKind::Position, r.runs());
        let pf = panel_figure(
            PlotKind::Position,
            &panels[0],
            &r.view(),
            &PanelAsk::default(),
        );
        assert_eq!(pf.clipped, Some(2), "(c) a = 0.05 buries (a) and (b)");
        let (lo, hi) = pf.fit_bounds().expect("bounds");
        let b_max = r.runs()[1]
            .trace()
            .column(crate::trace::Column::X1)
            .iter()
            .fold(0.0_f64, |m, x| m.max(x.abs()));
        assert!(
            hi >= b_max && hi < 2.0 * b_max && lo <= -b_max * 0.5,
            "{lo}..{hi} against (b)'s {b_max}"
        );
        // Released 10 times apart, (b) has grown since: more than 10 times (a)'s range.
        let mut hidden = sel.clone();
        hidden.set_shown(2, false).expect("hide (c)");
        let panels = hidden.panels(PlotKind::Position, r.runs());
        let pf = panel_figure(
            PlotKind::Position,
            &panels[0],
            &r.view(),
            &PanelAsk::default(),
        );
        assert_eq!(pf.clipped, Some(1));
        // Runs of one size share the scale: chapter 3's two stiffnesses.
        let s = Settings::new(Chapter::Combined);
        let r = Runner::new(s.runs(), 5000).expect("runs");
        let panels = Selection::new(2, Layout::Overlay).panels(PlotKind::Position, r.runs());
        let pf = panel_figure(
            PlotKind::Position,
            &panels[0],
            &r.view(),
            &PanelAsk::default(),
        );
        assert_eq!(pf.clipped, None);
    }

    #[test]
    fn panels_are_titled_after_their_run_and_never_clip() {
        let r = fig22();
        let sel = Selection::new(3, Layout::Panels);
        let ask = PanelAsk {
            panelled: true,
            ..PanelAsk::default()
        };
        for (i, panel) in sel.panels(PlotKind::Position, r.runs()).iter().enumerate() {
            let pf = panel_figure(PlotKind::Position, panel, &r.view(), &ask);
            assert_eq!(pf.clipped, None);
            assert!(
                pf.fig.title.ends_with(&r.runs()[i].spec().label),
                "{}",
                pf.fig.title
            );
        }
    }

    #[test]
    fn a_comparison_run_is_dashed_overlaid_and_solid_alone_in_its_panel() {
        let s = Settings::new(Chapter::Combined);
        let r = Runner::new(s.runs(), 2000).expect("runs");
        assert!(
            r.runs()[1].spec().comparison,
            "chapter 3's second run compares"
        );
        let dashes = |layout, panelled: bool| -> Vec<bool> {
            let panels = Selection::new(2, layout).panels(PlotKind::Position, r.runs());
            let ask = PanelAsk {
                panelled,
                ..PanelAsk::default()
            };
            let pf = panel_figure(
                PlotKind::Position,
                panels.last().expect("a panel"),
                &r.view(),
                &ask,
            );
            pf.fig
                .series
                .iter()
                .filter(|s| s.run == Some(1))
                .map(|s| s.style.dashed)
                .collect()
        };
        let overlaid = dashes(Layout::Overlay, false);
        assert!(overlaid.contains(&true), "overlaid: told apart by dashes");
        let alone = dashes(Layout::Panels, true);
        assert!(
            !alone.is_empty() && !alone.contains(&true),
            "alone: {alone:?}"
        );
    }

    #[test]
    fn a_zoom_sets_the_time_range_of_time_plots_only() {
        let r = fig22();
        let sel = Selection::new(3, Layout::Overlay);
        let panels = sel.panels(PlotKind::Energy, r.runs());
        let ask = PanelAsk {
            zoom_x: Some((10.0, 20.0)),
            ..PanelAsk::default()
        };
        let pf = panel_figure(PlotKind::Energy, &panels[0], &r.view(), &ask);
        assert_eq!(pf.fig.x_range, Some((10.0, 20.0)));
        let pf = panel_figure(PlotKind::Spectrum, &panels[0], &r.view(), &ask);
        assert_ne!(pf.fig.x_range, Some((10.0, 20.0)), "frequency is not time");
        let ask = PanelAsk {
            options: Options {
                log: true,
                ..Options::default()
            },
            ..PanelAsk::default()
        };
        let pf = panel_figure(PlotKind::Energy, &panels[0], &r.view(), &ask);
        assert!(
            pf.fig.y_log && pf.clipped.is_none(),
            "a log axis shows every run"
        );
        assert_eq!(pf.fig.y_label, "|E − E₀| / E₀");
    }

    #[test]
    fn crosshair_numbers_have_four_significant_digits_and_a_real_minus() {
        assert_eq!(readout_number(12.3456), "12.35");
        assert_eq!(readout_number(-0.0123456), "−0.01235");
        assert_eq!(readout_number(0.0), "0");
        assert_eq!(readout_number(1234.5678), "1235");
        assert_eq!(readout_number(3.2e-6), "3.200×10⁻⁶");
        assert_eq!(readout_number(-4.5e7), "−4.500×10⁷");
    }

    #[test]
    fn the_legend_lists_every_run_then_the_other_keys_once() {
        let r = fig22();
        let mut sel = Selection::new(3, Layout::Overlay);
        sel.set_shown(1, false).expect("hide (b)");
        let panels = sel.panels(PlotKind::Envelope, r.runs());
        let pf = panel_figure(
            PlotKind::Envelope,
            &panels[0],
            &r.view(),
            &PanelAsk::default(),
        );
        let entries = legend(&[&pf.fig], r.runs(), &sel, Some(2));
        let runs: Vec<(Option<usize>, bool)> =
            entries.iter().take(3).map(|e| (e.run, e.shown)).collect();
        assert_eq!(
            runs,
            vec![(Some(0), true), (Some(1), false), (Some(2), true)]
        );
        assert!(entries[2].label.ends_with(CLIPPED_NOTE));
        assert!(
            entries[..3].iter().all(|e| e.style.is_some()),
            "overlaid: run colours"
        );
        assert!(entries[3..].iter().all(|e| e.run.is_none()));
        assert!(
            entries.iter().any(|e| e.label.starts_with("growth law")),
            "{entries:?}"
        );
        sel.layout = Layout::Panels;
        let panels = sel.panels(PlotKind::Position, r.runs());
        let figs: Vec<PanelFigure> = panels
            .iter()
            .map(|p| {
                panel_figure(
                    PlotKind::Position,
                    p,
                    &r.view(),
                    &PanelAsk {
                        panelled: true,
                        ..PanelAsk::default()
                    },
                )
            })
            .collect();
        let refs: Vec<&Figure> = figs.iter().map(|f| &f.fig).collect();
        let entries = legend(&refs, r.runs(), &sel, None);
        let keys: Vec<&str> = entries
            .iter()
            .filter(|e| e.run.is_none())
            .map(|e| e.label.as_str())
            .collect();
        assert_eq!(
            keys,
            ["mass 1", "mass 2"],
            "each once, though every panel has them"
        );
        assert!(entries
            .iter()
            .filter(|e| e.run.is_some())
            .all(|e| e.style.is_none()));
    }
}
