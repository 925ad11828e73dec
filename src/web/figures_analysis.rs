//! The plots that lay analysis over the recording: energy, phase portrait, period against
//! amplitude, growth envelope, spectrum, delay, half periods and the spacetime diagram.

use std::f64::consts::{PI, SQRT_2};

use crate::analysis::crossings::{envelope as turning_envelope, half_periods, periods};
use crate::analysis::crossings::zero_crossings_with_velocity;
use crate::analysis::exact::{relativistic_period, relativistic_period_large, relativistic_period_small};
use crate::analysis::spectrum::spectrum as power_spectrum;
use crate::charts::{Figure, Marker, Series, SeriesStyle};
use crate::params::Model;
use crate::trace::Column;

use super::figures::{run_style, upto};
use super::runner::Run;

fn zip(xs: &[f64], ys: &[f64]) -> Vec<(f64, f64)> {
    xs.iter().copied().zip(ys.iter().copied()).collect()
}

/// Energy over its release value, per run.
pub fn energy(runs: &[Run], tau: f64) -> Figure {
    let mut fig = Figure::new("Energy", "τ", "E / E₀");
    for (i, run) in runs.iter().enumerate() {
        let (t, e) = (upto(run, tau, Column::Tau), upto(run, tau, Column::Energy));
        let e0 = e.first().copied().filter(|v| *v != 0.0).unwrap_or(1.0);
        let points = t.iter().zip(e).map(|(&t, &e)| (t, e / e0)).collect();
        fig.series.push(Series::new(run.spec.label.clone(), points, run_style(i, run)));
    }
    fig.legend = runs.len() > 1;
    fig
}

/// Phase portrait of mass 1: (x, p) for relativistic models, (x, v) otherwise.
pub fn phase(runs: &[Run], tau: f64) -> Figure {
    let relativistic = runs.first().is_some_and(|r| r.spec.params.model.is_relativistic());
    let (col, label) = if relativistic { (Column::P1, "p₁") } else { (Column::V1, "v₁") };
    let mut fig = Figure::new("Phase portrait", "x₁", label);
    for (i, run) in runs.iter().enumerate() {
        let points = zip(upto(run, tau, Column::X1), upto(run, tau, col));
        let now = points.last().copied();
        fig.series.push(Series::new(run.spec.label.clone(), points, run_style(i, run)));
        if let Some(p) = now {
            fig.series.push(Series::new("", vec![p], SeriesStyle::markers(i, Marker::Circle)));
        }
    }
    fig.legend = runs.len() > 1;
    fig
}

/// Measured full period of mass 1 (last one), if two periods have been recorded.
fn measured_period(run: &Run, tau: f64) -> Option<f64> {
    let crossings = zero_crossings_with_velocity(
        upto(run, tau, Column::Tau),
        upto(run, tau, Column::X1),
        upto(run, tau, Column::V1),
    );
    periods(&crossings).last().map(|p| p.1)
}

/// Period against amplitude: exact T1(a), both limits, classical 2π, and each run's period.
pub fn period_amplitude(runs: &[Run], tau: f64) -> Figure {
    let a_max = runs.iter().map(|r| r.spec.params.a.abs()).fold(2.0_f64, f64::max) * 1.15;
    let grid: Vec<f64> = (1..=120).map(|k| a_max * f64::from(k) / 120.0).collect();
    let curve = |f: fn(f64) -> f64| grid.iter().map(|&a| (a, f(a))).collect::<Vec<_>>();
    let mut fig = Figure::new("Period against amplitude", "a", "T")
        .with_series(Series::new("exact T₁(a)", curve(relativistic_period), SeriesStyle::solid(3)))
        .with_series(Series::new("2π(1 + 3a²/16)", curve(relativistic_period_small), SeriesStyle::dashed(2)))
        .with_series(Series::new("4a + 4/a", curve(relativistic_period_large), SeriesStyle::dashed(4)))
        .with_hline(2.0 * PI, "2π")
        .with_y_range(5.0, 4.0 * a_max + 2.0)
        .with_x_range(0.0, a_max);
    for (i, run) in runs.iter().enumerate() {
        let a = run.spec.params.a.abs();
        let point = match measured_period(run, tau) {
            Some(t) => (a, t),
            None => continue,
        };
        let label = format!("{} (measured)", run.spec.label);
        fig.series.push(Series::new(label, vec![point], SeriesStyle::markers(i, Marker::Square).with_width(2.0)));
    }
    fig
}

