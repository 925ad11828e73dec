//! The runner's clock: turns wall-clock frame times into a whole number of fixed physics steps.
//!
//! Physics time steps are fixed; the frame rate is not. Each frame adds the elapsed wall time
//! (times the playback speed) to an accumulator and takes as many whole steps of `dt` as fit,
//! but never more than a cap, so a slow device or a long pause cannot freeze the page trying
//! to catch up. A gap longer than [`RESYNC_MS`] (a hidden tab, a pause, a debugger stop) is
//! not caught up at all: the clock resyncs to the present instead.

/// A frame gap longer than this (ms) is treated as a pause: no catch-up.
pub const RESYNC_MS: f64 = 250.0;

/// Fixed-step clock. Speed is simulated time (tau) per second of wall time.
#[derive(Debug, Clone, PartialEq)]
pub struct Clock {
    last_ms: Option<f64>,
    /// Simulated time owed but not yet stepped, in units of tau.
    owed_tau: f64,
}

impl Default for Clock {
    fn default() -> Self {
        Clock::new()
    }
}

impl Clock {
    /// A clock that has not seen a frame yet (its first frame takes no steps).
    pub fn new() -> Clock {
        Clock {
            last_ms: None,
            owed_tau: 0.0,
        }
    }

    /// Forgets the last frame time, so the next frame starts afresh (after pause or hide).
    pub fn resync(&mut self) {
        self.last_ms = None;
        self.owed_tau = 0.0;
    }

    /// The number of steps of `dt` owed at wall time `now_ms` at `speed` tau per second,
    /// at most `cap`. Steps beyond the cap are dropped, not carried: the simulation slows
    /// down instead of falling ever further behind.
    pub fn steps_due(&mut self, now_ms: f64, speed: f64, dt: f64, cap: u64) -> u64 {
        let usable = now_ms.is_finite() && dt > 0.0 && speed > 0.0; // false for NaN too
        if !usable {
            return 0;
        }
        let elapsed = match self.last_ms {
            Some(last) if now_ms >= last && now_ms - last <= RESYNC_MS => now_ms - last,
            // First frame, clock went backwards, or a long gap: resync, no catch-up.
            _ => 0.0,
        };
        self.last_ms = Some(now_ms);
        self.owed_tau += elapsed * 1e-3 * speed;
        // The tiny allowance keeps 0.1 / 0.01 from rounding down to 9 steps.
        let whole = (self.owed_tau / dt + 1e-9).floor();
        if whole < 1.0 {
            return 0;
        }
        let steps = if whole >= cap as f64 {
            cap
        } else {
            whole as u64
        };
        if steps == cap {
            self.owed_tau = 0.0;
        } else {
            self.owed_tau -= steps as f64 * dt;
        }
        steps
    }
}

/// The number of steps of `dt` that one frame of a 60 Hz display covers at `speed`, at least 1.
pub fn steps_per_frame(speed: f64, dt: f64) -> u64 {
    let steps = (speed / 60.0 / dt).round();
    if steps.is_finite() && steps >= 1.0 {
        steps.min(1e9) as u64
    } else {
        1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_frame_takes_no_steps_then_steps_follow_the_clock() {
        let mut clock = Clock::new();
        assert_eq!(clock.steps_due(1000.0, 1.0, 0.01, 1000), 0);
        // 100 ms at 1 tau/s = 0.1 tau = 10 steps of 0.01.
        assert_eq!(clock.steps_due(1100.0, 1.0, 0.01, 1000), 10);
        // The remainder carries: 16 ms = 1.6 steps -> 1, then another 16 ms -> 2 (3.2 total).
        assert_eq!(clock.steps_due(1116.0, 1.0, 0.01, 1000), 1);
        assert_eq!(clock.steps_due(1132.0, 1.0, 0.01, 1000), 2);
    }

    #[test]
    fn cap_limits_steps_and_drops_the_backlog() {
        let mut clock = Clock::new();
        clock.steps_due(0.0, 10.0, 0.001, 50);
        assert_eq!(clock.steps_due(200.0, 10.0, 0.001, 50), 50);
        // The backlog of 1950 steps is gone: the next 10 ms owe 100 steps, capped at 50.
        assert_eq!(clock.steps_due(201.0, 10.0, 0.001, 50), 10);
    }

    #[test]
    fn long_gap_resyncs_instead_of_catching_up() {
        let mut clock = Clock::new();
        clock.steps_due(0.0, 1.0, 0.01, 1_000_000);
        assert_eq!(clock.steps_due(60_000.0, 1.0, 0.01, 1_000_000), 0);
        assert_eq!(clock.steps_due(60_100.0, 1.0, 0.01, 1_000_000), 10);
    }

    #[test]
    fn resync_and_bad_inputs_take_no_steps() {
        let mut clock = Clock::new();
        clock.steps_due(0.0, 1.0, 0.01, 100);
        clock.resync();
        assert_eq!(clock.steps_due(100.0, 1.0, 0.01, 100), 0);
        assert_eq!(clock.steps_due(f64::NAN, 1.0, 0.01, 100), 0);
        assert_eq!(clock.steps_due(200.0, 1.0, 0.0, 100), 0);
        assert_eq!(clock.steps_due(300.0, f64::NAN, 0.01, 100), 0);
    }

    #[test]
    fn steps_per_frame_rounds_and_is_at_least_one() {
        assert_eq!(steps_per_frame(6.0, 0.01), 10);
        assert_eq!(steps_per_frame(0.01, 0.01), 1);
        assert_eq!(steps_per_frame(f64::NAN, 0.01), 1);
    }
}
