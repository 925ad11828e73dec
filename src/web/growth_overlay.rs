//! Overlays from the analysis module on the delayed-model plots: the growth law with its
//! blow-up time, the period predictions of chapter 3, and the spacetime diagram's light signals.

use crate::analysis::exact::two_mass_relativistic_period;
use crate::analysis::growth::{blow_up_time, growth_amplitude, growth_envelope};
use crate::charts::{nice_bounds, Figure, Series, SeriesStyle};
use crate::params::Model;
use crate::trace::Column;

use super::figures::upto;
use super::runner::{column_at, Run};

/// Adds run `i`'s growth law A(τ) = a/(1 − 4aτ/3π) (symmetric delayed releases only) and,
/// when it is near, the blow-up time τ*.
pub fn add(fig: &mut Figure, i: usize, run: &Run, tau: f64) {
    let p = &run.spec.params;
    if p.model != Model::Delayed || p.x2.is_some() || p.v1 != 0.0 || p.v2 != 0.0 {
        return;
    }
    let a = p.a.abs();
    let star = blow_up_time(a);
    let end = tau.max(1.0).min(0.97 * star);
    let grid: Vec<f64> = (0..=200).map(|k| end * f64::from(k) / 200.0).collect();
    let law = growth_envelope(a, &grid);
    fig.series.push(Series::new(
        if i == 0 { "growth law" } else { "" },
        law,
        SeriesStyle::dashed(i).with_width(1.2),
    ));
    if star.is_finite() && star <= 1.3 * tau.max(10.0) {
        fig.vlines.push((star, format!("τ* = {star:.1}")));
    }
}

/// The thesis's period prediction for the combined model: the growth law's amplitude fed into
/// the two-mass relativistic period law, T2(A(τ))/2, as a half period.
pub fn add_period_predictions(fig: &mut Figure, main: &Run, tau: f64) {
    let a = main.spec.params.a.abs();
    let star = blow_up_time(a);
    let end = tau.max(1.0).min(0.97 * star);
    let points: Vec<(f64, f64)> = (0..=200)
        .map(|k| end * f64::from(k) / 200.0)
        .map(|t| (t, two_mass_relativistic_period(growth_amplitude(a, t)) / 2.0))
        .filter(|p| p.1.is_finite())
        .collect();
    fig.series.push(Series::new("thesis: T₂(A(τ))/2", points, SeriesStyle::dashed(3).with_width(1.2)));
}

/// World lines of both masses over the latest window of the main run, and the light signals
/// that reach each test mass: from the source where it was at the retarded time, at 45°.
pub fn spacetime(runs: &[Run], tau: f64) -> Figure {
    let mut fig = Figure::new("Spacetime", "x", "τ").with_equal_aspect();
    let Some(run) = runs.first() else { return fig };
    let extent = [Column::X1, Column::X2]
        .iter()
        .flat_map(|&c| run.trace.column(c).iter())
        .fold(1e-6_f64, |m, x| m.max(x.abs()));
    let (lo_x, hi_x) = nice_bounds(-1.1 * extent, 1.1 * extent);
    let window = 1.5 * (hi_x - lo_x);
    let page = (tau / (window / 2.0)).floor();
    let lo = ((page - 1.0) * window / 2.0).max(0.0);
    fig = fig.with_x_range(lo_x, hi_x).with_y_range(lo, lo + window);
    let t = upto(run, tau, Column::Tau);
    let start = t.partition_point(|&s| s < lo);
    for (col, label) in [(Column::X1, "mass 1"), (Column::X2, "mass 2")] {
        let xs = &upto(run, tau, col)[start..];
        let points = xs.iter().zip(&t[start..]).map(|(&x, &s)| (x, s)).collect();
        let width = if col == Column::X1 { 2.0 } else { 1.2 };
        fig.series.push(Series::new(label, points, SeriesStyle::solid(0).with_width(width)));
    }
    for (n, (test, source, retarded, colour)) in [
        (Column::X1, Column::X2, Column::R1, 5),
        (Column::X2, Column::X1, Column::R2, 6),
    ]
    .into_iter()
    .enumerate()
    {
        let mut points = Vec::new();
        let mut s = tau;
        while s >= lo {
            let r = column_at(&run.trace, retarded, s);
            points.push((column_at(&run.trace, source, r), r));
            points.push((column_at(&run.trace, test, s), s));
            points.push((f64::NAN, f64::NAN));
            s -= window / 10.0;
        }
        let label = if n == 0 { "light signals" } else { "" };
        fig.series.push(Series::new(label, points, SeriesStyle::solid(colour).with_width(1.2)));
    }
    fig
}
