//! Chapter 3's period predictions for the combined model (relativistic momentum + delay).
//!
//! Two predictions of how the period grows with time, both for the symmetric release from
//! rest at x1 = a, x2 = -a, to be drawn against the half-periods measured from a run:
//!
//! - [`thesis_period_prediction`]: Clark (2011, ch. 3) feeds the amplitude growth of the
//!   delayed Newtonian model into the period-amplitude law of the relativistic model
//!   without delay. Here the growth is the first-order law of [`super::growth`] and the
//!   law is T2(A) = T1(sqrt(2) A) / sqrt(2). It assumes the two effects simply compose, and
//!   inherits the growth law's blow-up at tau* = 3 pi / (4 a), where it stops.
//!   [`period_from_envelope`] does the same with a measured envelope instead of the law,
//!   which is literally what the thesis did.
//! - [`adiabatic_growth`]: first-order averaging done for the combined model itself. The
//!   delay expanded to first order (x(r) ~ x - 2|x| v) makes each mass gain energy at the
//!   rate 2|x| v^2; averaged over one period of the undelayed relativistic motion this gives
//!   dA/dtau = 4 / (A T2(A)) Integral_0^A x v(x) dx, with v(x) from energy conservation,
//!   gamma(x) = 1 + A^2 - x^2. It assumes the delay small against the period and the
//!   growth slow over one period; for large A the delay 2|x| is not small, and the rate
//!   tends to 1/2 there, a bound on the prediction's validity rather than a physical result.
//!   For small A it reduces to the growth law 4 A^2 / (3 pi).
//!
//! Rest-frame stiffness (kappa = 1/gamma, thesis section 3.4): the same averaging applies
//! unchanged, because with H = p^2/2 + x^2 (conserved without delay) the delayed force
//! again gives dH/dtau = 2|x| v^2. Only the orbit changes: p^2 = 2 (A^2 - x^2), so
//! v = p / sqrt(1 + p^2), and the period is the rest-frame lab period. Both predictions take
//! a [`Stiffness`] and use the matching period law and velocity profile; the thesis-style
//! one keeps the Newtonian growth law for either, as the thesis's recipe would.

use super::exact::{two_mass_relativistic_period, two_mass_rest_frame_lab_period};
use super::growth::growth_amplitude;
use super::quadrature::GaussLegendre;
use crate::error::SpringsError;
use crate::params::Stiffness;
use std::f64::consts::SQRT_2;

/// Gauss–Legendre nodes for the inner integral of [`adiabatic_rate`]. After the
/// substitutions below the integrand is smooth; measured worst relative errors over
/// 0.01 <= A <= 50 at 8 / 12 / 16 / 24 nodes: 1e-9 / 3e-12 / 4e-15 / 5e-16 (plain) and
/// 2e-8 / 2e-10 / 3e-13 / 3e-16 (rest frame).
pub const INNER_NODES: usize = 24;

/// Most steps [`adiabatic_growth`] takes.
pub const MAX_PREDICTION_STEPS: usize = 1_000_000;

/// One point of a predicted growth: time, mass amplitude and the period at that amplitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PredictionPoint {
    /// Time tau.
    pub tau: f64,
    /// Predicted mass amplitude A(tau).
    pub amplitude: f64,
    /// Period of the undelayed two-mass motion at that amplitude.
    pub period: f64,
}

impl PredictionPoint {
    /// Half the period: what the crossings of a run measure.
    pub fn half_period(&self) -> f64 {
        0.5 * self.period
    }
}

/// Period of the two-mass relativistic motion without delay at mass amplitude A, for
/// the given stiffness: T2(A) (plain) or the rest-frame lab period at sqrt(2) A over
/// sqrt(2). NaN unless A is finite and >= 0.
pub fn period_at_amplitude(amplitude: f64, stiffness: Stiffness) -> f64 {
    match stiffness {
        Stiffness::Plain => two_mass_relativistic_period(amplitude),
        Stiffness::RestFrame => two_mass_rest_frame_lab_period(amplitude),
    }
}

