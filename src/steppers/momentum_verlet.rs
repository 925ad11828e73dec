//! The thesis's chapter 3 scheme (appendix A.3): two-step "momentum Verlet" with x and p on the
//! same grid and the retarded time rounded to a grid index by BisectWhile.

use super::bisect_while::{grid_retarded_index, NeighbourCheck};
use super::grid_history::{push_pair, GridHistory};
use super::work::Work;
use super::{Engine, Watch};
use crate::error::SpringsError;
use crate::models::TwoMass;
use crate::sample::Sample;

/// x_{j+1} = x_{j-1} + 2 dt v(p_j),  p_{j+1} = p_{j-1} + 2 dt F(x_j, p_j, y_{k_r}): a leapfrog
/// over two grid spacings (for the combined model v = p / sqrt(1 + p^2) and F = -kappa (x - y)),
/// k_r from BisectWhile with tolerance 10 dt.
///
/// Start-up as in the appendix: x and p are duplicated at the first two grid points (for a
/// release with velocity v, the second position is x0 + v dt). Rest-frame stiffness uses
/// kappa(p_j). The grid search never looks before tau = 0 (the mass held at its release point
/// before). The engine keeps one step ahead so a sample reports the retarded time used at it.
#[derive(Debug, Clone)]
pub struct MomentumVerlet<M> {
    model: M,
    h: f64,
    n: u64,
    x: [GridHistory; 2],
    /// p_n and p_{n+1} of each mass.
    p: [[f64; 2]; 2],
    /// The velocity of p_n of each mass, the watched one.
    v: [f64; 2],
    r: [f64; 2],
    check: NeighbourCheck,
}

impl<M: TwoMass> MomentumVerlet<M> {
    /// Releases mass 1 at (x1, v1) and mass 2 at (x2, v2).
    pub fn new(
        model: M,
        (x1, v1): (f64, f64),
        (x2, v2): (f64, f64),
        h: f64,
        check: NeighbourCheck,
    ) -> Self {
        let mut x = [GridHistory::new(x1), GridHistory::new(x2)];
        // Two fresh buffers of 1024 always have room for a second point.
        let _ = x[0].push(x1 + v1 * h);
        let _ = x[1].push(x2 + v2 * h);
        let (p1, p2) = (model.momentum(v1), model.momentum(v2));
        MomentumVerlet {
            h,
            n: 0,
            x,
            p: [[p1, p1], [p2, p2]],
            v: [model.velocity(p1), model.velocity(p2)],
            r: [0.0; 2],
            check,
            model,
        }
    }

    fn position(&self, i: usize, k: u64) -> f64 {
        self.x[i].get(k).unwrap_or(f64::NAN)
    }
}

impl<M: TwoMass> Engine for MomentumVerlet<M> {
    // Inlined natively into `advance_logged`, which reads the new state straight back: through
    // memory those reads stall on the stores just made (BENCHMARKS.md, "Against d8549e2").
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn step(&mut self) -> Result<(), SpringsError> {
        let (h, c) = (self.h, self.n + 1);
        let mut next = [[0.0; 2]; 2];
        let mut v = [0.0; 2];
        for (i, out) in next.iter_mut().enumerate() {
            let (x, x_prev) = (self.x[i].newest(), self.position(i, c - 1));
            let [p_prev, p] = self.p[i];
            let src = &self.x[1 - i];
            let k = grid_retarded_index(src, c, x, h, self.check);
            let y = src.get(k).unwrap_or(f64::NAN);
            *out = [
                self.model.displacement(p, 2.0 * h) + x_prev,
                p_prev + 2.0 * h * self.model.force(x, p, y),
            ];
            self.r[i] = k as f64 * h;
            v[i] = self.model.velocity(p);
        }
        if !next.iter().flatten().all(|v| v.is_finite()) {
            return Err(SpringsError::NonFinite {
                tau: (c + 1) as f64 * h,
            });
        }
        push_pair(&mut self.x, [next[0][0], next[1][0]], c + 1, h)?;
        for (i, [_, p]) in next.into_iter().enumerate() {
            self.p[i] = [self.p[i][1], p];
        }
        self.v = v;
        self.n += 1;
        Ok(())
    }

    fn work(&self) -> Work {
        Work {
            accepted: self.n,
            // One grid index from BisectWhile per mass and step.
            solves: 2 * self.n,
            history_bytes: self.x[0].bytes() + self.x[1].bytes(),
            ..Work::default()
        }
    }

    fn history_points(&self) -> usize {
        self.x[0].len() + self.x[1].len()
    }

    fn tau(&self) -> f64 {
        self.n as f64 * self.h
    }

    fn steps(&self) -> u64 {
        self.n
    }

    fn sample(&self) -> Sample {
        let w = self.watch();
        let (p1, p2) = (self.p[0][0], self.p[1][0]);
        Sample {
            tau: self.tau(),
            x1: w.x1,
            v1: w.v1,
            p1,
            x2: w.x2,
            v2: w.v2,
            p2,
            r1: w.r1,
            r2: w.r2,
            energy: self.model.energy(w.x1, p1, w.x2, p2),
        }
    }

    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn watch(&self) -> Watch {
        Watch {
            tau: self.tau(),
            x1: self.position(0, self.n),
            v1: self.v[0],
            x2: self.position(1, self.n),
            v2: self.v[1],
            r1: self.r[0],
            r2: self.r[1],
        }
    }
}
