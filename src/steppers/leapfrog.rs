//! Störmer–Verlet (kick-drift-kick leapfrog) for one mass: symplectic when the Hamiltonian is
//! separable (classical, relativistic with plain stiffness).

use super::OneMassStepper;
use crate::models::OneMass;

/// Kick-drift-kick: p' = p + h/2 F(x, p'), x += h v(p'), p += h/2 F(x, p').
///
/// For a separable H = K(p) + V(x) this is the symplectic Störmer–Verlet scheme (bounded energy
/// error, no drift). With rest-frame stiffness the force depends on p, H is not separable and
/// the first half kick is implicit (the model solves it); the scheme is then the generalised
/// Störmer–Verlet method: still symmetric, so time-reversible, and second order.
/// The mass's clock advances with the midpoint rule at the half-step momentum.
#[derive(Debug, Clone, Copy, Default)]
pub struct Leapfrog;

impl<M: OneMass> OneMassStepper<M> for Leapfrog {
    #[inline]
    fn step(&mut self, model: &M, y: &mut [f64; 3], h: f64) {
        let half = 0.5 * h;
        let p_half = model.half_kick(y[0], y[1], half);
        y[0] += h * model.rate(p_half);
        y[1] = p_half + half * model.force(y[0], p_half);
        y[2] += h * model.clock_rate(p_half);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::Classical;

    #[test]
    fn classical_error_is_second_order() {
        // x'' = -x from x = 1: compare x(1) with cos(1) at two steps; the ratio must be ~4.
        let err = |n: usize| {
            let h = 1.0 / n as f64;
            let mut y = [1.0, 0.0, 0.0];
            for _ in 0..n {
                Leapfrog.step(&Classical, &mut y, h);
            }
            (y[0] - 1f64.cos()).abs()
        };
        let ratio = err(100) / err(200);
        assert!((ratio - 4.0).abs() < 0.05, "ratio {ratio}");
    }
}
