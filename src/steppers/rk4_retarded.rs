//! RK4 with Hermite history for the two-mass models with a retarded force: fourth order,
//! including the steps where the delay vanishes and where the news of the release arrives.

use super::rk4_breaks::{Break, Breaks};
use super::work::Work;
use super::{Engine, Watch};
use crate::error::SpringsError;
use crate::history::{History, PreHistory};
use crate::models::TwoMass;
use crate::retarded::{retarded_times, retarded_times_near, Root};
use crate::sample::Sample;
use std::cell::Cell;

/// Nodes of history kept behind the oldest retarded time still in use.
const KEEP_BEHIND: u64 = 8;

/// Classical RK4 on (x1, p1, x2, p2) with each mass's history stored at the grid points and
/// interpolated by cubic Hermite polynomials; every stage solves both retarded times on them.
///
/// The right-hand side is not smooth everywhere, and a step straddling a break would cost
/// orders: where the masses meet the force has a kink, where the news of the release arrives
/// the source's path breaks ([`super::rk4_breaks`]). Such a step is first taken as is, the
/// break located on the Hermite dense output of that trial step, and the step redone in pieces
/// that end at the breaks. A retarded time inside the step being taken uses the last history
/// segment extrapolated, accurate to O(h^4).
///
/// With a rest length L (model R, docs/physics.md §Model R) each test position is shifted by
/// its mass's place, +L for mass 1 and -L for mass 2 ([`Breaks::test_positions`]), and
/// everything downstream (the roots, their signs sigma, the breaks where the separation
/// L + x1 - x2 vanishes or the news of the release arrives) sees the shifted positions. For
/// L = 0 the shifts are +0 and -0, which leave every number as it was, so zero rest length
/// runs the thesis models bit for bit.
#[derive(Debug, Clone)]
pub struct RetardedRk4<M> {
    model: M,
    h: f64,
    steps: u64,
    y: [f64; 4],
    /// Velocities of the current state.
    v: [f64; 2],
    hist: [History; 2],
    roots: [Root; 2],
    /// dr/dtau of both roots at the start of the previous step (for second-order guesses).
    rate_prev: [f64; 2],
    /// The rest length's geometry and the release's news: where the breaks are.
    breaks: Breaks,
    fast: bool,
    /// Steps that had to be split at a break (diagnostic).
    pub split_steps: u64,
    /// Retarded times solved so far (two per solve of both roots).
    solves: Cell<u64>,
}

/// Time and state where the masses met inside a step, if they did.
type Kink = Option<(f64, [f64; 4])>;

/// End state of one RK4 step and the last stage's roots and positions (for the next guesses).
struct StepOut {
    y: [f64; 4],
    roots4: [Root; 2],
    x4: [f64; 2],
    rate0: [f64; 2],
}

impl<M: TwoMass> RetardedRk4<M> {
    /// Releases mass 1 at (x1, v1) and mass 2 at (x2, v2), histories in uniform motion before,
    /// with no rest length (the thesis's models).
    pub fn new(model: M, m1: (f64, f64), m2: (f64, f64), h: f64) -> Self {
        Self::with_rest_length(model, m1, m2, h, 0.0, PreHistory::UniformMotion)
    }

    /// Releases mass 1 at (x1, v1) and mass 2 at (x2, v2), displacements from their places
    /// +L/2 and -L/2 on a spring of rest length `length`, with pre-history `before`.
    pub fn with_rest_length(
        model: M,
        (x1, v1): (f64, f64),
        (x2, v2): (f64, f64),
        h: f64,
        length: f64,
        before: PreHistory,
    ) -> Self {
        let y = [x1, model.momentum(v1), x2, model.momentum(v2)];
        let hist = [
            History::with_pre_history(h, x1, v1, before),
            History::with_pre_history(h, x2, v2, before),
        ];
        let mut e = RetardedRk4 {
            model,
            h,
            steps: 0,
            y,
            v: [v1, v2],
            hist,
            roots: [Root::default(); 2],
            rate_prev: [f64::NAN; 2],
            breaks: Breaks::new(length, [x1, x2]),
            fast: v1.abs() >= 1.0 || v2.abs() >= 1.0,
            split_steps: 0,
            solves: Cell::new(0),
        };
        // Guess from the instantaneous light travel time.
        let travel = (length + (x1 - x2)).abs();
        let guess = [-travel, -travel];
        e.roots = e.solve(0.0, &y, guess);
        e.breaks.hear([e.roots[0].r, e.roots[1].r]);
        e
    }

    /// Retarded roots of both masses at time t for state y: r1 on mass 2's history, r2 on 1's.
    #[inline]
    fn solve(&self, t: f64, y: &[f64; 4], guess: [f64; 2]) -> [Root; 2] {
        self.solves.set(self.solves.get() + 2);
        let tests = self.breaks.test_positions(y);
        retarded_times([&self.hist[1], &self.hist[0]], t, tests, guess)
    }

