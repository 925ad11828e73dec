//! Exact periods of the oscillators without delay, to compare the numerics against.
//!
//! Nondimensional units (c = m = k = 1, docs/physics.md §Units). The relativistic
//! period T1(a) comes from the conserved Hamiltonian H = gamma + x^2/2 (Clark 2011,
//! ch. 1, eq. 1.2 gives the energy statement); it is computed two independent ways,
//! by Gauss–Legendre quadrature and by complete elliptic integrals, and the two agree
//! to about 1e-15 relative.
//!
//! Domain convention: amplitudes must be finite and >= 0 and elliptic parameters finite
//! and <= 1. Outside the domain the functions return NaN instead of panicking, so a
//! plotted curve simply has a gap.

use super::quadrature::GaussLegendre;
use std::f64::consts::{PI, SQRT_2};

/// Default node count for [`relativistic_period_quadrature`]. Measured relative error
/// against the elliptic form at this count: <= 1e-15 for a <= 30, 2e-11 at a = 100
/// (at 16 nodes: 2e-16 at a = 1.7, 1e-9 at a = 10; at 96 nodes: < 1e-15 at a = 100).
pub const PERIOD_NODES: usize = 48;

/// Period of the classical oscillator x'' = -x: 2 pi for every amplitude.
pub fn classical_period() -> f64 {
    2.0 * PI
}

/// Period of two unit masses on a unit spring without delay (Newtonian): 2 pi / sqrt(2).
///
/// Each mass sees the stiffness 2 about the fixed centre of mass, so the angular
/// frequency is sqrt(2) and the FFT peak sits at sqrt(2) / (2 pi) = 0.22508.
pub fn coupled_period() -> f64 {
    2.0 * PI / SQRT_2
}

/// The frequency of that motion, sqrt(2) / (2 pi) cycles per unit tau: where the spectrum of a
/// delayed run peaks (the delay moves it only at second order in the amplitude).
pub const COUPLED_FREQUENCY: f64 = SQRT_2 / (2.0 * PI);

/// T1(a): exact period of one relativistic mass on a wall spring released from rest at a.
///
/// Computed by the elliptic closed form
/// T1 = 4 [ sqrt(4 + a^2) E(m) - 2 K(m) / sqrt(4 + a^2) ],  m = a^2 / (4 + a^2),
/// with K and E from Bulirsch's complete integrals of the complementary modulus (full
/// precision for every a >= 0).
/// Limits: 2 pi (1 + 3 a^2 / 16) for small a, 4 a + 4 / a for large a.
/// Returns NaN unless a is finite and >= 0.
pub fn relativistic_period(a: f64) -> f64 {
    if !is_amplitude(a) {
        return f64::NAN;
    }
    let s = (4.0 + a * a).sqrt();
    // Pass the complementary parameter 1 - m = 4 / (4 + a^2) so large a loses nothing.
    let (k, e) = elliptic_ke_complementary(4.0 / (s * s));
    4.0 * (s * e - 2.0 * k / s)
}

/// T1(a) by `nodes`-point Gauss–Legendre quadrature of the period integral
/// T1 = 4 Integral_0^{pi/2} (1 + (a^2/2) cos^2 th) / sqrt(1 + (a^2/4) cos^2 th) dth.
///
/// An independent check of [`relativistic_period`]; the error falls geometrically
/// with `nodes` (the rate slows as a grows, because the integrand's complex
/// singularities approach th = pi/2 at distance ~ 2/a). Returns NaN outside the domain.
pub fn relativistic_period_quadrature(a: f64, nodes: usize) -> f64 {
    if !is_amplitude(a) {
        return f64::NAN;
    }
    let rule = GaussLegendre::new(nodes);
    let q = a * a / 4.0;
    4.0 * rule.integrate(0.0, PI / 2.0, |th| {
        let c2 = th.cos().powi(2);
        (1.0 + 2.0 * q * c2) / (1.0 + q * c2).sqrt()
    })
}

/// Small-amplitude limit of T1: 2 pi (1 + 3 a^2 / 16) (error O(a^4)).
pub fn relativistic_period_small(a: f64) -> f64 {
    2.0 * PI * (1.0 + 3.0 * a * a / 16.0)
}

/// Large-amplitude limit of T1: 4 a + 4 / a (the photon between mirrors plus the
/// first correction; relative error O(ln(a) / a^4)).
pub fn relativistic_period_large(a: f64) -> f64 {
    4.0 * a + 4.0 / a
}

/// T2(A): period of two relativistic masses on one spring, no delay, symmetric release
/// with mass amplitude A: T2(A) = T1(sqrt(2) A) / sqrt(2).
///
/// Each mass sees stiffness 2; rescaling time by sqrt(2) and length by sqrt(2) maps it to
/// the one-mass model. Tends to 2 pi / sqrt(2) for small A and to 4 A for large A.
pub fn two_mass_relativistic_period(a: f64) -> f64 {
    relativistic_period(SQRT_2 * a) / SQRT_2
}

