//! The reference period a run is measured against (the exact period where one exists, the
//! undelayed one for the delayed models at L = 0, model R's small-amplitude mode with a rest
//! length, the lowest mode's for the chain), and the amplitude a
//! conserved energy implies, at which that period is taken.

use super::chain_modes::lowest_frequency;
use super::delay_mode::constant_delay_root;
use super::exact::{
    classical_period, coupled_period, relativistic_period, rest_frame_lab_period,
    two_mass_relativistic_period, two_mass_rest_frame_lab_period,
};
use crate::params::{Model, Params, Stiffness};

/// The model's reference period and what it is, for amplitude `amp` (the current one for
/// models whose amplitude grows).
pub fn reference_period(params: &Params, amp: f64) -> (f64, &'static str) {
    let rest = params.stiffness == Stiffness::RestFrame;
    match params.model {
        Model::Classical => (classical_period(), "2π"),
        Model::Relativistic if rest => (rest_frame_lab_period(amp), "exact, rest-frame"),
        Model::Relativistic => (relativistic_period(amp), "exact T₁(a)"),
        // Model R (docs/physics.md §Model R): at a << L the delay is nearly L and the swing
        // goes as exp(s tau), s the root of s^2 + 1 + exp(-s L) = 0; its period is 2 pi / Im s.
        Model::Delayed if params.length > 0.0 => (
            std::f64::consts::TAU / constant_delay_root(params.length).im,
            "2π/ω, model R's mode at small a",
        ),
        Model::Delayed => (coupled_period(), "undelayed 2π/√2"),
        Model::Combined if rest => (
            two_mass_rest_frame_lab_period(amp),
            "no delay, at current A",
        ),
        Model::Combined => (two_mass_relativistic_period(amp), "T₂(A), current A"),
        Model::Chain => {
            let omega = params
                .chain()
                .map_or(f64::NAN, |c| lowest_frequency(c.length, c.beads));
            (
                std::f64::consts::TAU / omega,
                "2π/ω, the chain's lowest mode",
            )
        }
    }
}

/// The amplitude (largest |x|) the energy `energy` of a run of `params` implies, for the models
/// whose energy is conserved and has x alone at a turning point: classical E = p^2/2 + x^2/2,
/// relativistic H = sqrt(1 + p^2) + x^2/2, rest-frame stiffness E = (x^2 + p^2)/2 (the
/// proper-time circle). `None` for the others (the delayed models' energy grows; the chain
/// shares it with its spring) and for an energy no real amplitude has.
pub fn amplitude_from_energy(params: &Params, energy: f64) -> Option<f64> {
    let squared = match params.model {
        Model::Classical => 2.0 * energy,
        Model::Relativistic if params.stiffness == Stiffness::RestFrame => 2.0 * energy,
        // At a turning point p = 0, so gamma = 1.
        Model::Relativistic => 2.0 * (energy - 1.0),
        Model::Delayed | Model::Combined | Model::Chain => return None,
    };
    (squared.is_finite() && squared >= 0.0).then(|| squared.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Model R's reference is its own mode, not the undelayed 2π/√2: at L = 0.5 the root
    /// s = 0.209083520250806 + 1.32441341474968 i (docs/physics.md §Model R, computed
    /// independently) gives 2π/1.32441341474968; at L = 0 the thesis's model keeps 2π/√2.
    #[test]
    fn model_r_is_measured_against_its_own_mode() {
        let with = |length| Params {
            model: Model::Delayed,
            a: 0.01,
            length,
            ..Params::default()
        };
        let (period, what) = reference_period(&with(0.5), 0.01);
        assert!(
            (period - std::f64::consts::TAU / 1.324_413_414_749_68).abs() < 1e-12,
            "{period}"
        );
        assert!(what.contains("model R"), "{what}");
        let (period, what) = reference_period(&with(0.0), 0.01);
        assert_eq!((period, what), (coupled_period(), "undelayed 2π/√2"));
    }
    use crate::simulation::Simulation;

    /// The amplitude from the release energy against the largest |x| an independent accurate
    /// run reaches over two periods, for releases with and without a starting speed.
    #[test]
    fn the_energy_amplitude_is_the_largest_excursion_of_a_run() {
        for (model, stiffness) in [
            (Model::Classical, Stiffness::Plain),
            (Model::Relativistic, Stiffness::Plain),
            (Model::Relativistic, Stiffness::RestFrame),
        ] {
            for (a, v1) in [(0.7, 0.0), (1.3, 0.6)] {
                let params = Params {
                    model,
                    stiffness,
                    a,
                    v1,
                    dt: 1e-4,
                    ..Params::default()
                };
                let mut sim = Simulation::new(&params).expect("valid");
                let amp = amplitude_from_energy(&params, sim.sample().energy).expect("conserved");
                let mut widest: f64 = 0.0;
                for _ in 0..200_000 {
                    sim.step().expect("finite");
                    widest = widest.max(sim.sample().x1.abs());
                }
                // The step brackets the turning point: |x| there is short of it by O(v dt)
                // at most, here O(dt^2) since v = 0 at the turning point.
                assert!(
                    (amp - widest).abs() < 1e-6,
                    "{model:?} {stiffness:?} {a} {v1}: {amp} vs {widest}"
                );
                if v1 == 0.0 {
                    assert!((amp - a).abs() < 1e-12, "from rest the amplitude is a");
                }
            }
        }
    }

    /// Against the values of docs/physics.md §Relativistic oscillator and §Delayed force, and
    /// the quadrature (an independent computation) for the two-mass law at A = 0.5.
    #[test]
    fn each_model_is_measured_against_its_own_period() {
        let of = |model, stiffness, amp: f64| {
            let p = Params {
                model,
                stiffness,
                ..Params::default()
            };
            reference_period(&p, amp).0
        };
        let tau = std::f64::consts::TAU;
        assert!((of(Model::Classical, Stiffness::Plain, 3.0) - tau).abs() < 1e-15);
        assert!((of(Model::Relativistic, Stiffness::Plain, 1.0) - 7.380_684_549_44).abs() < 1e-10);
        assert!((of(Model::Relativistic, Stiffness::Plain, 1.7) - 9.136_573_517_04).abs() < 1e-10);
        assert!((of(Model::Delayed, Stiffness::Plain, 0.3) - tau / 2f64.sqrt()).abs() < 1e-15);
        let t2 = crate::analysis::exact::relativistic_period_quadrature(0.5 * 2f64.sqrt(), 96);
        let t2 = t2 / 2f64.sqrt();
        assert!((of(Model::Combined, Stiffness::Plain, 0.5) - t2).abs() < 1e-13);
        // Rest frame, one mass, small amplitude: 2 pi (1 + a^2/4) to O(a^4).
        let small = of(Model::Relativistic, Stiffness::RestFrame, 0.01);
        assert!((small - tau * (1.0 + 0.25e-4)).abs() < 1e-8, "{small}");
    }

    #[test]
    fn models_whose_energy_moves_have_no_energy_amplitude() {
        for model in [Model::Delayed, Model::Combined] {
            let p = Params {
                model,
                ..Params::default()
            };
            assert_eq!(amplitude_from_energy(&p, 1.0), None);
        }
        let relativistic = Params::default();
        assert_eq!(
            amplitude_from_energy(&relativistic, 0.5),
            None,
            "below the rest energy"
        );
        assert_eq!(amplitude_from_energy(&relativistic, f64::NAN), None);
    }
}
