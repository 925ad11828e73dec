//! Reading and moving a plot: the mapping between pixels and data of a drawn plot (what a
//! pointer points at), and the range arithmetic of zooming, panning and zooming to a dragged
//! box, with limits so that no gesture leaves a range that cannot be drawn.

use super::range::AxisRange;

/// The plot rectangle of a drawn chart (left, top, width, height, in the pixels the pointer
/// positions are given in) and the data ranges it shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlotMapping {
    /// Left, top, width, height.
    pub rect: (f64, f64, f64, f64),
    /// The x range shown, left to right.
    pub x: AxisRange,
    /// The y range shown, bottom to top.
    pub y: AxisRange,
}

impl PlotMapping {
    /// The data point under pixel (`px`, `py`) (outside the plot too: extrapolated).
    pub fn to_data(&self, px: f64, py: f64) -> (f64, f64) {
        let (l, t, w, h) = self.rect;
        let fx = (px - l) / w.max(1e-9);
        let fy = (t + h - py) / h.max(1e-9);
        (
            self.x.0 + fx * (self.x.1 - self.x.0),
            self.y.0 + fy * (self.y.1 - self.y.0),
        )
    }

    /// The pixel of data point (`x`, `y`).
    pub fn to_px(&self, x: f64, y: f64) -> (f64, f64) {
        let (l, t, w, h) = self.rect;
        (
            l + (x - self.x.0) / (self.x.1 - self.x.0) * w,
            t + h - (y - self.y.0) / (self.y.1 - self.y.0) * h,
        )
    }

    /// Whether pixel (`px`, `py`) is on the plot (its frame included).
    pub fn contains(&self, px: f64, py: f64) -> bool {
        let (l, t, w, h) = self.rect;
        px >= l && px <= l + w && py >= t && py <= t + h
    }

    /// The data ranges of the box between two pixels, or `None` when it is less than
    /// `least_px` across either way (a click, not a drag).
    pub fn box_ranges(
        &self,
        a: (f64, f64),
        b: (f64, f64),
        least_px: f64,
    ) -> Option<(AxisRange, AxisRange)> {
        if (a.0 - b.0).abs() < least_px || (a.1 - b.1).abs() < least_px {
            return None;
        }
        let (p, q) = (self.to_data(a.0, a.1), self.to_data(b.0, b.1));
        Some(((p.0.min(q.0), p.0.max(q.0)), (p.1.min(q.1), p.1.max(q.1))))
    }
}

/// Limits on a zoomed range: it stays at least `min_span` wide and, where given, inside
/// `bounds` (the data recorded), shifted back in rather than cut.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZoomLimits {
    /// The narrowest span allowed.
    pub min_span: f64,
    /// The range a zoomed range must stay inside, if any.
    pub bounds: Option<AxisRange>,
}

impl ZoomLimits {
    /// `range` made to respect the limits: widened about its middle to `min_span`, shrunk to
    /// `bounds` if wider, and shifted inside them. `None` if the range is not finite.
    pub fn apply(&self, (lo, hi): AxisRange) -> Option<AxisRange> {
        if !(lo.is_finite() && hi.is_finite()) {
            return None;
        }
        let (mut lo, mut hi) = (lo.min(hi), lo.max(hi));
        let least = self.min_span.max(f64::MIN_POSITIVE);
        if hi - lo < least {
            let middle = lo / 2.0 + hi / 2.0;
            (lo, hi) = (middle - least / 2.0, middle + least / 2.0);
        }
        if let Some((b0, b1)) = self.bounds.filter(|b| b.0 < b.1) {
            let span = (hi - lo).min(b1 - b0);
            if lo < b0 {
                (lo, hi) = (b0, b0 + span);
            } else if hi > b1 {
                (lo, hi) = (b1 - span, b1);
            } else {
                hi = lo + span;
            }
        }
        (lo.is_finite() && hi.is_finite() && lo < hi).then_some((lo, hi))
    }
}

