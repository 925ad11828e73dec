//! Which data each live plot shows: the recorded columns up to the cursor, and the analysis
//! (exact periods, crossings, envelope, spectrum, growth law) laid over them. Builds plain
//! `charts::Figure`s; drawing them is `plots.rs`'s job.

use crate::charts::{Figure, Marker, Series, SeriesStyle};
use crate::trace::Column;

use super::chapter::PlotKind;
use super::runner::Run;

/// The caption (and accessible name) of a plot.
pub fn caption(kind: PlotKind) -> &'static str {
    match kind {
        PlotKind::Position => "Positions against time (mass 2 thinner; comparison runs dashed).",
        PlotKind::Velocity => "Velocities against time; the grey lines are light speed, ±c.",
        PlotKind::Energy => "Energy relative to its value at release.",
        PlotKind::Phase => "Phase portrait: position against momentum (velocity for Newtonian models).",
        PlotKind::PeriodAmplitude => {
            "Period against amplitude: exact T₁(a), its small- and large-amplitude limits, and the runs."
        }
        PlotKind::Envelope => "Amplitude envelope of mass 1 with the growth law and its blow-up time.",
        PlotKind::Spectrum => "Spectrum of x₁, with the undelayed frequency √2/2π.",
        PlotKind::Delay => "The delay τ − r: how old the news each test mass feels is.",
        PlotKind::HalfPeriod => "Half periods against time with the thesis's and the adiabatic prediction.",
        PlotKind::Spacetime => "Spacetime: world lines of both masses, light signals at 45°.",
    }
}

/// Plots built from an analysis of the whole recording, refreshed a few times a second.
pub fn is_slow(kind: PlotKind) -> bool {
    matches!(
        kind,
        PlotKind::Envelope | PlotKind::Spectrum | PlotKind::HalfPeriod | PlotKind::PeriodAmplitude
    )
}

/// The recorded rows of `run` up to time `tau`: a column's slice.
pub fn upto(run: &Run, tau: f64, column: Column) -> &[f64] {
    let end = run.row_at(tau) + 1;
    &run.trace.column(column)[..end]
}

/// A run's style: palette colour by index, dashed if it is a comparison run.
pub fn run_style(i: usize, run: &Run) -> SeriesStyle {
    let style = if run.spec.overlay {
        SeriesStyle::dashed(i)
    } else {
        SeriesStyle::solid(i)
    };
    style.with_width(1.6)
}

fn xy(run: &Run, tau: f64, x: Column, y: Column) -> Vec<(f64, f64)> {
    let (xs, ys) = (upto(run, tau, x), upto(run, tau, y));
    xs.iter().copied().zip(ys.iter().copied()).collect()
}

/// A per-run time plot of column `c1` (and `c2` for two-mass runs, thinner).
fn time_plot(title: &str, y_label: &str, runs: &[Run], tau: f64, c1: Column, c2: Column) -> Figure {
    let mut fig = Figure::new(title, "τ", y_label);
    for (i, run) in runs.iter().enumerate() {
        let style = run_style(i, run);
        fig.series.push(Series::new(run.spec.label.clone(), xy(run, tau, Column::Tau, c1), style));
        if run.spec.params.is_two_mass() {
            fig.series.push(Series::new("", xy(run, tau, Column::Tau, c2), style.with_width(0.8)));
        }
    }
    fig.legend = runs.len() > 1;
    fig
}

/// A marker at the cursor on each run's main curve (so the series layer always shows the now).
fn now_markers(fig: &mut Figure, runs: &[Run], tau: f64, x: Column, y: Column) {
    for (i, run) in runs.iter().enumerate() {
        let point = xy(run, tau, x, y).last().copied();
        if let Some(p) = point {
            fig.series.push(Series::new("", vec![p], SeriesStyle::markers(i, Marker::Circle)));
        }
    }
}

/// Builds the figure of one plot for the runs at cursor `tau`.
pub fn build(kind: PlotKind, runs: &[Run], tau: f64) -> Figure {
    use super::figures_analysis as an;
    match kind {
        PlotKind::Position => {
            let mut fig = time_plot("Position", "x", runs, tau, Column::X1, Column::X2);
            now_markers(&mut fig, runs, tau, Column::Tau, Column::X1);
            fig
        }
        PlotKind::Velocity => {
            let mut fig = time_plot("Velocity", "v / c", runs, tau, Column::V1, Column::V2);
            if runs.iter().any(|r| xy(r, tau, Column::Tau, Column::V1).iter().any(|p| p.1.abs() > 0.5)) {
                fig = fig.with_hline(1.0, "c").with_hline(-1.0, "−c");
            }
            now_markers(&mut fig, runs, tau, Column::Tau, Column::V1);
            fig
        }
        PlotKind::Energy => an::energy(runs, tau),
        PlotKind::Phase => an::phase(runs, tau),
        PlotKind::PeriodAmplitude => an::period_amplitude(runs, tau),
        PlotKind::Envelope => an::envelope(runs, tau),
        PlotKind::Spectrum => an::spectrum(runs, tau),
        PlotKind::Delay => an::delay(runs, tau),
        PlotKind::HalfPeriod => an::half_period(runs, tau),
        PlotKind::Spacetime => an::spacetime(runs, tau),
    }
}
