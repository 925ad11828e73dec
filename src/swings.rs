//! The swings of a run, watched at every step: when the spring passes its rest length (for the
//! measured period) and how far it swings out (for the current amplitude), located between
//! steps by cubic Hermite interpolation of the displacement and its rate.
//!
//! The page's trace thins itself in a long run until a period may span only a few rows, and a
//! slow swing may take longer than the rows a readout can look back over; this log sees every
//! step, whatever the trace keeps, and is bounded on its own: each entry is self-contained (a
//! crossing carries the half and full period that end at it), so thinning the log to every
//! other entry leaves every kept entry true.
//!
//! The displacement is that of mass 1 for one mass, and half the extension (x1 − x2)/2 for two
//! (mass 1's own for the symmetric release, and free of any drift of the centre of mass).

use crate::history::{hermite, hermite_zero};

/// Entries each log keeps before thinning itself to every other one.
pub const MAX_SWINGS: usize = 4096;

/// A zero crossing of the displacement, with the half and full periods that end at it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// When it happened.
    pub tau: f64,
    /// Time since the previous crossing (NaN for the first).
    pub half_period: f64,
    /// Time since the crossing before the previous one (NaN for the first two).
    pub period: f64,
}

/// A turning point: the displacement at rest for an instant, at its largest in that swing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Turn {
    /// When it happened.
    pub tau: f64,
    /// |displacement| there.
    pub amplitude: f64,
}

/// The swings seen so far.
#[derive(Debug, Clone, Default)]
pub struct SwingLog {
    crossings: Vec<Crossing>,
    turns: Vec<Turn>,
    /// The last two crossing times, newest first (NaN: none yet).
    zeros: [f64; 2],
}

/// One state the log looks at: (tau, displacement, rate).
pub type SwingState = (f64, f64, f64);

/// Pushes onto a bounded log, first thinning it to every other entry (the newest kept) when full.
fn push_bounded<T>(log: &mut Vec<T>, item: T) {
    if log.len() >= MAX_SWINGS {
        let mut i = 0;
        log.retain(|_| {
            i += 1;
            i % 2 == 0
        });
    }
    log.push(item);
}

/// The last entry of `log` at or before `tau` (entries are in time order).
fn last_before<T>(log: &[T], tau: f64, at: impl Fn(&T) -> f64) -> Option<&T> {
    let n = log.partition_point(|e| at(e) <= tau);
    n.checked_sub(1).map(|i| &log[i])
}

impl SwingLog {
    /// A log starting at the release `(tau, d, rate)`: a release from rest is a turning point.
    pub fn new((tau, d, rate): SwingState) -> SwingLog {
        let mut log = SwingLog {
            zeros: [f64::NAN; 2],
            ..SwingLog::default()
        };
        if rate == 0.0 && tau.is_finite() && d.is_finite() {
            let amplitude = d.abs();
            push_bounded(&mut log.turns, Turn { tau, amplitude });
        }
        log
    }

    /// Looks at one step, from the state `from` to the state `to`. The log keeps no state of
    /// its own between steps (the caller has both ends), so the common step, one that neither
    /// crosses zero nor turns, is two products and three comparisons and stores nothing.
    #[inline(always)]
    pub fn step(&mut self, from: SwingState, to: SwingState) {
        let ((t0, d0, r0), (tau, d, rate)) = (from, to);
        // Both products positive means same, nonzero signs (an underflowing product falls
        // through to the full test below, as does anything not finite).
        if d0 * d > 0.0 && r0 * rate > 0.0 && tau > t0 && (d * rate).is_finite() {
            return;
        }
        self.step_apart(from, to);
    }

    /// A step that may cross zero or turn.
    #[cold]
    #[inline(never)]
    fn step_apart(&mut self, (t0, d0, r0): SwingState, (tau, d, rate): SwingState) {
        let finite = |x: f64, y: f64, z: f64| x.is_finite() && y.is_finite() && z.is_finite();
        if !(finite(tau, d, rate) && finite(t0, d0, r0)) {
            return;
        }
        let h = tau - t0;
        if h <= 0.0 {
            return;
        }
        if d == 0.0 || (d0 != 0.0 && d0.signum() != d.signum()) {
            let when = t0 + h * hermite_zero(d0, d, r0, rate, h);
            self.crossed(when);
        }
        if r0 != 0.0 && (rate == 0.0 || r0.signum() != rate.signum()) {
            let s = turning_fraction([d0, r0], [d, rate], h);
            let amplitude = hermite([d0, r0], [d, rate], h, s).x.abs();
            push_bounded(
                &mut self.turns,
                Turn {
                    tau: t0 + s * h,
                    amplitude,
                },
            );
        }
    }

