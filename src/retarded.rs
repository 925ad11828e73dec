//! The retarded time: solving r = t - |x_test(t) - x_source(r)| on the source's interpolated
//! history, to near machine precision, in O(1) per solve from a good guess. Why the root is
//! unique below light speed, moves forward, and what changes above it: docs/physics.md
//! §Retarded time.

use crate::history::{History, Point};
pub use crate::path_bounds::Stretch;

/// What the solver needs from a source mass's past: the fixed grid of [`History`] (RK4) and the
/// uneven dense output of [`crate::dense_history::DenseHistory`] (the adaptive method) alike.
pub trait Past {
    /// Position, velocity and acceleration of the interpolant at time s (before 0 the
    /// pre-history; past the newest time, the last piece extrapolated).
    fn eval(&self, s: f64) -> Point;
    /// A typical spacing of the stored times: the smallest stride of the backward search and
    /// how close to a superluminal stretch a root may lie before it is distrusted.
    fn spacing(&self) -> f64;
    /// Latest stored time at which |v| >= 1 (minus infinity if never).
    fn last_superluminal(&self) -> f64;
    /// Largest |v| stored over the whole run.
    fn max_abs_v(&self) -> f64;
    /// Oldest time still kept (minus infinity while nothing has been forgotten).
    fn oldest_kept(&self) -> f64;
    /// A time `c <= s` such that t - u - |x_test - x(u)| < 0 for every u in [c, s], known from
    /// bounds on the stored path without evaluating it: how far the backward search past light
    /// speed may jump. `s` itself when nothing is known (the default).
    fn certified_back(&self, _t: f64, _x_test: f64, s: f64) -> f64 {
        s
    }
    /// The stretch of the path just before time s on which the backward search may stride
    /// by the bound it gives (the default, the fixed grid's: the whole past, bounded by the
    /// largest speed with a margin for the interpolant's overshoot, no acceleration bound).
    fn stretch_before(&self, _s: f64) -> Stretch {
        Stretch {
            start: f64::NEG_INFINITY,
            lipschitz: 1.0 + 1.5 * self.max_abs_v(),
            v: f64::NAN,
            accel: f64::INFINITY,
            floor: self.spacing() / 64.0,
        }
    }
}

impl Past for History {
    #[inline(always)]
    fn eval(&self, s: f64) -> Point {
        History::eval(self, s)
    }
    #[inline]
    fn spacing(&self) -> f64 {
        History::spacing(self)
    }
    #[inline]
    fn last_superluminal(&self) -> f64 {
        History::last_superluminal(self)
    }
    #[inline]
    fn max_abs_v(&self) -> f64 {
        History::max_abs_v(self)
    }
    #[inline]
    fn oldest_kept(&self) -> f64 {
        if self.first() == 0 {
            f64::NEG_INFINITY
        } else {
            self.first() as f64 * self.spacing()
        }
    }
}

/// A solved retarded time with what the force and the next guess need.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Root {
    /// The retarded time r <= t.
    pub r: f64,
    /// The source's interpolated position, velocity and acceleration at r.
    pub source: Point,
    /// sign(x_test - x_source(r)).
    pub sigma: f64,
}

impl Root {
    /// dr/dx_test at fixed t: how the root moves when the test position moves by one unit.
    #[inline]
    pub fn dr_dx(&self) -> f64 {
        -self.sigma / (1.0 - self.sigma * self.source.v)
    }

    /// The root for the same time and source when the test position moves by `dx` (to
    /// `x_test`), by the second-order expansion r + r_x dx + r_xx dx^2 / 2 and a Taylor step on
    /// the source; `None` unless the estimated third-order remainder is below `tol`, the sign
    /// of the separation is unchanged and the source stayed below light speed.
    #[inline]
    pub fn shifted<P: Past>(
        &self,
        src: &P,
        t: f64,
        x_test: f64,
        dx: f64,
        tol: f64,
    ) -> Option<Root> {
        let (sigma, p) = (self.sigma, self.source);
        let closing = 1.0 - sigma * p.v;
        let rx = -sigma / closing;
        let rxx = sigma * p.a * rx * rx / closing;
        let dr = dx * (rx + 0.5 * rxx * dx);
        let r = self.r + dr;
        let cubic = dr.abs().powi(3) * (1.0 + p.a.abs()) / (closing * closing);
        let x = p.x + dr * (p.v + 0.5 * dr * p.a);
        let same_side = (x_test - x) * sigma > 0.0;
        let fine = closing > 1e-15 && cubic <= tol && same_side && r <= t;
        if !fine || src.last_superluminal() >= r - src.spacing() {
            return None;
        }
        Some(Root {
            r,
            source: Point {
                x,
                v: p.v + dr * p.a,
                a: p.a,
            },
            sigma,
        })
    }

