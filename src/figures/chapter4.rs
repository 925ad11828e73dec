//! Chapter 4 figures (this project's, beyond the thesis): the spring given a body.
//!
//! 4.1 model R and the chain from the same release, positions and energies; 4.2 model R's growth
//! against its exponential law; 4.3 the chain's lowest frequency approaching the continuum
//! limit; 4.4 causality after a kick (docs/physics.md §Spring with a body, §Model R, §Model C).

use super::chapter1::Built;
use super::rendered::{FigureError, Panel};
use super::runs::{ending, record};
use crate::analysis::chain_modes::{continuum_frequency, lowest_frequency};
use crate::analysis::crossings::turning_points;
use crate::analysis::delay_mode::constant_delay_root;
use crate::charts::{Figure, Marker, Series, SeriesStyle};
use crate::experiment::entry::{Experiment, Release};
use crate::experiment::{Recording, Run, RunSpec};
use crate::params::{Method, Params};
use crate::trace::Column;

const TAU_LABEL: &str = "τ (units of √(m/k))";

/// The entry's `i`-th release with the accurate method, and its number of steps.
fn release(e: &Experiment, i: usize) -> Result<(&Release, Params, u64), FigureError> {
    let r = e
        .releases
        .get(i)
        .ok_or_else(|| FigureError::Run(format!("{} has no release {i}", e.id)))?;
    Ok((r, e.params(r, Method::Accurate), e.steps(r)))
}

/// A run of `steps` recorded every `every` steps, with the masses' and the spring's energy at
/// every recorded row (the spring's is (x1 - x2)^2/2 for model R, whose spring has no body).
fn energy_run(p: &Params, steps: u64, every: u64) -> Result<(Run, Vec<[f64; 3]>), FigureError> {
    let spec = RunSpec::new(p.clone(), p.model.to_string());
    let mut run = Run::new(spec, Recording::complete(steps, every))
        .map_err(|e| FigureError::Run(e.to_string()))?;
    let mut split = vec![energy_row(&run)];
    while run.steps() + every <= steps && run.stopped().is_none() {
        run.advance(every);
        split.push(energy_row(&run));
    }
    Ok((run, split))
}

/// (tau, masses' energy, spring's energy) now.
fn energy_row(run: &Run) -> [f64; 3] {
    let s = run.sample();
    match run.simulation().energy_split() {
        Some(e) => [s.tau, e.masses, e.spring],
        None => {
            let stretch = 0.5 * (s.x1 - s.x2) * (s.x1 - s.x2);
            [s.tau, s.energy - stretch, stretch]
        }
    }
}

/// Column `i` (1: masses, 2: spring) of energy rows over `e0`.
fn share(rows: &[[f64; 3]], i: usize, e0: f64) -> Vec<(f64, f64)> {
    rows.iter().map(|r| (r[0], r[i] / e0)).collect()
}

/// Masses plus spring over `e0`.
fn total(rows: &[[f64; 3]], e0: f64) -> Vec<(f64, f64)> {
    rows.iter().map(|r| (r[0], (r[1] + r[2]) / e0)).collect()
}

