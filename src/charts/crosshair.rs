//! The crosshair of a time plot: each labelled curve's value at the time under the pointer,
//! read from the figure's own points (what is drawn), with the curve's colour for the key.

use super::figure::Figure;

/// One curve's value at the crosshair.
#[derive(Debug, Clone, PartialEq)]
pub struct CrosshairValue {
    /// The curve's legend label.
    pub label: String,
    /// Its palette colour.
    pub colour: usize,
    /// The run it shows, if any.
    pub run: Option<usize>,
    /// The value (in the figure's y units: log10 on a log axis).
    pub y: f64,
}

/// The value at `x` of the polyline `points` (x increasing, gaps as non-finite points):
/// linear between the two points around `x`; `None` outside the points' span or in a gap.
pub fn value_at(points: &[(f64, f64)], x: f64) -> Option<f64> {
    if !x.is_finite() {
        return None;
    }
    let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
    // A scan, not a search: gaps are NaN, which no ordering search can step over, and a
    // crosshair reads a few thousand points once per pointer move.
    let hit = points.windows(2).find_map(|w| {
        let (a, b) = (w[0], w[1]);
        let inside = finite(&a) && finite(&b) && a.0 <= x && x <= b.0;
        inside.then(|| {
            if b.0 > a.0 {
                a.1 + (x - a.0) / (b.0 - a.0) * (b.1 - a.1)
            } else {
                a.1
            }
        })
    });
    hit.or_else(|| match points {
        [only] if finite(only) && only.0 == x => Some(only.1),
        _ => None,
    })
}

/// Every labelled line series' value at `x`, in legend order (series with no value there,
/// marker-only series and unlabelled ones left out).
pub fn crosshair_values(fig: &Figure, x: f64) -> Vec<CrosshairValue> {
    fig.series
        .iter()
        .filter(|s| s.style.line && !s.label.is_empty())
        .filter_map(|s| {
            value_at(&s.points, x).map(|y| CrosshairValue {
                label: s.label.clone(),
                colour: s.style.colour,
                run: s.run,
                y,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::charts::figure::{Marker, Series, SeriesStyle};

    #[test]
    fn values_are_interpolated_between_the_points_around_x() {
        let pts = [(0.0, 0.0), (1.0, 10.0), (3.0, 30.0)];
        assert_eq!(value_at(&pts, 0.5), Some(5.0));
        assert_eq!(value_at(&pts, 2.0), Some(20.0));
        assert_eq!(value_at(&pts, 3.0), Some(30.0));
        assert_eq!(value_at(&pts, 0.0), Some(0.0));
        assert_eq!(value_at(&pts, -0.1), None);
        assert_eq!(value_at(&pts, 3.1), None);
        assert_eq!(value_at(&pts, f64::NAN), None);
        assert_eq!(value_at(&[], 1.0), None);
    }

    #[test]
    fn a_gap_has_no_value() {
        let gap = (f64::NAN, f64::NAN);
        let pts = [(0.0, 0.0), (1.0, 1.0), gap, (2.0, 2.0), (3.0, 3.0)];
        assert_eq!(value_at(&pts, 1.5), None);
        assert_eq!(value_at(&pts, 2.5), Some(2.5));
        assert_eq!(value_at(&pts, 0.5), Some(0.5));
    }

    #[test]
    fn the_crosshair_reads_each_labelled_line() {
        let fig = Figure::new("t", "τ", "x")
            .with_series(
                Series::new("a", vec![(0.0, 1.0), (2.0, 3.0)], SeriesStyle::solid(4)).of_run(1),
            )
            .with_series(Series::new(
                "",
                vec![(0.0, 1.0), (2.0, 3.0)],
                SeriesStyle::solid(0),
            ))
            .with_series(Series::new(
                "now",
                vec![(1.0, 2.0)],
                SeriesStyle::markers(0, Marker::Circle),
            ))
            .with_series(Series::new(
                "short",
                vec![(0.0, 0.0), (0.5, 1.0)],
                SeriesStyle::solid(2),
            ));
        let values = crosshair_values(&fig, 1.0);
        assert_eq!(
            values,
            vec![CrosshairValue {
                label: "a".into(),
                colour: 4,
                run: Some(1),
                y: 2.0
            }]
        );
    }
}
