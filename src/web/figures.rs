//! Which data each live plot shows: the recorded columns up to the cursor, and the analysis
//! (exact periods, crossings, envelope, spectrum, growth law) laid over them. Builds plain
//! `charts::Figure`s; drawing them is `plots.rs`'s job.

use crate::charts::{self, line_figure, Curve, Figure, Marker, Series, SeriesStyle};
use crate::quantity::Quantity;
use crate::trace::Column;

use super::chapter::PlotKind;
use super::event_list::mark_events;
use super::figures_analysis as an;
use super::recording::{history, mark_ends, run_style, span, tag, upto};
use super::runner::View;
use super::selection::Pick;
use super::xy_choice::XyAxes;
use crate::experiment::Run;

/// The caption (and accessible name) of a plot.
pub fn caption(kind: PlotKind) -> &'static str {
    match kind {
        PlotKind::Position => "Positions against time (with several runs: mass 2 thinner, comparison runs dashed).",
        PlotKind::Velocity => "Velocities against time; the grey lines are light speed, ±c.",
        PlotKind::Energy => "Energy: its change since release (relative to it when runs are compared).",
        PlotKind::Phase => "Phase portrait: position against momentum (velocity for Newtonian models).",
        PlotKind::PeriodAmplitude => {
            "Period against amplitude: exact T₁(a), its small- and large-amplitude limits, and the runs."
        }
        PlotKind::Envelope => "Amplitude envelope of mass 1 with the growth law and its blow-up time.",
        PlotKind::Spectrum => "Spectrum of x₁, with the undelayed frequency √2/2π.",
        PlotKind::Delay => "The delay τ − r: how old the news each test mass feels is.",
        PlotKind::HalfPeriod => "Half periods against time with the thesis's and the adiabatic prediction.",
        PlotKind::EnergySplit => {
            "Where the energy is: the masses' kinetic energy, the spring's (model R: (x₁ − x₂)²/2; the chain: its beads' kinetic plus its segments' elastic energy) and their total."
        }
        PlotKind::Growth => {
            "Mass 1's swing at each turning point on a log scale, with model R's law e^(στ), σ the real part of the root of s² + 1 + e^(−sL) = 0."
        }
        PlotKind::Xy => {
            "Graph anything: choose the quantities across and up from the run's columns (the CSV's), over the same window as the phase portrait."
        }
        PlotKind::Spacetime => {
            "Spacetime: world lines of both masses over the whole run (or its last periods), and the light signals each mass feels at the cursor, sent by the other at its retarded time."
        }
    }
}

/// Plots of the whole recording (trends and analyses): refreshed a few times a second, one per
/// frame, while the plots of the present (position, velocity, phase, spacetime) follow every
/// frame.
pub fn is_history(kind: PlotKind) -> bool {
    matches!(
        kind,
        PlotKind::Energy
            | PlotKind::Delay
            | PlotKind::Envelope
            | PlotKind::Spectrum
            | PlotKind::HalfPeriod
            | PlotKind::PeriodAmplitude
            | PlotKind::EnergySplit
            | PlotKind::Growth
    )
}

fn xy(run: &Run, view: &View, x: Column, y: Column) -> Vec<(f64, f64)> {
    let (xs, ys) = (span(run, view, x), span(run, view, y));
    xs.iter().copied().zip(ys.iter().copied()).collect()
}

/// A per-run time plot of column `c1` (and `c2` for two-mass runs, thinner) over the view's
/// window, with a marker at the cursor on each run's main curve (so the series layer always
/// shows the present).
fn time_plot(
    title: &str,
    y_label: &str,
    runs: &[Pick],
    view: &View,
    c1: Column,
    c2: Column,
) -> Figure {
    let mut curves = Vec::new();
    let mut owners = Vec::new();
    let single_pair = matches!(runs, [p] if p.run.params().is_two_mass());
    for p in runs {
        let (run, t) = (p.run, span(p.run, view, Column::Tau));
        let style = run_style(p.colour, run);
        if single_pair {
            // One pair of masses: each mass in its own colour, named in the legend.
            curves.push(Curve::xy("mass 1", t, span(run, view, c1)).styled(style));
            let second = SeriesStyle::solid(p.colour + 1).with_width(1.2);
            curves.push(Curve::xy("mass 2", t, span(run, view, c2)).styled(second));
            owners.extend([p.id, p.id]);
            continue;
        }
        curves.push(Curve::xy(&run.spec().label, t, span(run, view, c1)).styled(style));
        owners.push(p.id);
        if run.params().is_two_mass() {
            curves.push(Curve::xy("", t, span(run, view, c2)).styled(style.with_width(0.8)));
            owners.push(p.id);
        }
    }
    let mut fig = line_figure(title, "time τ", y_label, &curves)
        .with_legend(runs.len() > 1 || single_pair)
        .with_x_range(view.from, view.to);
    tag(&mut fig, &owners);
    for p in runs {
        if let Some(now) = xy(p.run, view, Column::Tau, c1).last().copied() {
            let style = SeriesStyle::markers(p.colour, Marker::Circle);
            fig.series
                .push(Series::new("", vec![now], style).of_run(p.id));
        }
    }
    fig
}