    fn crossed(&mut self, tau: f64) {
        let [last, before] = self.zeros;
        push_bounded(
            &mut self.crossings,
            Crossing {
                tau,
                half_period: tau - last,
                period: tau - before,
            },
        );
        self.zeros = [tau, last];
    }

    /// Every crossing kept, in time order.
    pub fn crossings(&self) -> &[Crossing] {
        &self.crossings
    }

    /// Every turning point kept, in time order.
    pub fn turns(&self) -> &[Turn] {
        &self.turns
    }

    /// The last crossing at or before `tau`.
    pub fn crossing_before(&self, tau: f64) -> Option<&Crossing> {
        last_before(&self.crossings, tau, |c| c.tau)
    }

    /// The last turning point at or before `tau`.
    pub fn turn_before(&self, tau: f64) -> Option<&Turn> {
        last_before(&self.turns, tau, |t| t.tau)
    }
}

/// Where in [0, 1] the rate of the cubic Hermite interpolant on a step changes sign (its ends'
/// rates differ in sign, or the second is zero): bisection on the interpolant's derivative.
fn turning_fraction(n0: [f64; 2], n1: [f64; 2], h: f64) -> f64 {
    let positive = n0[1] > 0.0;
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if (hermite(n0, n1, h, mid).v > 0.0) == positive {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x = A cos(w t) sampled every `h`: crossings at (k + 1/2) pi / w, turns at k pi / w.
    fn cosine(amp: f64, w: f64, h: f64, steps: usize) -> SwingLog {
        let at = |i: usize| {
            let t = i as f64 * h;
            (t, amp * (w * t).cos(), -amp * w * (w * t).sin())
        };
        let mut log = SwingLog::new(at(0));
        for i in 1..=steps {
            log.step(at(i - 1), at(i));
        }
        log
    }

    #[test]
    fn crossings_turns_and_periods_of_a_cosine_to_the_interpolants_order() {
        let (amp, w, h) = (0.7, 1.3, 0.05);
        let log = cosine(amp, w, h, 2000);
        let half = std::f64::consts::PI / w;
        let c = log.crossings();
        assert!(c.len() > 20 && c[0].half_period.is_nan() && c[1].period.is_nan());
        for (k, x) in c.iter().enumerate() {
            // Cubic Hermite: O(h^4) in time, here well below 1e-6.
            assert!(
                (x.tau - (k as f64 + 0.5) * half).abs() < 1e-6,
                "{k}: {}",
                x.tau
            );
            if k >= 2 {
                assert!(
                    (x.period - 2.0 * half).abs() < 1e-6 && (x.half_period - half).abs() < 1e-6
                );
            }
        }
        let t = log.turns();
        assert_eq!(
            t[0],
            Turn {
                tau: 0.0,
                amplitude: amp
            },
            "the release from rest"
        );
        for (k, turn) in t.iter().enumerate().skip(1) {
            assert!(
                (turn.tau - k as f64 * half).abs() < 1e-5,
                "{k}: {}",
                turn.tau
            );
            assert!(
                (turn.amplitude - amp).abs() < 1e-7,
                "{k}: {}",
                turn.amplitude
            );
        }
        let before = log.crossing_before(3.0 * half).expect("crossings before");
        assert!((before.tau - 2.5 * half).abs() < 1e-6);
        assert!(log.turn_before(-1.0).is_none());
    }

    #[test]
    fn a_swing_longer_than_any_window_is_still_seen_and_the_log_stays_bounded() {
        // Period 2 pi / 1e-4 = 62 832 at h = 0.5: 125 664 samples per period, and the last
        // turning point (at tau = 62 832) is 14 336 samples before the end.
        let log = cosine(3.0, 1e-4, 0.5, 140_000);
        let turn = log.turn_before(f64::INFINITY).expect("a turning point");
        assert!(
            (turn.tau - std::f64::consts::TAU / 1e-4).abs() < 1e-3,
            "{}",
            turn.tau
        );
        assert!((turn.amplitude - 3.0).abs() < 1e-9);
        // Fast swings over a long run: thinned, still in order and self-consistent.
        let log = cosine(1.0, 1.0, 0.1, 400_000);
        let c = log.crossings();
        assert!(c.len() <= MAX_SWINGS && c.len() > MAX_SWINGS / 2);
        assert!(c.windows(2).all(|p| p[0].tau < p[1].tau));
        let last = c.last().expect("crossings");
        assert!(
            (last.period - std::f64::consts::TAU).abs() < 1e-5,
            "{}",
            last.period
        );
        assert!((last.tau - 40_000.0).abs() < std::f64::consts::PI);
    }
}