/// Figure 4.1: model R and the chain from one release: the delayed amplitude grows, the
/// chain's does not; model R's total energy grows while the chain's stays, shared out between
/// its masses and its spring.
pub fn compared(e: &'static Experiment) -> Built {
    let ((r, r_params, steps), (c, c_params, _)) = (release(e, 0)?, release(e, 1)?);
    let every = 20;
    let (delayed, r_split) = energy_run(&r_params, steps, every)?;
    let (chain, c_split) = energy_run(&c_params, steps, every)?;
    let (length, beads) = (c.length, c.beads.unwrap_or(0));
    let title = format!(
        "Fig. 4.1 — model R and the chain, L = {length}, a = {}, N = {beads}",
        r.a
    );
    let mut positions = Figure::new(&title, TAU_LABEL, "x1 (units of c √(m/k))");
    for (release, run, colour) in [(r, &delayed, 0), (c, &chain, 2)] {
        positions.series.push(Series::new(
            Experiment::label(release),
            run.xy(Column::Tau, Column::X1),
            SeriesStyle::solid(colour).with_width(1.5),
        ));
    }
    // Both models start from the same release, so the same initial energy.
    let e0 = c_split[0][1] + c_split[0][2];
    let growth = |rows: &[[f64; 3]]| {
        let total = |r: &[f64; 3]| r[1] + r[2];
        total(&rows[rows.len() - 1]) / total(&rows[0])
    };
    let notes = vec![
        ending(&delayed, "model R"),
        ending(&chain, "chain"),
        format!(
            "Total energy at tau = {} over its initial value: model R {:.3}, \
             the chain {:.9}.",
            delayed.tau(),
            growth(&r_split),
            growth(&c_split)
        ),
    ];
    let panels = vec![
        Panel {
            suffix: "positions",
            figure: positions,
        },
        Panel {
            suffix: "energy",
            figure: energy_shares(&title, &r_split, &c_split, e0),
        },
        Panel {
            suffix: "energy-growth",
            figure: energy_growth(&title, &r_split, &c_split, e0),
        },
    ];
    Ok((panels, notes))
}

/// Figure 4.1's energy panel: both totals and the chain's split over the initial energy `e0`.
fn energy_shares(title: &str, r_split: &[[f64; 3]], c_split: &[[f64; 3]], e0: f64) -> Figure {
    let mut energy = Figure::new(title, TAU_LABEL, "energy / initial energy")
        .with_y_range(0.0, 2.5)
        .with_hline(1.0, "");
    let lines = [
        (
            "model R: total (grows out of view)",
            total(r_split, e0),
            SeriesStyle::solid(0),
        ),
        (
            "chain: total",
            total(c_split, e0),
            SeriesStyle::solid(2).with_width(2.0),
        ),
        (
            "chain: masses",
            share(c_split, 1, e0),
            SeriesStyle::dashed(4),
        ),
        (
            "chain: spring (beads + segments)",
            share(c_split, 2, e0),
            SeriesStyle::dashed(2),
        ),
    ];
    for (label, points, style) in lines {
        energy.series.push(Series::new(label, points, style));
    }
    energy
}

/// Figure 4.1's growth panel: log10 of both totals over the initial energy `e0`.
fn energy_growth(title: &str, r_split: &[[f64; 3]], c_split: &[[f64; 3]], e0: f64) -> Figure {
    let mut log_energy = Figure::new(title, TAU_LABEL, "log10(total energy / initial energy)");
    let log = |rows: &[[f64; 3]]| -> Vec<(f64, f64)> {
        total(rows, e0)
            .into_iter()
            .map(|(t, e)| (t, e.log10()))
            .collect()
    };
    for (label, rows, colour) in [("model R", r_split, 0), ("chain", c_split, 2)] {
        let style = SeriesStyle::solid(colour);
        log_energy.series.push(Series::new(label, log(rows), style));
    }
    log_energy
}

/// The window figure 4.2 fits the growth rate over (the amplitude is still small against L).
const FIT: (f64, f64) = (5.0, 25.0);

/// Least-squares line (slope, intercept) through points.
fn fit_line(points: &[(f64, f64)]) -> (f64, f64) {
    let n = points.len() as f64;
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.0 / n, b + p.1 / n));
    let (sxy, sxx) = points.iter().fold((0.0, 0.0), |(a, b), p| {
        (a + (p.0 - mx) * (p.1 - my), b + (p.0 - mx) * (p.0 - mx))
    });
    let slope = sxy / sxx;
    (slope, my - slope * mx)
}

/// Figure 4.2: ln(A/a) at the turning points of model R from a small release, and the
/// exponential law with the rate sigma of the root of s^2 + 1 + exp(-s L) = 0 (level matched
/// over the fit window).
pub fn growth(e: &'static Experiment) -> Built {
    let a = e.releases.first().map_or(f64::NAN, |r| r.a);
    let mut fig = Figure::new(
        format!("Fig. 4.2 — model R grows exponentially at small amplitude (a = {a})"),
        TAU_LABEL,
        "ln(A / a) at the turning points of x1",
    );
    let mut notes = Vec::new();
    for k in 0..e.releases.len() {
        notes.push(growth_of_release(e, k, &mut fig)?);
    }
    Ok((
        vec![Panel {
            suffix: "",
            figure: fig,
        }],
        notes,
    ))
}

