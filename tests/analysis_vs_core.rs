#![cfg(not(target_arch = "wasm32"))]
//! The analysis functions applied to real runs of the core, against the exact results.

use relativistic_springs::analysis::crossings::{
    periods, turning_points, zero_crossings_with_velocity,
};
use relativistic_springs::analysis::exact::{relativistic_period, rest_frame_lab_period};
use relativistic_springs::{Method, Model, Params, Simulation, Stiffness};

/// Columns of a one-mass relativistic run: tau, x, v, p and proper time s.
struct Run {
    tau: Vec<f64>,
    x: Vec<f64>,
    v: Vec<f64>,
    p: Vec<f64>,
    s: Vec<f64>,
}

fn run(a: f64, stiffness: Stiffness, method: Method, dt: f64, tau_end: f64) -> Run {
    let params = Params {
        model: Model::Relativistic,
        stiffness,
        a,
        dt,
        method,
        ..Params::default()
    };
    let mut sim = Simulation::new(&params).expect("valid parameters");
    let mut r = Run {
        tau: vec![],
        x: vec![],
        v: vec![],
        p: vec![],
        s: vec![],
    };
    while sim.tau() <= tau_end {
        let now = sim.sample();
        r.tau.push(now.tau);
        r.x.push(now.x1);
        r.v.push(now.v1);
        r.p.push(now.p1);
        r.s.push(sim.proper_time().unwrap_or(f64::NAN));
        sim.step().expect("step");
    }
    r
}

/// Largest relative deviation of the measured periods from `want`.
fn worst_period_error(periods: &[(f64, f64)], want: f64) -> f64 {
    assert!(periods.len() >= 4, "too few periods: {}", periods.len());
    periods
        .iter()
        .map(|(_, t)| ((t - want) / want).abs())
        .fold(0.0, f64::max)
}

#[test]
fn relativistic_periods_from_crossings_match_t1() {
    // RK4 at dt = 0.002, crossings by Hermite interpolation with the velocity; measured
    // worst errors 4e-14 (a = 1) to 1.7e-12 (a = 10).
    for a in [0.01, 0.3, 1.0, 1.7, 10.0] {
        let t1 = relativistic_period(a);
        let r = run(a, Stiffness::Plain, Method::Rk4, 0.002, 5.5 * t1);
        let c = zero_crossings_with_velocity(&r.tau, &r.x, &r.v);
        let err = worst_period_error(&periods(&c), t1);
        println!("a = {a}: T1 = {t1:.12}, worst relative period error {err:.2e}");
        assert!(err < 1e-10, "a = {a}: {err:e}");
        // Turning points: |x| = a at every one (energy conservation), to the run's accuracy.
        for (_, x) in turning_points(&r.tau, &r.x, &r.v) {
            assert!(
                (x.abs() - a).abs() < 1e-9 * a.max(1.0),
                "a = {a}: turning at {x}"
            );
        }
    }
}

#[test]
fn rest_frame_mass_is_isochronous_in_proper_time() {
    for a in [0.5, 2.0] {
        let lab = rest_frame_lab_period(a);
        let r = run(a, Stiffness::RestFrame, Method::Rk4, 0.002, 5.5 * lab);
        // Lab time: the elliptic-integral period.
        let c = zero_crossings_with_velocity(&r.tau, &r.x, &r.v);
        let err = worst_period_error(&periods(&c), lab);
        println!("a = {a}: lab period {lab:.12}, worst relative error {err:.2e}");
        assert!(err < 1e-10, "a = {a}: lab {err:e}");
        // Proper time: x against s has dx/ds = p, and the period is exactly 2 pi.
        assert!(
            r.s.iter().all(|s| s.is_finite()),
            "the core reports proper time"
        );
        let c = zero_crossings_with_velocity(&r.s, &r.x, &r.p);
        let err = worst_period_error(&periods(&c), 2.0 * std::f64::consts::PI);
        println!("a = {a}: worst relative proper-time period error {err:.2e}");
        assert!(err < 1e-10, "a = {a}: proper {err:e}");
    }
}
