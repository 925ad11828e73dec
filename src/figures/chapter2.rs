//! Chapter 2 figures: two masses, retarded Hooke force, Newtonian momentum.
//!
//! 2.2 (a)-(c) the trajectories of the table's three releases (thesis Verlet beside the accurate
//! method) with the growth law as envelope; 2.3 their spectra with the no-delay frequency
//! marked. The panels follow the corrected labels (docs/physics.md §Erratum 3).

use super::chapter1::Built;
use super::rendered::{FigureError, Panel};
use super::runs::{ending, max_difference, method_label, record_release};
use crate::analysis::crossings::envelope;
use crate::analysis::exact::COUPLED_FREQUENCY;
use crate::analysis::growth::{blow_up_time, growth_amplitude, light_speed_time};
use crate::analysis::spectrum::{spectrum, Spectrum};
use crate::charts::{Figure, Series, SeriesStyle};
use crate::experiment::{Experiment, Run};
use crate::params::Method;
use crate::trace::Column;

/// Keep every this many steps for the trajectory panels (dt_out = 0.02: ~220 points a period).
const EVERY: u64 = 4;

/// The panel letter of a release label `(b) a = 0.01`: `b`.
fn letter(label: &str) -> &str {
    label
        .strip_prefix('(')
        .and_then(|l| l.split(')').next())
        .unwrap_or("?")
}

/// The growth law +A(tau) and -A(tau) as two line pieces separated by a gap, drawn only while
/// A stays below `cap` (it blows up at 3 pi / (4 a)).
fn growth_envelope(a: f64, tau_end: f64, cap: f64) -> Vec<(f64, f64)> {
    let n = 800;
    let upper: Vec<(f64, f64)> = (0..=n)
        .map(|i| tau_end * i as f64 / n as f64)
        .map(|t| (t, growth_amplitude(a, t)))
        .take_while(|(_, amp)| amp.is_finite() && *amp > 0.0 && *amp <= cap)
        .collect();
    let lower = upper.iter().map(|&(t, amp)| (t, -amp));
    let mut out = upper.clone();
    out.push((f64::NAN, f64::NAN));
    out.extend(lower);
    out
}

/// Largest |x1| of a run (finite values only).
fn peak_abs(run: &Run) -> f64 {
    run.column(Column::X1)
        .iter()
        .filter(|x| x.is_finite())
        .fold(0.0, |m, x| m.max(x.abs()))
}

/// Twice the largest |x1| of either run before the first light-speed crossing of either, when
/// one of them crosses it.
fn sub_light_scale(thesis: &Run, accurate: &Run) -> Option<f64> {
    let first = [thesis.light_speed_at(), accurate.light_speed_at()]
        .into_iter()
        .flatten()
        .fold(f64::INFINITY, f64::min);
    if !first.is_finite() {
        return None;
    }
    let peak = |run: &Run| {
        run.column(Column::Tau)
            .iter()
            .zip(run.column(Column::X1))
            .take_while(|(t, _)| **t <= first)
            .fold(0.0f64, |m, (_, x)| m.max(x.abs()))
    };
    Some(2.0 * peak(thesis).max(peak(accurate)))
}

/// The measured envelope of the accurate run against the growth law at its last turning point.
fn envelope_note(run: &Run, a: f64) -> Option<String> {
    let env = envelope(
        run.column(Column::Tau),
        run.column(Column::X1),
        run.column(Column::V1),
    );
    // Below light speed and well before the law's own blow-up (where it is meaningless).
    let until = run
        .light_speed_at()
        .unwrap_or(f64::INFINITY)
        .min(light_speed_time(a));
    let &(t, amp) = env.iter().rev().find(|(t, _)| *t < until)?;
    let law = growth_amplitude(a, t);
    Some(format!(
        "Growth law against the accurate run's envelope at its last turning point before light \
         speed (in the run and in the law), tau = {t:.2}: law {law:.6}, measured {amp:.6} \
         (relative difference {:.2e}).",
        (law - amp).abs() / amp
    ))
}

/// The series of a figure 2.2 panel: both masses of the thesis run, the accurate x1, and the
/// growth law drawn while it stays within the data's scale.
fn trajectory_series(thesis: &Run, accurate: &Run, a: f64, tau_end: f64) -> Vec<Series> {
    let cap = 1.25 * peak_abs(thesis).max(peak_abs(accurate));
    let thin = |s: SeriesStyle| s.with_width(1.0);
    vec![
        Series::new(
            "x1 (thesis Verlet)",
            thesis.xy(Column::Tau, Column::X1),
            thin(SeriesStyle::solid(0)),
        ),
        Series::new(
            "x2 (thesis Verlet)",
            thesis.xy(Column::Tau, Column::X2),
            thin(SeriesStyle::solid(6)),
        ),
        Series::new(
            "x1 (accurate RK4)",
            accurate.xy(Column::Tau, Column::X1),
            thin(SeriesStyle::dashed(1)),
        ),
        Series::new(
            "growth law ±a/(1 - 4 a tau/(3 pi))",
            growth_envelope(a, tau_end, cap),
            SeriesStyle::solid(3).with_width(1.5),
        ),
    ]
}

