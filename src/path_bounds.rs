//! Bounds on a source mass's stored path for the backward search for the retarded time past
//! light speed: position bounds around stretches of the adaptive method's dense history, so
//! that a stretch the light cone cannot reach is passed over in one comparison instead of in
//! many small strides, and the stride a bound on a stretch allows (docs/physics.md
//! §Retarded time).

/// Segments per block of [`BlockSpans`]: a lookback of 30 time units over steps of 10^-3 is
/// about a hundred block tests.
pub const BLOCK: u64 = 32;

/// An interval of positions that holds a stretch of the path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Span {
    /// Least position.
    pub lo: f64,
    /// Greatest position.
    pub hi: f64,
}

impl Span {
    /// Holds x(theta) = c0 + c1 theta + ... + c4 theta^4 for theta in [0, 1]: each term lies
    /// between 0 and its coefficient. The margin covers the rounding of Horner's rule and of
    /// theta itself (a time at the end of a step can give theta a few ulps above 1).
    pub fn of_quartic(c: &[f64; 5]) -> Span {
        let (mut lo, mut hi, mut size) = (c[0], c[0], c[0].abs());
        for &ci in &c[1..] {
            if ci < 0.0 {
                lo += ci;
            } else {
                hi += ci;
            }
            size += 4.0 * ci.abs();
        }
        let margin = 1e-12 * size;
        Span {
            lo: lo - margin,
            hi: hi + margin,
        }
    }

    /// The smallest span holding both.
    pub fn union(self, other: Span) -> Span {
        Span {
            lo: self.lo.min(other.lo),
            hi: self.hi.max(other.hi),
        }
    }

    /// Distance from x to the span (0 inside it).
    pub fn distance(&self, x: f64) -> f64 {
        (self.lo - x).max(x - self.hi).max(0.0)
    }
}

/// Whether no signal leaving a stretch with positions in `span` at times from `start` on
/// reaches (t, x): the distance from x to the span exceeds the longest time of flight, t -
/// start, with a margin for the rounding of the residual t - s - |x - x(s)| itself.
pub fn out_of_reach(span: &Span, start: f64, t: f64, x: f64) -> bool {
    let slack = 1e-12 * (1.0 + t.abs() + x.abs());
    span.distance(x) > t - start + slack
}

/// The spans of the complete blocks of [`BLOCK`] consecutive segments, numbered by the
/// segments' absolute index (counted from the first segment ever stored, so that forgetting
/// old segments keeps the numbering). A block is listed once its last segment is stored, so a
/// provisional newest segment, pushed and popped, never widens a span.
#[derive(Debug, Clone, Default)]
pub struct BlockSpans {
    /// `spans[k]` is the span of block `first + k`.
    spans: Vec<Span>,
    first: u64,
}

impl BlockSpans {
    /// Lists the block that segment `index` (its last) completes, with its segments' span.
    pub fn complete(&mut self, index: u64, span: Span) {
        let block = index / BLOCK;
        if self.first + self.spans.len() as u64 != block {
            self.spans.clear();
            self.first = block;
        }
        self.spans.push(span);
    }

    /// Unlists the block that segment `index` completed, as that segment is removed.
    pub fn uncomplete(&mut self, index: u64) {
        if index % BLOCK == BLOCK - 1 && self.first + self.spans.len() as u64 == index / BLOCK + 1 {
            self.spans.pop();
        }
    }

    /// Forgets the blocks that hold only segments before `index`.
    pub fn forget_before(&mut self, index: u64) {
        let k = (index / BLOCK)
            .saturating_sub(self.first)
            .min(self.spans.len() as u64);
        if k > 0 {
            self.spans.copy_within(k as usize.., 0);
            self.spans.truncate(self.spans.len() - k as usize);
            self.first += k;
        }
    }

    /// The span of the block holding segment `index`, if that block is complete and kept.
    pub fn get(&self, index: u64) -> Option<Span> {
        let k = (index / BLOCK).checked_sub(self.first)?;
        self.spans.get(k as usize).copied()
    }

    /// Bytes held (the list's capacity).
    pub fn bytes(&self) -> usize {
        self.spans.capacity() * std::mem::size_of::<Span>()
    }
}

/// Index of the first segment of the block holding segment `index`.
pub fn block_start(index: u64) -> u64 {
    index - index % BLOCK
}