/// The thesis's prediction: A(tau) from the growth law, period from the period law.
///
/// Points at and after the growth law's blow-up are left out.
pub fn thesis_period_prediction(
    a: f64,
    stiffness: Stiffness,
    taus: &[f64],
) -> Result<Vec<PredictionPoint>, SpringsError> {
    check_amplitude(a)?;
    let points = taus
        .iter()
        .map(|&tau| (tau, growth_amplitude(a, tau)))
        .filter(|(_, amplitude)| amplitude.is_finite())
        .map(|(tau, amplitude)| PredictionPoint {
            tau,
            amplitude,
            period: period_at_amplitude(amplitude, stiffness),
        })
        .collect();
    Ok(points)
}

/// The thesis's recipe applied to a measured envelope (tau, |x|), e.g. from
/// [`super::crossings::envelope`] of a delayed-model run. Non-finite or negative
/// amplitudes are skipped.
pub fn period_from_envelope(envelope: &[(f64, f64)], stiffness: Stiffness) -> Vec<PredictionPoint> {
    envelope
        .iter()
        .filter(|(tau, amplitude)| tau.is_finite() && amplitude.is_finite() && *amplitude >= 0.0)
        .map(|&(tau, amplitude)| PredictionPoint {
            tau,
            amplitude,
            period: period_at_amplitude(amplitude, stiffness),
        })
        .collect()
}

/// The first-order adiabatic growth rate dA/dtau = 4 / (A T(A)) Integral_0^A x v(x) dx.
///
/// The inner integral is written as Integral_0^A s v(s) ds with s^2 = A^2 - x^2, whose
/// integrand is smooth: s^2 sqrt(2 + s^2) / (1 + s^2) (plain) or
/// sqrt(2) s^2 / sqrt(1 + 2 s^2) (rest frame), integrated by Gauss–Legendre.
/// Returns 0 for A = 0 and NaN unless A is finite and >= 0.
pub fn adiabatic_rate(amplitude: f64, stiffness: Stiffness) -> f64 {
    adiabatic_rate_with(&GaussLegendre::new(INNER_NODES), amplitude, stiffness)
}

fn adiabatic_rate_with(rule: &GaussLegendre, amplitude: f64, stiffness: Stiffness) -> f64 {
    if !(amplitude.is_finite() && amplitude >= 0.0) {
        return f64::NAN;
    }
    if amplitude == 0.0 {
        return 0.0;
    }
    let work = inner_integral(rule, amplitude, stiffness);
    4.0 * work / (amplitude * period_at_amplitude(amplitude, stiffness))
}

/// Integral_0^A x v(x) dx for the stiffness's orbit at amplitude A.
///
/// With s = sinh t the integrand's complex singularities (s = +-i, +-i sqrt 2, or
/// +-i / sqrt 2) stay a fixed distance from the real t axis while the interval grows only
/// like ln(2A), so one rule converges fast for every amplitude.
fn inner_integral(rule: &GaussLegendre, amplitude: f64, stiffness: Stiffness) -> f64 {
    let integrand = |t: f64| {
        let (s, c) = (t.sinh(), t.cosh());
        let s2 = s * s;
        match stiffness {
            // s^2 sqrt(2 + s^2) / (1 + s^2) ds, with 1 + s^2 = c^2.
            Stiffness::Plain => s2 * (1.0 + c * c).sqrt() / c,
            Stiffness::RestFrame => SQRT_2 * s2 * c / (1.0 + 2.0 * s2).sqrt(),
        }
    };
    rule.integrate(0.0, amplitude.asinh(), integrand)
}

/// Integrates the adiabatic law dA/dtau = [`adiabatic_rate`] by RK4 from A(0) = a to
/// `tau_end` in steps of `dtau`, returning every step (including tau = 0 and tau_end; the
/// last step is shortened to land on it).
///
/// Errors: a not finite and >= 0, tau_end not finite and >= 0, dtau not finite and > 0,
/// or more than [`MAX_PREDICTION_STEPS`] steps.
pub fn adiabatic_growth(
    a: f64,
    stiffness: Stiffness,
    tau_end: f64,
    dtau: f64,
) -> Result<Vec<PredictionPoint>, SpringsError> {
    check_amplitude(a)?;
    if !(tau_end.is_finite() && tau_end >= 0.0) {
        return Err(SpringsError::invalid(
            "tau",
            tau_end,
            "must be a finite number >= 0",
        ));
    }
    if !(dtau.is_finite() && dtau > 0.0) {
        return Err(SpringsError::invalid(
            "dtau",
            dtau,
            "must be a finite number > 0",
        ));
    }
    let steps = (tau_end / dtau).ceil();
    if steps > MAX_PREDICTION_STEPS as f64 {
        let allowed = format!("tau / dtau must be at most {MAX_PREDICTION_STEPS}");
        return Err(SpringsError::invalid("dtau", dtau, allowed));
    }
    let rule = GaussLegendre::new(INNER_NODES);
    let rate = |amplitude: f64| adiabatic_rate_with(&rule, amplitude, stiffness);
    let point = |tau: f64, amplitude: f64| PredictionPoint {
        tau,
        amplitude,
        period: period_at_amplitude(amplitude, stiffness),
    };
    let mut points = Vec::with_capacity(steps as usize + 1);
    let (mut tau, mut amplitude) = (0.0, a);
    points.push(point(tau, amplitude));
    for k in 1..=steps as usize {
        let next_tau = (k as f64 * dtau).min(tau_end);
        let h = next_tau - tau;
        let k1 = rate(amplitude);
        let k2 = rate(amplitude + 0.5 * h * k1);
        let k3 = rate(amplitude + 0.5 * h * k2);
        let k4 = rate(amplitude + h * k3);
        amplitude += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        tau = next_tau;
        points.push(point(tau, amplitude));
    }
    Ok(points)
}