    /// dr/dt along a trajectory whose test mass moves at `v_test`.
    #[inline]
    pub fn dr_dt(&self, v_test: f64) -> f64 {
        (1.0 - self.sigma * v_test) / (1.0 - self.sigma * self.source.v)
    }
}

/// g(s) = t - s - |x_test - x_src(s)|, decreasing in s while the source is slower than light.
#[inline(always)]
fn residual<P: Past>(src: &P, t: f64, x_test: f64, s: f64) -> (f64, Point, f64) {
    let p = src.eval(s);
    let d = x_test - p.x;
    (t - s - d.abs(), p, if d < 0.0 { -1.0 } else { 1.0 })
}

/// The retarded time nearest the present for a test mass at `x_test` at time `t`, searching from
/// `guess` (the previous solution, extrapolated).
///
/// While the source is slower than light, g is strictly decreasing so the root is unique and a
/// safeguarded Newton iteration from the guess finds it in one or two evaluations. If the source
/// passed light speed after the root found, other roots may lie nearer the present; the thesis
/// takes the one nearest the present, and so does [`nearest_root`], scanning back from t.
pub fn retarded_time<P: Past>(src: &P, t: f64, x_test: f64, guess: f64) -> Root {
    let root = newton_root(src, t, x_test, guess);
    if src.last_superluminal() >= root.r - src.spacing() {
        nearest_root(src, t, x_test)
    } else {
        root
    }
}

/// Both masses' retarded times at once, [`retarded_time`] for each: `srcs[i]` is the history
/// of the mass that test position `x_test[i]` looks at. The common case (a good guess, one
/// Newton step to machine precision) runs for both side by side, so the two dependency chains
/// overlap; anything else falls back to the full search.
#[inline]
pub fn retarded_times<P: Past>(
    srcs: [&P; 2],
    t: f64,
    x_test: [f64; 2],
    guess: [f64; 2],
) -> [Root; 2] {
    let tol = tolerance(t);
    let a = one_newton_step(srcs[0], t, x_test[0], guess[0], tol);
    let b = one_newton_step(srcs[1], t, x_test[1], guess[1], tol);
    [
        a.unwrap_or_else(|| retarded_time(srcs[0], t, x_test[0], guess[0])),
        b.unwrap_or_else(|| retarded_time(srcs[1], t, x_test[1], guess[1])),
    ]
}

/// Both roots at time t for test positions `x_test`, from roots `near` found at the same time
/// for test positions `x_near`: [`Root::shifted`] where it is accurate to `tol`, else the full
/// solve from the first-order estimate.
#[inline]
pub fn retarded_times_near<P: Past>(
    srcs: [&P; 2],
    t: f64,
    x_test: [f64; 2],
    near: [Root; 2],
    x_near: [f64; 2],
) -> [Root; 2] {
    let tol = tolerance(t);
    let dx = [x_test[0] - x_near[0], x_test[1] - x_near[1]];
    let a = near[0].shifted(srcs[0], t, x_test[0], dx[0], tol);
    let b = near[1].shifted(srcs[1], t, x_test[1], dx[1], tol);
    match (a, b) {
        (Some(a), Some(b)) => [a, b],
        _ => {
            let guess = [0, 1].map(|i| near[i].r + near[i].dr_dx() * dx[i]);
            let full = retarded_times(srcs, t, x_test, guess);
            [a.unwrap_or(full[0]), b.unwrap_or(full[1])]
        }
    }
}

/// One evaluation at the guess and one Newton step, accepted only if its quadratic error
/// estimate is below `tol` and the source stayed below light speed since the root.
#[inline(always)]
fn one_newton_step<P: Past>(src: &P, t: f64, x_test: f64, guess: f64, tol: f64) -> Option<Root> {
    if guess.is_nan() || guess > t {
        return None;
    }
    let (g, p, sigma) = residual(src, t, x_test, guess);
    let slope = -1.0 + sigma * p.v;
    let step = -g / slope;
    let next = guess + step;
    let small = 0.5 * p.a.abs() * step * step <= tol * -slope;
    let fine = slope < -1e-15 && small && step.abs() <= 1e-4 * (1.0 + guess.abs()) && next <= t;
    if !fine || src.last_superluminal() >= next - src.spacing() {
        return None;
    }
    Some(Root {
        r: next,
        source: Point {
            x: p.x + step * (p.v + 0.5 * step * p.a),
            v: p.v + step * p.a,
            a: p.a,
        },
        sigma,
    })
}

fn tolerance(t: f64) -> f64 {
    2.0 * f64::EPSILON * t.abs().max(1.0)
}

