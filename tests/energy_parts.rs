#![cfg(not(target_arch = "wasm32"))]
//! The energy split behind the page's energy bars (`analysis::energy_parts`) against exact
//! values: the classical oscillator's a²/2 cos²τ and a²/2 sin²τ, the relativistic H − 1 kept by
//! leapfrog, chapter 2's growth against the growth law, chapter 3's total against the model's
//! own energy less the rest energies, and the chain's spring part against the chain's own split.

use relativistic_springs::analysis::energy_parts::{
    energy_parts, energy_parts_at, largest_total, PartKind,
};
use relativistic_springs::analysis::growth::growth_amplitude;
use relativistic_springs::experiment::{Recording, Run, RunSpec};
use relativistic_springs::models::chain::Chain;
use relativistic_springs::{Model, Params, Sample, Simulation, Stiffness};

fn params(model: Model, a: f64, dt: f64) -> Params {
    Params {
        model,
        a,
        dt,
        ..Params::default()
    }
}

fn run(p: Params, steps: u64) -> Run {
    let mut run = Run::new(RunSpec::new(p, "run"), Recording::bounded(1 << 16)).expect("valid");
    run.advance(steps);
    run
}

#[test]
fn the_classical_split_is_a_squared_over_two_cos_squared_and_sin_squared() {
    let (a, p) = (1.2, params(Model::Classical, 1.2, 1e-3));
    // The exact state x = a cos τ, v = −a sin τ: the split to rounding.
    for tau in [0.0, 0.4, 1.3, 2.9, 5.0] {
        let (x, v) = (a * f64::cos(tau), -a * f64::sin(tau));
        let s = Sample {
            tau,
            x1: x,
            v1: v,
            p1: v,
            ..Sample::default()
        };
        let e = energy_parts(&p, &s);
        let kinetic = e.get(PartKind::Kinetic(1)).expect("a mass");
        let spring = e.get(PartKind::Spring).expect("a spring");
        assert!(
            (kinetic - a * a / 2.0 * tau.sin().powi(2)).abs() < 1e-15,
            "K at {tau}"
        );
        assert!(
            (spring - a * a / 2.0 * tau.cos().powi(2)).abs() < 1e-15,
            "U at {tau}"
        );
        assert!((e.total() - a * a / 2.0).abs() < 1e-15);
        assert_eq!(
            e.get(PartKind::Kinetic(2)),
            None,
            "one mass on a wall spring"
        );
    }
    // A leapfrog run at dt = 1e-3: its phase error after τ = 10 is about τ dt²/24 ≈ 4e-7, so the
    // split follows the exact one to 1e-6.
    let r = run(p.clone(), 10_000);
    let taus = r
        .trace()
        .column(relativistic_springs::trace::Column::Tau)
        .to_vec();
    for row in (0..taus.len()).step_by(997) {
        let e = energy_parts_at(&p, r.trace(), row);
        let want = a * a / 2.0 * taus[row].sin().powi(2);
        let got = e.get(PartKind::Kinetic(1)).expect("a mass");
        assert!(
            (got - want).abs() < 1e-6,
            "K at τ = {}: {got} against {want}",
            taus[row]
        );
    }
}

#[test]
#[allow(clippy::needless_range_loop)] // the row indexes both the trace and the energy column
fn the_relativistic_split_adds_up_to_h_minus_one_and_stays() {
    let p = params(Model::Relativistic, 1.0, 0.01);
    let r = run(p.clone(), 3000);
    let energy = r
        .trace()
        .column(relativistic_springs::trace::Column::Energy);
    let release = energy_parts_at(&p, r.trace(), 0);
    // At release the mass is at rest: everything is in the spring, a²/2.
    assert_eq!(release.get(PartKind::Kinetic(1)), Some(0.0));
    assert!((release.total() - 0.5).abs() < 1e-15);
    for row in 0..r.trace().len() {
        let e = energy_parts_at(&p, r.trace(), row);
        // γ − 1 + x²/2 is the Hamiltonian γ + x²/2 less the rest energy.
        assert!((e.total() - (energy[row] - 1.0)).abs() < 1e-13, "row {row}");
        // Leapfrog keeps H to about 1e-5 at dt = 0.01: chapter 1's total visibly stays.
        assert!(
            (e.total() / release.total() - 1.0).abs() < 1e-4,
            "row {row}"
        );
    }
    assert!((largest_total(&p, r.trace(), r.trace().len()) - 0.5).abs() < 1e-4);
}

