//! Velocity Verlet on the chain (model C): symplectic, so the energy error stays bounded with no
//! drift, and fast: the state is a structure of arrays that a step sweeps twice.

use super::{Engine, Watch};
use crate::error::SpringsError;
use crate::models::chain::{Chain, EnergySplit};
use crate::sample::Sample;

/// The chain's state (displacements, velocities, accelerations of every point, masses at both
/// ends) and velocity Verlet (kick half a step, drift a step, kick half a step) on it. The
/// arrays are allocated once; a step allocates nothing and its loops run over zipped slices.
#[derive(Debug, Clone)]
pub struct ChainVerlet {
    chain: Chain,
    h: f64,
    steps: u64,
    x: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    /// Set after a step in which some bead moved at light speed or faster (or not finitely).
    bead_at_light_speed: bool,
}

impl ChainVerlet {
    /// The chain released with mass 1 at (x1, v1) and mass 2 at (x2, v2): the spring uniformly
    /// stretched between them, the beads at rest.
    pub fn new(chain: Chain, (x1, v1): (f64, f64), (x2, v2): (f64, f64), h: f64) -> Self {
        let n = chain.points();
        let x: Vec<f64> = (0..n).map(|j| chain.released_position(j, x1, x2)).collect();
        let mut v = vec![0.0; n];
        v[0] = v1;
        v[n - 1] = v2;
        let mut a = vec![0.0; n];
        chain.accelerations(&x, &mut a);
        ChainVerlet {
            chain,
            h,
            steps: 0,
            x,
            v,
            a,
            bead_at_light_speed: false,
        }
    }

    /// The chain this engine integrates.
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// Displacements of every point: mass 1, the beads, mass 2.
    pub fn positions(&self) -> &[f64] {
        &self.x
    }

    /// Velocities of every point.
    pub fn velocities(&self) -> &[f64] {
        &self.v
    }

    /// True when some bead moves at light speed or faster now. Cheap: the step sets it.
    pub fn bead_at_light_speed(&self) -> bool {
        self.bead_at_light_speed
    }

    /// The fastest bead now (1 ..= N) and its speed |v|: a sweep over the beads.
    pub fn fastest_bead(&self) -> (usize, f64) {
        let beads = &self.v[1..self.v.len() - 1];
        let mut best = (1, f64::NEG_INFINITY);
        for (i, u) in beads.iter().enumerate() {
            if u.abs() > best.1 {
                best = (i + 1, u.abs());
            }
        }
        best
    }
}

/// v += h/2 a, then x += h v: the first half kick and the drift, one sweep.
#[inline]
fn kick_drift(x: &mut [f64], v: &mut [f64], a: &[f64], h: f64) {
    let half = 0.5 * h;
    for ((xi, vi), ai) in x.iter_mut().zip(v.iter_mut()).zip(a) {
        *vi += half * ai;
        *xi += h * *vi;
    }
}

/// The new accelerations from the drifted positions and the second half kick with them,
/// fused into one sweep; returns whether a bead (not the masses at the ends) now moves at
/// light speed or faster, or has a speed that is not a number.
#[inline]
fn accelerate_kick(chain: &Chain, x: &[f64], v: &mut [f64], a: &mut [f64], h: f64) -> bool {
    let half = 0.5 * h;
    let n = x.len();
    let kappa = chain.segment_stiffness();
    let per_bead = kappa / chain.bead_mass();
    let mut superluminal = false;
    let points = a[1..n - 1].iter_mut().zip(v[1..n - 1].iter_mut());
    let neighbours = x[..n - 2].iter().zip(x[1..n - 1].iter().zip(&x[2..]));
    for ((ai, vi), (left, (mid, right))) in points.zip(neighbours) {
        *ai = per_bead * ((left - mid) + (right - mid));
        *vi += half * *ai;
        // An `or` of comparisons, not a running maximum: a floating-point max reduction keeps
        // LLVM from vectorising the loop (it must respect NaN), a boolean one does not. Written
        // negated so that a NaN speed sets the flag too.
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        let not_slower = !(vi.abs() < 1.0);
        superluminal |= not_slower;
    }
    a[0] = kappa * (x[1] - x[0]);
    a[n - 1] = kappa * (x[n - 2] - x[n - 1]);
    v[0] += half * a[0];
    v[n - 1] += half * a[n - 1];
    superluminal
}

