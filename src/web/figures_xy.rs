//! The graph-anything plot: one chosen quantity of each run against another (`xy_choice`),
//! over the view's window up to the cursor, with the present marked (the phase portrait is
//! this figure of x₁ and p₁ or v₁). A run whose model lacks a chosen quantity (the chain has no
//! retarded time) is left out and the title says so.

use crate::charts::{line_figure, Curve, Figure};
use crate::experiment::Run;
use crate::quantity::Quantity;

use super::recording::{mark_ends, rows, run_style, tag};
use super::runner::View;
use super::selection::Pick;
use super::xy_choice::{label, symbol, XyAxes};

/// Most points a graph (and the phase portrait) draws (its segments are long: they cost fill, not count).
const PHASE_POINTS: usize = 1500;

/// Keeps at most `max` points, evenly spaced, always including the last.
fn thin(points: Vec<(f64, f64)>, max: usize) -> Vec<(f64, f64)> {
    if points.len() <= max {
        return points;
    }
    let every = points.len().div_ceil(max);
    let last = points[points.len() - 1];
    let mut out: Vec<(f64, f64)> = points.into_iter().step_by(every).collect();
    if out.last() != Some(&last) {
        out.push(last);
    }
    out
}

/// Whether `run` has quantity `q`.
fn has(run: &Run, q: Quantity) -> bool {
    Quantity::named(run.params().model, q.name()).is_some()
}

/// The points (x, y) of `run` for `axes` in the view's window, up to the cursor.
pub fn xy_points(run: &Run, view: &View, axes: XyAxes) -> Vec<(f64, f64)> {
    let (from, to) = rows(run, view);
    let xs = axes.x.values(run.trace(), from, to);
    let ys = axes.y.values(run.trace(), from, to);
    let mut points = Vec::with_capacity(xs.len());
    for (x, y) in xs.iter().zip(ys.iter()) {
        points.push((*x, *y));
    }
    points
}

/// The figure: `axes.y` against `axes.x` for every run that has both, thinned like the phase
/// portrait's orbits.
pub fn xy_plot(runs: &[Pick], view: &View, axes: XyAxes) -> Figure {
    // One loop and plain pushes: the page's wasm carries less code than for collects.
    let mut orbits = Vec::new();
    let mut owners = Vec::new();
    let mut lacking = String::new();
    for p in runs {
        if has(p.run, axes.x) && has(p.run, axes.y) {
            orbits.push((p, thin(xy_points(p.run, view, axes), PHASE_POINTS)));
            owners.push(p.id);
        } else {
            lacking.push_str(if lacking.is_empty() {
                " (not in "
            } else {
                ", "
            });
            lacking.push_str(&p.run.spec().label);
        }
    }
    let mut curves = Vec::new();
    for (p, orbit) in &orbits {
        curves.push(Curve::pairs(&p.run.spec().label, orbit).styled(run_style(p.colour, p.run)));
    }
    if !lacking.is_empty() {
        lacking.push(')');
    }
    let title = format!("{} against {}{lacking}", symbol(axes.y), symbol(axes.x));
    let mut fig =
        line_figure(&title, label(axes.x), label(axes.y), &curves).with_legend(owners.len() > 1);
    tag(&mut fig, &owners);
    mark_ends(&mut fig);
    fig
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trace::Column;
    use crate::web::chapter::Chapter;
    use crate::web::runner::Runner;
    use crate::web::selection::all;
    use crate::web::settings::Settings;

    fn run_of(chapter: Chapter, steps: u64) -> Runner {
        let mut runner = Runner::new(Settings::new(chapter).runs(), 0).expect("runs");
        runner.advance_live(steps);
        runner
    }

    #[test]
    fn p1_against_x1_is_the_traces_own_rows_in_the_window() {
        let runner = run_of(Chapter::Relativistic, 3000);
        let run = &runner.runs()[0];
        let view = runner.view();
        let axes = XyAxes::default();
        let points = xy_points(run, &view, axes);
        let (from, to) = rows(run, &view);
        assert!(to - from > 100 && points.len() == to - from);
        let (x1, p1) = (
            run.trace().column(Column::X1),
            run.trace().column(Column::P1),
        );
        for (k, p) in points.iter().enumerate() {
            assert_eq!(*p, (x1[from + k], p1[from + k]));
        }
        let fig = xy_plot(&all(runner.runs()), &view, axes);
        assert_eq!(
            (fig.x_label.as_str(), fig.y_label.as_str()),
            ("position x₁", "momentum p₁")
        );
        assert_eq!(fig.title, "p₁ against x₁");
        // The orbit spans the amplitude: x₁ from −a to a (to the thinning's and the window's
        // sampling, 1 % of a at dτ = 0.01 and a = 1).
        let a = run.params().a;
        let xs = fig.series[0].points.iter().map(|p| p.0);
        let (lo, hi) = xs.fold((f64::MAX, f64::MIN), |(l, h), x| (l.min(x), h.max(x)));
        assert!(
            (lo + a).abs() < 0.01 * a && (hi - a).abs() < 0.01 * a,
            "{lo}..{hi}"
        );
        // The main run's marker is the present, at the cursor's row.
        let marker = fig
            .series
            .iter()
            .rfind(|s| s.run == Some(0) && s.points.len() == 1);
        assert_eq!(marker.map(|s| s.points[0]), points.last().copied());
    }

    #[test]
    fn the_delay_is_tau_less_r1_and_a_run_without_it_is_named_in_the_title() {
        let runner = run_of(Chapter::Delayed, 2000);
        let run = &runner.runs()[0];
        let view = runner.view();
        let axes = XyAxes::default_for(Chapter::Delayed);
        let points = xy_points(run, &view, axes);
        let (from, _) = rows(run, &view);
        let (tau, r1) = (
            run.trace().column(Column::Tau),
            run.trace().column(Column::R1),
        );
        for (k, p) in points.iter().enumerate() {
            assert_eq!(p.1, tau[from + k] - r1[from + k]);
        }
        // Chapter 4: model R has retarded times, the chain beside it has none.
        let runner = run_of(Chapter::SpringBody, 200);
        let fig = xy_plot(&all(runner.runs()), &runner.view(), axes);
        let chain = &runner.runs()[1];
        assert!(
            fig.title
                .ends_with(&format!("(not in {})", chain.spec().label)),
            "{}",
            fig.title
        );
        assert!(fig.series.iter().all(|s| s.run != Some(1)));
    }
}