#[test]
fn chapter_two_total_grows_as_the_growth_law_says() {
    // Symmetric release from rest at a = 0.05: at release the spring holds (2a)²/2 = 2a².
    let (a, p) = (0.05, params(Model::Delayed, 0.05, 0.005));
    let r = run(p.clone(), 8000); // τ = 40, before light speed (near τ = 48.5)
    let release = energy_parts_at(&p, r.trace(), 0);
    assert!((release.total() - 2.0 * a * a).abs() < 1e-15);
    let taus = r.trace().column(relativistic_springs::trace::Column::Tau);
    let grown_at = |tau: f64| {
        let row = taus.partition_point(|&t| t < tau - 1e-9);
        let now = energy_parts_at(&p, r.trace(), row);
        // Mirror symmetry: both masses carry the same kinetic energy.
        let (k1, k2) = (now.get(PartKind::Kinetic(1)), now.get(PartKind::Kinetic(2)));
        assert!(
            (k1.unwrap_or(0.0) - k2.unwrap_or(1.0)).abs() < 1e-12,
            "τ = {tau}"
        );
        now.total() / release.total()
    };
    // The undelayed energy of the pair swinging with amplitude A is 2A², so the total grows as
    // (A/a)². The first-order growth law gives A(τ) to better than 2 % while A < 2a (measured
    // 0.5 % at τ = 10, 1.2 % at τ = 20); by τ = 40 (A ≈ 6a) it overshoots, but the total has
    // grown by more than a decade, which is what puts the bars on a log axis.
    for tau in [10.0, 20.0] {
        let (grown, law) = (grown_at(tau), (growth_amplitude(a, tau) / a).powi(2));
        assert!(
            (grown / law - 1.0).abs() < 0.02,
            "τ = {tau}: ×{grown} against ×{law}"
        );
    }
    assert!(grown_at(40.0) > 20.0, "×{}", grown_at(40.0));
}

#[test]
fn chapter_three_total_is_the_model_energy_less_the_rest_energies() {
    for stiffness in [Stiffness::Plain, Stiffness::RestFrame] {
        let p = Params {
            stiffness,
            ..params(Model::Combined, 0.5, 0.002)
        };
        let r = run(p.clone(), 5000);
        let energy = r
            .trace()
            .column(relativistic_springs::trace::Column::Energy);
        for row in (0..r.trace().len()).step_by(101) {
            let e = energy_parts_at(&p, r.trace(), row);
            assert!(
                (e.total() - (energy[row] - 2.0)).abs() < 1e-12,
                "{stiffness:?} row {row}"
            );
            assert!(e.parts.iter().all(|part| part.value >= 0.0));
        }
    }
}

#[test]
fn the_chain_spring_part_is_its_beads_and_segments() {
    let (length, beads) = (0.5, 64);
    let dt = 0.25 * Chain { length, beads }.stability_limit();
    let p = Params {
        length,
        beads: Some(beads),
        ..params(Model::Chain, 0.01, dt)
    };
    let mut sim = Simulation::new(&p).expect("valid");
    for _ in 0..5000 {
        sim.step().expect("finite");
    }
    let split = sim.energy_split().expect("the chain splits its energy");
    let e = energy_parts(&p, &sim.sample());
    let masses =
        e.get(PartKind::Kinetic(1)).unwrap_or(0.0) + e.get(PartKind::Kinetic(2)).unwrap_or(0.0);
    assert!(
        (masses - split.masses).abs() < 1e-15,
        "{masses} against {}",
        split.masses
    );
    let spring = e.get(PartKind::Spring).unwrap_or(0.0);
    assert!((spring - split.spring).abs() < 1e-15 * split.total().max(1.0));
    assert!(
        spring > 0.0 && masses > 0.0,
        "energy in both at this instant"
    );
}
