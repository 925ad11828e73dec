//! Where the retarded models' right-hand side breaks, for RK4 with Hermite history to step onto,
//! and the rest length's bookkeeping that decides it: the test positions shifted by the masses'
//! places, the separation L + x1 - x2 whose zero is a meeting, and which masses have heard of
//! the release yet (docs/physics.md §Model R, §Pre-history).
//!
//! Where the masses meet, r = tau and sign(L + x1 - x2(r)) flips, so the force has a kink; where
//! r_i passes 0 the news of the release reaches mass i and the source's path changes there
//! (its acceleration jumps; after a kick its velocity too). A fourth-order step straddling
//! either loses orders, so the engine finds them on a trial step and redoes it in pieces.

use crate::history::{hermite, hermite_zero};
use crate::order::insertion_sort_by;

/// Where the right-hand side is not smooth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Break {
    /// The masses meet: r = tau and the force has a kink.
    Meeting,
    /// The news of mass j's release reaches mass i (r_i = 0): the source's path breaks there.
    Release(usize),
}

/// The rest length's geometry and the release's news, as the breaks need them.
///
/// The signal to mass 1 covers |L + x1(tau) - x2(r1)| and the one to mass 2
/// |L + x1(r2) - x2(tau)| = |(x2(tau) - L) - x1(r2)|: each test position is shifted by its
/// mass's place, +L for mass 1 and -L for mass 2. For L = 0 the shifts are +0 and -0, which
/// leave every number as it was.
#[derive(Debug, Clone)]
pub struct Breaks {
    /// Rest length L of the spring.
    length: f64,
    /// What each test position is shifted by in the light-travel distance: [+L, -L].
    test_shift: [f64; 2],
    /// Where each mass was released: the news of it leaves from there at tau = 0.
    release_x: [f64; 2],
    /// Whether the news of the other mass's release has reached each mass (r_i >= 0 once).
    released: [bool; 2],
}

impl Breaks {
    /// A spring of rest length `length` whose masses were released at `release_x`, the news
    /// of neither release having arrived yet.
    pub fn new(length: f64, release_x: [f64; 2]) -> Breaks {
        Breaks {
            length,
            test_shift: [length, -length],
            release_x,
            released: [false; 2],
        }
    }

    /// Rest length L of the spring.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// The test positions as the light-travel distance sees them: x1 + L and x2 - L, for the
    /// state y = (x1, p1, x2, p2).
    #[inline]
    pub fn test_positions(&self, y: &[f64; 4]) -> [f64; 2] {
        [y[0] + self.test_shift[0], y[2] + self.test_shift[1]]
    }

    /// The separation L + x1 - x2 whose sign is sigma and whose zero is a meeting.
    #[inline]
    pub fn separation(&self, y: &[f64; 4]) -> f64 {
        self.length + (y[0] - y[2])
    }

    /// Notes the retarded times `r` now in use: once r_i >= 0, mass i has heard of the release.
    pub fn hear(&mut self, r: [f64; 2]) {
        for (heard, r) in self.released.iter_mut().zip(r) {
            *heard |= r >= 0.0;
        }
    }

    /// Times strictly inside the trial step (t0, t0 + h) from state y0 (velocities v0) to y1
    /// where the right-hand side breaks, in order, and how many there are. `v1`, the
    /// velocities at y1, is asked for only when a break is possible.
    pub fn within(
        &self,
        (t0, h): (f64, f64),
        (y0, v0): (&[f64; 4], [f64; 2]),
        y1: &[f64; 4],
        v1: impl FnOnce() -> [f64; 2],
    ) -> ([(f64, Break); 3], usize) {
        let mut out = [(0.0, Break::Meeting); 3];
        let mut n = 0;
        let (d0, d1) = (self.separation(y0), self.separation(y1));
        let meet = d0 * d1 < 0.0;
        if !meet && self.released == [true, true] {
            return (out, 0);
        }
        let v1 = v1();
        if meet {
            out[n] = (
                hermite_zero(d0, d1, v0[0] - v0[1], v1[0] - v1[1], h),
                Break::Meeting,
            );
            n += 1;
        }
        for i in 0..2 {
            if self.released[i] {
                continue;
            }
            // r_i < 0 exactly when phi(t) = t - |x_i(t) + shift_i - x_j(0)| < 0.
            let (xj0, shift) = (self.release_x[1 - i], self.test_shift[i]);
            let phi = |theta: f64| {
                let x = hermite([y0[2 * i], v0[i]], [y1[2 * i], v1[i]], h, theta).x;
                t0 + theta * h - ((x + shift) - xj0).abs()
            };
            if phi(0.0) < 0.0 && phi(1.0) > 0.0 {
                out[n] = (bisect_zero(phi), Break::Release(i));
                n += 1;
            }
        }
        let found = &mut out[..n];
        insertion_sort_by(found, |a, b| a.0.total_cmp(&b.0).is_lt());
        for (t, _) in found.iter_mut() {
            *t = t0 + *t * h;
        }
        (out, n)
    }

    /// How far the state y (velocities v) at time t is from break `kind`, and the rate it
    /// closes at: a Newton correction -residual / rate moves the break time onto the
    /// integrated trajectory.
    pub fn residual(&self, kind: Break, t: f64, y: &[f64; 4], v: [f64; 2]) -> (f64, f64) {
        match kind {
            Break::Meeting => (self.separation(y), v[0] - v[1]),
            Break::Release(i) => {
                let d = (y[2 * i] + self.test_shift[i]) - self.release_x[1 - i];
                (t - d.abs(), 1.0 - d.signum() * v[i])
            }
        }
    }
}

/// The theta in (0, 1) where `phi` turns from negative to non-negative, to an ulp of 1.
fn bisect_zero(phi: impl Fn(f64) -> f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    while hi - lo > f64::EPSILON {
        let mid = 0.5 * (lo + hi);
        if phi(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}
