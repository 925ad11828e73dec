//! Model R at small amplitude: the delay is nearly the constant L and the symmetric mode grows
//! exponentially at the rate set by the characteristic equation s^2 + 1 + exp(-s L) = 0.
//!
//! For a << L the signal's path |L + x1 - x2(r)| is L up to O(a), so the symmetric mode u = x1 =
//! -x2 obeys u'' = -(u(tau) + u(tau - L)) (docs/physics.md §Model R). Trying u = exp(s tau)
//! gives s^2 + 1 + exp(-s L) = 0; the root that continues s = i sqrt 2 (the undelayed coupled
//! oscillation) from L = 0 has a positive real part sigma (about L/2 for small L): the growth
//! rate of the amplitude, A ~ a exp(sigma tau).

use num_complex::Complex64;

/// The root s = sigma + i omega of s^2 + 1 + exp(-s L) = 0 that continues i sqrt 2 from
/// L = 0, found by complex Newton iteration with continuation in L (steps of at most 0.05, so
/// every start is inside the next root's basin). Its real part is the growth rate of model R
/// at small amplitude, its imaginary part the angular frequency. `length` must be >= 0 and
/// finite (returns NaN otherwise).
pub fn constant_delay_root(length: f64) -> Complex64 {
    if !(length.is_finite() && length >= 0.0) {
        return Complex64::new(f64::NAN, f64::NAN);
    }
    let mut s = Complex64::new(0.0, std::f64::consts::SQRT_2);
    let pieces = (length / 0.05).ceil().max(1.0);
    for k in 1..=pieces as u64 {
        s = newton(s, length * k as f64 / pieces);
    }
    s
}

/// Newton's method on F(s) = s^2 + 1 + exp(-s L) from `s`, until the step stops shrinking.
fn newton(mut s: Complex64, length: f64) -> Complex64 {
    let mut last_step = f64::INFINITY;
    for _ in 0..100 {
        let e = (-s * length).exp();
        let f = s * s + 1.0 + e;
        let df = 2.0 * s - length * e;
        let step = f / df;
        let size = step.norm();
        if !size.is_finite() || size >= last_step {
            break;
        }
        s -= step;
        if size <= 4.0 * f64::EPSILON * s.norm() {
            break;
        }
        last_step = size;
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_solve_the_characteristic_equation() {
        for length in [0.0, 0.01, 0.2, 0.5, 1.0, 2.0] {
            let s = constant_delay_root(length);
            let residual = (s * s + 1.0 + (-s * length).exp()).norm();
            assert!(residual < 1e-14, "L = {length}: |F| = {residual:e}");
        }
        let undelayed = constant_delay_root(0.0) - Complex64::new(0.0, 2f64.sqrt());
        assert!(undelayed.norm() < 4.0 * f64::EPSILON, "{undelayed}");
        assert!(constant_delay_root(-1.0).re.is_nan());
    }

    /// The value in docs/physics.md §Model R, computed independently (15 digits).
    #[test]
    fn reference_root_for_half_a_unit() {
        let s = constant_delay_root(0.5);
        assert!((s.re - 0.209083520250806).abs() < 1e-14, "{s}");
        assert!((s.im - 1.32441341474968).abs() < 1e-13, "{s}");
    }

    /// Small L: with s = s0 + d, s0 = i sqrt 2, to first order exp(-s L) = 1 - s0 L, so
    /// 2 s0 d = s0 L and d = L/2: sigma = L/2 (1 + O(L)).
    #[test]
    fn growth_rate_is_about_half_the_rest_length_for_short_springs() {
        for length in [1e-4, 1e-3, 1e-2] {
            let sigma = constant_delay_root(length).re;
            assert!(
                (sigma / (0.5 * length) - 1.0).abs() < 2.0 * length,
                "{length}: {sigma}"
            );
        }
    }
}
