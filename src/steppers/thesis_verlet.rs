//! The thesis's chapter 2 scheme (appendix A.2): position Verlet on a fixed grid with the
//! retarded time rounded to a grid index by BisectWhile.

use super::bisect_while::{grid_retarded_index, NeighbourCheck};
use super::grid_history::{push_pair, GridHistory};
use super::work::Work;
use super::{Engine, Watch};
use crate::error::SpringsError;
use crate::models::{Delayed, TwoMass};
use crate::sample::Sample;

/// x_{n+1} = 2 x_n - x_{n-1} - dt^2 (x_n - y_{k_r}) for each mass, y the other mass and k_r the
/// grid index BisectWhile returns (tolerance 10 dt, searching the indices before the newest).
///
/// Start-up as in the appendix: the first two grid points both hold the release position (for a
/// release with velocity v, the second holds x0 + v dt). The grid search never looks before
/// tau = 0, so the pre-history is the mass held at its release point. The appendix solves one
/// retarded time (symmetric release); here each mass gets its own, which for the symmetric
/// release gives the same index. The engine keeps one step ahead so that it can report the
/// central-difference velocity (x_{n+1} - x_{n-1}) / 2 dt at the sampled point.
#[derive(Debug, Clone)]
pub struct ThesisVerlet {
    h: f64,
    n: u64,
    x: [GridHistory; 2],
    r: [f64; 2],
    /// Position and central-difference velocity of each mass at tau = n dt, kept by the step
    /// that has both ends of the difference in hand (the watch after every step reads them).
    now: [[f64; 2]; 2],
    check: NeighbourCheck,
}

impl ThesisVerlet {
    /// Releases mass 1 at (x1, v1) and mass 2 at (x2, v2).
    pub fn new((x1, v1): (f64, f64), (x2, v2): (f64, f64), h: f64, check: NeighbourCheck) -> Self {
        let mut x = [GridHistory::new(x1), GridHistory::new(x2)];
        // Two fresh buffers of 1024 always have room for a second point.
        let _ = x[0].push(x1 + v1 * h);
        let _ = x[1].push(x2 + v2 * h);
        ThesisVerlet {
            h,
            n: 0,
            x,
            r: [0.0; 2],
            now: [[x1, v1], [x2, v2]],
            check,
        }
    }

    fn position(&self, i: usize, k: u64) -> f64 {
        self.x[i].get(k).unwrap_or(f64::NAN)
    }
}

impl Engine for ThesisVerlet {
    // Inlined natively into `advance_logged`, which reads the new state straight back: through
    // memory those reads stall on the stores just made (BENCHMARKS.md, "Against d8549e2").
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn step(&mut self) -> Result<(), SpringsError> {
        let (h, c) = (self.h, self.n + 1);
        let mut next = [0.0; 2];
        let mut held = [[0.0; 2]; 2];
        for (i, out) in next.iter_mut().enumerate() {
            let (x, x_prev) = (self.x[i].newest(), self.position(i, c - 1));
            held[i] = [x, x_prev];
            let src = &self.x[1 - i];
            let k = grid_retarded_index(src, c, x, h, self.check);
            let y = src.get(k).unwrap_or(f64::NAN);
            *out = 2.0 * x - x_prev - h * h * (x - y);
            self.r[i] = k as f64 * h;
        }
        if !next.iter().all(|v| v.is_finite()) {
            return Err(SpringsError::NonFinite {
                tau: (c + 1) as f64 * h,
            });
        }
        push_pair(&mut self.x, next, c + 1, h)?;
        for ((now, [x, x_prev]), x_next) in self.now.iter_mut().zip(held).zip(next) {
            // The state at the new step c: x_c and (x_{c+1} - x_{c-1}) / 2 dt.
            *now = [x, (x_next - x_prev) / (2.0 * h)];
        }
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
        w.newtonian_sample(Delayed.energy(w.x1, w.v1, w.x2, w.v2))
    }

    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn watch(&self) -> Watch {
        Watch {
            tau: self.tau(),
            x1: self.now[0][0],
            v1: self.now[0][1],
            x2: self.now[1][0],
            v2: self.now[1][1],
            r1: self.r[0],
            r2: self.r[1],
        }
    }
}
