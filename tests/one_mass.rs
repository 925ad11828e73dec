#![cfg(not(target_arch = "wasm32"))]
//! One mass on a wall spring: periods against the exact quadratures, energy over long runs,
//! the rest-frame stiffness's isochrony, and the measured orders of the one-mass methods.

use relativistic_springs::analysis::exact::{relativistic_period, rest_frame_lab_period};
use relativistic_springs::history::hermite_zero;
use relativistic_springs::{Method, Model, Params, Simulation, Stiffness};
use std::f64::consts::TAU;

fn params(stiffness: Stiffness, a: f64, dt: f64, method: Method) -> Params {
    Params {
        model: Model::Relativistic,
        stiffness,
        a,
        dt,
        method,
        ..Params::default()
    }
}

/// Zero crossings of x1 up to `count`, located on the cubic Hermite interpolant of (x, v)
/// between steps; with them the clock `clock` read at the same instants (linear in between).
fn crossings(p: &Params, count: usize, clock: fn(&Simulation) -> f64) -> Vec<(f64, f64)> {
    let mut sim = Simulation::new(p).expect("valid");
    let mut out = Vec::new();
    let mut prev = (sim.sample(), clock(&sim));
    while out.len() < count {
        sim.step().expect("finite");
        let now = (sim.sample(), clock(&sim));
        let (a, b) = (prev.0, now.0);
        if a.x1 != 0.0 && a.x1.signum() != b.x1.signum() {
            let theta = hermite_zero(a.x1, b.x1, a.v1, b.v1, p.dt);
            let tau = a.tau + theta * p.dt;
            out.push((tau, prev.1 + theta * (now.1 - prev.1)));
        }
        prev = now;
    }
    out
}

fn lab(sim: &Simulation) -> f64 {
    sim.tau()
}

fn proper(sim: &Simulation) -> f64 {
    sim.proper_time().unwrap_or(f64::NAN)
}

#[test]
fn exact_period_reference_matches_physics_md() {
    for (a, t) in [
        (0.3, 6.38847817729),
        (1.0, 7.38068454944),
        (1.7, 9.13657351704),
    ] {
        assert!((relativistic_period(a) - t).abs() < 2e-11, "T1({a})");
    }
}

/// Measured period over three periods (six crossings) against T1(a), relative error < 1e-9,
/// for RK4 (dt = 1e-3) and adaptive Dormand–Prince (dt = 0.01); leapfrog (dt = 2e-4) is second
/// order and is held to 1e-8.
#[test]
fn relativistic_period_matches_t1_from_small_to_ultra_relativistic() {
    for a in [0.01, 0.1, 0.3, 1.0, 1.7, 3.0, 10.0] {
        let exact = relativistic_period(a);
        for (method, dt, tol) in [
            (Method::Rk4, 1e-3, 1e-9),
            (Method::Adaptive, 1e-2, 1e-9),
            (Method::Leapfrog, 2e-4, 1e-8),
        ] {
            let c = crossings(&params(Stiffness::Plain, a, dt, method), 7, lab);
            let measured = (c[6].0 - c[0].0) / 3.0;
            let rel = (measured / exact - 1.0).abs();
            assert!(
                rel < tol,
                "a = {a}, {method:?}: {measured} vs {exact} ({rel:e})"
            );
        }
    }
}

/// Rest-frame stiffness: the proper time between crossings two apart is exactly 2 pi for every
/// amplitude (a circle in proper time), the lab period is 4 sqrt(1 + a^2) E(a^2 / (1 + a^2)).
#[test]
fn rest_frame_stiffness_is_isochronous_in_proper_time() {
    for a in [0.1, 1.0, 3.0, 10.0] {
        for method in [Method::Rk4, Method::Adaptive, Method::Leapfrog] {
            let dt = if method == Method::Leapfrog {
                2e-4
            } else {
                1e-3
            };
            let p = params(Stiffness::RestFrame, a, dt, method);
            let c = crossings(&p, 5, proper);
            let proper_period = (c[4].1 - c[0].1) / 2.0;
            let tol = if method == Method::Leapfrog {
                1e-7
            } else {
                1e-9
            };
            assert!(
                (proper_period / TAU - 1.0).abs() < tol,
                "a = {a}, {method:?}"
            );
            let lab_period = (c[4].0 - c[0].0) / 2.0;
            let exact = rest_frame_lab_period(a);
            assert!(
                (lab_period / exact - 1.0).abs() < tol,
                "a = {a}, {method:?} lab"
            );
        }
    }
}

/// Leapfrog, a = 1, dt = 0.01, 10^4 periods (7.4 million steps): the energy error stays in the
/// band it has from the first period (measured max |dE| = 8.7963584e-6 over the first 100
/// periods and 8.7963584e-6 over the last 100, i.e. 0.088 dt^2): bounded, and no drift.
#[test]
fn leapfrog_energy_error_is_bounded_without_drift_over_ten_thousand_periods() {
    let (a, dt) = (1.0, 0.01);
    let p = params(Stiffness::Plain, a, dt, Method::Leapfrog);
    let e0 = 1.0 + 0.5 * a * a;
    let period = relativistic_period(a);
    let steps = (1e4 * period / dt) as u64;
    let window = (100.0 * period / dt) as u64;
    let mut sim = Simulation::new(&p).expect("valid");
    let (mut first, mut last, mut worst) = (0.0_f64, 0.0_f64, 0.0_f64);
    for n in 0..steps {
        sim.step().expect("finite");
        let err = (sim.sample().energy - e0).abs();
        worst = worst.max(err);
        if n < window {
            first = first.max(err);
        } else if n >= steps - window {
            last = last.max(err);
        }
    }
    assert!(worst < 1e-5, "energy error {worst:e}");
    assert!(
        last <= first * (1.0 + 1e-6),
        "drift: first {first:e}, last {last:e}"
    );
}

/// Position error at tau = 20 (a = 1.7) against an adaptive run, as dt halves from 0.02.
/// Measured: leapfrog 2.00, RK4 4.00 (plain stiffness); rest-frame leapfrog 2.00.
#[test]
fn one_mass_methods_have_their_orders() {
    let order = |stiffness: Stiffness, method: Method| {
        let reference = run_to(params(stiffness, 1.7, 0.01, Method::Adaptive), 20.0);
        let err = |dt: f64| (run_to(params(stiffness, 1.7, dt, method), 20.0) - reference).abs();
        (err(0.02) / err(0.01)).log2()
    };
    for (stiffness, method, expected) in [
        (Stiffness::Plain, Method::Leapfrog, 2.0),
        (Stiffness::Plain, Method::Rk4, 4.0),
        (Stiffness::RestFrame, Method::Leapfrog, 2.0),
        (Stiffness::RestFrame, Method::Rk4, 4.0),
    ] {
        let p = order(stiffness, method);
        assert!(
            (p - expected).abs() < 0.15,
            "{stiffness:?} {method:?}: order {p}"
        );
    }
}

fn run_to(p: Params, tau: f64) -> f64 {
    let mut sim = Simulation::new(&p).expect("valid");
    sim.advance((tau / p.dt).round() as u64).expect("finite");
    sim.sample().x1
}
