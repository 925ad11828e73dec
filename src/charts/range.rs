//! Axis ranges: fitting the data with padding, "nice" bounds, and ranges that grow with
//! hysteresis so a live plot's axes (costly text) are redrawn only now and then.

use super::error::ChartError;
use super::figure::Figure;
use super::ticks::{labelable, RESOLVABLE};

/// An axis range (lower, upper) in data units.
pub type AxisRange = (f64, f64);

/// Fraction of the span added on each side of automatically fitted data.
const PADDING: f64 = 0.05;

/// Running minimum and maximum of finite values.
#[derive(Debug, Clone, Copy, Default)]
struct Bounds(Option<(f64, f64)>);

impl Bounds {
    fn add(&mut self, v: f64) {
        if v.is_finite() {
            self.0 = Some(match self.0 {
                None => (v, v),
                Some((lo, hi)) => (lo.min(v), hi.max(v)),
            });
        }
    }
}

/// Bounds of a figure's finite data and reference lines: x over every point and vertical line;
/// y over the points whose x lies in `x_window` (all points if `None`) and horizontal lines.
/// A point counts only if both its coordinates are finite.
pub fn data_bounds(
    fig: &Figure,
    x_window: Option<(f64, f64)>,
) -> (Option<AxisRange>, Option<AxisRange>) {
    let (mut xb, mut yb) = (Bounds::default(), Bounds::default());
    let inside = |x: f64| x_window.is_none_or(|(lo, hi)| x >= lo && x <= hi);
    for &(x, y) in fig.series.iter().flat_map(|s| s.points.iter()) {
        if x.is_finite() && y.is_finite() {
            xb.add(x);
            if inside(x) {
                yb.add(y);
            }
        }
    }
    fig.vlines.iter().for_each(|(x, _)| xb.add(*x));
    fig.hlines.iter().for_each(|(y, _)| yb.add(*y));
    (xb.0, yb.0)
}

/// Widens `[lo, hi]` by `frac` of its span on each side, without crossing zero when the data
/// does not (a time axis starting at 0 stays at 0). A single value, or values too close to
/// label apart, get a span around themselves (a single 0 gets [0, 1], as data that starts at 0
/// usually grows from there).
fn pad(lo: f64, hi: f64, frac: f64) -> (f64, f64) {
    let span = hi - lo;
    if span <= RESOLVABLE * lo.abs().max(hi.abs()) {
        if lo == 0.0 {
            return (0.0, 1.0);
        }
        let middle = lo / 2.0 + hi / 2.0;
        let half = middle.abs() * 0.1;
        return (middle - half, middle + half);
    }
    let (mut a, mut b) = (lo - frac * span, hi + frac * span);
    if lo >= 0.0 && a < 0.0 {
        a = 0.0;
    }
    if hi <= 0.0 && b > 0.0 {
        b = 0.0;
    }
    (a, b)
}

/// The smallest 1, 2 or 5 × 10^k that is at least `raw` (1 for a non-positive or bad input).
pub fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let decade = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * decade)
        .find(|s| *s >= raw * (1.0 - 1e-12))
        .unwrap_or(10.0 * decade)
}

/// `[lo, hi]` widened outward to multiples of a nice step of about a tenth of its span.
pub fn nice_bounds(lo: f64, hi: f64) -> (f64, f64) {
    let step = nice_step((hi - lo) / 10.0);
    let (a, b) = ((lo / step).floor() * step, (hi / step).ceil() * step);
    if a.is_finite() && b.is_finite() && a < b {
        (a, b)
    } else {
        (lo, hi)
    }
}

/// An explicit range, checked, and widened if too narrow to label.
fn checked(axis: &'static str, (lo, hi): (f64, f64)) -> Result<(f64, f64), ChartError> {
    if lo.is_finite() && hi.is_finite() && lo < hi && (hi - lo).is_finite() {
        Ok(labelable(lo, hi).unwrap_or((lo, hi)))
    } else {
        Err(ChartError::InvalidRange { axis, lo, hi })
    }
}