impl Engine for ChainVerlet {
    fn step(&mut self) -> Result<(), SpringsError> {
        let h = self.h;
        kick_drift(&mut self.x, &mut self.v, &self.a, h);
        self.bead_at_light_speed =
            accelerate_kick(&self.chain, &self.x, &mut self.v, &mut self.a, h);
        self.steps += 1;
        let n = self.x.len();
        let ends = [self.x[0], self.v[0], self.x[n - 1], self.v[n - 1]];
        let beads_finite = !self.bead_at_light_speed || self.fastest_bead().1.is_finite();
        if !(beads_finite && ends.iter().all(|u| u.is_finite())) {
            return Err(SpringsError::NonFinite {
                tau: self.steps as f64 * h,
            });
        }
        Ok(())
    }

    fn tau(&self) -> f64 {
        self.steps as f64 * self.h
    }

    fn steps(&self) -> u64 {
        self.steps
    }

    fn fast_bead(&self) -> Option<(usize, f64)> {
        self.bead_at_light_speed.then(|| self.fastest_bead())
    }

    fn energy_split(&self) -> Option<EnergySplit> {
        Some(self.chain.energy(&self.x, &self.v))
    }

    fn chain_positions(&self) -> Option<&[f64]> {
        Some(&self.x)
    }

    fn sample(&self) -> Sample {
        let energy = self.chain.energy(&self.x, &self.v).total();
        self.watch().newtonian_sample(energy)
    }

    /// The chain's forces are local, so there is no retarded time: r1 = r2 = tau.
    fn watch(&self) -> Watch {
        let n = self.x.len();
        let tau = self.tau();
        Watch {
            tau,
            x1: self.x[0],
            v1: self.v[0],
            x2: self.x[n - 1],
            v2: self.v[n - 1],
            r1: tau,
            r2: tau,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The step's fused sweep computes the same accelerations as the chain's own, bit for bit,
    /// kicks by half a step with them, and flags a bead at light speed (or not a number) but
    /// not a mass.
    #[test]
    fn the_fused_sweep_agrees_with_the_chains_accelerations() {
        let chain = Chain {
            length: 0.7,
            beads: 11,
        };
        let n = chain.points();
        let x: Vec<f64> = (0..n).map(|j| 0.01 * ((j * j) as f64).sin()).collect();
        let v: Vec<f64> = (0..n).map(|j| 0.1 * (j as f64).cos()).collect();
        let mut expected = vec![f64::NAN; n];
        chain.accelerations(&x, &mut expected);
        let h = 0.01;
        let (mut a, mut kicked) = (vec![f64::NAN; n], v.clone());
        assert!(!accelerate_kick(&chain, &x, &mut kicked, &mut a, h));
        assert_eq!(a, expected);
        for j in 0..n {
            assert_eq!(kicked[j], v[j] + 0.5 * h * expected[j], "point {j}");
        }
        let at = |j: usize, speed: f64| {
            let mut w = v.clone();
            w[j] = speed;
            accelerate_kick(&chain, &x, &mut w, &mut vec![0.0; n], h)
        };
        assert!(at(4, 1.5) && at(4, -1.5) && at(11, f64::NAN));
        assert!(!at(0, 1.5) && !at(n - 1, -1.5), "the masses are not beads");
    }

    /// One bead, released with the ends swinging against each other and the bead still: the
    /// exact motion is x1 = a cos(sqrt(kappa) tau) with the bead at rest (kappa = 2).
    #[test]
    fn one_bead_swings_at_its_exact_frequency() {
        let chain = Chain {
            length: 1.0,
            beads: 1,
        };
        let (a, h) = (0.01, 1e-3);
        let mut e = ChainVerlet::new(chain, (a, 0.0), (-a, 0.0), h);
        for _ in 0..5000 {
            e.step().expect("finite");
        }
        let exact = a * (2f64.sqrt() * 5.0).cos();
        // Verlet's phase error: x = a cos(w~ tau), w~ = w (1 + (w h)^2 / 24 + ...).
        assert!(
            (e.positions()[0] - exact).abs() < 2e-8,
            "{}",
            e.positions()[0]
        );
        assert!(e.positions()[1].abs() < 1e-17 && e.fastest_bead().1 < 1e-17);
    }
}