/// `range` scaled by `factor` about `centre` (factor < 1 zooms in), within `limits`.
pub fn zoom_about(
    range: AxisRange,
    centre: f64,
    factor: f64,
    limits: &ZoomLimits,
) -> Option<AxisRange> {
    if !(factor.is_finite() && factor > 0.0 && centre.is_finite()) {
        return None;
    }
    let lo = centre - (centre - range.0) * factor;
    let hi = centre + (range.1 - centre) * factor;
    limits.apply((lo, hi))
}

/// `range` moved by `delta` data units, within `limits` (its span kept).
pub fn pan_by(range: AxisRange, delta: f64, limits: &ZoomLimits) -> Option<AxisRange> {
    if !delta.is_finite() {
        return None;
    }
    limits.apply((range.0 + delta, range.1 + delta))
}

#[cfg(test)]
mod tests {
    use super::*;

    const M: PlotMapping = PlotMapping {
        rect: (50.0, 20.0, 400.0, 200.0),
        x: (0.0, 100.0),
        y: (-1.0, 1.0),
    };

    #[test]
    fn pixels_map_to_data_and_back() {
        assert_eq!(M.to_data(50.0, 220.0), (0.0, -1.0), "bottom left");
        assert_eq!(M.to_data(450.0, 20.0), (100.0, 1.0), "top right");
        assert_eq!(M.to_data(250.0, 120.0), (50.0, 0.0), "middle");
        for (x, y) in [(12.5, 0.3), (99.0, -0.99), (-10.0, 2.0)] {
            let (px, py) = M.to_px(x, y);
            let (bx, by) = M.to_data(px, py);
            assert!((bx - x).abs() < 1e-12 && (by - y).abs() < 1e-12);
        }
        assert!(M.contains(50.0, 20.0) && !M.contains(49.0, 100.0) && !M.contains(100.0, 221.0));
    }

    #[test]
    fn a_box_needs_a_drag_and_gives_sorted_ranges() {
        assert_eq!(M.box_ranges((100.0, 50.0), (102.0, 150.0), 4.0), None);
        let (x, y) = M
            .box_ranges((250.0, 220.0), (90.0, 120.0), 4.0)
            .expect("a box");
        assert_eq!((x, y), ((10.0, 50.0), (-1.0, 0.0)));
    }

    #[test]
    fn zooming_keeps_the_point_under_the_pointer() {
        let free = ZoomLimits {
            min_span: 1e-9,
            bounds: None,
        };
        let r = zoom_about((0.0, 100.0), 25.0, 0.5, &free).expect("zoomed");
        assert_eq!(r, (12.5, 62.5));
        let f = |r: AxisRange| (25.0 - r.0) / (r.1 - r.0);
        assert_eq!(f(r), f((0.0, 100.0)));
        let back = zoom_about(r, 25.0, 2.0, &free).expect("out again");
        assert!((back.0 - 0.0).abs() < 1e-12 && (back.1 - 100.0).abs() < 1e-12);
        assert_eq!(zoom_about(r, 25.0, f64::NAN, &free), None);
        assert_eq!(zoom_about(r, 25.0, 0.0, &free), None);
    }

    #[test]
    fn limits_keep_a_least_span_and_the_range_inside_its_bounds() {
        let limits = ZoomLimits {
            min_span: 1.0,
            bounds: Some((0.0, 50.0)),
        };
        assert_eq!(
            limits.apply((10.0, 10.2)),
            Some((9.6, 10.6)),
            "widened about the middle"
        );
        assert_eq!(
            limits.apply((-5.0, 5.0)),
            Some((0.0, 10.0)),
            "shifted in, span kept"
        );
        assert_eq!(limits.apply((45.0, 60.0)), Some((35.0, 50.0)));
        assert_eq!(
            limits.apply((-100.0, 200.0)),
            Some((0.0, 50.0)),
            "no wider than the data"
        );
        assert_eq!(limits.apply((f64::NAN, 1.0)), None);
        assert_eq!(pan_by((10.0, 20.0), 35.0, &limits), Some((40.0, 50.0)));
        assert_eq!(pan_by((10.0, 20.0), -3.0, &limits), Some((7.0, 17.0)));
        assert_eq!(pan_by((10.0, 20.0), f64::INFINITY, &limits), None);
    }
}
