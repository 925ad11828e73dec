//! The time one animation frame may spend, shared out between the slices of work it does:
//! computing a figure, stepping live runs, redrawing plots. A frame that kept the main thread
//! past about 50 ms would be a freeze the reader feels (a "long task"); each frame stops
//! starting new work once its budget is spent and leaves the rest to the next frames.
//!
//! The clock is passed in (the page's `performance.now()`; a counter in tests), so this names
//! no browser API.

/// What one frame may spend on computing before it draws (ms): with the drawing, the frame
/// stays well under 50 ms even on a slow laptop (4x slower than this machine).
pub const COMPUTE_MS: f64 = 10.0;

/// What one frame may spend stepping the live runs while playing (ms): with the scene and the
/// plots (3-4 ms), a frame stays within 8 ms. A burst of costly steps (model R past light
/// speed) falls behind the clock for a few frames and catches up after (web::runner).
pub const LIVE_MS: f64 = 3.0;

/// How long a frame may run (ms from its start, stepping and computing included) before the
/// drawing that can wait does: a plot whose axes must be redrawn after another's, the panels
/// after the first of a plot of the whole recording, the plots a new figure shows beyond the
/// first. Their turn comes in the next frames.
pub const FRAME_MS: f64 = 8.0;

/// A deadline on a clock.
pub struct Budget<C: FnMut() -> f64> {
    clock: C,
    until: f64,
}

impl<C: FnMut() -> f64> Budget<C> {
    /// A budget of `ms` from now on `clock` (ms).
    pub fn new(mut clock: C, ms: f64) -> Budget<C> {
        let until = clock() + ms;
        Budget { clock, until }
    }

    /// Whether time is left.
    pub fn left(&mut self) -> bool {
        (self.clock)() < self.until
    }

    /// Starts again: `ms` from now.
    pub fn renew(&mut self, ms: f64) {
        self.until = (self.clock)() + ms;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    #[test]
    fn the_budget_runs_out_on_its_clock_and_can_be_renewed() {
        let now = Cell::new(100.0);
        let mut b = Budget::new(|| now.get(), 10.0);
        assert!(b.left());
        now.set(109.9);
        assert!(b.left());
        now.set(110.0);
        assert!(!b.left(), "spent at the deadline");
        b.renew(5.0);
        assert!(b.left());
        now.set(115.0);
        assert!(!b.left());
    }
}