fn check_amplitude(a: f64) -> Result<(), SpringsError> {
    if a.is_finite() && a >= 0.0 {
        Ok(())
    } else {
        Err(SpringsError::invalid(
            "a",
            a,
            "must be a finite number >= 0",
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::exact::coupled_period;
    use crate::analysis::growth::{blow_up_time, GROWTH_COEFFICIENT};

    fn rel(got: f64, want: f64) -> f64 {
        ((got - want) / want).abs()
    }

    #[test]
    fn small_amplitude_limit_is_the_growth_law() {
        // Expansions (derived from the integrands): plain rate = law (1 - 33 A^2 / 40),
        // rest frame rate = law (1 - 11 A^2 / 10), each + O(A^4).
        for (stiffness, c2) in [(Stiffness::Plain, 33.0 / 40.0), (Stiffness::RestFrame, 1.1)] {
            for amp in [1e-4, 1e-3, 1e-2] {
                let law = GROWTH_COEFFICIENT * amp * amp;
                let rate = adiabatic_rate(amp, stiffness);
                assert!(
                    rel(rate, law) < 1.01 * c2 * amp * amp,
                    "{stiffness:?} A = {amp}"
                );
                let second_order = law * (1.0 - c2 * amp * amp);
                assert!(
                    rel(rate, second_order) < 5.0 * amp.powi(4) + 1e-13,
                    "A = {amp}"
                );
            }
        }
    }

    #[test]
    fn inner_integral_converges() {
        // References (30 digits, mpmath): quadrature of the plain integrand, and the closed
        // form (u sqrt(1 + u^2) - asinh u) / 4, u = sqrt(2) A, for the rest frame.
        let plain = [
            (0.01, 4.713_833_090_395_787e-7),
            (0.5, 0.053_249_445_603_357_81),
            (2.0, 1.764_770_539_780_895_2),
            (10.0, 49.717_077_104_348_527),
            (50.0, 1_249.714_701_796_62),
        ];
        let rest_frame = [
            (0.01, 4.713_762_395_498_491e-7),
            (0.5, 0.051_886_613_830_507_57),
            (2.0, 1.680_633_550_049_871),
            (10.0, 49.288_955_757_765_28),
            (50.0, 1_248.887_045_307_495),
        ];
        let rule = GaussLegendre::new(INNER_NODES);
        for (stiffness, table) in [
            (Stiffness::Plain, plain),
            (Stiffness::RestFrame, rest_frame),
        ] {
            for (amp, want) in table {
                let got = inner_integral(&rule, amp, stiffness);
                assert!(
                    rel(got, want) < 2e-15,
                    "{stiffness:?} A = {amp}: {got} vs {want}"
                );
                // Geometric convergence: 8 nodes already within 3e-8, 16 within 3e-13.
                let at = |n| rel(inner_integral(&GaussLegendre::new(n), amp, stiffness), want);
                assert!(at(8) < 3e-8 && at(16) < 3e-13, "{stiffness:?} A = {amp}");
            }
        }
        // 4 nodes are visibly not enough at A = 50: the node count matters.
        assert!(
            rel(
                inner_integral(&GaussLegendre::new(4), 50.0, Stiffness::Plain),
                plain[4].1
            ) > 1e-3
        );
    }

    #[test]
    fn adiabatic_growth_matches_the_law_while_small_and_slows_after() {
        let a = 0.01;
        let run = adiabatic_growth(a, Stiffness::Plain, 150.0, 0.5).unwrap_or_default();
        assert_eq!(run.len(), 301);
        assert_eq!(run[0].amplitude, a);
        assert!((run[0].period - coupled_period()).abs() < 1e-3);
        let last = run[run.len() - 1];
        assert_eq!(last.tau, 150.0);
        // The law gives 0.0275 at tau = 150; the relativistic corrections slow it slightly.
        let law = growth_amplitude(a, 150.0);
        assert!(
            last.amplitude < law && rel(last.amplitude, law) < 5e-3,
            "{}",
            last.amplitude
        );
        // Rest-frame stiffness grows more slowly still (thesis section 3.4).
        let rf = adiabatic_growth(a, Stiffness::RestFrame, 150.0, 0.5).unwrap_or_default();
        assert!(rf[300].amplitude < last.amplitude);
        // Past the law's blow-up the adiabatic amplitude stays finite and the period grows.
        let long = adiabatic_growth(0.5, Stiffness::Plain, 30.0, 0.01).unwrap_or_default();
        assert!(long.iter().all(|p| p.amplitude.is_finite()));
        assert!(long.windows(2).all(|w| w[1].period > w[0].period));
        assert!(blow_up_time(0.5) < 30.0);
    }

    #[test]
    fn adiabatic_rk4_is_converged() {
        // Halving dtau changes A(30) from a = 0.5 by about 1e-9 relative (RK4: h^4).
        let end = |dtau| adiabatic_growth(0.5, Stiffness::Plain, 30.0, dtau).unwrap_or_default();
        let (coarse, fine) = (end(0.1), end(0.05));
        let (c, f) = (
            coarse[coarse.len() - 1].amplitude,
            fine[fine.len() - 1].amplitude,
        );
        assert!(rel(c, f) < 5e-9, "{c} vs {f}");
    }

    #[test]
    fn thesis_prediction() {
        let taus: Vec<f64> = (0..=100).map(|k| k as f64 * 0.1).collect();
        let p = thesis_period_prediction(0.5, Stiffness::Plain, &taus).unwrap_or_default();
        // tau* = 3 pi / 2 = 4.712: the points at 4.8 and on are left out.
        assert_eq!(p.len(), 48);
        assert!((p[0].period - two_mass_relativistic_period(0.5)).abs() < 1e-15);
        let k = 30;
        assert!((p[k].amplitude - growth_amplitude(0.5, 3.0)).abs() < 1e-15);
        assert!(
            (p[k].half_period() - 0.5 * two_mass_relativistic_period(p[k].amplitude)).abs() < 1e-15
        );
        let rf = thesis_period_prediction(0.5, Stiffness::RestFrame, &taus).unwrap_or_default();
        assert!(
            rf[10].period > p[10].period,
            "rest-frame period is longer at equal amplitude"
        );
        let env =
            period_from_envelope(&[(0.0, 0.5), (1.0, f64::NAN), (2.0, 0.6)], Stiffness::Plain);
        assert_eq!(env.len(), 2);
        assert!((env[1].period - two_mass_relativistic_period(0.6)).abs() < 1e-15);
    }

    #[test]
    fn invalid_inputs_are_errors() {
        assert!(thesis_period_prediction(f64::NAN, Stiffness::Plain, &[1.0]).is_err());
        assert!(adiabatic_growth(-1.0, Stiffness::Plain, 1.0, 0.1).is_err());
        assert!(adiabatic_growth(0.1, Stiffness::Plain, f64::INFINITY, 0.1).is_err());
        assert!(adiabatic_growth(0.1, Stiffness::Plain, 1.0, 0.0).is_err());
        let e = adiabatic_growth(0.1, Stiffness::Plain, 1e9, 1e-3);
        assert!(e.is_err_and(|e| e.to_string().starts_with("dtau = 0.001")));
        assert!(adiabatic_rate(f64::NAN, Stiffness::RestFrame).is_nan());
        assert_eq!(adiabatic_rate(0.0, Stiffness::Plain), 0.0);
        assert_eq!(
            adiabatic_growth(0.1, Stiffness::Plain, 0.0, 0.1).map(|v| v.len()),
            Ok(1)
        );
    }
}
