//! The plots that lay analysis over the recording: period against amplitude, growth envelope,
//! spectrum, delay and half periods. The charts' builders draw the first run picked; the other
//! runs (presets, the other stiffness) are added in their own colours, and every series that
//! shows a run is marked with it (`Series::run`).

use crate::analysis::adiabatic::adiabatic_growth;
use crate::analysis::crossings::zero_crossings_with_velocity;
use crate::analysis::crossings::{envelope as turning_envelope, half_periods, periods};
use crate::analysis::exact::{
    relativistic_period, relativistic_period_large, relativistic_period_small,
};
use crate::analysis::growth::{self, blow_up_time, growth_envelope};
use crate::analysis::period_law::PredictionPoint;
use crate::analysis::prediction::{self, thesis_prediction};
use crate::analysis::reference::reference_period;
use crate::analysis::spectrum::spectrum as power_spectrum;
use crate::charts::{self, line_figure, Curve, Figure, Marker, Series, SeriesStyle};
use crate::experiment::Run;
use crate::params::Stiffness;
use crate::trace::Column;
use std::cell::RefCell;

use super::recording::{history, recent_crossings, run_style, tag, uniform, upto};
use super::selection::Pick;

/// Zero crossings of mass 1 up to `tau`.
fn crossings(run: &Run, tau: f64) -> Vec<f64> {
    zero_crossings_with_velocity(
        upto(run, tau, Column::Tau),
        upto(run, tau, Column::X1),
        upto(run, tau, Column::V1),
    )
}

fn marker_series(label: String, points: Vec<(f64, f64)>, i: usize) -> Series {
    let style = SeriesStyle::markers(i, Marker::Square);
    Series::new(
        label,
        points,
        SeriesStyle {
            marker_size: 5.0,
            ..style
        },
    )
}

/// Period against amplitude: exact T1(a) with both limits, the first run's measured period,
/// and the other runs' (figure 1.1's three releases).
pub fn period_amplitude(runs: &[Pick], tau: f64) -> Figure {
    let a_max = runs
        .iter()
        .map(|p| p.run.params().a.abs())
        .fold(2.0_f64, f64::max)
        * 1.15;
    let a: Vec<f64> = (1..=120).map(|k| a_max * f64::from(k) / 120.0).collect();
    let curve = |f: fn(f64) -> f64| a.iter().map(|&a| f(a)).collect::<Vec<_>>();
    let measured = |run: &Run| {
        periods(&recent_crossings(run, run.row_at(tau) + 1))
            .last()
            .map(|p| (run.params().a.abs(), p.1))
    };
    let current = runs.first().and_then(|p| measured(p.run));
    let (exact, small, large) = (
        curve(relativistic_period),
        curve(relativistic_period_small),
        curve(relativistic_period_large),
    );
    let mut fig = charts::period_amplitude(&a, &exact, &small, &large, current);
    fig = fig.with_x_range(0.0, a_max);
    for p in runs.iter().skip(1) {
        if let Some(point) = measured(p.run) {
            let label = p.run.spec().label.clone();
            fig.series
                .push(marker_series(label, vec![point], p.colour).of_run(p.id));
        }
    }
    if let (Some(first), Some(this)) = (
        runs.first(),
        fig.series.iter_mut().find(|s| s.label == "this run"),
    ) {
        this.run = Some(first.id);
        if runs.len() > 1 {
            // The first run's marker in its colour, named like the others.
            this.label = first.run.spec().label.clone();
            this.style = SeriesStyle::markers(first.colour, Marker::Square);
        }
    }
    if fig.y_range.is_none() {
        fig = fig.with_y_range(5.0, 4.0 * a_max + 4.0);
    }
    fig
}

/// The growth law of a run, if it is a symmetric delayed release from rest.
fn growth_law(run: &Run, tau: f64) -> Option<(Vec<(f64, f64)>, f64)> {
    let p = run.params();
    if !growth::applies(p) {
        return None;
    }
    let a = p.a.abs();
    let star = blow_up_time(a);
    let end = tau.max(1.0).min(0.97 * star);
    let grid: Vec<f64> = (0..=200).map(|k| end * f64::from(k) / 200.0).collect();
    Some((growth_envelope(a, &grid), star))
}

fn envelope_of(run: &Run, tau: f64) -> Vec<(f64, f64)> {
    turning_envelope(
        upto(run, tau, Column::Tau),
        upto(run, tau, Column::X1),
        upto(run, tau, Column::V1),
    )
}

