//! How a reader moves around a time plot, as plain state the plot view owns: the zoomed time
//! range (or none: the view's own window), the crosshair's time, and what each key does.
//! No browser here: the wasm side turns pointer and key events into these calls.
//!
//! Keys on a focused time plot: ← / → move the crosshair (with Shift: pan), Home / End put it
//! at the start or end, + and − zoom about it, 0 resets the zoom, Enter moves the playback
//! cursor to it, Escape hides it.

use crate::charts::{pan_by, zoom_about, AxisRange, ZoomLimits};

/// What the crosshair moves by per arrow key, as a fraction of the range shown.
const KEY_STEP: f64 = 0.01;
/// What Shift+arrow pans by, as a fraction of the range shown.
const KEY_PAN: f64 = 0.1;
/// What + and − zoom by.
const KEY_ZOOM: f64 = 0.5;

/// A key's effect on the plot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum KeyEffect {
    /// Not a key of the plot's: let the page have it.
    Ignored,
    /// The plot changed (crosshair or zoom): redraw it.
    Redraw,
    /// Move the playback cursor to this time.
    Seek(f64),
}

/// The reader's position on one time plot.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlotNav {
    /// The zoomed time range; `None` shows the view's own window.
    pub zoom_x: Option<AxisRange>,
    /// Where the crosshair is, in time; `None` hides it.
    pub hover: Option<f64>,
}

impl PlotNav {
    /// Zooms the time range `shown` by `factor` about `centre` (factor < 1 zooms in). True
    /// if the zoom changed.
    pub fn zoom(
        &mut self,
        shown: AxisRange,
        centre: f64,
        factor: f64,
        limits: &ZoomLimits,
    ) -> bool {
        self.set(zoom_about(shown, centre, factor, limits))
    }

    /// Moves the time range `shown` by `delta`. True if the zoom changed.
    pub fn pan(&mut self, shown: AxisRange, delta: f64, limits: &ZoomLimits) -> bool {
        self.set(pan_by(shown, delta, limits))
    }

    /// Shows exactly `range` (a dragged box), within `limits`. True if the zoom changed.
    pub fn zoom_to(&mut self, range: AxisRange, limits: &ZoomLimits) -> bool {
        self.set(limits.apply(range))
    }

    /// Back to the view's own window. True if it was zoomed.
    pub fn reset(&mut self) -> bool {
        self.zoom_x.take().is_some()
    }

    fn set(&mut self, next: Option<AxisRange>) -> bool {
        match next {
            Some(r) if Some(r) != self.zoom_x => {
                self.zoom_x = Some(r);
                true
            }
            _ => false,
        }
    }