/// A fitted range: padded data bounds, or [0, 1] with no data.
fn fitted(axis: &'static str, bounds: Option<(f64, f64)>) -> Result<(f64, f64), ChartError> {
    match bounds {
        None => Ok((0.0, 1.0)),
        Some((lo, hi)) => checked(axis, pad(lo, hi, PADDING)),
    }
}

/// The ranges a figure is drawn with on a plot of `plot_px` device pixels: explicit ranges as
/// given, otherwise fitted; with `equal_aspect` the axis with fewer units per pixel is widened.
pub(crate) fn resolve_ranges(
    fig: &Figure,
    plot_px: (u32, u32),
) -> Result<(AxisRange, AxisRange), ChartError> {
    let x = match fig.x_range {
        Some(r) => checked("x", r)?,
        None => fitted("x", data_bounds(fig, None).0)?,
    };
    let y = match fig.y_range {
        Some(r) => checked("y", r)?,
        None => fitted("y", data_bounds(fig, Some(x)).1)?,
    };
    if !fig.equal_aspect {
        return Ok((x, y));
    }
    let (w, h) = (f64::from(plot_px.0.max(1)), f64::from(plot_px.1.max(1)));
    let (ux, uy) = ((x.1 - x.0) / w, (y.1 - y.0) / h);
    let widen = |(lo, hi): (f64, f64), half: f64| ((lo + hi) / 2.0 - half, (lo + hi) / 2.0 + half);
    Ok(if ux < uy {
        (widen(x, uy * w / 2.0), y)
    } else {
        (x, widen(y, ux * h / 2.0))
    })
}

/// The smallest width of a paged window, as a fraction of the time it is at: far above
/// [`RESOLVABLE`], so that the window's ends stay apart and its axis can be labelled however
/// late a run gets (an adaptive run that grows for 10^6 steps reaches tau ~ 1e31, where a
/// window of a few periods is below one ulp of tau and would have no width at all).
pub const MIN_PAGE_FRACTION: f64 = 1e-9;

/// The window at time `tau` of pages `width` wide that move on by half a page (a reader's
/// view of an open-ended run: its axis changes every half page, not every frame). Never
/// before 0; never narrower than [`MIN_PAGE_FRACTION`] of `tau`.
pub fn paged_window(tau: f64, width: f64) -> (f64, f64) {
    let width = width.max(tau.abs() * MIN_PAGE_FRACTION);
    let half = width / 2.0;
    let lo = (((tau / half).floor() - 1.0) * half).max(0.0);
    (lo, lo + width)
}

/// A range that only grows, and then by a margin and to nice bounds, so that steadily growing
/// data (a time axis, a growing amplitude) changes it only a logarithmic number of times.
#[derive(Debug, Clone, PartialEq)]
pub struct GrowingRange {
    range: Option<(f64, f64)>,
    headroom: f64,
}

impl Default for GrowingRange {
    fn default() -> Self {
        GrowingRange::new()
    }
}

impl GrowingRange {
    /// An empty range that grows by half its span past the data when the data escapes it.
    pub fn new() -> GrowingRange {
        GrowingRange::with_headroom(0.5)
    }

    /// An empty range with another headroom (fraction of the span added on a growing side;
    /// taken as 0.5 unless it is a finite number in [0, 10]).
    pub fn with_headroom(headroom: f64) -> GrowingRange {
        let ok = headroom.is_finite() && (0.0..=10.0).contains(&headroom);
        GrowingRange {
            range: None,
            headroom: if ok { headroom } else { 0.5 },
        }
    }

    /// The current range, if any data has been seen.
    pub fn range(&self) -> Option<(f64, f64)> {
        self.range
    }

    /// Forgets the range (a new run).
    pub fn reset(&mut self) {
        self.range = None;
    }

