//! Classical fourth-order Runge–Kutta for one mass.

use super::OneMassStepper;
use crate::models::OneMass;

/// The classical RK4 step, with its four stage buffers kept between steps.
#[derive(Debug, Clone, Default)]
pub struct Rk4 {
    k: [[f64; 3]; 4],
}

impl<M: OneMass> OneMassStepper<M> for Rk4 {
    fn step(&mut self, model: &M, y: &mut [f64; 3], h: f64) {
        let stage = |y: &[f64; 3], k: &[f64; 3], c: f64| -> [f64; 3] {
            [y[0] + c * k[0], y[1] + c * k[1], y[2] + c * k[2]]
        };
        let [k1, k2, k3, k4] = &mut self.k;
        model.derivs(y, k1);
        model.derivs(&stage(y, k1, 0.5 * h), k2);
        model.derivs(&stage(y, k2, 0.5 * h), k3);
        model.derivs(&stage(y, k3, h), k4);
        for i in 0..3 {
            y[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::Classical;

    #[test]
    fn classical_error_is_fourth_order() {
        let err = |n: usize| {
            let h = 1.0 / n as f64;
            let mut y = [1.0, 0.0, 0.0];
            let mut rk = Rk4::default();
            for _ in 0..n {
                rk.step(&Classical, &mut y, h);
            }
            (y[0] - 1f64.cos()).abs()
        };
        let order = (err(20) / err(40)).log2();
        assert!((order - 4.0).abs() < 0.1, "order {order}");
    }
}