    /// What `key` (a DOM `KeyboardEvent.key`) does on a plot showing the time range `shown`
    /// with the playback cursor at `cursor`.
    pub fn key(
        &mut self,
        key: &str,
        shift: bool,
        shown: AxisRange,
        cursor: f64,
        limits: &ZoomLimits,
    ) -> KeyEffect {
        let span = shown.1 - shown.0;
        let at = self.hover.unwrap_or(cursor).clamp(shown.0, shown.1);
        let moved = |nav: &mut PlotNav, to: f64| {
            nav.hover = Some(to.clamp(shown.0, shown.1));
            KeyEffect::Redraw
        };
        match key {
            "ArrowLeft" | "ArrowRight" if shift => {
                let sign = if key == "ArrowLeft" { -1.0 } else { 1.0 };
                self.pan(shown, sign * KEY_PAN * span, limits);
                KeyEffect::Redraw
            }
            "ArrowLeft" => moved(self, at - KEY_STEP * span),
            "ArrowRight" => moved(self, at + KEY_STEP * span),
            "Home" => moved(self, shown.0),
            "End" => moved(self, shown.1),
            "+" | "=" => {
                self.zoom(shown, at, KEY_ZOOM, limits);
                KeyEffect::Redraw
            }
            "-" | "_" => {
                self.zoom(shown, at, 1.0 / KEY_ZOOM, limits);
                KeyEffect::Redraw
            }
            "0" => {
                self.reset();
                KeyEffect::Redraw
            }
            "Escape" if self.hover.is_some() => {
                self.hover = None;
                KeyEffect::Redraw
            }
            "Enter" => KeyEffect::Seek(at),
            _ => KeyEffect::Ignored,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LIMITS: ZoomLimits = ZoomLimits {
        min_span: 0.01,
        bounds: Some((0.0, 100.0)),
    };

    #[test]
    fn arrows_move_the_crosshair_from_the_cursor_and_enter_seeks_there() {
        let mut nav = PlotNav::default();
        let shown = (0.0, 50.0);
        assert_eq!(
            nav.key("ArrowRight", false, shown, 20.0, &LIMITS),
            KeyEffect::Redraw
        );
        assert_eq!(nav.hover, Some(20.5), "1 % of the range from the cursor");
        nav.key("ArrowLeft", false, shown, 20.0, &LIMITS);
        nav.key("ArrowLeft", false, shown, 20.0, &LIMITS);
        assert_eq!(nav.hover, Some(19.5));
        assert_eq!(
            nav.key("Enter", false, shown, 20.0, &LIMITS),
            KeyEffect::Seek(19.5)
        );
        nav.key("End", false, shown, 20.0, &LIMITS);
        nav.key("ArrowRight", false, shown, 20.0, &LIMITS);
        assert_eq!(nav.hover, Some(50.0), "kept on the plot");
        assert_eq!(
            nav.key("Escape", false, shown, 20.0, &LIMITS),
            KeyEffect::Redraw
        );
        assert_eq!(nav.hover, None);
        assert_eq!(
            nav.key("x", false, shown, 20.0, &LIMITS),
            KeyEffect::Ignored
        );
        assert_eq!(
            nav.key("Escape", false, shown, 20.0, &LIMITS),
            KeyEffect::Ignored
        );
    }

    #[test]
    fn plus_and_minus_zoom_about_the_crosshair_and_zero_resets() {
        let mut nav = PlotNav {
            zoom_x: None,
            hover: Some(10.0),
        };
        nav.key("+", false, (0.0, 40.0), 0.0, &LIMITS);
        assert_eq!(nav.zoom_x, Some((5.0, 25.0)));
        nav.key("-", false, (5.0, 25.0), 0.0, &LIMITS);
        assert_eq!(nav.zoom_x, Some((0.0, 40.0)));
        nav.key("0", false, (0.0, 40.0), 0.0, &LIMITS);
        assert_eq!(nav.zoom_x, None);
        assert!(!nav.reset(), "nothing left to reset");
    }

    #[test]
    fn shift_arrows_pan_within_the_recording() {
        let mut nav = PlotNav::default();
        nav.key("ArrowRight", true, (10.0, 30.0), 0.0, &LIMITS);
        assert_eq!(nav.zoom_x, Some((12.0, 32.0)));
        nav.key("ArrowLeft", true, (1.0, 21.0), 0.0, &LIMITS);
        assert_eq!(nav.zoom_x, Some((0.0, 20.0)), "not before the release");
    }

    #[test]
    fn zoom_pan_and_box_respect_the_limits_and_report_changes() {
        let mut nav = PlotNav::default();
        assert!(nav.zoom((0.0, 100.0), 50.0, 0.5, &LIMITS));
        assert_eq!(nav.zoom_x, Some((25.0, 75.0)));
        assert!(
            !nav.zoom((25.0, 75.0), 50.0, f64::NAN, &LIMITS),
            "a bad factor changes nothing"
        );
        assert!(nav.pan((25.0, 75.0), 100.0, &LIMITS));
        assert_eq!(nav.zoom_x, Some((50.0, 100.0)));
        assert!(nav.zoom_to((40.0, 40.001), &LIMITS));
        let (lo, hi) = nav.zoom_x.expect("zoomed");
        assert!(
            (hi - lo - 0.01).abs() < 1e-12,
            "no narrower than the least span"
        );
        assert!(nav.reset() && nav.zoom_x.is_none());
    }
}
