//! Model 1, relativistic momentum: one mass on a wall spring (thesis chapter 1).

use super::{gamma_of_momentum, momentum_of_velocity, velocity_of_momentum, OneMass};
use crate::params::Stiffness;

/// One unit mass on a wall spring with relativistic momentum.
///
/// Variables: position x, momentum p, gamma = sqrt(1 + p^2), velocity v = p/gamma (|v| < 1),
/// proper time s of the mass.
/// Equations: dx/dtau = p/gamma, dp/dtau = -kappa x, ds/dtau = 1/gamma, with kappa = 1
/// ([`Stiffness::Plain`]) or kappa = 1/gamma ([`Stiffness::RestFrame`], thesis section 3.4).
///
/// Plain: H = gamma + x^2/2 is conserved and reported as the energy; the period from rest at a
/// is T1(a) (docs/physics.md §Relativistic oscillator). Rest frame (§Rest-frame stiffness): in
/// proper time dx/ds = p, dp/ds = -x, so the orbit is the circle x^2 + p^2 = a^2 with proper
/// period exactly 2 pi; the energy reported is that proper-time invariant (x^2 + p^2)/2, since
/// gamma + x^2/2 is not conserved here.
#[derive(Debug, Clone, Copy)]
pub struct Relativistic {
    /// Which spring-constant law applies.
    pub stiffness: Stiffness,
}

impl OneMass for Relativistic {
    #[inline]
    fn velocity(&self, p: f64) -> f64 {
        velocity_of_momentum(p)
    }
    /// p / gamma without the clamp below light speed that [`velocity_of_momentum`] applies for
    /// a reader: the two differ only where p / gamma rounds to 1 (|p| above about 9.5e7),
    /// where the position gains 1 instead of 1 - 2^-53 per unit tau, and the clamp in the
    /// steppers' inner loop halved RK4's speed on this model (BENCHMARKS.md).
    #[inline]
    fn rate(&self, p: f64) -> f64 {
        p / gamma_of_momentum(p)
    }
    #[inline]
    fn force(&self, x: f64, p: f64) -> f64 {
        match self.stiffness {
            Stiffness::Plain => -x,
            Stiffness::RestFrame => -x / gamma_of_momentum(p),
        }
    }
    #[inline]
    fn clock_rate(&self, p: f64) -> f64 {
        1.0 / gamma_of_momentum(p)
    }
    fn momentum(&self, v: f64) -> f64 {
        momentum_of_velocity(v)
    }
    fn energy(&self, x: f64, p: f64) -> f64 {
        match self.stiffness {
            Stiffness::Plain => gamma_of_momentum(p) + 0.5 * x * x,
            Stiffness::RestFrame => 0.5 * (x * x + p * p),
        }
    }
    /// Rest-frame stiffness makes the kick implicit: q = p - h2 x / sqrt(1 + q^2), solved by
    /// Newton's method (the map is a contraction for the allowed steps: |dF/dq| <= h2 |x|).
    fn half_kick(&self, x: f64, p: f64, h2: f64) -> f64 {
        if self.stiffness == Stiffness::Plain {
            return p - h2 * x;
        }
        let mut q = p - h2 * x / gamma_of_momentum(p);
        for _ in 0..20 {
            let g = gamma_of_momentum(q);
            let residual = q - p + h2 * x / g;
            let slope = 1.0 - h2 * x * q / (g * g * g);
            let next = q - residual / slope;
            if !next.is_finite() {
                break;
            }
            let done = (next - q).abs() <= 1e-16 * (1.0 + q.abs());
            q = next;
            if done {
                break;
            }
        }
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::MAX_SUBLIGHT_SPEED;

    /// The steppers' rate is the reader's velocity wherever p / gamma is below 1 in f64, and
    /// one ulp of 1 away from it (never more) where the clamp applies.
    #[test]
    fn rate_differs_from_velocity_only_where_the_speed_rounds_to_light_speed() {
        let m = Relativistic {
            stiffness: Stiffness::Plain,
        };
        let mut clamped = 0;
        for k in -400..=400 {
            let p = 10f64.powf(k as f64 / 40.0);
            for p in [p, -p] {
                let (rate, v) = (m.rate(p), m.velocity(p));
                assert!(v.abs() <= MAX_SUBLIGHT_SPEED, "p = {p}: v = {v}");
                if rate.abs() < 1.0 {
                    assert_eq!(rate, v, "p = {p}");
                } else {
                    assert_eq!(rate.abs() - v.abs(), f64::EPSILON / 2.0, "p = {p}");
                    clamped += 1;
                }
            }
        }
        assert!(clamped > 0, "the range reaches the clamp");
    }
}
