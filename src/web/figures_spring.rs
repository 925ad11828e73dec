//! Chapter 4's own plots (docs/physics.md §Spring with a body): where each run's energy sits
//! against time (the masses, the spring, their total), and model R's swing against its
//! exponential law on a log scale, the chain's beside it. The energy split is the core's
//! (`analysis::energy_parts`), the law's rate the core's root of s² + 1 + e^(−sL) = 0
//! (`analysis::delay_mode`).

use crate::analysis::crossings::envelope as turning_envelope;
use crate::analysis::delay_mode::constant_delay_root;
use crate::analysis::energy_parts::{sample_at_row, spring_and_total};
use crate::charts::{self, line_figure, Curve, Figure, Marker, Series, SeriesStyle};
use crate::experiment::Run;
use crate::params::Model;
use crate::trace::Column;

use super::recording::{history, run_style, tag, upto};
use super::selection::Pick;

/// The masses' energy, the spring's and their total in rows 0..=`end` of `run`, each reduced
/// for drawing: (tau, masses), (tau, spring), (tau, total).
fn split_columns(run: &Run, end: usize) -> [(Vec<f64>, Vec<f64>); 3] {
    let (params, trace) = (run.params(), run.trace());
    let taus = &trace.column(Column::Tau)[..end];
    let mut masses = Vec::with_capacity(end);
    let mut spring = Vec::with_capacity(end);
    let mut total = Vec::with_capacity(end);
    for row in 0..end {
        let (u, e) = spring_and_total(params, &sample_at_row(trace, row));
        masses.push(e - u);
        spring.push(u);
        total.push(e);
    }
    [
        history(taus, &masses),
        history(taus, &spring),
        history(taus, &total),
    ]
}

/// Energy split against time, each run in its colour: the total thick, the masses thin, the
/// spring dashed. The first run's curves are named by what they are (the legend's keys to the
/// line styles); the others' by their run, so that overlaid they go with its legend entry.
pub fn energy_split(runs: &[Pick], tau: f64) -> Figure {
    let names = ["masses", "spring", "total"];
    let columns: Vec<_> = runs
        .iter()
        .map(|p| split_columns(p.run, p.run.row_at(tau) + 1))
        .collect();
    let mut labels = Vec::new();
    let mut styles = Vec::new();
    let mut owners = Vec::new();
    for (i, p) in runs.iter().enumerate() {
        let base = run_style(p.colour, p.run);
        for (k, name) in names.iter().enumerate() {
            let style = match k {
                0 => base.with_width(1.0),
                1 => SeriesStyle::dashed(p.colour).with_width(1.3),
                _ => base.with_width(2.4),
            };
            let label = match (i, k) {
                (0, 0) => "masses (thin)".to_string(),
                (0, 1) => "spring (dashed)".to_string(),
                (0, _) => "total (thick)".to_string(),
                _ => format!("{}: {name}", p.run.spec().label),
            };
            labels.push(label);
            styles.push(style);
            owners.push(p.id);
        }
    }
    let curves: Vec<Curve> = columns
        .iter()
        .flat_map(|cols| cols.iter())
        .zip(labels.iter().zip(&styles))
        .map(|((t, e), (label, style))| Curve::xy(label, t, e).styled(*style))
        .collect();
    let mut fig = line_figure(
        "Energy: masses, spring, total",
        "time τ",
        "energy (m c²)",
        &curves,
    )
    .with_legend(true);
    tag(&mut fig, &owners);
    fig
}

/// Model R's growth rate at small amplitude, for a run of model R (the delayed model with a
/// rest length).
fn model_r_rate(run: &Run) -> Option<f64> {
    let p = run.params();
    (p.model == Model::Delayed && p.length > 0.0).then(|| constant_delay_root(p.length).re)
}

/// Mass 1's swing (|x₁| at its turning points) against time on a log scale, for every run;
/// for model R also the law A e^(στ) through its first turning point (the release, from
/// rest), dashed.
pub fn growth(runs: &[Pick], tau: f64) -> Figure {
    let mut fig = line_figure("Growth of the swing", "time τ", "amplitude |x₁|", &[]);
    for p in runs {
        let (t, x, v) = (
            upto(p.run, tau, Column::Tau),
            upto(p.run, tau, Column::X1),
            upto(p.run, tau, Column::V1),
        );
        let mut turns = turning_envelope(t, x, v);
        // A release from rest is itself a turning point (the envelope finds only later ones).
        if let (Some(&t0), Some(&x0), Some(&v0)) = (t.first(), x.first(), v.first()) {
            if v0 == 0.0 && x0 != 0.0 && turns.first().is_none_or(|p| p.0 > t0) {
                turns.insert(0, (t0, x0.abs()));
            }
        }
        let style = run_style(p.colour, p.run)
            .with_marker(Marker::Circle)
            .with_width(1.2);
        let label = p.run.spec().label.clone();
        if let (Some(sigma), Some(&(t0, a0))) = (model_r_rate(p.run), turns.first()) {
            let end = tau.max(t0);
            let law: Vec<(f64, f64)> = (0..=100)
                .map(|k| t0 + (end - t0) * f64::from(k) / 100.0)
                .map(|s| (s, a0 * (sigma * (s - t0)).exp()))
                .collect();
            let dashed = SeriesStyle::dashed(p.colour + 1).with_width(1.2);
            let name = format!("e^(στ), σ = {sigma:.4} (root of s² + 1 + e^(−sL) = 0)");
            fig.series.push(Series::new(name, law, dashed).of_run(p.id));
        }
        fig.series
            .push(Series::new(label, turns, style).of_run(p.id));
    }
    fig.legend = true;
    charts::to_log_y(&mut fig);
    fig
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::web::chapter::Chapter;
    use crate::web::runner::Runner;
    use crate::web::selection::all;
    use crate::web::settings::Settings;

    /// Chapter 4's default release over tau = 20: the chain's total stays (its split parts
    /// add up to it), model R's grows; model R's law has the core's rate and runs through
    /// its first turning point.
    #[test]
    fn the_split_adds_up_and_model_r_follows_its_law() {
        let mut runner = Runner::new(Settings::new(Chapter::SpringBody).runs(), 0).expect("runs");
        runner.advance_live(20_000);
        let picks = all(runner.runs());
        let tau = runner.view().tau;
        let fig = energy_split(&picks, tau);
        assert_eq!(fig.series.len(), 6, "three curves per run");
        let last = |i: usize| fig.series[i].points.last().expect("points").1;
        let first = |i: usize| fig.series[i].points[0].1;
        for run in [0, 3] {
            assert!((last(run) + last(run + 1) - last(run + 2)).abs() < 1e-12 * last(run + 2));
        }
        assert!(
            last(2) > 2.0 * first(2),
            "model R grows: {} -> {}",
            first(2),
            last(2)
        );
        assert!(
            (last(5) / first(5) - 1.0).abs() < 1e-6,
            "the chain's total stays"
        );
        let g = growth(&picks, tau);
        assert!(g.y_log);
        let law = &g.series[0];
        assert!(law.label.contains("σ = 0.2091"), "{}", law.label);
        let turns = &g.series[1];
        assert_eq!(
            law.points[0], turns.points[0],
            "through the first turning point"
        );
    }
}