    /// Makes the range hold `[lo, hi]`; returns true if it changed. Bad bounds are ignored.
    pub fn update(&mut self, lo: f64, hi: f64) -> bool {
        if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
            return false;
        }
        let next = match self.range {
            None => {
                let (a, b) = pad(lo, hi, PADDING);
                nice_bounds(a, b)
            }
            Some((a, b)) if lo >= a && hi <= b => return false,
            Some((a, b)) => {
                let span = b.max(hi) - a.min(lo);
                let a2 = if lo < a { lo - self.headroom * span } else { a };
                let b2 = if hi > b { hi + self.headroom * span } else { b };
                let (a2, b2) = pad(a2.min(a), b2.max(b), 0.0);
                let (n0, n1) = nice_bounds(a2, b2);
                (n0.min(a), n1.max(b))
            }
        };
        if !(next.0.is_finite() && next.1.is_finite() && next.0 < next.1) {
            return false;
        }
        self.range = Some(next);
        true
    }
}

/// Growing x and y ranges for one live figure.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LiveRanges {
    /// The x axis.
    pub x: GrowingRange,
    /// The y axis.
    pub y: GrowingRange,
}

impl LiveRanges {
    /// Empty ranges.
    pub fn new() -> LiveRanges {
        LiveRanges::default()
    }

    /// Forgets both ranges (a new run).
    pub fn reset(&mut self) {
        self.x.reset();
        self.y.reset();
    }

