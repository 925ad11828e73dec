//! The energy bars' axis: linear from 0 while the total stays within ten times its release
//! value, logarithmic (whole decades) once it has grown by more, so chapter 2's runaway stays
//! readable. The largest total of a run is tracked as the run records, without rescanning it.
//! Plain numbers, no browser: tested natively; the energy split itself is the core's
//! (`analysis::energy_parts`).

use crate::analysis::energy_parts::{sample_at_row, spring_and_total};
use crate::params::Params;
use crate::trace::Trace;

/// A total that grew past this many times its release value gets a log axis.
pub const LOG_ABOVE: f64 = 10.0;
/// How many decades a log axis shows below the release total (parts smaller than that are
/// drawn empty).
const DECADES_BELOW: i32 = 2;

/// The axis of a lane's energy bars.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BarAxis {
    /// From 0 to `max`, a round number at or above the largest total.
    Linear {
        /// The value at the full bar length.
        max: f64,
    },
    /// From 10^`from` to 10^`to`.
    Log {
        /// Lowest decade.
        from: i32,
        /// Highest decade (above the largest total).
        to: i32,
    },
}

/// `mantissa` × 10^`power`, as the nearest double to the decimal (0.6, not 6 × 0.1).
pub fn decimal(mantissa: f64, power: i32) -> f64 {
    if power >= 0 {
        mantissa * 10f64.powi(power)
    } else {
        mantissa / 10f64.powi(-power)
    }
}

/// The round number at or above `v` (> 0): 1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 times a power
/// of ten.
fn round_up(v: f64) -> f64 {
    let power = v.log10().floor() as i32;
    [1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0]
        .into_iter()
        .map(|s| decimal(s, power))
        .find(|&c| c >= v * (1.0 - 1e-12))
        .unwrap_or(decimal(1.0, power + 1))
}

impl BarAxis {
    /// The axis for a run released with total energy `release` whose total has reached at most
    /// `largest` so far. Values that are not finite or not positive give the axis [0, 1].
    pub fn new(release: f64, largest: f64) -> BarAxis {
        let top = largest.max(release);
        if !(top.is_finite() && top > 0.0) {
            return BarAxis::Linear { max: 1.0 };
        }
        if release > 0.0 && top > LOG_ABOVE * release {
            let from = release.log10().floor() as i32 - DECADES_BELOW;
            let to = (top.log10().ceil() as i32).max(from + 1);
            return BarAxis::Log { from, to };
        }
        // A little headroom, so a kept total's last-digit wobble never moves the scale.
        BarAxis::Linear {
            max: round_up(1.05 * top),
        }
    }

    /// Where `value` falls along the bar, 0 (empty) to 1 (full); below a log axis's lowest
    /// decade (and 0) is empty, above the top full; NaN is empty.
    pub fn fraction(&self, value: f64) -> f64 {
        let f = match *self {
            BarAxis::Linear { max } => value / max,
            BarAxis::Log { from, to } => {
                if value <= 0.0 {
                    0.0
                } else {
                    (value.log10() - f64::from(from)) / f64::from(to - from)
                }
            }
        };
        if f.is_nan() {
            0.0
        } else {
            f.clamp(0.0, 1.0)
        }
    }

    /// The labelled ticks: (fraction along the bar, value). Linear: 0, the middle and the
    /// top; log: every decade, or every other one when there are more than five.
    pub fn ticks(&self) -> Vec<(f64, f64)> {
        match *self {
            BarAxis::Linear { max } => vec![(0.0, 0.0), (0.5, max / 2.0), (1.0, max)],
            BarAxis::Log { from, to } => {
                // Counted down from the top decade, so the top is always labelled.
                let every = if to - from > 5 { 2 } else { 1 };
                let mut ticks: Vec<(f64, f64)> = (from..=to)
                    .filter(|d| (to - d) % every == 0)
                    .map(|d| (self.fraction(decimal(1.0, d)), decimal(1.0, d)))
                    .collect();
                ticks.dedup();
                ticks
            }
        }
    }

    /// True for a log axis.
    pub fn is_log(&self) -> bool {
        matches!(self, BarAxis::Log { .. })
    }
}

/// The largest total energy a run's trace has recorded, kept up to date as rows arrive. When
/// the trace thins itself (every other row kept) the rows already scanned are still counted:
/// the largest value seen stays a value the run really had.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TotalTracker {
    scanned: usize,
    stride: u64,
    largest: f64,
}

