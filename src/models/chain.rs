//! Model C, the chain: the spring given a body, as N beads between the two masses
//! (docs/physics.md §Model C; beyond the thesis, which ends by asking where the delayed force's
//! energy comes from).

use crate::analysis::chain_modes;
use crate::error::SpringsError;

/// Two unit masses joined by a spring of rest length L > 0 that has mass: N beads of mass
/// mu = L^2/(N+1) joined by N + 1 equal segments of stiffness kappa = N + 1. In series the
/// segments make stiffness 1, and long waves run along the chain at sqrt(kappa/mu) L/(N+1) = 1,
/// light speed: the slowest a spring can carry its pull, and the speed model R assumes.
///
/// Variables: displacements y_0 = x1 (mass 1, at +L/2 in equilibrium), y_1..y_N (the beads,
/// evenly spaced in between), y_{N+1} = x2 (mass 2, at -L/2), and their velocities; all
/// Newtonian. Segment j joins y_j and y_{j+1} and is stretched by y_j - y_{j+1}.
/// Equations: m_j y_j'' = kappa (y_{j-1} - y_j) - kappa (y_j - y_{j+1}), the missing neighbour
/// dropped at the ends (m = 1 for the masses, mu for the beads).
/// Energy: H = (v1^2 + v2^2)/2 (the masses) + sum mu v_j^2/2 + sum kappa/2 (y_j - y_{j+1})^2
/// (the spring: beads' kinetic plus segments' potential energy), conserved. H is separable, so
/// velocity Verlet is symplectic here, stable for dt < 2/omega_max, about L/(N+1) for light
/// beads (L^2 << N+1; heavier beads lower it, towards 2/sqrt(N+1)).
/// Release from (x1, x2): the spring uniformly stretched between them, beads at rest. A kick
/// (x1 = x2 = 0) is the same rule: everything at rest, the masses' velocities set at tau = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chain {
    /// Rest length L of the spring (> 0), in units of x0 = c sqrt(m/k).
    pub length: f64,
    /// Number of beads N (in [`chain_modes::BEADS`]).
    pub beads: usize,
}

/// The chain's energy, split between the two masses and the spring.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EnergySplit {
    /// Kinetic energy of the two masses.
    pub masses: f64,
    /// Beads' kinetic energy plus the segments' potential energy.
    pub spring: f64,
}

impl EnergySplit {
    /// Masses plus spring: the conserved total.
    pub fn total(&self) -> f64 {
        self.masses + self.spring
    }
}

impl Chain {
    /// The chain of rest length `length` with `beads` beads, or an error naming what is wrong:
    /// L must be positive and finite (a chain of length 0 has no room for beads), N in
    /// [`chain_modes::BEADS`].
    pub fn checked(length: f64, beads: usize) -> Result<Chain, SpringsError> {
        if !(length.is_finite() && length > 0.0) {
            return Err(SpringsError::invalid(
                "length",
                length,
                "the chain needs a rest length L > 0 (finite) to hold its beads",
            ));
        }
        if !chain_modes::BEADS.contains(&beads) {
            let allowed = format!("must be {}", chain_modes::BEADS_ALLOWED);
            return Err(SpringsError::invalid("beads", beads, allowed));
        }
        Ok(Chain { length, beads })
    }

    /// Accepts a step `dt` that velocity Verlet can take on this chain, or says what is wrong.
    /// The largest allowed step is the stability limit 2/omega_max rounded down to 5
    /// significant digits. A chain shorter than [`Chain::shortest_length`] allows no step of at
    /// least `min_dt`, the smallest step runs may take, whatever its beads; a longer one may
    /// have too many beads, and the message names how many it may have.
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // the negations refuse NaN (see below)
    pub fn check_step(&self, dt: f64, min_dt: f64) -> Result<(), SpringsError> {
        let shortest = Chain::shortest_length(min_dt);
        // Negated comparisons, so that a NaN is refused too.
        if !(self.length >= shortest) {
            return Err(SpringsError::invalid(
                "length",
                self.length,
                format!(
                    "a chain must be at least {shortest:e} long: a shorter one, even with one \
                     bead, needs steps below the smallest dt {min_dt:e}"
                ),
            ));
        }
        let shown = self.largest_step();
        if !(shown >= min_dt) {
            let most = self.most_beads(min_dt);
            let allowed = format!(
                "too many beads for L = {}: the stability limit {shown:e} is below the smallest \
                 step {min_dt:e}; use at most {most} bead{}",
                self.length,
                if most == 1 { "" } else { "s" }
            );
            return Err(SpringsError::invalid("beads", self.beads, allowed));
        }
        if dt <= shown {
            return Ok(());
        }
        Err(SpringsError::invalid(
            "dt",
            dt,
            format!(
                "above the chain's stability limit for L = {}, N = {}: the largest allowed dt \
                 is {shown} (2/omega_max, about L/(N+1) for L^2 << N+1; fewer beads allow \
                 larger steps)",
                self.length, self.beads
            ),
        ))
    }