fn newton_root<P: Past>(src: &P, t: f64, x_test: f64, guess: f64) -> Root {
    let tol = tolerance(t);
    let mut s = if guess.is_finite() { guess.min(t) } else { t };
    let (mut g, mut p, mut sigma) = residual(src, t, x_test, s);
    let (mut lo, mut hi) = (f64::NEG_INFINITY, t);
    if g > 0.0 {
        lo = s;
    } else {
        hi = s;
    }
    for _ in 0..100 {
        if g == 0.0 {
            break;
        }
        let slope = -1.0 + sigma * p.v;
        let mut next = s - g / slope;
        let step = next - s;
        let newton_ok = slope < -1e-15 && ((next > lo && next < hi) || step.abs() <= tol);
        if newton_ok {
            // Quadratic convergence: the error after this step is about |g''/2g'| step^2.
            let small = 0.5 * p.a.abs() * step * step <= tol * -slope;
            if small && step.abs() <= 1e-4 * (1.0 + s.abs()) {
                let x = p.x + step * (p.v + 0.5 * step * p.a);
                let v = p.v + step * p.a;
                return Root {
                    r: next,
                    source: Point { x, v, a: p.a },
                    sigma,
                };
            }
        } else if lo.is_finite() {
            next = 0.5 * (lo + hi);
        } else {
            // No lower bracket yet: step back by the residual (at least), doubling each time.
            next = hi - 2.0 * (hi - s).max(-g).max(src.spacing());
        }
        s = next;
        (g, p, sigma) = residual(src, t, x_test, s);
        if g > 0.0 {
            lo = s;
        } else {
            hi = s;
        }
        if hi - lo <= tol {
            break;
        }
    }
    Root {
        r: s,
        source: p,
        sigma,
    }
}

/// The largest root r <= t, found by stepping back from t in safe strides: from a point with
/// g = -D < 0 no root lies within the stride the stretch strided over allows
/// ([`Past::stretch_before`], [`Stretch::stride`]): D / L with L = 1 + the largest speed there,
/// or, where the stretch's acceleration is bounded (the dense history), the second-order
/// stride, which closes on a simple root from one side quadratically. Stretches the source's
/// path bounds put out of the light cone's reach are passed over whole
/// ([`Past::certified_back`]). The first point with g > 0 brackets the root nearest the
/// present, which bisection then pins down. Used only once light speed was passed; a root older
/// than the kept history is clamped to the oldest node. On the fixed grid (no bounds) the
/// strides are the slope bound with L = 1 + 1.5 max|v_source| (the 1.5 covers the
/// interpolant's overshoot), at least a 64th of the grid step; the dense history's least stride
/// is a few ulps (a 64th of its mean step strode over roots near the present on the adaptive
/// method's uneven steps).
pub fn nearest_root<P: Past>(src: &P, t: f64, x_test: f64) -> Root {
    let oldest = src.oldest_kept();
    let (g, _, mut sigma) = residual(src, t, x_test, t);
    let (mut hi, mut g) = (t, g);
    for _ in 0..10_000_000 {
        if g == 0.0 {
            break;
        }
        let clear = src.certified_back(t, x_test, hi).max(oldest);
        if clear < hi {
            // No root in [clear, hi]: g < 0 at clear too.
            let (g_clear, _, s_clear) = residual(src, t, x_test, clear);
            (hi, g, sigma) = (clear, g_clear, s_clear);
            if clear <= oldest {
                break;
            }
        }
        let stretch = src.stretch_before(hi);
        let mut lo = (hi - stretch.stride(-g, sigma))
            .max(stretch.start)
            .max(oldest);
        if lo == f64::NEG_INFINITY {
            // An unbounded stride on an unbounded stretch (g falls going back for ever): step
            // by the slope bound instead.
            lo = hi - (-g / stretch.lipschitz).max(stretch.floor);
        }
        let (g_lo, _, s_lo) = residual(src, t, x_test, lo);
        if g_lo > 0.0 {
            return bisect(src, t, x_test, lo, hi);
        }
        if lo <= oldest {
            break;
        }
        (hi, g, sigma) = (lo, g_lo, s_lo);
    }
    let (_, p, sigma) = residual(src, t, x_test, hi);
    Root {
        r: hi,
        source: p,
        sigma,
    }
}

fn bisect<P: Past>(src: &P, t: f64, x_test: f64, mut lo: f64, mut hi: f64) -> Root {
    let tol = tolerance(t);
    let mut best = residual(src, t, x_test, hi);
    let mut r = hi;
    for _ in 0..200 {
        if hi - lo <= tol {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let here = residual(src, t, x_test, mid);
        if here.0 > 0.0 {
            lo = mid;
        } else {
            hi = mid;
            best = here;
            r = mid;
        }
    }
    Root {
        r,
        source: best.1,
        sigma: best.2,
    }
}