/// Amplitude envelope of mass 1 with the growth law and its blow-up time; other runs added.
pub fn envelope(runs: &[Pick], tau: f64) -> Figure {
    let Some(main) = runs.first() else {
        return Figure::default();
    };
    let (law, star) = growth_law(main.run, tau).map_or((Vec::new(), None), |(l, s)| (l, Some(s)));
    let mut fig = charts::amplitude_envelope(&envelope_of(main.run, tau), &law, star);
    tag(&mut fig, &[main.id, main.id]);
    // The first run in its colour, its growth law dashed in the next (alone) or the same.
    fig.series[0].style.colour = main.colour;
    let law_colour = if runs.len() > 1 {
        main.colour
    } else {
        main.colour + 1
    };
    if let Some(law) = fig.series.get_mut(1) {
        law.style = SeriesStyle::dashed(law_colour).with_width(1.2);
    }
    for p in runs.iter().skip(1) {
        let style = SeriesStyle::solid(p.colour)
            .with_marker(Marker::Circle)
            .with_width(1.2);
        let label = p.run.spec().label.clone();
        fig.series
            .push(Series::new(label, envelope_of(p.run, tau), style).of_run(p.id));
        if let Some((law, _)) = growth_law(p.run, tau) {
            let dashed = SeriesStyle::dashed(p.colour).with_width(1.0);
            fig.series.push(Series::new("", law, dashed).of_run(p.id));
        }
    }
    if runs.len() > 1 {
        fig.series[0].label = main.run.spec().label.clone();
        fig.y_range = None; // the runs differ by orders of magnitude: fit them all
    }
    fig
}

/// Normalised power spectrum of x1 (peak = 1) and its peak frequency.
fn spectrum_of(run: &Run, tau: f64) -> Option<(Vec<f64>, Vec<f64>, f64)> {
    let x = upto(run, tau, Column::X1);
    if x.len() < 16 {
        return None;
    }
    // The rows are uneven in time with the adaptive method: on an even grid first.
    let (spacing, even) = uniform(upto(run, tau, Column::Tau), x);
    let s = power_spectrum(&even, spacing);
    let top = s.power.iter().copied().fold(0.0_f64, f64::max);
    let scale = if top > 0.0 { 1.0 / top } else { 1.0 };
    let power = s.power.iter().map(|p| p * scale).collect();
    let peak = s.peak();
    Some((s.freq, power, peak))
}

/// Spectrum of x1 with √2/2π marked; other runs' spectra added.
pub fn spectrum(runs: &[Pick], tau: f64) -> Figure {
    let main = runs.first();
    let Some((freq, power, peak)) = main.and_then(|p| spectrum_of(p.run, tau)) else {
        return charts::spectrum(&[], &[], None)
            .with_x_range(0.0, 1.0)
            .with_y_range(0.0, 1.05);
    };
    let mut fig = charts::spectrum(&freq, &power, Some(peak)).with_y_range(0.0, 1.05);
    fig.y_label = "power (peak = 1)".into();
    if let Some(main) = main {
        tag(&mut fig, &[main.id, main.id]);
        fig.series[0].style.colour = main.colour;
    }
    for p in runs.iter().skip(1) {
        if let Some((f, pw, _)) = spectrum_of(p.run, tau) {
            let style = SeriesStyle::solid(p.colour).with_width(1.2);
            let label = p.run.spec().label.clone();
            fig.series
                .push(Series::from_xy(label, &f, &pw, style).of_run(p.id));
        }
    }
    if let (Some(main), true) = (main, runs.len() > 1) {
        fig.series[0].label = main.run.spec().label.clone();
        if let Some(peak) = fig.series.get_mut(1) {
            peak.style.colour = main.colour; // the first run's peak, in its colour
        }
    }
    fig
}

/// The delay τ − r of both masses for one run; mass 1's for each of several.
pub fn delay(runs: &[Pick], tau: f64) -> Figure {
    let lag = |run: &Run, r: Column| {
        let t = upto(run, tau, Column::Tau);
        let lag: Vec<f64> = t
            .iter()
            .zip(upto(run, tau, r))
            .map(|(t, r)| t - r)
            .collect();
        history(t, &lag)
    };
    let mut lags = Vec::new();
    let mut owners = Vec::new();
    for p in runs {
        let named = |what: &str| {
            if runs.len() > 1 {
                format!("{} ({what})", p.run.spec().label)
            } else {
                what.to_string()
            }
        };
        let first = (named("mass 1: τ − r₁"), lag(p.run, Column::R1));
        lags.push((first.0, first.1, run_style(p.colour, p.run)));
        owners.push(p.id);
        if runs.len() == 1 {
            let second = SeriesStyle::solid(p.colour + 1).with_width(1.2);
            lags.push((named("mass 2: τ − r₂"), lag(p.run, Column::R2), second));
            owners.push(p.id);
        }
    }
    let curves: Vec<Curve> = lags
        .iter()
        .map(|(l, (t, d), style)| Curve::xy(l, t, d).styled(*style))
        .collect();
    // The charts' `delay` builder, on columns reduced first (its two curves share one τ column,
    // which two reductions do not).
    let mut fig = line_figure(
        "Retarded time: delay τ − r",
        "time τ",
        "delay τ − r",
        &curves,
    );
    tag(&mut fig, &owners);
    fig
}