/// Amplitude envelope of mass 1 per run, with the growth law and its blow-up time.
pub fn envelope(runs: &[Run], tau: f64) -> Figure {
    let mut fig = Figure::new("Growth envelope", "τ", "amplitude |x₁|");
    for (i, run) in runs.iter().enumerate() {
        let points = turning_envelope(
            upto(run, tau, Column::Tau),
            upto(run, tau, Column::X1),
            upto(run, tau, Column::V1),
        );
        let style = SeriesStyle::solid(i).with_width(1.2).with_marker(Marker::Circle);
        fig.series.push(Series::new(run.spec.label.clone(), points, style));
        super::growth_overlay::add(&mut fig, i, run, tau);
    }
    fig
}

/// Power spectrum of x1 per run, with the undelayed frequency.
pub fn spectrum(runs: &[Run], tau: f64) -> Figure {
    let f0 = SQRT_2 / (2.0 * PI);
    let mut fig = Figure::new("Spectrum of x₁", "frequency f", "power (normalised)")
        .with_vline(f0, "√2/2π")
        .with_x_range(0.0, 4.0 * f0);
    for (i, run) in runs.iter().enumerate() {
        let x = upto(run, tau, Column::X1);
        let spacing = run.spec.params.dt * run.trace.stride() as f64;
        if x.len() < 16 {
            continue;
        }
        let s = power_spectrum(x, spacing);
        let top = s.power.iter().copied().fold(0.0_f64, f64::max);
        let scale = if top > 0.0 { 1.0 / top } else { 1.0 };
        let points = s.freq.iter().zip(&s.power).filter(|(f, _)| **f <= 4.0 * f0).map(|(&f, &p)| (f, p * scale)).collect();
        fig.series.push(Series::new(run.spec.label.clone(), points, SeriesStyle::solid(i).with_width(1.4)));
    }
    fig.with_y_range(0.0, 1.05)
}

/// The delay tau - r1 (and tau - r2, thinner) against tau.
pub fn delay(runs: &[Run], tau: f64) -> Figure {
    let mut fig = Figure::new("Delay of the news", "τ", "τ − r");
    for (i, run) in runs.iter().enumerate() {
        let t = upto(run, tau, Column::Tau);
        for (col, width, label) in [(Column::R1, 1.6, run.spec.label.clone()), (Column::R2, 0.8, String::new())] {
            let points = t.iter().zip(upto(run, tau, col)).map(|(&t, &r)| (t, t - r)).collect();
            fig.series.push(Series::new(label, points, run_style(i, run).with_width(width)));
        }
    }
    fig.legend = runs.len() > 1;
    fig
}

/// Half periods of mass 1 per run, with the predictions for this run's release.
pub fn half_period(runs: &[Run], tau: f64) -> Figure {
    let mut fig = Figure::new("Half period", "τ", "half period");
    for (i, run) in runs.iter().enumerate() {
        let crossings = zero_crossings_with_velocity(
            upto(run, tau, Column::Tau),
            upto(run, tau, Column::X1),
            upto(run, tau, Column::V1),
        );
        let style = run_style(i, run).with_marker(Marker::Circle);
        fig.series.push(Series::new(run.spec.label.clone(), half_periods(&crossings), style));
    }
    if let Some(main) = runs.first().filter(|r| r.spec.params.model == Model::Combined) {
        super::growth_overlay::add_period_predictions(&mut fig, main, tau);
    }
    fig
}

/// Spacetime diagram of the main run: world lines and light signals, the latest window.
pub fn spacetime(runs: &[Run], tau: f64) -> Figure {
    super::growth_overlay::spacetime(runs, tau)
}