/// Energy: E − E₀ for one run (the charts' energy plot), (E − E₀)/E₀ per run when several are
/// compared, and |E − E₀|/E₀ for every run on a log axis (`log`).
fn energy(runs: &[Pick], tau: f64, log: bool) -> Figure {
    if let ([p], false) = (runs, log) {
        let (t, e) = history(
            upto(p.run, tau, Column::Tau),
            upto(p.run, tau, Column::Energy),
        );
        let mut fig = charts::energy(&t, &e);
        tag(&mut fig, &[p.id]);
        mark_ends(&mut fig);
        return fig;
    }
    let ratios: Vec<(Vec<f64>, Vec<f64>)> = runs
        .iter()
        .map(|p| {
            let (t, e) = history(
                upto(p.run, tau, Column::Tau),
                upto(p.run, tau, Column::Energy),
            );
            let e0 = e.first().copied().filter(|v| *v != 0.0).unwrap_or(1.0);
            let change = |v: &f64| {
                if log {
                    (v - e0).abs() / e0.abs()
                } else {
                    (v - e0) / e0.abs()
                }
            };
            (t, e.iter().map(change).collect())
        })
        .collect();
    // Conserved energies change by 1e-6 or so: the axis puts the power of ten in its title.
    let curves: Vec<Curve> = runs
        .iter()
        .zip(&ratios)
        .map(|(p, (t, r))| Curve::xy(&p.run.spec().label, t, r).styled(run_style(p.colour, p.run)))
        .collect();
    let y_label = if log {
        "|E − E₀| / E₀"
    } else {
        "(E − E₀) / E₀"
    };
    let mut fig = line_figure("Relative energy change", "time τ", y_label, &curves)
        .with_legend(runs.len() > 1);
    tag(&mut fig, &runs.iter().map(|p| p.id).collect::<Vec<_>>());
    mark_ends(&mut fig);
    fig
}

/// Phase portrait of mass 1 over the view's window: (x, p) for relativistic models, (x, v)
/// otherwise; the graph's figure of those axes (one orbit per run, thinned, with the present
/// marked) under its own title.
fn phase(runs: &[Pick], view: &View) -> Figure {
    let relativistic = runs
        .first()
        .is_some_and(|p| p.run.params().model.is_relativistic());
    let y = if relativistic { Column::P1 } else { Column::V1 };
    let axes = XyAxes {
        x: Quantity::Column(Column::X1),
        y: Quantity::Column(y),
    };
    let mut fig = super::figures_xy::xy_plot(runs, view, axes);
    fig.title = "Phase portrait".to_string();
    fig
}

/// What a plot is asked to show besides the runs.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Options {
    /// A log y axis, where the plot offers one (energy as |E − E₀|/E₀).
    pub log: bool,
    /// The spacetime diagram: only the last few periods before the cursor, at equal scales
    /// (light at 45°), instead of the whole run.
    pub recent: bool,
    /// The graph-anything plot's axes.
    pub xy: XyAxes,
}

/// Builds the figure of one plot for the runs `runs` as `view` shows them (on a log y axis
/// when asked and offered); the time plots carry a mark at each event up to the cursor.
pub fn build(kind: PlotKind, runs: &[Pick], view: &View, options: Options) -> Figure {
    let tau = view.tau;
    let log = options.log && kind.offers_log();
    let mut fig = match kind {
        PlotKind::Position => {
            time_plot("Position", "position x", runs, view, Column::X1, Column::X2)
        }
        PlotKind::Velocity => {
            let fig = time_plot(
                "Velocity",
                "velocity v / c",
                runs,
                view,
                Column::V1,
                Column::V2,
            );
            let fast = runs
                .iter()
                .any(|p| span(p.run, view, Column::V1).iter().any(|v| v.abs() > 0.5));
            if fast {
                fig.with_hline(1.0, "c").with_hline(-1.0, "−c")
            } else {
                fig
            }
        }
        PlotKind::Energy => energy(runs, tau, log),
        PlotKind::Phase => phase(runs, view),
        PlotKind::PeriodAmplitude => an::period_amplitude(runs, tau),
        PlotKind::Envelope => an::envelope(runs, tau),
        PlotKind::Spectrum => an::spectrum(runs, tau),
        PlotKind::Delay => an::delay(runs, tau),
        PlotKind::HalfPeriod => an::half_period(runs, tau),
        PlotKind::Spacetime => super::figures_spacetime::spacetime(runs, tau, options.recent),
        PlotKind::EnergySplit => super::figures_spring::energy_split(runs, tau),
        PlotKind::Growth => super::figures_spring::growth(runs, tau),
        PlotKind::Xy => super::figures_xy::xy_plot(runs, view, options.xy),
    };
    if log {
        charts::to_log_y(&mut fig);
    }
    // The time plots mark each event that has happened by the cursor (see `event_list`).
    match kind {
        PlotKind::Position | PlotKind::Velocity => {
            mark_events(&mut fig, runs, tau, (view.from, view.to));
        }
        PlotKind::Energy => mark_events(&mut fig, runs, tau, (0.0, tau)),
        _ => {}
    }
    fig
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::web::chapter::Chapter;
    use crate::web::runner::Runner;
    use crate::web::settings::Settings;

    #[test]
    fn every_plot_of_every_chapter_builds_at_release_and_later() {
        for chapter in Chapter::ALL {
            let mut runner = Runner::new(Settings::new(chapter).runs(), 0).expect("runs");
            for steps in [0, 2000] {
                runner.advance_live(steps);
                for &kind in chapter.plots() {
                    let fig = build(
                        kind,
                        &crate::web::selection::all(runner.runs()),
                        &runner.view(),
                        Options::default(),
                    );
                    let points: usize = fig.series.iter().map(|s| s.points.len()).sum();
                    let needs_data = kind == PlotKind::Spectrum && steps == 0; // 16 rows at least
                    assert!(
                        points > 0 || needs_data,
                        "{chapter:?} {kind:?} after {steps} steps: no points"
                    );
                }
            }
        }
    }
}
