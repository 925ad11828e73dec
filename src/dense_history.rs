//! What the past was for the adaptive method: one mass's position as the integrator's own
//! continuous extension, a quartic polynomial per (uneven) step, in a queue that forgets the
//! steps no lookback can reach.

use crate::history::{Point, PreHistory};
use crate::path_bounds::{BlockSpans, Stretch, BLOCK};
use crate::retarded::Past;
use std::cell::Cell;
use std::collections::VecDeque;

mod search;

/// Most steps one dense history may hold. A segment is 64 bytes, so this is 64 MiB per mass,
/// the same budget as the fixed grid's [`crate::history::MAX_HISTORY_POINTS`] nodes of 16 bytes.
pub const MAX_DENSE_SEGMENTS: usize = 1 << 20;

/// One step of the dense output: x(t0 + theta h) = c0 + c1 theta + ... + c4 theta^4, theta in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Start of the step.
    pub t0: f64,
    /// Length of the step.
    pub h: f64,
    /// 1 / h, kept so that evaluation does not divide.
    pub inv_h: f64,
    /// Monomial coefficients in theta.
    pub c: [f64; 5],
}

impl Segment {
    /// The segment of step [t0, t0 + h] with monomial coefficients `c` in theta.
    pub fn new(t0: f64, h: f64, c: [f64; 5]) -> Segment {
        Segment {
            t0,
            h,
            inv_h: 1.0 / h,
            c,
        }
    }

    /// End of the step.
    pub fn end(&self) -> f64 {
        self.t0 + self.h
    }

    /// Position, velocity and acceleration at time s (extrapolated outside the step).
    #[inline(always)]
    pub fn eval(&self, s: f64) -> Point {
        let t = (s - self.t0) * self.inv_h;
        let [c0, c1, c2, c3, c4] = self.c;
        let x = c0 + t * (c1 + t * (c2 + t * (c3 + t * c4)));
        let dx = c1 + t * (2.0 * c2 + t * (3.0 * c3 + t * 4.0 * c4));
        let ddx = 2.0 * c2 + t * (6.0 * c3 + t * 12.0 * c4);
        Point {
            x,
            v: dx * self.inv_h,
            a: ddx * self.inv_h * self.inv_h,
        }
    }
}

/// One mass's past on uneven steps, with a pre-history before s = 0 as for the fixed grid's
/// [`crate::history::History`]: uniform motion x0 + v0 s (held at rest for a release from rest),
/// or rest at x0 for a kick.
#[derive(Debug, Clone)]
pub struct DenseHistory {
    segs: VecDeque<Segment>,
    /// Index into `segs` of the segment the last evaluation used: retarded times move forward,
    /// so the next evaluation almost always lands in it or the next one.
    cursor: Cell<usize>,
    /// Steps forgotten so far: the absolute index of `segs[0]`.
    base: u64,
    /// Position bounds of blocks of steps, for the backward search past light speed.
    blocks: BlockSpans,
    x0: f64,
    /// Velocity before s = 0.
    pre_v: f64,
    forgot_any: bool,
    last_fast: f64,
    max_abs_x: f64,
    max_abs_v: f64,
    peak_len: usize,
}

impl DenseHistory {
    /// An empty past (only the pre-history) for a mass released at x0 with velocity v0, in
    /// uniform motion before.
    pub fn new(x0: f64, v0: f64) -> DenseHistory {
        DenseHistory::with_pre_history(x0, v0, PreHistory::UniformMotion)
    }

    /// An empty past for a mass released at x0 with velocity v0 and the given pre-history.
    pub fn with_pre_history(x0: f64, v0: f64, before: PreHistory) -> DenseHistory {
        DenseHistory {
            segs: VecDeque::with_capacity(256),
            cursor: Cell::new(0),
            base: 0,
            blocks: BlockSpans::default(),
            x0,
            pre_v: match before {
                PreHistory::UniformMotion => v0,
                PreHistory::Rest => 0.0,
            },
            forgot_any: false,
            last_fast: if v0.abs() >= 1.0 {
                0.0
            } else {
                f64::NEG_INFINITY
            },
            max_abs_x: x0.abs(),
            max_abs_v: v0.abs(),
            peak_len: 0,
        }
    }