/// Lab-frame period of one mass with rest-frame stiffness (dp/dtau = -x / gamma),
/// released from rest at a: 4 sqrt(1 + a^2) E(a^2 / (1 + a^2)).
///
/// In proper time s the orbit is the circle x^2 + p^2 = a^2 with period exactly 2 pi;
/// lab time is dtau = gamma ds = sqrt(1 + a^2 sin^2 s) ds, which integrates to the
/// formula. Small a: 2 pi (1 + a^2 / 4). Returns NaN outside the domain.
pub fn rest_frame_lab_period(a: f64) -> f64 {
    if !is_amplitude(a) {
        return f64::NAN;
    }
    let (_, e) = elliptic_ke_complementary(1.0 / (1.0 + a * a));
    4.0 * (1.0 + a * a).sqrt() * e
}

/// Proper-time period of the rest-frame-stiffness mass: exactly 2 pi for every amplitude.
pub fn rest_frame_proper_period() -> f64 {
    2.0 * PI
}

/// Two masses with rest-frame stiffness, no delay, mass amplitude A:
/// [`rest_frame_lab_period`]`(sqrt(2) A) / sqrt(2)` (the same rescaling as T2).
pub fn two_mass_rest_frame_lab_period(a: f64) -> f64 {
    rest_frame_lab_period(SQRT_2 * a) / SQRT_2
}

/// Complete elliptic integral of the first kind K(m), parameter m = k^2 (m <= 1).
///
/// K(1) = +inf; NaN for m > 1 or non-finite m.
pub fn ellip_k(m: f64) -> f64 {
    if !(m.is_finite() && m <= 1.0) {
        return f64::NAN;
    }
    elliptic_ke_complementary(1.0 - m).0
}

/// Complete elliptic integral of the second kind E(m), parameter m = k^2 (m <= 1).
///
/// E(1) = 1; NaN for m > 1 or non-finite m.
pub fn ellip_e(m: f64) -> f64 {
    if !(m.is_finite() && m <= 1.0) {
        return f64::NAN;
    }
    elliptic_ke_complementary(1.0 - m).1
}

/// (K, E) from the complementary parameter m1 = 1 - m >= 0, by Bulirsch's complete
/// integrals of the complementary modulus kc = sqrt(m1) (the `ellip` crate): K = cel1(kc),
/// E = cel2(kc, 1, kc^2).
///
/// Taking m1 directly keeps full relative precision as m -> 1 (large amplitudes), where
/// 1 - m would cancel; that is why the complementary forms are used rather than
/// `ellip::ellipk(m)` and `ellip::ellipe(m)`.
fn elliptic_ke_complementary(m1: f64) -> (f64, f64) {
    if !(m1.is_finite() && m1 >= 0.0) {
        return (f64::NAN, f64::NAN);
    }
    if m1 == 0.0 {
        return (f64::INFINITY, 1.0);
    }
    let kc = m1.sqrt();
    // Both only fail for kc = 0, NaN or infinite arguments, all excluded above.
    let k = ellip::cel1(kc).unwrap_or(f64::NAN);
    let e = ellip::cel2(kc, 1.0, m1).unwrap_or(f64::NAN);
    (k, e)
}