impl TotalTracker {
    /// Reads the rows recorded since the last call and returns the largest total so far.
    pub fn update(&mut self, params: &Params, trace: &Trace) -> f64 {
        if trace.stride() != self.stride {
            // Halvings since the last call: rows 0, 2, 4... of the old trace are rows 0, 1, 2...
            let halvings = trace.stride().checked_ilog2().unwrap_or(0)
                - self.stride.max(1).checked_ilog2().unwrap_or(0);
            self.scanned = self.scanned.div_ceil(1 << halvings.min(63));
            self.stride = trace.stride();
        }
        self.scanned = self.scanned.min(trace.len());
        for row in self.scanned..trace.len() {
            let total = spring_and_total(params, &sample_at_row(trace, row)).1;
            if total.is_finite() {
                self.largest = self.largest.max(total);
            }
        }
        self.scanned = trace.len();
        self.largest
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::energy_parts::largest_total;
    use crate::experiment::{Recording, Run, RunSpec};
    use crate::params::Model;

    #[test]
    fn a_kept_total_gets_a_linear_axis_with_room_above_it() {
        let axis = BarAxis::new(0.5, 0.500_001);
        assert_eq!(axis, BarAxis::Linear { max: 0.6 });
        assert_eq!(
            BarAxis::new(0.5, 0.499),
            BarAxis::Linear { max: 0.6 },
            "wobble below"
        );
        assert!((axis.fraction(0.5) - 0.5 / 0.6).abs() < 1e-15);
        assert_eq!(axis.fraction(-1.0), 0.0);
        assert_eq!(axis.fraction(9.0), 1.0);
        assert_eq!(axis.fraction(f64::NAN), 0.0);
        assert_eq!(axis.ticks(), vec![(0.0, 0.0), (0.5, 0.3), (1.0, 0.6)]);
        // Growth up to tenfold stays linear; the top is round and holds the largest total.
        for largest in [0.6, 1.3, 2.2, 4.99] {
            let BarAxis::Linear { max } = BarAxis::new(0.5, largest) else {
                panic!("{largest}: linear");
            };
            assert!(
                max >= 1.05 * largest && max <= 1.35 * largest,
                "{largest}: {max}"
            );
        }
    }

    #[test]
    fn growth_by_decades_gets_a_log_axis() {
        // Chapter 2 at a = 0.05: released with 2a² = 0.005, runaway totals reach 10 and more.
        let axis = BarAxis::new(0.005, 37.0);
        assert_eq!(axis, BarAxis::Log { from: -5, to: 2 });
        assert!((axis.fraction(0.005) - (0.005f64.log10() + 5.0) / 7.0).abs() < 1e-12);
        assert_eq!(axis.fraction(1e-9), 0.0);
        assert_eq!(axis.fraction(0.0), 0.0);
        assert_eq!(axis.fraction(100.0), 1.0);
        let ticks = axis.ticks();
        assert_eq!(ticks.last(), Some(&(1.0, 100.0)));
        assert!(ticks.len() >= 3 && ticks.len() <= 5, "{ticks:?}");
        assert!(ticks.windows(2).all(|w| w[0].0 < w[1].0));
        assert!(axis.is_log() && !BarAxis::new(1.0, 2.0).is_log());
        // Nonsense in, a drawable axis out.
        assert_eq!(
            BarAxis::new(f64::NAN, f64::NAN),
            BarAxis::Linear { max: 1.0 }
        );
        assert_eq!(BarAxis::new(0.0, 0.0), BarAxis::Linear { max: 1.0 });
    }

    #[test]
    fn the_tracker_agrees_with_a_full_scan_across_thinning() {
        let p = Params {
            model: Model::Delayed,
            a: 0.05,
            dt: 0.005,
            ..Params::default()
        };
        // A small trace thins itself several times over 9000 steps; a large one keeps every
        // step, so its scan is the largest total the run ever had.
        let spec = RunSpec::new(p.clone(), "r");
        let mut run = Run::new(spec.clone(), Recording::bounded(512)).expect("run");
        let mut every = Run::new(spec, Recording::bounded(1 << 14)).expect("run");
        let mut tracker = TotalTracker::default();
        let mut seen = 0.0;
        for _ in 0..30 {
            run.advance(300);
            every.advance(300);
            let tracked = tracker.update(&p, run.trace());
            let scan = largest_total(&p, run.trace(), run.trace().len());
            let truth = largest_total(&p, every.trace(), every.trace().len());
            // Never below what the trace holds now or was seen before, never above the truth.
            assert!(
                tracked >= scan && tracked >= seen,
                "{tracked} {scan} {seen}"
            );
            assert!(
                tracked <= truth,
                "{tracked} above the run's largest {truth}"
            );
            seen = tracked;
        }
        assert!(run.trace().stride() >= 8, "the trace thinned");
        let mut fresh = TotalTracker::default();
        assert_eq!(
            fresh.update(&p, run.trace()),
            largest_total(&p, run.trace(), run.trace().len())
        );
    }
}
