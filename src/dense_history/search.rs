//! The dense history as the backward search for the retarded time past light speed sees it:
//! stretches the light cone cannot reach, passed over whole by their position bounds, and
//! each step's bounds on speed and acceleration for the strides in between
//! (docs/physics.md §Retarded time).

use super::{DenseHistory, Segment};
use crate::path_bounds::{block_start, out_of_reach, Span, Stretch};

impl Segment {
    /// Bounds on |dx/ds| and |d^2x/ds^2| for theta in [0, theta_max] (theta_max >= 1: past the
    /// step's end for the newest one, extrapolated), term by term, with a margin for rounding.
    pub fn bounds(&self, theta_max: f64) -> (f64, f64) {
        let [_, c1, c2, c3, c4] = self.c.map(f64::abs);
        let m = theta_max;
        let dx = c1 + m * (2.0 * c2 + m * (3.0 * c3 + m * 4.0 * c4));
        let ddx = 2.0 * c2 + m * (6.0 * c3 + m * 12.0 * c4);
        let margin = 1.0 + 1e-12;
        (
            dx * self.inv_h * margin,
            ddx * self.inv_h * self.inv_h * margin,
        )
    }
}

impl DenseHistory {
    /// Lists the block that the newest step, `index`, completes (out of line: a push is
    /// inlined where the steps are taken, and this runs once in 32 pushes).
    #[inline(never)]
    pub(super) fn complete_block(&mut self, index: u64) {
        let n = self.segs.len();
        let first = (block_start(index).max(self.base) - self.base) as usize;
        let span = (first..n)
            .map(|k| Span::of_quartic(&self.segs[k].c))
            .fold(Span::of_quartic(&self.segs[n - 1].c), Span::union);
        self.blocks.complete(index, span);
    }

    /// Walks back over whole blocks, then single steps, whose position bounds the light cone
    /// of (t, x_test) cannot reach.
    pub(super) fn out_of_reach_back(&self, t: f64, x_test: f64, s: f64) -> f64 {
        let n = self.segs.len();
        if n == 0 || s < 0.0 || s > self.segs[n - 1].end() {
            return s;
        }
        let mut j = self.locate(s);
        if s < self.segs[j].t0 {
            return s;
        }
        let mut reached = s;
        loop {
            let index = self.base + j as u64;
            let first = (block_start(index).max(self.base) - self.base) as usize;
            let block_clear = first < j
                && self
                    .blocks
                    .get(index)
                    .is_some_and(|span| out_of_reach(&span, self.segs[first].t0, t, x_test));
            let from = if block_clear {
                first
            } else {
                let seg = &self.segs[j];
                if !out_of_reach(&Span::of_quartic(&seg.c), seg.t0, t, x_test) {
                    break;
                }
                j
            };
            reached = self.segs[from].t0;
            if from == 0 {
                break;
            }
            j = from - 1;
        }
        reached
    }

    /// The step that holds s (the one ending at s when s is a step's start; the newest one,
    /// extrapolated, past the end), with its polynomial's bounds; before s = 0 the pre-history's
    /// uniform motion. The least stride is a few ulps of s: the second-order stride closes on
    /// a root, so only roots closer together than that can be missed.
    pub(super) fn stretch_ending_at(&self, s: f64) -> Stretch {
        let floor = 8.0 * f64::EPSILON * s.abs().max(1.0);
        let uniform = |v: f64, start: f64| Stretch {
            start,
            lipschitz: 1.0 + v.abs(),
            v,
            accel: 0.0,
            floor,
        };
        if s <= 0.0 || self.segs.is_empty() {
            return uniform(self.pre_v, f64::NEG_INFINITY);
        }
        let mut j = self.locate(s);
        let seg = &self.segs[j];
        if s < seg.t0 {
            // Before the oldest kept step the position is held (see `eval`).
            return uniform(0.0, f64::NEG_INFINITY);
        }
        if s == seg.t0 {
            if j == 0 {
                // The start of the first kept step: what came before (the pre-history, or
                // the held position once steps were forgotten).
                return uniform(
                    if self.forgot_any { 0.0 } else { self.pre_v },
                    f64::NEG_INFINITY,
                );
            }
            j -= 1;
        }
        let seg = &self.segs[j];
        let (speed, accel) = seg.bounds(((s - seg.t0) * seg.inv_h).max(1.0));
        Stretch {
            start: seg.t0,
            lipschitz: 1.0 + speed,
            v: seg.eval(s).v,
            accel,
            floor,
        }
    }
}
