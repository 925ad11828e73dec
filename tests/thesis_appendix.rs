#![cfg(not(target_arch = "wasm32"))]
//! The thesis schemes (Method::Thesis) against a literal, 1-based, keep-everything restatement
//! of the appendix routines (BisectWhile, Verlet, ComboVerlet) written independently here: the
//! engines' ring buffers, forgotten history and 0-based indices must not change a single bit.

use relativistic_springs::{Method, Model, Params, Simulation};

/// BisectWhile as printed, on 1-based indices, evaluating F afresh each time as the original
/// does. The original's loop counter is never incremented inside the loop, so a bracket that
/// stops shrinking would spin forever; like the engine, stop there.
fn bisect_while(f: &dyn Fn(usize) -> f64, maxz: usize, eps: f64) -> usize {
    let mut retval: i64 = -1;
    let (mut xl, mut xr) = (1usize, maxz);
    let mut xm = (xl + xr) / 2;
    let mut val = f(xl);
    let var = f(xr);
    let mut vam = f(xm);
    let pos = if f(xl).abs() > f(maxz).abs() {
        maxz + 1
    } else {
        1
    };
    if val * var > 0.0 {
        retval = pos as i64;
    } else {
        while vam.abs() > eps {
            let before = (xl, xr);
            if val * vam < 0.0 {
                xr = xm;
            } else {
                xl = xm;
            }
            xm = (xl + xr) / 2;
            val = f(xl);
            let _var = f(xr);
            vam = f(xm);
            retval = xm as i64;
            if before == (xl, xr) {
                break;
            }
        }
    }
    // The two neighbour checks are `If[a | b, ...]`: Alternatives, not Or, so they never act.
    if retval == -1 {
        retval = pos as i64;
    }
    retval as usize
}

/// Appendix A.2 for the symmetric release: x1 and x2 positions, 1-based (index 1 is tau = 0).
fn verlet(a: f64, dt: f64, n: usize) -> Vec<f64> {
    let (mut x1, mut x2) = (vec![a, a], vec![-a, -a]);
    for i in 2..=n {
        let len = x1.len();
        let f = |j: usize| j as f64 * dt - len as f64 * dt + (x1[len - 1] - x2[j - 1]).abs();
        let tr = bisect_while(&f, len - 1, 10.0 * dt);
        let pos1 = 2.0 * x1[i - 1] - x1[i - 2] - dt * dt * (x1[i - 1] - x2[tr - 1]);
        let pos2 = 2.0 * x2[i - 1] - x2[i - 2] - dt * dt * (x2[i - 1] - x1[tr - 1]);
        x1.push(pos1);
        x2.push(pos2);
    }
    x1
}

/// Appendix A.3 for the symmetric release: x1 and p1, 1-based.
fn combo_verlet(a: f64, dt: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
    let (mut x1, mut x2) = (vec![a, a], vec![-a, -a]);
    let (mut p1, mut p2) = (vec![0.0, 0.0], vec![0.0, 0.0]);
    for i in 2..=n {
        let len = x1.len();
        let f = |j: usize| j as f64 * dt - len as f64 * dt + (x1[len - 1] - x2[j - 1]).abs();
        let tr = bisect_while(&f, len - 1, 10.0 * dt);
        let mom1 = p1[i - 2] - 2.0 * dt * (x1[i - 1] - x2[tr - 1]);
        let mom2 = p2[i - 2] - 2.0 * dt * (x2[i - 1] - x1[tr - 1]);
        let pos1 = 2.0 * dt * p1[i - 1] / (1.0 + p1[i - 1] * p1[i - 1]).sqrt() + x1[i - 2];
        let pos2 = 2.0 * dt * p2[i - 1] / (1.0 + p2[i - 1] * p2[i - 1]).sqrt() + x2[i - 2];
        x1.push(pos1);
        x2.push(pos2);
        p1.push(mom1);
        p2.push(mom2);
    }
    (x1, p1)
}

fn thesis_run(model: Model, a: f64, dt: f64) -> Simulation {
    let params = Params {
        model,
        a,
        dt,
        method: Method::Thesis,
        ..Params::default()
    };
    Simulation::new(&params).expect("valid parameters")
}

#[test]
fn chapter_2_verlet_matches_the_appendix_bit_for_bit() {
    // a = 0.05 covers the quiet start, growth, light speed (tau ~ 40) and the erratic regime.
    for (a, steps) in [(0.05, 9_000), (0.01, 6_000), (0.001, 3_000)] {
        let dt = 0.005;
        let reference = verlet(a, dt, steps + 1);
        let mut sim = thesis_run(Model::Delayed, a, dt);
        for (n, &x) in reference.iter().enumerate().take(steps) {
            let s = sim.sample();
            assert_eq!(
                s.x1.to_bits(),
                x.to_bits(),
                "a = {a}, step {n}: {} vs {x}",
                s.x1
            );
            assert_eq!(s.x2, -s.x1);
            sim.step().expect("finite");
        }
    }
}

#[test]
fn chapter_3_momentum_verlet_matches_the_appendix_bit_for_bit() {
    // The thesis's figure 3.3 parameters: a = 0.5, dt = 0.001, 30 000 steps.
    let (a, dt, steps) = (0.5, 0.001, 30_000);
    let (xs, ps) = combo_verlet(a, dt, steps + 1);
    let mut sim = thesis_run(Model::Combined, a, dt);
    for n in 0..steps {
        let s = sim.sample();
        assert_eq!(
            s.x1.to_bits(),
            xs[n].to_bits(),
            "step {n}: {} vs {}",
            s.x1,
            xs[n]
        );
        assert_eq!(s.p1.to_bits(), ps[n].to_bits(), "step {n}");
        sim.step().expect("finite");
    }
}