fn is_amplitude(a: f64) -> bool {
    a.is_finite() && a >= 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(got: f64, want: f64) -> f64 {
        ((got - want) / want).abs()
    }

    #[test]
    fn sample_values_of_physics_md() {
        for (a, want) in [
            (0.3, 6.38847817729),
            (1.0, 7.38068454944),
            (1.7, 9.13657351704),
        ] {
            assert!((relativistic_period(a) - want).abs() < 6e-11, "T1({a})");
            let q = relativistic_period_quadrature(a, PERIOD_NODES);
            assert!((q - want).abs() < 6e-11, "quadrature T1({a})");
        }
    }

    #[test]
    fn closed_form_and_quadrature_agree_to_1e_13() {
        let mut a = 0.0;
        while a <= 10.0 {
            let (e, q) = (
                relativistic_period(a),
                relativistic_period_quadrature(a, PERIOD_NODES),
            );
            assert!(rel(q, e) < 1e-13, "a = {a}: {e} vs {q}");
            a += 0.05;
        }
        for a in [0.001, 0.01, 15.0, 20.0, 30.0] {
            let (e, q) = (
                relativistic_period(a),
                relativistic_period_quadrature(a, PERIOD_NODES),
            );
            assert!(rel(q, e) < 1e-12, "a = {a}: {e} vs {q}");
        }
    }

    #[test]
    fn quadrature_converges_geometrically() {
        // Error at a = 1.7 against T1(1.7) = 9.136573517036322842126 (the elliptic form
        // evaluated independently with mpmath at 40 digits): 8 -> 16 -> 32 nodes. Both double
        // precision forms are within a few ulps of it.
        let want = 9.136_573_517_036_323;
        assert!(rel(relativistic_period(1.7), want) < 1e-15);
        let err = |n| rel(relativistic_period_quadrature(1.7, n), want);
        assert!(err(8) < 1e-6 && err(8) > 1e-12, "err(8) = {}", err(8));
        assert!(err(16) < 1e-11, "err(16) = {}", err(16));
        assert!(err(32) < 1e-15, "err(32) = {}", err(32));
    }

    #[test]
    fn limits() {
        for a in [1e-3, 1e-2, 0.05] {
            // Next term of the expansion is O(a^4): stay inside 0.1 a^4 relative.
            let small = relativistic_period_small(a);
            assert!(
                rel(relativistic_period(a), small) < 0.1 * a.powi(4) + 1e-15,
                "a = {a}"
            );
        }
        for a in [50.0, 100.0, 1000.0] {
            let large = relativistic_period_large(a);
            let bound = 4.0 * f64::ln(a) / a.powi(4);
            assert!(rel(relativistic_period(a), large) < bound, "a = {a}");
        }
        assert!((relativistic_period(0.0) - 2.0 * PI).abs() < 1e-15);
    }

    #[test]
    fn two_mass_period_limits() {
        assert!(rel(two_mass_relativistic_period(1e-4), coupled_period()) < 1e-8);
        assert!((coupled_period() - 4.442_882_938_158_366).abs() < 1e-14);
        // docs/physics.md §Exact results: the FFT peak at 0.22508 (five digits).
        assert!((COUPLED_FREQUENCY - 0.225_08).abs() < 5e-6);
        assert!((COUPLED_FREQUENCY * coupled_period() - 1.0).abs() < 1e-15);
        // Large A: T2 -> 4 A (+ 2 / A from the 4/a term).
        let big = 200.0;
        assert!(rel(two_mass_relativistic_period(big), 4.0 * big + 2.0 / big) < 1e-8);
    }

    #[test]
    fn elliptic_reference_values() {
        // Abramowitz & Stegun table 17.1 / DLMF 19.6: K(1/2), E(1/2), K(0.9), E(0.9).
        assert!((ellip_k(0.5) - 1.854_074_677_301_372).abs() < 1e-15);
        assert!((ellip_e(0.5) - 1.350_643_881_047_675_5).abs() < 1e-15);
        assert!((ellip_k(0.9) - 2.578_092_113_348_173).abs() < 2e-15);
        assert!((ellip_e(0.9) - 1.104_774_732_704_073).abs() < 2e-15);
        assert_eq!(ellip_k(0.0), PI / 2.0);
        assert_eq!(ellip_e(0.0), PI / 2.0);
        assert_eq!(ellip_e(1.0), 1.0);
        assert!(ellip_k(1.0).is_infinite());
        // Legendre's relation E K' + E' K - K K' = pi/2 at m = 0.3.
        let (k, e, kp, ep) = (ellip_k(0.3), ellip_e(0.3), ellip_k(0.7), ellip_e(0.7));
        assert!((e * kp + ep * k - k * kp - PI / 2.0).abs() < 1e-15);
    }

    #[test]
    fn rest_frame_period_against_quadrature_of_lab_time() {
        // Integrate dtau = sqrt(1 + a^2 sin^2 s) ds over one proper period directly.
        let rule = GaussLegendre::new(64);
        for a in [0.1, 0.5, 1.0, 3.0] {
            let direct =
                4.0 * rule.integrate(0.0, PI / 2.0, |s| (1.0 + a * a * s.sin().powi(2)).sqrt());
            assert!(rel(rest_frame_lab_period(a), direct) < 1e-14, "a = {a}");
        }
        let a: f64 = 1e-3;
        assert!(rel(rest_frame_lab_period(a), 2.0 * PI * (1.0 + a * a / 4.0)) < 1e-12);
        assert!(
            rel(
                two_mass_rest_frame_lab_period(0.5),
                rest_frame_lab_period(0.5 * SQRT_2) / SQRT_2
            ) < 1e-16
        );
        assert_eq!(rest_frame_proper_period(), classical_period());
    }

    #[test]
    fn invalid_inputs_give_nan() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -0.5] {
            assert!(relativistic_period(bad).is_nan());
            assert!(relativistic_period_quadrature(bad, 10).is_nan());
            assert!(two_mass_relativistic_period(bad).is_nan());
            assert!(rest_frame_lab_period(bad).is_nan());
        }
        for bad in [f64::NAN, f64::INFINITY, 1.5] {
            assert!(ellip_k(bad).is_nan() && ellip_e(bad).is_nan());
        }
        // Negative parameters are inside the domain of K and E.
        assert!(ellip_k(-1.0).is_finite() && ellip_e(-1.0) > ellip_e(0.0));
    }
}