    /// The largest step [`Chain::check_step`] allows: the stability limit rounded down to 5
    /// significant digits, so that the value a message prints is itself allowed.
    pub fn largest_step(&self) -> f64 {
        round_down(self.stability_limit(), 5)
    }

    /// The shortest chain that can take a step of `min_dt` (with one bead, the fewest): one
    /// bead's limit is sqrt(2) L / sqrt(L^2 + 4), which reaches `min_dt` at
    /// L = 2 min_dt / sqrt(2 - min_dt^2), about sqrt(2) min_dt; rounded up to 3 significant
    /// digits so that the limit at that length clears the 5-digit rounding of
    /// [`Chain::largest_step`].
    pub fn shortest_length(min_dt: f64) -> f64 {
        round_up(2.0 * min_dt / (2.0 - min_dt * min_dt).sqrt(), 3)
    }

    /// The most beads this chain's length allows with steps of at least `min_dt` (at least
    /// the fewest, 1, when the length is at least [`Chain::shortest_length`]). The limit falls
    /// as beads are added, so bisection finds the last count that passes; about
    /// L/min_dt - 1 for light beads.
    pub fn most_beads(&self, min_dt: f64) -> usize {
        let passes = |beads: usize| Chain { beads, ..*self }.largest_step() >= min_dt;
        let (mut lo, mut hi) = (*chain_modes::BEADS.start(), *chain_modes::BEADS.end());
        if passes(hi) {
            return hi;
        }
        // Invariant: passes(lo) or lo is the fewest; !passes(hi).
        while hi - lo > 1 {
            let mid = lo + (hi - lo) / 2;
            if passes(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo
    }

    /// Number of points: the two masses and the beads.
    pub fn points(&self) -> usize {
        self.beads + 2
    }

    /// Mass of one bead, mu = L^2/(N+1): together the beads weigh N/(N+1) of the rod's L^2.
    pub fn bead_mass(&self) -> f64 {
        chain_modes::bead_mass(self.length, self.beads)
    }

    /// Stiffness of one segment, kappa = N + 1.
    pub fn segment_stiffness(&self) -> f64 {
        chain_modes::segment_stiffness(self.beads)
    }

    /// Largest stable step of velocity Verlet on this chain, 2/omega_max.
    pub fn stability_limit(&self) -> f64 {
        chain_modes::stability_limit(self.length, self.beads)
    }

    /// Lowest nonzero vibration frequency, the one the masses mostly swing at.
    pub fn lowest_frequency(&self) -> f64 {
        chain_modes::lowest_frequency(self.length, self.beads)
    }

    /// Displacement of point j (0 ..= N + 1) when the spring is uniformly stretched between
    /// mass 1 at x1 and mass 2 at x2.
    pub fn released_position(&self, j: usize, x1: f64, x2: f64) -> f64 {
        if j == 0 {
            return x1;
        }
        if j == self.beads + 1 {
            return x2;
        }
        x1 + (x2 - x1) * (j as f64 / (self.beads + 1) as f64)
    }

    /// Energy of displacements `x` and velocities `v` (both of length N + 2).
    pub fn energy(&self, x: &[f64], v: &[f64]) -> EnergySplit {
        let n = self.points();
        let (first, last) = (v[0], v[n - 1]);
        let beads_kinetic: f64 = v[1..n - 1].iter().map(|u| u * u).sum();
        let stretch: f64 = x.windows(2).map(|w| (w[0] - w[1]) * (w[0] - w[1])).sum();
        EnergySplit {
            masses: 0.5 * (first * first + last * last),
            spring: 0.5 * (self.bead_mass() * beads_kinetic + self.segment_stiffness() * stretch),
        }
    }

    /// Accelerations of every point for displacements `x`, into `a` (both of length N + 2).
    /// The interior loop runs over zipped slices: no bounds checks, and it vectorises.
    #[inline]
    pub fn accelerations(&self, x: &[f64], a: &mut [f64]) {
        let n = x.len();
        let kappa = self.segment_stiffness();
        let per_bead = kappa / self.bead_mass();
        let inner = a[1..n - 1].iter_mut().zip(&x[..n - 2]);
        for ((ai, left), (mid, right)) in inner.zip(x[1..n - 1].iter().zip(&x[2..])) {
            *ai = per_bead * ((left - mid) + (right - mid));
        }
        a[0] = kappa * (x[1] - x[0]);
        a[n - 1] = kappa * (x[n - 2] - x[n - 1]);
    }
}

/// `x > 0` rounded up to `digits` significant digits (so the printed value is itself above x).
fn round_up(x: f64, digits: i32) -> f64 {
    let scale = 10f64.powi(digits - 1 - x.log10().floor() as i32);
    let shown = (x * scale).ceil() / scale;
    if shown < x {
        ((x * scale).ceil() + 1.0) / scale
    } else {
        shown
    }
}

/// `x > 0` rounded down to `digits` significant digits (so the printed value is itself below x).
fn round_down(x: f64, digits: i32) -> f64 {
    let scale = 10f64.powi(digits - 1 - x.log10().floor() as i32);
    let shown = (x * scale).floor() / scale;
    // Division can round up by an ulp; step back below x if it did.
    if shown > x {
        ((x * scale).floor() - 1.0) / scale
    } else {
        shown
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_above_the_stability_limit_are_refused_with_the_largest_allowed() {
        let chain = Chain::checked(1.0, 256).expect("valid");
        let limit = chain.stability_limit();
        assert!(chain.check_step(0.99 * limit, 1e-5).is_ok());
        let e = chain
            .check_step(1.01 * limit, 1e-5)
            .unwrap_err()
            .to_string();
        let shown: f64 = e
            .split("largest allowed dt is ")
            .nth(1)
            .and_then(|rest| rest.split(' ').next())
            .and_then(|number| number.parse().ok())
            .expect("the message names a number");
        assert!(shown <= limit && shown > 0.9999 * limit, "{e}");
        assert!(chain.check_step(shown, 1e-5).is_ok(), "{e}");
        assert!(Chain::checked(0.0, 4).is_err() && Chain::checked(f64::NAN, 4).is_err());
        assert!(Chain::checked(1.0, 0).is_err() && Chain::checked(1.0, 1025).is_err());
    }

    /// The shortest length passes with one bead and is within 1 % of the exact floor, where
    /// one bead's computed limit is the smallest step; shorter (or not a number) is refused on
    /// the length; the most beads are the last count a scan finds allowed.
    #[test]
    fn the_shortest_chain_and_the_most_beads_are_the_last_that_pass() {
        let min_dt = 1e-5;
        let shortest = Chain::shortest_length(min_dt);
        let exact = 2.0 * min_dt / (2.0 - min_dt * min_dt).sqrt();
        let at_floor = Chain {
            length: exact,
            beads: 1,
        }
        .stability_limit();
        assert!((at_floor / min_dt - 1.0).abs() < 1e-12, "{at_floor:e}");
        assert!(shortest >= exact && shortest < 1.01 * exact, "{shortest:e}");
        let one = |length| Chain { length, beads: 1 };
        assert!(one(shortest).check_step(min_dt, min_dt).is_ok());
        for length in [0.999 * shortest, 1e-9, 1e-160, f64::NAN] {
            let e = one(length)
                .check_step(min_dt, min_dt)
                .unwrap_err()
                .to_string();
            assert!(e.starts_with("length = ") && e.contains("at least"), "{e}");
        }
        for length in [shortest, 1e-4, 3e-3, 0.02] {
            let passes = |beads| Chain { length, beads }.largest_step() >= min_dt;
            let scan = (1..=1024).take_while(|&n| passes(n)).last();
            assert_eq!(Some(one(length).most_beads(min_dt)), scan, "L {length}");
        }
    }

    #[test]
    fn uniform_stretch_stores_the_massless_springs_energy() {
        let chain = Chain {
            length: 0.7,
            beads: 9,
        };
        let (x1, x2) = (0.3, -0.1);
        let x: Vec<f64> = (0..chain.points())
            .map(|j| chain.released_position(j, x1, x2))
            .collect();
        let v = vec![0.0; chain.points()];
        let e = chain.energy(&x, &v);
        assert!((e.spring - 0.5 * (x1 - x2) * (x1 - x2)).abs() < 1e-15);
        assert_eq!(e.masses, 0.0);
        // Uniform stretch: the beads feel no net force, the masses the whole spring's pull.
        let mut a = vec![f64::NAN; chain.points()];
        chain.accelerations(&x, &mut a);
        assert!(
            a[1..=chain.beads].iter().all(|ai| ai.abs() < 1e-12),
            "{a:?}"
        );
        assert!((a[0] + (x1 - x2)).abs() < 1e-14 && (a[chain.beads + 1] - (x1 - x2)).abs() < 1e-14);
    }
}
