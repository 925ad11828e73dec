#![cfg(not(target_arch = "wasm32"))]
//! Measured convergence orders of the two-mass methods. Error = the largest |x1 - x1_ref| or
//! |x2 - x2_ref| over the samples every 0.04, against RK4-Hermite at dt = 0.0003125.
//!
//! Numbers as measured (`cargo test --release --test convergence`, dt = 0.04 ... 0.0025):
//!
//! | case (tau end)                     | RK4 + Hermite, order per halving | thesis, fitted |
//! |------------------------------------|----------------------------------|----------------|
//! | delayed, a = 0.1 (1.2)             | 4.00 3.99 4.00 3.99              | 0.96           |
//! | delayed, a = 0.1 (10)              | 3.99 3.99 3.98 4.02              | 1.70           |
//! | combined, a = 0.1 (10)             | 3.95 3.94 4.01 3.98              | 1.72           |
//! | combined rest-frame, a = 0.1 (10)  | 3.92 3.97 4.00 4.01              | 1.69           |
//! | delayed, general release (10)      | 3.91 4.02 3.97 4.00              | 1.44           |
//! | combined, general release (10)     | 3.96 4.02 3.99 4.01              | 1.30           |
//!
//! Tau = 1.2 ends just past the first meeting of the masses (tau ~ 1.11), where the delay
//! vanishes and the retarded time enters the step being taken. The thesis schemes are first
//! order through it (the retarded index is good to 10 dt in |F|) and look better than first
//! order later only because their error, large from the start (1e-2 at dt = 0.005), partly
//! cancels; they are not consistent enough to have a clean order.

use relativistic_springs::{Method, Model, Params, Simulation, Stiffness};

const REFERENCE_DT: f64 = 0.0003125;
const SAMPLE_EVERY: f64 = 0.04;

fn trajectory(p: &Params, dt: f64, method: Method, tau: f64) -> Vec<(f64, f64)> {
    let p = Params {
        dt,
        method,
        ..p.clone()
    };
    let mut sim = Simulation::new(&p).expect("valid");
    let every = (SAMPLE_EVERY / dt).round() as u64;
    let mut out = vec![(sim.sample().x1, sim.sample().x2)];
    for _ in 0..(tau / SAMPLE_EVERY).round() as u64 {
        sim.advance(every).expect("finite");
        out.push((sim.sample().x1, sim.sample().x2));
    }
    out
}

/// Sup-norm errors for dt = 0.04, 0.02, 0.01, 0.005, 0.0025.
fn errors(p: &Params, method: Method, tau: f64) -> Vec<f64> {
    let reference = trajectory(p, REFERENCE_DT, Method::Accurate, tau);
    [0.04, 0.02, 0.01, 0.005, 0.0025]
        .iter()
        .map(|&dt| {
            let run = trajectory(p, dt, method, tau);
            run.iter()
                .zip(&reference)
                .map(|(a, b)| (a.0 - b.0).abs().max((a.1 - b.1).abs()))
                .fold(0.0, f64::max)
        })
        .collect()
}

fn symmetric(model: Model, stiffness: Stiffness) -> Params {
    Params {
        model,
        stiffness,
        a: 0.1,
        ..Params::default()
    }
}

fn general(model: Model) -> Params {
    Params {
        model,
        a: 0.15,
        v1: 0.1,
        x2: Some(-0.05),
        v2: -0.2,
        ..Params::default()
    }
}

fn cases() -> Vec<(&'static str, Params, f64)> {
    vec![
        (
            "delayed to 1.2",
            symmetric(Model::Delayed, Stiffness::Plain),
            1.2,
        ),
        ("delayed", symmetric(Model::Delayed, Stiffness::Plain), 10.0),
        (
            "combined",
            symmetric(Model::Combined, Stiffness::Plain),
            10.0,
        ),
        (
            "combined rest frame",
            symmetric(Model::Combined, Stiffness::RestFrame),
            10.0,
        ),
        ("delayed general", general(Model::Delayed), 10.0),
        ("combined general", general(Model::Combined), 10.0),
    ]
}

#[test]
fn rk4_with_hermite_history_is_fourth_order() {
    for (name, p, tau) in cases() {
        let e = errors(&p, Method::Accurate, tau);
        for w in e.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!((3.8..=4.2).contains(&order), "{name}: {e:?}");
        }
    }
}

#[test]
fn thesis_schemes_are_about_first_order_and_far_less_accurate() {
    for (name, p, tau) in cases() {
        let e = errors(&p, Method::Thesis, tau);
        let fitted = (e[0] / e[4]).log2() / 4.0;
        let range = if tau < 2.0 { 0.8..=1.2 } else { 1.2..=2.0 };
        assert!(range.contains(&fitted), "{name}: fitted {fitted}, {e:?}");
        assert!(e[3] > 1e-4, "{name}: suspiciously accurate {e:?}");
    }
}