    /// Number of steps kept.
    pub fn len(&self) -> usize {
        self.segs.len()
    }

    /// True when no step is stored yet.
    pub fn is_empty(&self) -> bool {
        self.segs.is_empty()
    }

    /// Most steps kept at once so far.
    pub fn peak_len(&self) -> usize {
        self.peak_len
    }

    /// Bytes held by the stored steps (the queue's capacity).
    pub fn bytes(&self) -> usize {
        self.segs.capacity() * std::mem::size_of::<Segment>() + self.blocks.bytes()
    }

    /// Largest |x| over the whole run.
    pub fn max_abs_x(&self) -> f64 {
        self.max_abs_x
    }

    /// The newest stored step, if any.
    pub fn newest(&self) -> Option<&Segment> {
        self.segs.back()
    }

    /// Appends the step after the newest one. `false` when the history is full.
    pub fn push(&mut self, seg: Segment) -> bool {
        if self.segs.len() >= MAX_DENSE_SEGMENTS {
            return false;
        }
        let (start, end) = (seg.eval(seg.t0), seg.eval(seg.end()));
        for p in [start, end] {
            self.max_abs_x = self.max_abs_x.max(p.x.abs());
            self.max_abs_v = self.max_abs_v.max(p.v.abs());
        }
        if start.v.abs() >= 1.0 || end.v.abs() >= 1.0 {
            self.last_fast = seg.end();
        }
        let index = self.base + self.segs.len() as u64;
        self.segs.push_back(seg);
        if index % BLOCK == BLOCK - 1 {
            self.complete_block(index);
        }
        self.peak_len = self.peak_len.max(self.segs.len());
        true
    }

    /// Removes the newest step (a provisional one that is being recomputed).
    pub fn pop(&mut self) -> Option<Segment> {
        let seg = self.segs.pop_back();
        let n = self.segs.len();
        if self.cursor.get() >= n {
            self.cursor.set(n.saturating_sub(1));
        }
        if seg.is_some() {
            self.blocks.uncomplete(self.base + n as u64);
        }
        seg
    }

    /// Forgets the steps that end before time s (the newest is always kept).
    pub fn forget_before(&mut self, s: f64) {
        let mut dropped = 0;
        while self.segs.len() > 1 && self.segs[0].end() < s {
            self.segs.pop_front();
            dropped += 1;
        }
        if dropped > 0 {
            self.base += dropped as u64;
            self.blocks.forget_before(self.base);
            self.forgot_any = true;
            self.cursor.set(self.cursor.get().saturating_sub(dropped));
        }
    }

    /// Index of the segment that holds s (clamped to the kept range), searching from the cursor.
    #[inline]
    fn locate(&self, s: f64) -> usize {
        let n = self.segs.len();
        let k = self.cursor.get().min(n - 1);
        let seg = &self.segs[k];
        // Retarded times move forward by about a step: the cursor's segment or the next.
        if s >= seg.t0 && (s < seg.end() || k + 1 == n) {
            return k;
        }
        if s >= seg.end() && s < self.segs[k + 1].end() {
            self.cursor.set(k + 1);
            return k + 1;
        }
        let k = self.gallop(k, s);
        self.cursor.set(k);
        k
    }

