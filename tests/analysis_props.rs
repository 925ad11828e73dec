#![cfg(not(target_arch = "wasm32"))]
//! Property tests of the analysis module: random sinusoids and random junk input.

use proptest::prelude::*;
use relativistic_springs::analysis::crossings::*;
use std::f64::consts::PI;

/// Samples of amp cos(w t + phase) and its derivative on t = k dt, k < n.
fn sinusoid(amp: f64, w: f64, phase: f64, dt: f64, n: usize) -> [Vec<f64>; 3] {
    let tau: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
    let x = tau.iter().map(|t| amp * (w * t + phase).cos()).collect();
    let v = tau
        .iter()
        .map(|t| -amp * w * (w * t + phase).sin())
        .collect();
    [tau, x, v]
}

/// Exact zero crossings of cos(w t + phase) in [0, t_end].
fn exact_crossings(w: f64, phase: f64, t_end: f64) -> Vec<f64> {
    let first = ((phase / PI) - 0.5).floor() as i64;
    (first..first + 4 + (w * t_end / PI) as i64)
        .map(|k| ((k as f64 + 0.5) * PI - phase) / w)
        .filter(|&t| t >= 0.0 && t <= t_end)
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn crossings_of_random_sinusoids(
        amp in 0.01f64..10.0, w in 0.3f64..3.0, phase in 0.0f64..(2.0 * PI),
        wdt in 0.01f64..0.2, periods in 2.0f64..6.0,
    ) {
        let dt = wdt / w;
        let n = (periods * 2.0 * PI / wdt) as usize;
        let [tau, x, v] = sinusoid(amp, w, phase, dt, n);
        let exact = exact_crossings(w, phase, tau[n - 1]);
        // Hermite: O((w dt)^4) everywhere, edges included.
        let hermite = zero_crossings_with_velocity(&tau, &x, &v);
        prop_assert_eq!(hermite.len(), exact.len());
        let bound = 0.01 * wdt.powi(4) / w + 1e-13;
        for (got, want) in hermite.iter().zip(&exact) {
            prop_assert!((got - want).abs() < bound, "hermite {} vs {}", got, want);
        }
        // Four-point cubic: same order in the interior (edges fall back to lower order).
        let cubic = zero_crossings(&tau, &x);
        prop_assert_eq!(cubic.len(), exact.len());
        let bound = 0.05 * wdt.powi(4) / w + 1e-13;
        for (got, want) in cubic.iter().zip(&exact) {
            if *want > 2.0 * dt && *want < tau[n - 1] - 2.0 * dt {
                prop_assert!((got - want).abs() < bound, "cubic {} vs {}", got, want);
            }
        }
        // Every half period of a sinusoid is pi / w.
        for (_, h) in half_periods(&hermite) {
            prop_assert!((h - PI / w).abs() < 2.0 * bound);
        }
        // Envelope: |x| at turning points is the amplitude.
        for (_, a) in envelope(&tau, &x, &v) {
            prop_assert!((a - amp).abs() < amp * 0.01 * wdt.powi(4) + 1e-13);
        }
    }

    #[test]
    fn junk_input_never_panics(
        tau in prop::collection::vec(prop::num::f64::ANY, 0..40),
        x in prop::collection::vec(prop::num::f64::ANY, 0..40),
        v in prop::collection::vec(prop::num::f64::ANY, 0..40),
    ) {
        let c = zero_crossings(&tau, &x);
        let ch = zero_crossings_with_velocity(&tau, &x, &v);
        let tp = turning_points(&tau, &x, &v);
        let _ = envelope(&tau, &x, &v);
        let _ = (half_periods(&c), periods(&ch));
        // Whatever is reported lies within the finite time values.
        let lo = tau.iter().copied().filter(|t| t.is_finite()).fold(f64::INFINITY, f64::min);
        let hi = tau.iter().copied().filter(|t| t.is_finite()).fold(f64::NEG_INFINITY, f64::max);
        for t in c.iter().chain(&ch).chain(tp.iter().map(|(t, _)| t)) {
            prop_assert!(*t >= lo && *t <= hi, "{} outside [{}, {}]", t, lo, hi);
        }
    }
}
