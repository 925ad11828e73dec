//! Runs that would bury the others: when one run's y range is more than [`OUTLIER_RATIO`]
//! times the largest range of the other runs shown, the y axis is fitted to the others and
//! that run is drawn clipped at the plot's edges, with a marker wherever it leaves the plot,
//! instead of setting a scale on which the other runs are flat lines.
//!
//! Runs are told apart by [`Series::run`]; series that belong to no run (exact curves,
//! reference laws) always count for the fit.

use super::figure::{Figure, Marker, Series, SeriesStyle};
use super::range::AxisRange;

/// How many times the largest range of the other runs a run's range may be before it is
/// drawn clipped instead of setting the scale.
pub const OUTLIER_RATIO: f64 = 10.0;

/// What a clipped run's legend label says after its own label.
pub const CLIPPED_NOTE: &str = "(off scale: clipped)";

/// The y extent of each run's finite points with x inside `x_window` (all x if `None`), in
/// order of first appearance: (run, (lo, hi)).
pub fn run_extents(fig: &Figure, x_window: Option<AxisRange>) -> Vec<(usize, AxisRange)> {
    let mut out: Vec<(usize, AxisRange)> = Vec::new();
    let inside = |x: f64| x_window.is_none_or(|(lo, hi)| x >= lo && x <= hi);
    for s in &fig.series {
        let Some(run) = s.run else { continue };
        for &(x, y) in &s.points {
            if !(x.is_finite() && y.is_finite() && inside(x)) {
                continue;
            }
            match out.iter_mut().find(|(r, _)| *r == run) {
                Some((_, e)) => *e = (e.0.min(y), e.1.max(y)),
                None => out.push((run, (y, y))),
            }
        }
    }
    out
}

/// The run whose y range is more than [`OUTLIER_RATIO`] times the largest range of every
/// other run with data in `x_window`, if there is one (there can be at most one). Needs two
/// runs at least, and the others must not all be flat (a ratio to zero says nothing).
pub fn outlier_run(fig: &Figure, x_window: Option<AxisRange>) -> Option<usize> {
    let spans: Vec<(usize, f64)> = run_extents(fig, x_window)
        .into_iter()
        .map(|(run, (lo, hi))| (run, hi - lo))
        .collect();
    let (widest, span) = spans.iter().copied().max_by(|a, b| a.1.total_cmp(&b.1))?;
    let others = spans
        .iter()
        .filter(|(run, _)| *run != widest)
        .map(|s| s.1)
        .fold(f64::NEG_INFINITY, f64::max);
    (others > 0.0 && span > OUTLIER_RATIO * others).then_some(widest)
}

/// The y bounds of the figure's data in `x_window` and its reference lines, leaving out the
/// series of run `run`: what the y axis is fitted to while that run is clipped.
pub fn bounds_without(fig: &Figure, x_window: Option<AxisRange>, run: usize) -> Option<AxisRange> {
    let inside = |x: f64| x_window.is_none_or(|(lo, hi)| x >= lo && x <= hi);
    let data = fig
        .series
        .iter()
        .filter(|s| s.run != Some(run))
        .flat_map(|s| s.points.iter())
        .filter(|(x, y)| x.is_finite() && y.is_finite() && inside(*x))
        .map(|p| p.1);
    let lines = fig.hlines.iter().map(|l| l.0).filter(|y| y.is_finite());
    data.chain(lines).fold(None, |b, y| match b {
        None => Some((y, y)),
        Some((lo, hi)) => Some((lo.min(y), hi.max(y))),
    })
}

/// Where the polyline `points` leaves the band `y0..y1` going outwards: (x, edge) with
/// `true` for the top edge, at most one every `min_dx` in x (a fast oscillation crosses the
/// edge twice a period; one mark per stretch is enough to say "it went off here").
pub fn exits(points: &[(f64, f64)], (y0, y1): AxisRange, min_dx: f64) -> Vec<(f64, bool)> {
    let mut out: Vec<(f64, bool)> = Vec::new();
    let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        if !(finite(&a) && finite(&b)) {
            continue;
        }
        let crossing = if a.1 <= y1 && b.1 > y1 {
            Some((y1, true))
        } else if a.1 >= y0 && b.1 < y0 {
            Some((y0, false))
        } else {
            None
        };
        let Some((edge, top)) = crossing else {
            continue;
        };
        let x = a.0 + (b.0 - a.0) * (edge - a.1) / (b.1 - a.1);
        let far_enough = out
            .iter()
            .rev()
            .find(|e| e.1 == top)
            .is_none_or(|e| (x - e.0).abs() >= min_dx);
        if x.is_finite() && far_enough {
            out.push((x, top));
        }
    }
    out
}