    /// Roots at time t for state y from roots `near` at the same time for state `y_near`.
    #[inline]
    fn solve_near(&self, t: f64, y: &[f64; 4], near: [Root; 2], y_near: &[f64; 4]) -> [Root; 2] {
        self.solves.set(self.solves.get() + 2);
        let srcs = [&self.hist[1], &self.hist[0]];
        let (tests, tests_near) = (
            self.breaks.test_positions(y),
            self.breaks.test_positions(y_near),
        );
        retarded_times_near(srcs, t, tests, near, tests_near)
    }

    #[inline]
    fn derivs(&self, y: &[f64; 4], roots: &[Root; 2]) -> [f64; 4] {
        let m = &self.model;
        [
            m.velocity(y[1]),
            m.force(y[0], y[1], roots[0].source.x),
            m.velocity(y[3]),
            m.force(y[2], y[3], roots[1].source.x),
        ]
    }

    /// One RK4 step of size hh from (t0, y0) whose roots at t0 are `r0`.
    fn rk4(&self, t0: f64, y0: &[f64; 4], hh: f64, r0: &[Root; 2]) -> StepOut {
        let add = |k: &[f64; 4], c: f64| std::array::from_fn::<f64, 4, _>(|i| y0[i] + c * k[i]);
        let k1 = self.derivs(y0, r0);
        let v0 = [k1[0], k1[2]];
        let y2 = add(&k1, 0.5 * hh);
        let rate0 = [0, 1].map(|i| r0[i].dr_dt(v0[i]));
        let g2 = [0, 1].map(|i| {
            // Quadratic in time when the previous full step's rate is known.
            let bend = (rate0[i] - self.rate_prev[i]) / self.h;
            let bend = if hh == self.h && bend.is_finite() {
                bend
            } else {
                0.0
            };
            r0[i].r + 0.5 * hh * rate0[i] + 0.125 * hh * hh * bend
        });
        let r2 = self.solve(t0 + 0.5 * hh, &y2, g2);
        let k2 = self.derivs(&y2, &r2);
        let y3 = add(&k2, 0.5 * hh);
        let r3 = self.solve_near(t0 + 0.5 * hh, &y3, r2, &y2);
        let k3 = self.derivs(&y3, &r3);
        let y4 = add(&k3, hh);
        let v3 = [k3[0], k3[2]];
        let g4 = [0, 1].map(|i| r0[i].r + hh * r3[i].dr_dt(v3[i]));
        let r4 = self.solve(t0 + hh, &y4, g4);
        let k4 = self.derivs(&y4, &r4);
        let y = std::array::from_fn(|i| y0[i] + hh / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]));
        StepOut {
            y,
            roots4: r4,
            x4: [y4[0], y4[2]],
            rate0,
        }
    }

    /// Guesses for roots at the end of a step from its last stage, moved to the end positions.
    fn end_guess(out: &StepOut) -> [f64; 2] {
        [0, 1].map(|i| out.roots4[i].r + out.roots4[i].dr_dx() * (out.y[2 * i] - out.x4[i]))
    }

    /// Velocities of the state y.
    #[inline]
    fn velocities(&self, y: &[f64; 4]) -> [f64; 2] {
        [self.model.velocity(y[1]), self.model.velocity(y[3])]
    }

    /// The step redone in pieces ending at the breaks; each break time is then corrected by
    /// Newton on the pieces' own end states, and the step redone, until the corrections vanish.
    fn split_step(&self, t0: f64, y0: &[f64; 4], breaks: &mut [(f64, Break)]) -> (StepOut, Kink) {
        let h = self.h;
        let mut out = self.rk4(t0, y0, h, &self.roots);
        let mut kink = None;
        for _pass in 0..4 {
            let (mut t, mut y, mut roots) = (t0, *y0, self.roots);
            let mut largest: f64 = 0.0;
            for (tb, kind) in breaks.iter_mut() {
                if *tb - t <= 1e-12 * h || *tb >= t0 + h {
                    continue;
                }
                out = self.rk4(t, &y, *tb - t, &roots);
                (t, y) = (*tb, out.y);
                if *kind == Break::Meeting {
                    kink = Some((t, y));
                }
                roots = self.solve(t, &y, Self::end_guess(&out));
                let (residual, rate) = self.breaks.residual(*kind, t, &y, self.velocities(&y));
                let correction = -residual / rate;
                if correction.is_finite() {
                    largest = largest.max(correction.abs());
                    *tb = (*tb + correction).clamp(t0, t0 + h);
                }
            }
            out = self.rk4(t, &y, t0 + h - t, &roots);
            if largest <= 1e-14 * h {
                break;
            }
        }
        (out, kink)
    }

    /// How far each current retarded time is from solving its equation on the history it was
    /// solved on: t - r_i - |x_i + shift_i - x_j(r_i)| (a diagnostic; zero up to rounding).
    pub fn residuals(&self) -> [f64; 2] {
        let t = self.steps as f64 * self.h;
        let tests = self.breaks.test_positions(&self.y);
        [0, 1].map(|i| {
            let r = self.roots[i].r;
            t - r - (tests[i] - self.hist[1 - i].eval(r).x).abs()
        })
    }

    fn forget_unreachable(&mut self, tau: f64) {
        let h = self.h;
        for i in 0..2 {
            // Root i looks into the history of mass 1 - i.
            let oldest_needed = if self.fast {
                // The light-travel distance is at most L + |x1| + |x2|; twice that and a unit
                // more covers every root a superluminal history can produce.
                let spread = self.hist[0].max_abs_x() + self.hist[1].max_abs_x();
                let reach = 2.0 * spread + 1.0 + 2.0 * self.breaks.length();
                tau - reach
            } else {
                self.roots[i].r
            };
            if oldest_needed > 0.0 {
                let k = (oldest_needed / h) as u64;
                self.hist[1 - i].forget_before(k.saturating_sub(KEEP_BEHIND));
            }
        }
    }
}

