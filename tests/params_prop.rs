#![cfg(not(target_arch = "wasm32"))]
//! Random parameters thrown at every model and method: nothing panics; either the parameters
//! are refused with one clear line, or a few hundred steps run with finite values (a runaway
//! may stop the run, again with a clean error).

use proptest::prelude::*;
use relativistic_springs::models::chain::Chain;
use relativistic_springs::{Method, Model, Params, Simulation, SpringsError, Stiffness};

fn any_number(typical: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -typical..typical,
        1 => Just(0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => -1e6..1e6,
        1 => prop::num::f64::ANY,
    ]
}

fn any_params() -> impl Strategy<Value = Params> {
    (
        prop::sample::select(Model::ALL.to_vec()),
        prop::sample::select(Stiffness::ALL.to_vec()),
        prop::sample::select(Method::ALL.to_vec()),
        any_number(25.0),
        any_number(1.2),
        prop::option::of(any_number(25.0)),
        any_number(1.2),
        prop_oneof![3 => 1e-5..0.12, 1 => any_number(1.0)],
        prop_oneof![2 => Just(0.0), 2 => 0.0..2.0, 1 => any_number(25.0)],
        prop::option::of(prop_oneof![0usize..1100, Just(usize::MAX)]),
    )
        .prop_map(
            |(model, stiffness, method, a, v1, x2, v2, dt, length, beads)| Params {
                model,
                stiffness,
                a,
                v1,
                x2,
                v2,
                dt,
                method,
                length,
                beads,
                tol: None,
            },
        )
}

fn finite(s: &relativistic_springs::Sample) -> bool {
    [
        s.tau, s.x1, s.v1, s.p1, s.x2, s.v2, s.p2, s.r1, s.r2, s.energy,
    ]
    .iter()
    .all(|v| v.is_finite())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn random_parameters_are_refused_cleanly_or_run_finite(p in any_params()) {
        match Simulation::new(&p) {
            Err(e) => {
                let msg = e.to_string();
                prop_assert!(!msg.is_empty() && !msg.contains('\n'), "{msg}");
                let named = matches!(e, SpringsError::InvalidParam { .. }
                    | SpringsError::NothingMoves { .. }
                    | SpringsError::UnsupportedMethod { .. });
                prop_assert!(named, "{e:?}");
            }
            Ok(mut sim) => {
                prop_assert!(p.validate().is_ok());
                prop_assert!(finite(&sim.sample()));
                for _ in 0..300 {
                    match sim.step() {
                        Ok(()) => prop_assert!(finite(&sim.sample()), "{:?}", sim.sample()),
                        Err(e) => {
                            let runaway = matches!(e, SpringsError::NonFinite { .. }
                                | SpringsError::HistoryOverflow { .. });
                            prop_assert!(runaway, "{e:?}");
                            break;
                        }
                    }
                }
                if p.model.is_relativistic() {
                    prop_assert!(sim.max_speed() < 1.0);
                }
            }
        }
    }
}

fn valid_params() -> impl Strategy<Value = Params> {
    (
        prop::sample::select(Model::ALL.to_vec()),
        prop::sample::select(Stiffness::ALL.to_vec()),
        prop::sample::select(Method::ALL.to_vec()),
        -20.0..20.0f64,
        -0.999..0.999f64,
        prop::option::of(-20.0..20.0f64),
        -0.999..0.999f64,
        1e-5..0.1f64,
        (0.05..2.0f64, 1usize..=1024, 0.01..1.0f64),
    )
        .prop_map(|(model, stiffness, method, a, v1, x2, v2, dt, body)| {
            let two = model.is_two_mass();
            let (length, beads, dt) = match model {
                // The chain's step is in range up to the largest step it allows: the
                // stability limit rounded down to the digits its message prints, so a fraction
                // of the unrounded limit can be refused.
                Model::Chain => {
                    let (length, beads, fraction) = body;
                    (
                        length,
                        Some(beads),
                        chain_dt(&Chain { length, beads }, fraction),
                    )
                }
                Model::Delayed | Model::Combined if method != Method::Thesis => (body.0, None, dt),
                _ => (0.0, None, dt),
            };
            Params {
                model,
                stiffness,
                a,
                v1,
                x2: if two { x2 } else { None },
                v2: if two { v2 } else { 0.0 },
                dt,
                method,
                length,
                beads,
                tol: None,
            }
        })
        // Shrinking a failure sends a, x2, v1 and v2 to 0, the release that never moves, which
        // validation rightly refuses; without this the refusal would hide the real failure.
        .prop_filter("the release must move", moves)
}

/// Whether the release moves at all: the spring stretched or a mass given a speed.
fn moves(p: &Params) -> bool {
    p.a != p.release_x2() || p.v1 != 0.0 || p.v2 != 0.0
}

/// The chain's step for a `fraction` in [0.01, 1) of the largest step it allows (a long spring
/// of few beads may allow more than the largest dt of any run).
fn chain_dt(chain: &Chain, fraction: f64) -> f64 {
    (fraction * chain.largest_step()).clamp(1e-5, 0.1)
}

/// The generator's extremes for the chain are in range: fractions at both ends of their range,
/// at the shortest and longest rest lengths and the fewest and most beads. (A fraction of the
/// unrounded stability limit near 1 was refused, about once in 10^4 chain cases.)
#[test]
fn the_chain_steps_the_generator_draws_are_allowed() {
    let top = 1.0 - f64::EPSILON / 2.0;
    for (length, beads) in [(0.05, 1), (0.05, 1024), (2.0, 1), (2.0, 1024), (0.7, 37)] {
        let chain = Chain { length, beads };
        for dt in [chain_dt(&chain, top), chain_dt(&chain, 0.01)] {
            let p = Params {
                model: Model::Chain,
                a: 0.5,
                dt,
                length,
                beads: Some(beads),
                ..Params::default()
            };
            assert!(
                p.validate().is_ok(),
                "L = {length}, N = {beads}, dt = {dt}: {:?}",
                p.validate()
            );
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// In-range parameters: every model accepts them with its own methods and runs 300 steps;
    /// only the Newtonian models may run away (a clean NonFinite or HistoryOverflow error).
    #[test]
    fn in_range_parameters_run(p in valid_params()) {
        let allowed = p.resolved_method().is_ok();
        match Simulation::new(&p) {
            Err(e) => prop_assert!(!allowed, "{e}"),
            Ok(mut sim) => {
                for _ in 0..300 {
                    match sim.step() {
                        Ok(()) => prop_assert!(finite(&sim.sample()), "{:?}", sim.sample()),
                        Err(e) => {
                            prop_assert!(!p.model.is_relativistic(), "{p:?}: {e}");
                            break;
                        }
                    }
                }
            }
        }
    }
}