/// Marks run `run` of `fig` as clipped to the y range `y` shown over the x range `x`: its
/// labelled series say so in the legend, and a marker series in its colour (a triangle on the
/// edge, pointing out) is added wherever its lines leave the plot.
pub fn mark_clipped(fig: &mut Figure, run: usize, x: AxisRange, y: AxisRange) {
    let min_dx = (x.1 - x.0) / 40.0;
    let mut marks: Vec<Series> = Vec::new();
    for s in fig.series.iter_mut().filter(|s| s.run == Some(run)) {
        if !s.label.is_empty() && !s.label.ends_with(CLIPPED_NOTE) {
            s.label = format!("{} {CLIPPED_NOTE}", s.label);
        }
        if !s.style.line {
            continue;
        }
        let found = exits(&s.points, y, min_dx);
        for (top, marker) in [(true, Marker::Up), (false, Marker::Down)] {
            let edge = if top { y.1 } else { y.0 };
            let points: Vec<(f64, f64)> = found
                .iter()
                .filter(|e| e.1 == top)
                .map(|e| (e.0, edge))
                .collect();
            if !points.is_empty() {
                let style = SeriesStyle::markers(s.style.colour, marker);
                marks.push(Series::new("", points, style).of_run(run));
            }
        }
    }
    fig.series.extend(marks);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sine(run: usize, amplitude: f64) -> Series {
        let points = (0..=400)
            .map(|i| {
                let t = f64::from(i) * 0.05;
                (t, amplitude * t.sin())
            })
            .collect();
        Series::new(format!("run {run}"), points, SeriesStyle::solid(run)).of_run(run)
    }

    fn three(c: f64) -> Figure {
        Figure::new("t", "τ", "x")
            .with_series(sine(0, 0.001))
            .with_series(sine(1, 0.01))
            .with_series(sine(2, c))
    }

    #[test]
    fn a_run_more_than_ten_times_wider_than_the_others_is_the_outlier() {
        assert_eq!(outlier_run(&three(0.5), None), Some(2));
        assert_eq!(outlier_run(&three(0.099), None), None, "9.9 times: not yet");
        assert_eq!(outlier_run(&three(0.101), None), Some(2), "10.1 times");
        let one = Figure::new("t", "τ", "x").with_series(sine(0, 5.0));
        assert_eq!(outlier_run(&one, None), None, "one run sets its own scale");
        let flat = Figure::new("t", "τ", "x")
            .with_series(
                Series::new("", vec![(0.0, 1.0), (1.0, 1.0)], SeriesStyle::solid(0)).of_run(0),
            )
            .with_series(sine(1, 5.0));
        assert_eq!(outlier_run(&flat, None), None, "no ratio to a flat run");
    }

    #[test]
    fn only_data_inside_the_window_counts() {
        // Run 2 is large only after τ = 10.
        let mut fig = three(0.005);
        fig.series[2].points.push((15.0, 9.0));
        assert_eq!(outlier_run(&fig, None), Some(2));
        assert_eq!(outlier_run(&fig, Some((0.0, 10.0))), None);
    }

    #[test]
    fn the_fit_leaves_the_outlier_out_but_keeps_reference_lines_and_unowned_series() {
        let fig = three(0.5).with_hline(0.02, "");
        let (lo, hi) = bounds_without(&fig, None, 2).expect("bounds");
        assert!(
            (lo + 0.01).abs() < 1e-4 && (hi - 0.02).abs() < 1e-12,
            "{lo} {hi}"
        );
        let (lo, _) = crate::charts::data_bounds(&fig, None).1.expect("all");
        assert!((lo + 0.5).abs() < 1e-3);
    }

    #[test]
    fn exits_are_where_the_line_leaves_the_band_outwards() {
        let points = [(0.0, 0.0), (1.0, 2.0), (2.0, 0.0), (3.0, -2.0), (4.0, 0.0)];
        let found = exits(&points, (-1.0, 1.0), 0.0);
        assert_eq!(found, vec![(0.5, true), (2.5, false)]);
        let fast: Vec<(f64, f64)> = (0..100)
            .map(|i| (f64::from(i), if i % 2 == 0 { 0.0 } else { 5.0 }))
            .collect();
        assert_eq!(
            exits(&fast, (-1.0, 1.0), 10.0).len(),
            10,
            "thinned to one per 10 in x"
        );
    }

    #[test]
    fn a_clipped_run_is_labelled_and_marked_in_its_colour_on_the_edges() {
        let mut fig = three(0.5);
        mark_clipped(&mut fig, 2, (0.0, 20.0), (-0.011, 0.011));
        assert!(fig.series[2].label.ends_with(CLIPPED_NOTE));
        let marks: Vec<&Series> = fig.series[3..].iter().collect();
        assert_eq!(marks.len(), 2);
        for m in &marks {
            assert_eq!((m.run, m.style.colour, m.style.line), (Some(2), 2, false));
            assert!(m.label.is_empty(), "marks stay out of the legend");
            let edge = if m.style.marker == Some(Marker::Up) {
                0.011
            } else {
                -0.011
            };
            assert!(m.points.iter().all(|p| p.1 == edge));
        }
        assert!(fig.series[..2].iter().all(|s| !s.label.contains("clipped")));
        mark_clipped(&mut fig, 2, (0.0, 20.0), (-0.011, 0.011));
        assert_eq!(fig.series[2].label.matches(CLIPPED_NOTE).count(), 1);
    }
}