impl<M: TwoMass> Engine for RetardedRk4<M> {
    fn step(&mut self) -> Result<(), SpringsError> {
        let h = self.h;
        let t0 = self.steps as f64 * h;
        let y0 = self.y;
        let mut out = self.rk4(t0, &y0, h, &self.roots);
        self.rate_prev = out.rate0;
        let velocities = || self.velocities(&out.y);
        let (mut found, n) = self
            .breaks
            .within((t0, h), (&y0, self.v), &out.y, velocities);
        if n > 0 {
            self.split_steps += 1;
            let kink;
            (out, kink) = self.split_step(t0, &y0, &mut found[..n]);
            if let Some((t, y)) = kink {
                let k = self.steps;
                let m = &self.model;
                self.hist[0].set_kink(k, t, y[0], m.velocity(y[1]));
                self.hist[1].set_kink(k, t, y[2], m.velocity(y[3]));
            }
        }
        if !out.y.iter().all(|v| v.is_finite()) {
            return Err(SpringsError::NonFinite { tau: t0 + h });
        }
        self.y = out.y;
        self.steps += 1;
        let tau = self.steps as f64 * h;
        let v = [self.model.velocity(out.y[1]), self.model.velocity(out.y[3])];
        self.v = v;
        self.hist[0].push(out.y[0], v[0])?;
        self.hist[1].push(out.y[2], v[1])?;
        self.fast |= v[0].abs() >= 1.0 || v[1].abs() >= 1.0;
        // Stage 4's roots serve as neighbours unless they lay in the step just taken, where the
        // history was extrapolated then and is interpolated now.
        self.roots = if out.roots4.iter().all(|r| r.r <= t0) {
            let y4 = [out.x4[0], 0.0, out.x4[1], 0.0];
            self.solve_near(tau, &out.y, out.roots4, &y4)
        } else {
            self.solve(tau, &out.y, Self::end_guess(&out))
        };
        self.breaks.hear([self.roots[0].r, self.roots[1].r]);
        self.forget_unreachable(tau);
        Ok(())
    }

    fn work(&self) -> Work {
        Work {
            accepted: self.steps,
            // Four stages per step, and four more per piece of a step split at a break.
            evaluations: 4 * (self.steps + self.split_steps),
            solves: self.solves.get(),
            history_bytes: self.hist[0].bytes() + self.hist[1].bytes(),
            ..Work::default()
        }
    }

    fn history_points(&self) -> usize {
        self.hist[0].len() + self.hist[1].len()
    }

    fn tau(&self) -> f64 {
        self.steps as f64 * self.h
    }

    fn steps(&self) -> u64 {
        self.steps
    }

    fn sample(&self) -> Sample {
        let w = self.watch();
        let [x1, p1, x2, p2] = self.y;
        Sample {
            tau: self.tau(),
            x1,
            v1: w.v1,
            p1,
            x2,
            v2: w.v2,
            p2,
            r1: w.r1,
            r2: w.r2,
            energy: self.model.energy(x1, p1, x2, p2),
        }
    }

    fn watch(&self) -> Watch {
        Watch {
            tau: self.tau(),
            x1: self.y[0],
            v1: self.v[0],
            x2: self.y[2],
            v2: self.v[1],
            r1: self.roots[0].r,
            r2: self.roots[1].r,
        }
    }
}
