//! Where a run's energy sits at one instant: the kinetic energy of each mass and the energy held
//! by the spring, as a list of named parts (the page's energy bars draw it; docs/physics.md
//! §Energy split, and §Units for why these are energies in units of m c²).
//!
//! - Kinetic energy of a mass: γ − 1 with relativistic momentum (the energy above its rest
//!   energy), v²/2 for a Newtonian mass.
//! - The spring of the thesis's models: (x1 − x2)²/2 with the instantaneous extension between
//!   two masses, x²/2 for a spring fixed to a wall (§Delayed force, §Classical oscillator).
//! - The chain (§Model C) holds energy in its beads and segments too; a trace row does not
//!   record them, but it records the conserved total, so the spring's part is the total less
//!   the masses' kinetic energy.
//!
//! A new kind of spring (chapter 4) adds a [`PartKind`] and its arm in [`energy_parts`].

use crate::params::{Model, Params};
use crate::sample::Sample;
use crate::trace::{Column, Trace};

/// What one part of the energy is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PartKind {
    /// Kinetic energy of mass 1 or 2.
    Kinetic(u8),
    /// The energy the spring holds: elastic energy, and for a spring with a body (the chain)
    /// its beads' kinetic energy too.
    Spring,
}

impl PartKind {
    /// A short symbol for a bar's label: "K₁", "K₂", "U".
    pub fn symbol(self) -> &'static str {
        match self {
            PartKind::Kinetic(1) => "K₁",
            PartKind::Kinetic(_) => "K₂",
            PartKind::Spring => "U",
        }
    }

    /// What the part is, in words: "mass 1, kinetic".
    pub fn name(self) -> &'static str {
        match self {
            PartKind::Kinetic(1) => "mass 1, kinetic",
            PartKind::Kinetic(_) => "mass 2, kinetic",
            PartKind::Spring => "spring",
        }
    }
}

/// One part of the energy and its value (units of m c²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnergyPart {
    /// Which part.
    pub kind: PartKind,
    /// Its energy, ≥ 0 for every part defined here.
    pub value: f64,
}

/// The parts of a run's energy at one instant, masses first, then the spring.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EnergyParts {
    /// The parts, in the order the bars show them.
    pub parts: Vec<EnergyPart>,
}

impl EnergyParts {
    /// The sum of the parts.
    pub fn total(&self) -> f64 {
        self.parts.iter().map(|p| p.value).sum()
    }

    /// The value of one part, if the run has it.
    pub fn get(&self, kind: PartKind) -> Option<f64> {
        self.parts.iter().find(|p| p.kind == kind).map(|p| p.value)
    }
}

/// Kinetic energy of a unit mass with momentum `p`: γ − 1 = p²/(γ + 1) (written so that a slow
/// mass does not lose its energy to cancellation), or p²/2 when Newtonian (p = v).
pub fn kinetic(p: f64, relativistic: bool) -> f64 {
    if relativistic {
        let gamma = (1.0 + p * p).sqrt();
        p * p / (gamma + 1.0)
    } else {
        0.5 * p * p
    }
}

/// The kinetic energies of the masses (mass 2's for two-mass models) and the spring's energy
/// in state `s`, the one place they are computed.
fn values(params: &Params, s: &Sample) -> (f64, Option<f64>, f64) {
    let relativistic = params.model.is_relativistic();
    let k1 = kinetic(s.p1, relativistic);
    if !params.model.is_two_mass() {
        return (k1, None, 0.5 * s.x1 * s.x1);
    }
    let k2 = kinetic(s.p2, relativistic);
    let spring = match params.model {
        // The chain records its total (masses and spring); the spring holds the rest.
        Model::Chain => (s.energy - k1 - k2).max(0.0),
        // Model R: the spring's energy as if it were the stretch now, (x1 - x2)^2 / 2.
        _ => 0.5 * (s.x1 - s.x2).powi(2),
    };
    (k1, Some(k2), spring)
}

