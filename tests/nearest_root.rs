#![cfg(not(target_arch = "wasm32"))]
//! The retarded time: on the fixed grid from any guess and past light speed; past light speed
//! on the adaptive method's dense history, the root nearest the present checked against a
//! brute-force scan of the same interpolant, and model R's run past light speed converging as
//! the tolerance falls.
//!
//! The bug these pin: the backward search strode at least a 64th of the *mean* step, and the
//! adaptive steps are uneven (0.15 where the path is smooth, 10^-4 where the masses meet), so
//! it strode over roots near the present; the run then read the news from the wrong moment,
//! its force flickered between roots, and the adaptive steps shrank in bursts (2 s of CPU to
//! tau = 100 at L = 0.5, 0.1 s now), and its results moved with the tolerance by 2e-4.

use relativistic_springs::dense_history::{DenseHistory, Segment};
use relativistic_springs::history::History;
use relativistic_springs::retarded::{nearest_root, retarded_time, Past};
use relativistic_springs::{Method, Model, Params, Simulation};

/// A path faster than light (speed up to 3.3): x = 2.5 sin(1.3 s) + 0.3 sin(7 s), and its
/// velocity.
fn path(s: f64) -> (f64, f64) {
    (
        2.5 * (1.3 * s).sin() + 0.3 * (7.0 * s).sin(),
        3.25 * (1.3 * s).cos() + 2.1 * (7.0 * s).cos(),
    )
}

/// The path stored as uneven quartic steps, long ones with bursts of short ones as the
/// adaptive method takes them; each quartic matches the position and velocity at both ends
/// and the position half way, so the stored path is continuous as the method's is.
fn history(until: f64) -> DenseHistory {
    let mut hist = DenseHistory::new(path(0.0).0, 0.0);
    let (mut t, mut k) = (0.0, 0u64);
    while t < until {
        let h = if (k / 40) % 3 == 2 { 1e-3 } else { 0.15 };
        let ((x0, v0), (x1, v1), (xm, _)) = (path(t), path(t + h), path(t + h / 2.0));
        let (c0, c1) = (x0, v0 * h);
        let (a, b, m) = (x1 - c0 - c1, v1 * h - c1, xm - c0 - c1 / 2.0);
        let c4 = 2.0 * b - 8.0 * a + 16.0 * m;
        let c3 = b - 2.0 * a - 2.0 * c4;
        let c2 = a - c3 - c4;
        assert!(hist.push(Segment::new(t, h, [c0, c1, c2, c3, c4])));
        t += h;
        k += 1;
    }
    hist
}

/// g(s) = t - s - |x_test - x(s)| on the stored interpolant.
fn g(hist: &DenseHistory, t: f64, x_test: f64, s: f64) -> f64 {
    t - s - (x_test - hist.eval(s).x).abs()
}