/// The notes of a figure 2.2 panel: how each run ended, how far they differ while both are
/// below light speed, and the growth law against the accurate envelope.
fn comparison_notes(thesis: &Run, accurate: &Run, a: f64) -> Vec<String> {
    let until = thesis
        .light_speed_at()
        .into_iter()
        .chain(accurate.light_speed_at())
        .fold(f64::INFINITY, f64::min);
    let tau = accurate.column(Column::Tau);
    let diff = max_difference(
        tau,
        thesis.column(Column::X1),
        accurate.column(Column::X1),
        until,
    );
    let span = if until.is_finite() {
        format!("before light speed (tau < {until:.2})")
    } else {
        "over the run".into()
    };
    let mut notes = vec![
        ending(thesis, "Thesis run"),
        ending(accurate, "Accurate run"),
        format!(
            "Largest |x1(thesis) - x1(accurate)| {span} = {diff:.2e} (the amplitude is {:.3e}).",
            peak_abs(accurate)
        ),
        format!(
            "The growth law blows up at tau* = 3 pi/(4a) = {:.2}.",
            blow_up_time(a)
        ),
    ];
    if let (Some(t), None) = (thesis.light_speed_at(), accurate.light_speed_at()) {
        notes.push(format!(
            "Only the thesis scheme passes light speed here (tau = {t:.1}): its retarded time is \
             rounded to the grid within 10 dt = {:.3}, comparable to the delay 2|x| itself, and \
             the error feeds the growth. The accurate run stays below {:.3} c; the erratum on \
             the panel labels rests on the accurate runs.",
            10.0 * thesis.params().dt,
            accurate.max_speed()
        ));
    }
    notes.extend(envelope_note(accurate, a));
    notes
}

/// A vertical line where each run reaches light speed; only the first is labelled (labels a
/// few tau apart would overlap), the index says which is which.
fn mark_light_speed(fig: &mut Figure, runs: &[&Run]) {
    let crossings = runs.iter().filter_map(|r| r.light_speed_at());
    for (i, t) in crossings.enumerate() {
        let label = if i == 0 { "v = c" } else { "" };
        fig.vlines.push((t, label.to_string()));
    }
}

/// Figure 2.2 (a), (b) or (c): the entry's release `panel`, the delayed model released
/// symmetrically.
pub fn trajectories(e: &'static Experiment, panel: usize) -> Built {
    let r = e
        .releases
        .get(panel)
        .ok_or_else(|| FigureError::Run(format!("figure 2.2 has no panel {panel}")))?;
    let a = r.a;
    let thesis = record_release(e, r, Method::Thesis, EVERY)?;
    let accurate = record_release(e, r, Method::Accurate, EVERY)?;
    let tau_end = e.dt * e.steps(r) as f64;
    let title = format!(
        "Fig. 2.2 ({}) — delayed force, a = {a}, dt = {}, {} steps",
        letter(r.label),
        e.dt,
        e.steps(r)
    );
    let mut fig = Figure::new(
        title,
        "tau (units of sqrt(m/k))",
        "position (units of c sqrt(m/k))",
    )
    .with_x_range(0.0, tau_end);
    fig.series = trajectory_series(&thesis, &accurate, a, tau_end);
    mark_light_speed(&mut fig, &[&thesis, &accurate]);
    let mut notes = comparison_notes(&thesis, &accurate, a);
    if let Some(cap) = sub_light_scale(&thesis, &accurate) {
        // Past light speed the motion runs away by orders of magnitude: keep the sub-light
        // part readable and say so (the CSV keeps every value).
        fig.y_range = Some((-cap, cap));
        notes.push(format!(
            "The plot's y range is clipped to ±{cap:.3} (twice the largest |x| before light \
             speed); the CSV has every value."
        ));
    }
    Ok((
        vec![Panel {
            suffix: "",
            figure: fig,
        }],
        notes,
    ))
}

/// The spectrum up to `f_max`, its power divided by its largest finite value.
fn normalised(s: &Spectrum, f_max: f64) -> Vec<(f64, f64)> {
    let top = s
        .power
        .iter()
        .copied()
        .filter(|p| p.is_finite())
        .fold(0.0, f64::max);
    let scale = if top > 0.0 { 1.0 / top } else { 1.0 };
    s.freq
        .iter()
        .zip(&s.power)
        .filter(|(f, _)| **f <= f_max)
        .map(|(&f, &p)| (f, p * scale))
        .collect()
}

/// Figure 2.3: normalised power spectra of x1 of the three thesis runs, with the no-delay
/// coupled frequency sqrt(2)/(2 pi) marked; peaks of thesis and accurate runs in the notes.
pub fn spectra(e: &'static Experiment) -> Built {
    let f0 = COUPLED_FREQUENCY;
    let mut fig = Figure::new(
        format!(
            "Fig. 2.3 — spectra of x1, delayed force, {}",
            e.parameters()
        ),
        "frequency f (cycles per unit tau)",
        "power (normalised to its peak)",
    )
    .with_x_range(0.0, 0.6)
    .with_y_range(0.0, 1.05)
    .with_vline(f0, "f = sqrt(2)/(2 pi)");
    let mut notes = Vec::new();
    for (i, r) in e.releases.iter().enumerate() {
        let mut peaks = Vec::new();
        for method in [Method::Thesis, Method::Accurate] {
            let run = record_release(e, r, method, 1)?;
            let s = spectrum(run.column(Column::X1), e.dt);
            let window = run.column(Column::Tau).last().copied().unwrap_or(0.0);
            peaks.push(format!(
                "{} {:.5} (tau 0 to {window:.1})",
                method_label(run.params()),
                s.peak()
            ));
            if method == Method::Thesis {
                let label = Experiment::label(r);
                let points = normalised(&s, 0.6);
                fig.series
                    .push(Series::new(label, points, SeriesStyle::solid(i)));
            }
        }
        notes.push(format!(
            "{}: spectral peak at f = {} (no-delay value {f0:.5}).",
            Experiment::label(r),
            peaks.join(", ")
        ));
    }
    Ok((
        vec![Panel {
            suffix: "",
            figure: fig,
        }],
        notes,
    ))
}
