//! One adaptive step's continuous extension for the whole two-mass state, and the crossings
//! located on it.

use super::bracket::first_sign_change;
use super::dp5::{dense_coefficients, quartic};
use crate::models::TwoMass;
pub use crate::watch::Crossing;

/// Below this 1 - |v| a speed is reported as one double precision can hardly tell from light
/// speed: 1 - v is then resolved only to a few ulps (1.1e-16 each), so a further rise of the
/// momentum no longer shows in v.
pub const NEAR_LIGHT_DEFICIT: f64 = 1e-15;

/// The quartic extension of one step of (x1, p1, x2, p2) over [t0, t0 + h].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepPoly {
    /// Start of the step.
    pub t0: f64,
    /// Length of the step.
    pub h: f64,
    /// Monomial coefficients in theta, per component.
    pub c: [[f64; 5]; 4],
}

impl StepPoly {
    /// The extension of a step from y0 to y1 with stage slopes `k[s][component]`.
    pub fn new(t0: f64, h: f64, y0: &[f64; 4], y1: &[f64; 4], k: &[[f64; 4]; 7]) -> StepPoly {
        let c = std::array::from_fn(|i| {
            dense_coefficients(y0[i], y1[i], h, std::array::from_fn(|s| k[s][i]))
        });
        StepPoly { t0, h, c }
    }

    /// Component i at fraction theta of the step.
    #[inline]
    pub fn component(&self, i: usize, theta: f64) -> f64 {
        quartic(&self.c[i], theta).0
    }

    /// The state and its rate of change in tau at fraction theta of the step.
    pub fn at_theta(&self, theta: f64) -> ([f64; 4], [f64; 4]) {
        let mut u = [0.0; 4];
        let mut du = [0.0; 4];
        for i in 0..4 {
            let (x, dx) = quartic(&self.c[i], theta);
            u[i] = x;
            du[i] = dx / self.h;
        }
        (u, du)
    }
}

/// Light speed (|v| reaching 1) and speeds double precision cannot tell from it, located on
/// one accepted step's extension and appended to `out`.
pub fn locate_crossings<M: TwoMass>(model: &M, poly: &StepPoly, out: &mut Vec<Crossing>) {
    for i in 0..2 {
        let deficit = |theta: f64| model.speed_deficit(poly.component(2 * i + 1, theta));
        let mass = i as u8 + 1;
        if deficit(0.0) > 0.0 {
            if let Some(th) = first_sign_change(deficit, 4) {
                out.push(Crossing::LightSpeed {
                    tau: poly.t0 + th * poly.h,
                    mass,
                });
            }
        }
        let near = |theta: f64| deficit(theta) - NEAR_LIGHT_DEFICIT;
        if near(0.0) > 0.0 && deficit(1.0) > 0.0 {
            if let Some(th) = first_sign_change(near, 4) {
                out.push(Crossing::NearLightSpeed {
                    tau: poly.t0 + th * poly.h,
                    mass,
                });
            }
        }
    }
}