/// What the backward search past light speed may assume on a stretch of the source's path
/// that ends at the time asked about.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stretch {
    /// Where the stretch begins.
    pub start: f64,
    /// A bound on |dg/ds| over it, 1 + the largest speed there.
    pub lipschitz: f64,
    /// The source's velocity at the time asked about, from the stretch's own interpolant.
    pub v: f64,
    /// A bound on the source's |acceleration| over the stretch (infinite: none known).
    pub accel: f64,
    /// The least stride: two roots closer than this can be missed.
    pub floor: f64,
}

impl Stretch {
    /// How far back from a point where g = -deficit < 0 (sigma the sign of the separation there)
    /// g stays negative, by the larger of two bounds: the slope bound (g rises at most at rate
    /// `lipschitz`) and, where the acceleration is bounded, the second-order one. With sigma
    /// fixed, g <= t - s - sigma (x_test - x(s)) =: h(s), h equal to g at the point, and going
    /// back by d, h <= -deficit + b d + accel d^2 / 2 with b = 1 - sigma v. Its positive root
    /// strides over a grazing approach in a few steps and closes on a simple root from one side
    /// quadratically, where the slope bound alone creeps geometrically.
    pub fn stride(&self, deficit: f64, sigma: f64) -> f64 {
        let slope_bound = deficit / self.lipschitz;
        let a = self.accel;
        let b = 1.0 - sigma * self.v;
        let second_order = if !a.is_finite() || b.is_nan() {
            0.0
        } else if b > 0.0 {
            // The stable form of (sqrt(b^2 + 2 a D) - b) / a.
            2.0 * deficit / (b + (b * b + 2.0 * a * deficit).sqrt())
        } else if a > 0.0 {
            ((b * b + 2.0 * a * deficit).sqrt() - b) / a
        } else {
            f64::INFINITY
        };
        // The margin keeps the bound's rounding on the safe side.
        slope_bound.max(second_order * (1.0 - 1e-9)).max(self.floor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quartics_span_holds_it_on_the_unit_interval() {
        for c in [
            [0.3, -2.0, 5.0, -4.0, 1.5],
            [-1.0, 0.0, 0.0, 0.0, 0.0],
            [1e3, 1e-3, -7.0, 2.0, 3.0],
        ] {
            let s = Span::of_quartic(&c);
            for k in 0..=1000 {
                let th = k as f64 / 1000.0;
                let x = c[0] + th * (c[1] + th * (c[2] + th * (c[3] + th * c[4])));
                assert!(s.lo <= x && x <= s.hi, "{c:?} at {th}: {x} outside {s:?}");
            }
        }
        let s = Span { lo: -1.0, hi: 2.0 };
        assert_eq!(
            (s.distance(0.5), s.distance(3.5), s.distance(-4.0)),
            (0.0, 1.5, 3.0)
        );
        // 1.5 away, 1 time unit of flight: out of reach; 2 time units: within it.
        assert!(out_of_reach(&s, 9.0, 10.0, 3.5));
        assert!(!out_of_reach(&s, 8.0, 10.0, 3.5));
    }

    #[test]
    fn block_spans_list_complete_blocks_through_pops_and_forgetting() {
        let mut b = BlockSpans::default();
        let seg = |i: u64| Span {
            lo: i as f64,
            hi: i as f64 + 1.0,
        };
        // Segments 0..100 stored: blocks 0, 1 and 2 complete, block 3 (96..) not yet.
        for i in (BLOCK - 1..100).step_by(BLOCK as usize) {
            b.complete(i, seg(i));
        }
        assert_eq!((b.get(0), b.get(95)), (Some(seg(31)), Some(seg(95))));
        assert_eq!((b.get(96), block_start(99)), (None, 96));
        // Removing segment 95 unlists block 2; removing 94 then changes nothing.
        b.uncomplete(95);
        b.uncomplete(94);
        assert_eq!((b.get(64), b.get(63)), (None, Some(seg(63))));
        b.complete(95, seg(500));
        assert_eq!(b.get(70), Some(seg(500)));
        b.forget_before(70);
        assert_eq!((b.get(63), b.get(64)), (None, Some(seg(500))));
        assert_eq!(b.get(0), None);
    }
}