/// For test points (t, x_test) over a stretch of the path, the root found satisfies
/// t - r = |x_test - x(r)| to 1e-12 and no point of a scan 2e-5 apart from r to t has g >= 0.
/// The old search (least stride: the mean step over 64, about 1.2e-3 here) failed this.
#[test]
fn past_light_speed_the_search_finds_the_root_nearest_the_present() {
    let hist = history(40.0);
    assert!(hist.max_abs_v() > 3.0, "the source passes light speed");
    let mut checked = 0;
    for i in 0..60 {
        let t = 20.0 + 0.3137 * i as f64;
        for x_test in [-2.9, -1.2, -0.31, 0.0, 0.47, 1.9, 2.75] {
            let root = nearest_root(&hist, t, x_test);
            assert!(
                g(&hist, t, x_test, root.r).abs() < 1e-12,
                "t {t} x {x_test}: residual {}",
                g(&hist, t, x_test, root.r)
            );
            let n = ((t - root.r) / 2e-5).ceil() as usize;
            for k in 0..n {
                let s = t - (t - root.r) * k as f64 / n as f64;
                assert!(
                    g(&hist, t, x_test, s) < 0.0,
                    "t {t} x {x_test}: a root at {s}, nearer the present than {}",
                    root.r
                );
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 420);
}

/// x1 of model R (L = 0.5, a = 0.01, adaptive) at tau = 30, past light speed (tau = 22.4).
fn x1_at_30(tol: f64) -> f64 {
    let p = Params {
        model: Model::Delayed,
        length: 0.5,
        a: 0.01,
        dt: 0.001,
        method: Method::Adaptive,
        tol: Some(tol),
        ..Params::default()
    };
    let mut sim = Simulation::new(&p).expect("valid");
    while sim.tau() < 30.0 {
        sim.step().expect("finite");
    }
    sim.sample_at(30.0).expect("inside the last step").x1
}

/// Past light speed the model is unphysical but still a well-posed computation with the root
/// nearest the present: halving the error per step a hundredfold moves the answer by as
/// little. Measured: 3.27215293 at tol 1e-10 and 3.27215291 at 1e-12 (1.8e-8 apart); with the
/// old search 3.2725087 and 3.2723150, 1.9e-4 apart.
#[test]
fn model_r_past_light_speed_converges_as_the_tolerance_falls() {
    let (coarse, fine) = (x1_at_30(1e-10), x1_at_30(1e-12));
    assert!(
        (coarse - fine).abs() < 1e-7,
        "x1(30): {coarse} at tol 1e-10, {fine} at 1e-12"
    );
}

fn oscillating_source(h: f64, n: u64, amp: f64) -> History {
    let mut hist = History::new(h, -amp, 0.0);
    for k in 1..=n {
        let s = k as f64 * h;
        hist.push(-amp * s.cos(), amp * s.sin()).expect("room");
    }
    hist
}

/// On the fixed grid, from any guess, below light speed.
#[test]
fn solves_to_machine_precision_from_any_guess() {
    let hist = oscillating_source(0.01, 2000, 0.4);
    let (t, x) = (15.0, 0.3);
    let exact = {
        // Independent: bisection on the exact source x = -0.4 cos s.
        let f = |s: f64| t - s - (x + 0.4 * s.cos()).abs();
        let (mut lo, mut hi) = (t - 2.0, t);
        for _ in 0..200 {
            let m = 0.5 * (lo + hi);
            if f(m) > 0.0 {
                lo = m
            } else {
                hi = m
            }
        }
        lo
    };
    for guess in [exact, exact + 1e-6, exact - 0.3, t, 0.0, f64::NAN] {
        let root = retarded_time(&hist, t, x, guess);
        let g = t - root.r - (x - root.source.x).abs();
        assert!(g.abs() < 1e-14, "guess {guess}: residual {g}");
        // The interpolant differs from the cosine by O(h^4).
        assert!((root.r - exact).abs() < 1e-8, "{} vs {exact}", root.r);
    }
}

/// On the fixed grid, past light speed.
#[test]
fn takes_the_root_nearest_the_present_past_light_speed() {
    // A source that moved at speed 3 for a while: g has several roots; take the largest.
    let h = 0.001;
    let mut hist = History::new(h, 0.0, 0.0);
    let path = |s: f64| {
        if s < 1.0 {
            3.0 * s
        } else {
            3.0 - 3.0 * (s - 1.0)
        }
    };
    let speed = |s: f64| if s < 1.0 { 3.0 } else { -3.0 };
    for k in 1..=1900u64 {
        let s = k as f64 * h;
        hist.push(path(s), speed(s)).expect("room");
    }
    let (t, x) = (1.9, 1.5);
    let root = retarded_time(&hist, t, x, 0.2);
    let g = |s: f64| t - s - (x - path(s)).abs();
    assert!(g(root.r).abs() < 1e-9, "{}", g(root.r));
    // No other root between it and the present.
    let mut s = root.r + 1e-4;
    while s < t {
        assert!(g(s) < 0.0, "root nearer the present at {s}");
        s += 1e-4;
    }
}