/// Figure 4.2 for the entry's `k`-th release: its turning points and its law into `fig`, and
/// the note comparing the fitted rate with sigma.
fn growth_of_release(e: &Experiment, k: usize, fig: &mut Figure) -> Result<String, FigureError> {
    let (r, p, steps) = release(e, k)?;
    let (length, tau_end) = (r.length, steps as f64 * p.dt);
    let run = record(&p, steps, 5)?;
    let turns = turning_points(
        run.column(Column::Tau),
        run.column(Column::X1),
        run.column(Column::V1),
    );
    let logs: Vec<(f64, f64)> = turns
        .iter()
        .filter(|(t, x)| *t > 0.0 && x.abs() > 0.0)
        .map(|&(t, x)| (t, (x.abs() / r.a).ln()))
        .collect();
    let window: Vec<(f64, f64)> = logs
        .iter()
        .copied()
        .filter(|(t, _)| (FIT.0..=FIT.1).contains(t))
        .collect();
    let (fitted, _) = fit_line(&window);
    let sigma = constant_delay_root(length).re;
    // The law's level: the mean of ln(A/a) - sigma tau over the window.
    let level = window.iter().map(|(t, y)| y - sigma * t).sum::<f64>() / window.len() as f64;
    let law: Vec<(f64, f64)> = [0.0, tau_end]
        .iter()
        .map(|&t| (t, level + sigma * t))
        .collect();
    let style = SeriesStyle::markers(2 * k, Marker::Circle);
    fig.series.push(Series::new(
        format!("L = {length}: turning points"),
        logs,
        style,
    ));
    let label = format!("L = {length}: e^(στ), σ = {sigma:.6}");
    fig.series
        .push(Series::new(label, law, SeriesStyle::dashed(2 * k)));
    Ok(format!(
        "L = {length}: rate fitted over tau = {}..{}: {fitted:.5}; root of s^2 + 1 + \
         exp(-sL) = 0: sigma = {sigma:.6} ({:+.2} %).",
        FIT.0,
        FIT.1,
        100.0 * (fitted / sigma - 1.0)
    ))
}

/// Bead counts of figure 4.3.
const BEAD_COUNTS: [usize; 7] = [16, 32, 64, 128, 256, 512, 1024];

