//! Either two-mass model with a retarded force, chosen at run time: each two-mass engine is
//! then compiled once instead of once per model, which keeps the page's WebAssembly small.

use super::{Combined, Delayed, TwoMass};

/// The delayed (Newtonian) or the combined (relativistic) model.
#[derive(Debug, Clone, Copy)]
pub enum TwoMassModel {
    /// Model 2, Newtonian momentum.
    Delayed(Delayed),
    /// Model 3, relativistic momentum with either stiffness.
    Combined(Combined),
}

impl TwoMass for TwoMassModel {
    #[inline]
    fn velocity(&self, p: f64) -> f64 {
        match self {
            TwoMassModel::Delayed(m) => m.velocity(p),
            TwoMassModel::Combined(m) => m.velocity(p),
        }
    }
    #[inline]
    fn displacement(&self, p: f64, dt: f64) -> f64 {
        match self {
            TwoMassModel::Delayed(m) => m.displacement(p, dt),
            TwoMassModel::Combined(m) => m.displacement(p, dt),
        }
    }
    #[inline]
    fn force(&self, x: f64, p: f64, source_retarded: f64) -> f64 {
        match self {
            TwoMassModel::Delayed(m) => m.force(x, p, source_retarded),
            TwoMassModel::Combined(m) => m.force(x, p, source_retarded),
        }
    }
    fn momentum(&self, v: f64) -> f64 {
        match self {
            TwoMassModel::Delayed(m) => m.momentum(v),
            TwoMassModel::Combined(m) => m.momentum(v),
        }
    }
    fn energy(&self, x1: f64, p1: f64, x2: f64, p2: f64) -> f64 {
        match self {
            TwoMassModel::Delayed(m) => m.energy(x1, p1, x2, p2),
            TwoMassModel::Combined(m) => m.energy(x1, p1, x2, p2),
        }
    }
    #[inline]
    fn speed_deficit(&self, p: f64) -> f64 {
        match self {
            TwoMassModel::Delayed(m) => m.speed_deficit(p),
            TwoMassModel::Combined(m) => m.speed_deficit(p),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Stiffness;

    #[test]
    fn forwards_every_method_to_its_model() {
        let combined = Combined {
            stiffness: Stiffness::RestFrame,
        };
        let either = TwoMassModel::Combined(combined);
        for p in [0.0, 0.3, -2.0, 3e7] {
            assert_eq!(either.velocity(p), combined.velocity(p));
            assert_eq!(either.displacement(p, 0.01), combined.displacement(p, 0.01));
            assert_eq!(either.force(0.2, p, -0.1), combined.force(0.2, p, -0.1));
            assert_eq!(either.speed_deficit(p), combined.speed_deficit(p));
            assert_eq!(either.momentum(0.5), combined.momentum(0.5));
            assert_eq!(
                either.energy(0.1, p, -0.2, 0.4),
                combined.energy(0.1, p, -0.2, 0.4)
            );
        }
        let delayed = TwoMassModel::Delayed(Delayed);
        assert_eq!(delayed.velocity(1.5), 1.5);
        assert_eq!(delayed.speed_deficit(1.5), -0.5);
    }
}