    /// The segment holding s, by doubling strides away from segment k and then bisection: a
    /// search past light speed probes times close to each other, which this finds in a few
    /// comparisons however long the history.
    fn gallop(&self, k: usize, s: f64) -> usize {
        let n = self.segs.len();
        let (mut lo, mut hi);
        if s < self.segs[k].t0 {
            // Find lo with t0(lo) <= s, going back.
            let mut stride = 1;
            hi = k;
            lo = k.saturating_sub(stride);
            while lo > 0 && self.segs[lo].t0 > s {
                hi = lo;
                stride *= 2;
                lo = lo.saturating_sub(stride);
            }
        } else {
            // Find hi with end(hi) > s, going forward.
            let mut stride = 1;
            lo = k;
            hi = (k + stride).min(n - 1);
            while hi < n - 1 && self.segs[hi].end() <= s {
                lo = hi;
                stride *= 2;
                hi = (hi + stride).min(n - 1);
            }
        }
        // Now the answer lies in [lo, hi]: the first segment ending after s.
        while lo < hi {
            let mid = lo + (hi - lo) / 2;
            if self.segs[mid].end() <= s {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        lo
    }
}

impl Past for DenseHistory {
    #[inline]
    fn eval(&self, s: f64) -> Point {
        if s < 0.0 || self.segs.is_empty() {
            // Before the first step (or while it is being taken) the pre-history continued.
            let x = self.x0 + self.pre_v * s;
            return Point {
                x,
                v: self.pre_v,
                a: 0.0,
            };
        }
        let k = self.locate(s);
        let seg = &self.segs[k];
        if s < seg.t0 {
            // Before the oldest kept step: only reached past light speed, held at its start.
            let p = seg.eval(seg.t0);
            return Point { a: 0.0, ..p };
        }
        seg.eval(s)
    }

    fn certified_back(&self, t: f64, x_test: f64, s: f64) -> f64 {
        self.out_of_reach_back(t, x_test, s)
    }

    fn stretch_before(&self, s: f64) -> Stretch {
        self.stretch_ending_at(s)
    }

    fn spacing(&self) -> f64 {
        // The mean step over what is kept: the last step alone can be tiny (a step that
        // crossed a jump), and the backward search past light speed strides by at least a
        // fraction of this.
        match (self.segs.front(), self.segs.back()) {
            (Some(first), Some(last)) => (last.end() - first.t0) / self.segs.len() as f64,
            _ => 1e-3,
        }
    }

    fn last_superluminal(&self) -> f64 {
        self.last_fast
    }

    fn max_abs_v(&self) -> f64 {
        self.max_abs_v
    }

    fn oldest_kept(&self) -> f64 {
        if self.forgot_any {
            self.segs.front().map_or(f64::NEG_INFINITY, |s| s.t0)
        } else {
            f64::NEG_INFINITY
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The quartic through the values of x = s^4 - s on one step, in theta.
    fn quartic_step(t0: f64, h: f64) -> Segment {
        // x(t0 + theta h) expanded in theta by the binomial theorem.
        let c = [
            t0.powi(4) - t0,
            4.0 * t0.powi(3) * h - h,
            6.0 * t0 * t0 * h * h,
            4.0 * t0 * h.powi(3),
            h.powi(4),
        ];
        Segment::new(t0, h, c)
    }

    #[test]
    fn evaluates_uneven_steps_exactly_and_forgets_old_ones() {
        let f = |s: f64| s.powi(4) - s;
        let df = |s: f64| 4.0 * s.powi(3) - 1.0;
        let mut hist = DenseHistory::new(0.0, -1.0);
        let mut t = 0.0;
        for k in 0..200 {
            let h = 0.01 + 0.002 * (k % 7) as f64;
            assert!(hist.push(quartic_step(t, h)));
            t += h;
        }
        // Forward, backward and far jumps of the search all find the right step.
        for s in [0.003, 2.0, 0.5, 2.9, 1e-9, 1.7] {
            let p = hist.eval(s);
            assert!((p.x - f(s)).abs() < 1e-12, "{s}: {} vs {}", p.x, f(s));
            assert!((p.v - df(s)).abs() < 1e-10, "{s}");
            assert!((p.a - 12.0 * s * s).abs() < 1e-8, "{s}");
        }
        assert_eq!(hist.eval(-2.0).x, 2.0);
        assert_eq!(hist.oldest_kept(), f64::NEG_INFINITY);
        hist.forget_before(1.0);
        assert!(hist.len() < 200 && hist.oldest_kept() <= 1.0);
        assert!((hist.eval(1.5).x - f(1.5)).abs() < 1e-12);
        assert_eq!(hist.peak_len(), 200);
        let newest = *hist.newest().expect("kept");
        assert_eq!(hist.pop(), Some(newest));
    }
}