/// The energy parts of a run of `params` in state `s`.
pub fn energy_parts(params: &Params, s: &Sample) -> EnergyParts {
    let part = |kind, value| EnergyPart { kind, value };
    let (k1, k2, spring) = values(params, s);
    let mut parts = vec![part(PartKind::Kinetic(1), k1)];
    parts.extend(k2.map(|k2| part(PartKind::Kinetic(2), k2)));
    parts.push(part(PartKind::Spring, spring));
    EnergyParts { parts }
}

/// The spring's energy and the total in state `s`, as [`energy_parts`] gives them (the same
/// sums), without building the parts: for the plots of a whole recording, which read every
/// row (allocating the parts of each row was most of chapter 4's energy plot).
pub fn spring_and_total(params: &Params, s: &Sample) -> (f64, f64) {
    let (k1, k2, spring) = values(params, s);
    (spring, k2.map_or(k1, |k2| k1 + k2) + spring)
}

/// The sample recorded in row `row` of `trace` (the last row if `row` is past the end; the
/// default sample if the trace is empty).
pub fn sample_at_row(trace: &Trace, row: usize) -> Sample {
    let Some(last) = trace.len().checked_sub(1) else {
        return Sample::default();
    };
    let row = row.min(last);
    let at = |c: Column| trace.column(c)[row];
    Sample {
        tau: at(Column::Tau),
        x1: at(Column::X1),
        v1: at(Column::V1),
        p1: at(Column::P1),
        x2: at(Column::X2),
        v2: at(Column::V2),
        p2: at(Column::P2),
        r1: at(Column::R1),
        r2: at(Column::R2),
        energy: at(Column::Energy),
    }
}

/// The energy parts recorded in row `row` of a run's trace.
pub fn energy_parts_at(params: &Params, trace: &Trace, row: usize) -> EnergyParts {
    energy_parts(params, &sample_at_row(trace, row))
}

/// The largest total energy over the first `rows` rows of `trace` (0 for none): what the bars'
/// scale must hold.
pub fn largest_total(params: &Params, trace: &Trace, rows: usize) -> f64 {
    (0..rows.min(trace.len()))
        .map(|row| spring_and_total(params, &sample_at_row(trace, row)).1)
        .filter(|e| e.is_finite())
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinetic_energy_is_gamma_minus_one_without_cancellation() {
        // p = 3/4: gamma = 5/4 exactly, so gamma - 1 = 1/4.
        assert!((kinetic(0.75, true) - 0.25).abs() < 1e-16);
        // A slow mass: gamma - 1 = p²/2 - p⁴/8 + ..., so at p = 1e-9 it is 5e-19, not 0.
        let slow = kinetic(1e-9, true);
        assert!((slow / 5e-19 - 1.0).abs() < 1e-12, "{slow:e}");
        assert_eq!(kinetic(0.3, false), 0.5 * 0.09);
        assert_eq!(kinetic(-0.3, false), kinetic(0.3, false));
    }

    #[test]
    fn the_spring_and_the_total_are_those_of_the_parts() {
        for model in [
            Model::Classical,
            Model::Relativistic,
            Model::Delayed,
            Model::Combined,
            Model::Chain,
        ] {
            let params = Params {
                model,
                ..Params::default()
            };
            let s = Sample {
                x1: 0.3,
                p1: -0.7,
                x2: -0.2,
                p2: 1.9,
                energy: 2.5,
                ..Sample::default()
            };
            let parts = energy_parts(&params, &s);
            let spring = parts.get(PartKind::Spring).expect("a spring part");
            assert_eq!(
                spring_and_total(&params, &s),
                (spring, parts.total()),
                "{model:?}"
            );
            assert_eq!(parts.parts.len(), if model.is_two_mass() { 3 } else { 2 });
        }
    }

    #[test]
    fn sample_at_row_clamps_and_survives_an_empty_trace() {
        let mut trace = Trace::new(8);
        assert_eq!(sample_at_row(&trace, 3), Sample::default());
        for i in 0..3 {
            let tau = f64::from(i);
            trace.push(&Sample {
                tau,
                x1: 2.0 * tau,
                ..Sample::default()
            });
        }
        assert_eq!(sample_at_row(&trace, 1).x1, 2.0);
        assert_eq!(
            sample_at_row(&trace, 99).tau,
            2.0,
            "past the end: the last row"
        );
    }
}