/// A curve's points.
type Curve2 = Vec<(f64, f64)>;

/// How many releases' predictions are kept: one per panel of the busiest preset.
const PREDICTIONS_KEPT: usize = 4;

/// Predicted half periods (thesis, adiabatic) for release `a` over [0, H], H the first of
/// 25·2^k at or past `tau`. They depend on (a, stiffness, H) only, so they are kept (for the
/// last few releases: panels draw one each) and only recomputed when the run outgrows H (a
/// logarithmic number of times).
fn predicted_half_periods(a: f64, k: Stiffness, tau: f64) -> (Curve2, Curve2) {
    type Cached = ((u64, Stiffness, u64), Curve2, Curve2);
    thread_local! {
        static CACHE: RefCell<Vec<Cached>> = const { RefCell::new(Vec::new()) };
    }
    let mut horizon = 25.0;
    while horizon < tau && horizon < 1e9 {
        horizon *= 2.0;
    }
    let key = (a.to_bits(), k, f64::to_bits(horizon));
    let half = |pts: Vec<PredictionPoint>| {
        pts.iter()
            .map(|p| (p.tau, p.half_period()))
            .collect::<Vec<_>>()
    };
    CACHE.with(|cache| {
        if let Some((_, thesis, adiabatic)) = cache.borrow().iter().find(|c| c.0 == key) {
            return (thesis.clone(), adiabatic.clone());
        }
        let grid: Vec<f64> = (0..=400).map(|i| horizon * f64::from(i) / 400.0).collect();
        let thesis = thesis_prediction(a, k, &grid).map(half).unwrap_or_default();
        // Steps of at least 0.01 and at most 800 of them: cheap at any run length.
        let adiabatic = adiabatic_growth(a, k, horizon, (horizon / 800.0).max(0.01))
            .map(half)
            .unwrap_or_default();
        let mut kept = cache.borrow_mut();
        if kept.len() >= PREDICTIONS_KEPT {
            kept.remove(0);
        }
        kept.push((key, thesis.clone(), adiabatic.clone()));
        (thesis, adiabatic)
    })
}

/// Half the reference period of a run's model at its release amplitude.
fn reference_half_period(run: &Run) -> f64 {
    let p = run.params();
    0.5 * reference_period(p, p.a.abs()).0
}

/// Half periods of every run with the thesis's and the adiabatic prediction for the first.
pub fn half_period(runs: &[Pick], tau: f64) -> Figure {
    let dot = |colour| {
        SeriesStyle::solid(colour)
            .with_marker(Marker::Circle)
            .with_width(1.5)
    };
    let measured: Vec<(String, Curve2, SeriesStyle)> = runs
        .iter()
        .map(|p| {
            let points = half_periods(&crossings(p.run, tau));
            (p.run.spec().label.clone(), points, dot(p.colour))
        })
        .collect();
    let mut predictions: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    if let Some(main) = runs.first().filter(|p| prediction::applies(p.run.params())) {
        let (a, k) = (main.run.params().a.abs(), main.run.params().stiffness);
        let (thesis, adiabatic) = predicted_half_periods(a, k, tau);
        let upto_now = |p: &[(f64, f64)]| p.iter().copied().filter(|q| q.0 <= tau).collect();
        predictions.push(("thesis: T₂(A(τ))/2".into(), upto_now(&thesis)));
        predictions.push(("adiabatic".into(), upto_now(&adiabatic)));
    }
    // The thesis's recipe inherits the Newtonian growth law's blow-up: cut the predictions
    // where they leave the scale of the measurements, so the plot stays readable.
    let top = measured
        .iter()
        .flat_map(|(_, p, _)| p.iter().map(|q| q.1))
        .fold(0.0_f64, f64::max);
    let cap = 2.0 * top.max(runs.first().map_or(0.0, |p| reference_half_period(p.run)));
    for (_, points) in &mut predictions {
        points.retain(|p| p.1 <= cap);
    }
    // Predictions in the colours after every run's.
    let next = runs.iter().map(|p| p.colour + 1).max().unwrap_or(0);
    let m: Vec<Curve> = measured
        .iter()
        .map(|(l, p, style)| Curve::pairs(l, p).styled(*style))
        .collect();
    let p: Vec<Curve> = predictions
        .iter()
        .enumerate()
        .map(|(j, (l, p))| Curve::pairs(l, p).styled(SeriesStyle::dashed(next + j)))
        .collect();
    let mut fig = charts::half_period(&m, &p);
    tag(&mut fig, &runs.iter().map(|p| p.id).collect::<Vec<_>>());
    fig
}