    /// Grows both ranges to hold the figure's finite data and reference lines and writes them
    /// into `fig.x_range` / `fig.y_range`. True when a range changed: redraw the axes then.
    pub fn fit(&mut self, fig: &mut Figure) -> bool {
        let (xb, yb) = data_bounds(fig, None);
        let cx = xb.is_some_and(|(lo, hi)| self.x.update(lo, hi));
        let cy = yb.is_some_and(|(lo, hi)| self.y.update(lo, hi));
        fig.x_range = self.x.range().or(fig.x_range);
        fig.y_range = self.y.range().or(fig.y_range);
        cx || cy
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::charts::figure::{Series, SeriesStyle};

    fn fig(points: Vec<(f64, f64)>) -> Figure {
        Figure::new("t", "x", "y").with_series(Series::new("s", points, SeriesStyle::solid(0)))
    }

    #[test]
    fn fitted_ranges_pad_five_percent_and_keep_zero() {
        let f = fig(vec![(1.0, -2.0), (3.0, 2.0)]);
        let (x, y) = resolve_ranges(&f, (100, 100)).unwrap();
        assert!(
            (x.0 - 0.9).abs() < 1e-12 && (x.1 - 3.1).abs() < 1e-12,
            "{x:?}"
        );
        assert!(
            (y.0 + 2.2).abs() < 1e-12 && (y.1 - 2.2).abs() < 1e-12,
            "{y:?}"
        );
        let (x, _) = resolve_ranges(&fig(vec![(0.0, 1.0), (10.0, 1.0)]), (1, 1)).unwrap();
        assert_eq!(x, (0.0, 10.5));
    }

    #[test]
    fn paged_windows_move_by_half_a_page_and_keep_a_labelable_width_late_in_a_run() {
        assert_eq!(paged_window(0.0, 10.0), (0.0, 10.0));
        assert_eq!(paged_window(9.0, 10.0), (0.0, 10.0));
        assert_eq!(paged_window(12.0, 10.0), (5.0, 15.0));
        // Late in a run a few periods are below one ulp of tau: the window widens to a
        // fraction of tau, still holds the cursor, and an axis can be fitted to it.
        for tau in [1e15, 1e31, 1e300] {
            let (lo, hi) = paged_window(tau, 50.0);
            assert!(lo < hi && lo <= tau && tau <= hi, "{tau}: [{lo}, {hi}]");
            assert!(hi - lo > 100.0 * RESOLVABLE * hi, "{tau}: [{lo}, {hi}]");
            let f = fig(vec![(tau, 1.0)]).with_x_range(lo, hi);
            assert_eq!(resolve_ranges(&f, (100, 100)).unwrap().0, (lo, hi));
        }
    }

    #[test]
    fn explicit_ranges_are_kept_and_checked() {
        let f = fig(vec![(1.0, 1.0)])
            .with_x_range(-1.0, 5.0)
            .with_y_range(0.0, 2.0);
        assert_eq!(
            resolve_ranges(&f, (10, 10)).unwrap(),
            ((-1.0, 5.0), (0.0, 2.0))
        );
        let bad = fig(vec![]).with_x_range(2.0, 2.0);
        assert!(matches!(
            resolve_ranges(&bad, (10, 10)),
            Err(ChartError::InvalidRange { axis: "x", .. })
        ));
        let nan = fig(vec![]).with_y_range(f64::NAN, 1.0);
        assert!(resolve_ranges(&nan, (10, 10)).is_err());
    }

    #[test]
    fn y_fit_uses_only_points_inside_the_x_range() {
        let f = fig(vec![(0.0, 100.0), (1.0, 0.0), (2.0, 1.0)]).with_x_range(0.5, 2.5);
        let (_, y) = resolve_ranges(&f, (10, 10)).unwrap();
        assert!(
            (y.0 - 0.0).abs() < 1e-12 && (y.1 - 1.05).abs() < 1e-12,
            "{y:?}"
        );
    }

    #[test]
    fn empty_degenerate_and_non_finite_data_fit_without_error() {
        assert_eq!(
            resolve_ranges(&fig(vec![]), (1, 1)).unwrap(),
            ((0.0, 1.0), (0.0, 1.0))
        );
        let f = fig(vec![(f64::NAN, 1.0), (2.0, f64::INFINITY), (3.0, 5.0)]);
        let (x, y) = resolve_ranges(&f, (1, 1)).unwrap();
        assert!(
            (x.0 - 2.7).abs() < 1e-12 && (x.1 - 3.3).abs() < 1e-12,
            "{x:?}"
        );
        assert!(
            (y.0 - 4.5).abs() < 1e-12 && (y.1 - 5.5).abs() < 1e-12,
            "{y:?}"
        );
        let huge = fig(vec![(0.0, -f64::MAX), (1.0, f64::MAX)]);
        assert!(resolve_ranges(&huge, (1, 1)).is_err());
    }

    #[test]
    fn equal_aspect_gives_equal_units_per_pixel() {
        let f = fig(vec![(0.0, 0.0), (1.0, 4.0)])
            .with_x_range(0.0, 1.0)
            .with_y_range(0.0, 4.0)
            .with_equal_aspect();
        let (x, y) = resolve_ranges(&f, (200, 100)).unwrap();
        assert_eq!(y, (0.0, 4.0));
        assert!(((x.1 - x.0) / 200.0 - 0.04).abs() < 1e-12 && (x.0 + x.1 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn nice_steps_and_bounds() {
        assert_eq!(nice_step(0.3), 0.5);
        assert_eq!(nice_step(2.0), 2.0);
        assert_eq!(nice_step(7.0), 10.0);
        assert_eq!(nice_step(f64::NAN), 1.0);
        assert_eq!(nice_bounds(0.0, 7.3), (0.0, 8.0));
    }

    #[test]
    fn growing_range_changes_logarithmically_often_for_a_growing_time_axis() {
        let mut r = GrowingRange::new();
        let mut changes = 0;
        for i in 1..=1_000_000 {
            let tau = i as f64 * 0.001;
            changes += usize::from(r.update(0.0, tau));
            let (lo, hi) = r.range().unwrap();
            assert!(lo <= 0.0 && hi >= tau);
        }
        assert!(changes <= 40, "{changes} axis redraws");
        assert!(!r.update(f64::NAN, 1.0));
        assert_eq!(r.range().map(|r| r.0), Some(0.0));
    }

    #[test]
    fn live_ranges_fit_writes_ranges_and_reports_changes() {
        let mut live = LiveRanges::new();
        let mut f = fig(vec![(0.0, -1.0), (1.0, 1.0)]);
        assert!(live.fit(&mut f));
        assert!(!live.fit(&mut f));
        let (x, y) = (f.x_range.unwrap(), f.y_range.unwrap());
        assert!(x.0 <= 0.0 && x.1 >= 1.0 && y.0 <= -1.0 && y.1 >= 1.0);
        f.series[0].points.push((1.5, 0.5));
        assert!(live.fit(&mut f));
    }
}
