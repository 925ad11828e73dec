//! Chapter 3 figures: two masses with relativistic momentum and the retarded force.
//!
//! 3.1 the predicted period growth; 3.2 the trajectories for a = 0.5 (momentum Verlet,
//! dt = 0.001, 30 000 steps); 3.3 prediction against the measured period; 3.4 and 3.5 the
//! period and trajectories with and without the rest-frame stiffness.

use super::chapter1::Built;
use super::runs::{max_difference, record, release, Run};
use super::{FigureError, Panel};
use crate::analysis::crossings::{periods, zero_crossings_with_velocity};
use crate::analysis::prediction;
use crate::charts::{Figure, Marker, Series, SeriesStyle};
use crate::params::{Method, Model, Stiffness};
use crate::trace::Column;

/// The thesis's chapter 3 release, step and step count.
pub const A: f64 = 0.5;
/// Time step of the chapter 3 runs.
pub const DT: f64 = 0.001;
/// Steps of each chapter 3 run (tau = 30).
pub const STEPS: u64 = 30_000;
/// Keep every this many steps (dt_out = 0.005; crossings use Hermite interpolation with v).
const EVERY: u64 = 5;
const TAU_LABEL: &str = "tau (units of sqrt(m/k))";

fn combined_run(stiffness: Stiffness, method: Method) -> Result<Run, FigureError> {
    let p = release(Model::Combined, stiffness, A, DT, method);
    record(&p, STEPS, EVERY)
}

/// Periods (mid time, period) of x1 from its zero crossings.
pub fn measured_periods(run: &Run) -> Vec<(f64, f64)> {
    let c = zero_crossings_with_velocity(
        run.col(Column::Tau),
        run.col(Column::X1),
        run.col(Column::V1),
    );
    periods(&c)
}

/// A line with markers for measured periods.
fn period_series(label: &str, points: Vec<(f64, f64)>, colour: usize, dashed: bool) -> Series {
    let style = if dashed {
        SeriesStyle::dashed(colour)
    } else {
        SeriesStyle::solid(colour)
    };
    Series::new(label, points, style.with_marker(Marker::Circle))
}

/// The two predictions over tau in [0, tau_end]: the thesis's (growth law into T2) and the
/// first-order adiabatic one.
fn prediction_series(tau_end: f64) -> Vec<Series> {
    let taus: Vec<f64> = (0..=600).map(|i| tau_end * i as f64 / 600.0).collect();
    let thesis = prediction::thesis_period_prediction(A, &taus);
    let adiabatic = prediction::adiabatic_period_prediction(A, &taus);
    vec![
        Series::new("thesis prediction: T2(A(tau)), growth law", thesis, SeriesStyle::dashed(3)),
        Series::new("adiabatic prediction (first order)", adiabatic, SeriesStyle::dashed(2)),
    ]
}

/// Figure 3.1: the predicted period against time.
pub fn prediction() -> Built {
    let tau_end = DT * STEPS as f64;
    let mut fig = Figure::new(
        "Fig. 3.1 — predicted period growth, combined model, a = 0.5",
        TAU_LABEL,
        "period T (units of sqrt(m/k))",
    )
    .with_x_range(0.0, tau_end)
    .with_hline(crate::analysis::exact::two_mass_relativistic_period(A), "T2(0.5), no delay");
    fig.series.extend(prediction_series(tau_end));
    let notes = vec![prediction::describe(A)];
    Ok((vec![Panel { suffix: "", figure: fig }], notes))
}

/// Figure 3.2: x1 and x2 of the combined model (momentum Verlet), accurate x1 dashed.
pub fn combined_trajectories() -> Built {
    let thesis = combined_run(Stiffness::Plain, Method::Thesis)?;
    let accurate = combined_run(Stiffness::Plain, Method::Accurate)?;
    let mut fig = Figure::new(
        "Fig. 3.2 — combined model, a = 0.5, dt = 0.001, 30 000 steps",
        TAU_LABEL,
        "position (units of c sqrt(m/k))",
    );
    fig.series.push(Series::new("x1 (momentum Verlet)", thesis.xy(Column::Tau, Column::X1), SeriesStyle::solid(0).with_width(1.5)));
    fig.series.push(Series::new("x2 (momentum Verlet)", thesis.xy(Column::Tau, Column::X2), SeriesStyle::solid(6).with_width(1.5)));
    fig.series.push(Series::new("x1 (accurate RK4)", accurate.xy(Column::Tau, Column::X1), SeriesStyle::dashed(1).with_width(1.0)));
    let diff = max_difference(accurate.col(Column::Tau), thesis.col(Column::X1), accurate.col(Column::X1), f64::INFINITY);
    let notes = vec![
        thesis.ending("Thesis run"),
        accurate.ending("Accurate run"),
        format!("Largest |x1(momentum Verlet) - x1(accurate)| over the run: {diff:.2e}."),
    ];
    Ok((vec![Panel { suffix: "", figure: fig }], notes))
}