/// Figure 4.3: log10(omega_N - omega) against log10 N for the entry's rest lengths, with
/// omega_N the chain's lowest eigenfrequency (Sturm bisection on its matrices) and omega the
/// continuum root of omega tan(omega L/2) = L: lines of slope -1, first order. Computed, not
/// integrated.
pub fn convergence(e: &'static Experiment) -> Built {
    let mut fig = Figure::new(
        "Fig. 4.3 — the chain's lowest frequency approaches the continuum limit as 1/N",
        "log10 N (beads)",
        "log10(ω_N − ω), ω the continuum limit",
    );
    let mut notes = Vec::new();
    for (k, length) in e.releases.iter().map(|r| r.length).enumerate() {
        let limit = continuum_frequency(length);
        let errors: Vec<(f64, f64)> = BEAD_COUNTS
            .iter()
            .map(|&n| (n as f64, lowest_frequency(length, n) - limit))
            .collect();
        let points = errors
            .iter()
            .map(|&(n, e)| (n.log10(), e.log10()))
            .collect();
        let style = SeriesStyle::solid(2 * k).with_marker(Marker::Circle);
        fig.series
            .push(Series::new(format!("L = {length}"), points, style));
        let orders: Vec<String> = errors
            .windows(2)
            .map(|w| format!("{:.3}", (w[0].1 / w[1].1).log2()))
            .collect();
        let last = errors[errors.len() - 1];
        notes.push(format!(
            "L = {length}: continuum omega = {limit:.12}; N = 1024: omega_N = {:.10}; order per \
             doubling of N from 16: {}; N (omega_N - omega) at N = 1024: {:.4}.",
            limit + last.1,
            orders.join(", "),
            last.0 * last.1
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

/// Figure 4.4: x2 after mass 1 is kicked, around the light travel time tau = L, for both
/// models: nothing arrives before the signal can (the chain's precursors are exponentially
/// small; model R's x2 is exactly 0 until tau = L, then grows as v1 (tau - L)^3 / (6 (1 + v1))).
pub fn causality(e: &'static Experiment) -> Built {
    let ((r, r_params, steps), (c, c_params, _)) = (release(e, 0)?, release(e, 1)?);
    let delayed = record(&r_params, steps, 10)?;
    let chain = record(&c_params, steps, 10)?;
    let (length, beads) = (c.length, c.beads.unwrap_or(0));
    let title = format!(
        "Fig. 4.4 — kick of mass 1 (v1 = {}), L = {length}, N = {beads}",
        r.kick
    );
    let mut fig = Figure::new(&title, TAU_LABEL, "x2 (units of c √(m/k))")
        .with_vline(length, "τ = L, light crosses the spring");
    let window = |run: &Run| -> Vec<(f64, f64)> {
        let from = 0.7 * length;
        run.xy(Column::Tau, Column::X2)
            .into_iter()
            .filter(|(t, _)| *t >= from)
            .collect()
    };
    for (release, run, colour) in [(r, &delayed, 0), (c, &chain, 2)] {
        let style = SeriesStyle::solid(colour);
        fig.series
            .push(Series::new(Experiment::label(release), window(run), style));
    }
    let at = |run: &Run, tau: f64| run.column(Column::X2)[run.row_at(tau)];
    let mut notes = Vec::new();
    for (name, run) in [("model R", &delayed), ("the chain", &chain)] {
        notes.push(format!(
            "{name}: |x2| = {:.1e} at tau = 0.9 L, {:.2e} at tau = L, {:.2e} at tau = 1.1 L.",
            at(run, 0.9 * length).abs(),
            at(run, length).abs(),
            at(run, 1.1 * length).abs()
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::table;

    fn built(id: &str, make: fn(&'static Experiment) -> Built) -> (Vec<Panel>, Vec<String>) {
        let e = table::figure(id).expect("in the table");
        make(e).expect("the figure builds")
    }

    /// What the figures are drawn to show holds in their own runs: model R's energy grows a
    /// thousandfold while the chain's stays within 1e-6 (dt is half its stability limit), and
    /// the chain's split really moves.
    #[test]
    fn figure_4_1_shows_the_delayed_energy_grow_and_the_chains_stay() {
        let (panels, notes) = built("4.1", compared);
        assert_eq!(panels.len(), 3);
        let energy = &panels[1].figure;
        let points = |label: &str| {
            let s = energy.series.iter().find(|s| s.label.starts_with(label));
            s.expect("a series").points.clone()
        };
        let chain_total = points("chain: total");
        assert!(
            chain_total.iter().all(|p| (p.1 - 1.0).abs() < 1e-6),
            "{notes:?}"
        );
        let masses = points("chain: masses");
        assert!(masses.iter().any(|p| p.1 > 0.9) && masses.iter().any(|p| p.1 < 0.1));
        let r_total = points("model R: total");
        assert!(r_total.last().expect("points").1 > 1000.0, "{notes:?}");
    }

    #[test]
    fn figures_4_2_to_4_4_build_with_a_series_per_case() {
        let (panels, notes) = built("4.2", growth);
        assert_eq!((panels[0].figure.series.len(), notes.len()), (6, 3));
        let (panels, notes) = built("4.3", convergence);
        assert_eq!((panels[0].figure.series.len(), notes.len()), (3, 3));
        let (panels, notes) = built("4.4", causality);
        assert_eq!((panels[0].figure.series.len(), notes.len()), (2, 2));
    }
}