/// Figure 3.3: measured periods (thesis scheme and accurate) against the predictions.
pub fn prediction_against_measured() -> Built {
    let thesis = combined_run(Stiffness::Plain, Method::Thesis)?;
    let accurate = combined_run(Stiffness::Plain, Method::Accurate)?;
    let tau_end = DT * STEPS as f64;
    let mut fig = Figure::new(
        "Fig. 3.3 — period growth: predictions against the combined model, a = 0.5",
        TAU_LABEL,
        "period T (units of sqrt(m/k))",
    )
    .with_x_range(0.0, tau_end);
    fig.series.extend(prediction_series(tau_end));
    let (pt, pa) = (measured_periods(&thesis), measured_periods(&accurate));
    let last = |p: &[(f64, f64)]| p.last().map_or("none".to_string(), |(t, x)| format!("{x:.6} at tau = {t:.2}"));
    let notes = vec![
        format!("Last measured period: momentum Verlet {}, accurate {}.", last(&pt), last(&pa)),
        prediction::describe(A),
    ];
    fig.series.push(period_series("measured (momentum Verlet)", pt, 0, false));
    fig.series.push(period_series("measured (accurate RK4)", pa, 1, true));
    Ok((vec![Panel { suffix: "", figure: fig }], notes))
}

/// Figure 3.4: measured period with kappa = 1 and with the rest-frame stiffness.
pub fn stiffness_periods() -> Built {
    let mut fig = Figure::new(
        "Fig. 3.4 — period before and after the rest-frame stiffness, a = 0.5",
        TAU_LABEL,
        "period T (units of sqrt(m/k))",
    )
    .with_x_range(0.0, DT * STEPS as f64);
    let mut notes = Vec::new();
    let variants = [(Stiffness::Plain, "kappa = 1"), (Stiffness::RestFrame, "rest-frame kappa = sqrt(1 - v^2)")];
    for (i, (stiffness, name)) in variants.into_iter().enumerate() {
        for (method, label) in [(Method::Thesis, "momentum Verlet"), (Method::Accurate, "accurate")] {
            let run = combined_run(stiffness, method)?;
            let p = measured_periods(&run);
            if let Some((t, x)) = p.last() {
                notes.push(format!("{name}, {label}: last period {x:.6} at tau = {t:.2}."));
            }
            fig.series.push(period_series(&format!("{name} ({label})"), p, 3 * i, method == Method::Accurate));
        }
    }
    Ok((vec![Panel { suffix: "", figure: fig }], notes))
}

/// Figure 3.5: x1 with kappa = 1 (grey in the thesis) and with the rest-frame stiffness.
pub fn stiffness_trajectories() -> Built {
    let plain = combined_run(Stiffness::Plain, Method::Thesis)?;
    let rest = combined_run(Stiffness::RestFrame, Method::Thesis)?;
    let mut fig = Figure::new(
        "Fig. 3.5 — x1 before and after the rest-frame stiffness, a = 0.5, momentum Verlet",
        TAU_LABEL,
        "x1 (units of c sqrt(m/k))",
    );
    fig.series.push(Series::new("kappa = 1", plain.xy(Column::Tau, Column::X1), SeriesStyle::solid(6).with_width(1.5)));
    fig.series.push(Series::new("rest-frame kappa = sqrt(1 - v^2)", rest.xy(Column::Tau, Column::X1), SeriesStyle::solid(3).with_width(1.5)));
    let notes = vec![plain.ending("kappa = 1"), rest.ending("Rest-frame stiffness")];
    Ok((vec![Panel { suffix: "", figure: fig }], notes))
}
