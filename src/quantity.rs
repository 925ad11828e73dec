//! The quantities a graph may put on either axis: the columns of a run's CSV, named as its
//! header names them (the list is the CSV writer's, [`crate::csv::sample_columns`]), and three
//! read off them: each mass's delay τ − r (how old the news it feels is) and the separation
//! x₁ − x₂ of the masses (see docs/physics.md on the retarded time).

use std::borrow::Cow;

use crate::csv::{sample_columns, CHAIN_COLUMNS};
use crate::params::Model;
use crate::trace::{Column, Trace};

/// One quantity of a run: a recorded column, or one computed row by row from them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// A column of the trace and of the CSV.
    Column(Column),
    /// Mass 1's delay τ − r₁.
    Delay1,
    /// Mass 2's delay τ − r₂.
    Delay2,
    /// The signed separation x₁ − x₂ (negative once the masses have passed each other).
    Separation,
}

impl Quantity {
    /// Its name: the CSV's header for a column (`tau`, `x1`, `energy`, ...), else `delay1`,
    /// `delay2` or `separation`.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Column(c) => c.as_str(),
            Quantity::Delay1 => "delay1",
            Quantity::Delay2 => "delay2",
            Quantity::Separation => "separation",
        }
    }

    /// The quantities a run of `model` has, in CSV order, then those read off its columns: the
    /// delays where the force is retarded, the separation where there are two masses.
    pub fn offered(model: Model) -> Vec<Quantity> {
        let columns = if model == Model::Chain {
            CHAIN_COLUMNS
        } else {
            sample_columns(model.is_two_mass())
        };
        let mut out = Vec::with_capacity(columns.len() + 3);
        for &c in columns {
            out.push(Quantity::Column(c));
        }
        if model.is_retarded() {
            out.push(Quantity::Delay1);
            out.push(Quantity::Delay2);
        }
        if model.is_two_mass() {
            out.push(Quantity::Separation);
        }
        out
    }

    /// The quantity of `model` called `name`, if that model has it.
    pub fn named(model: Model, name: &str) -> Option<Quantity> {
        Quantity::offered(model)
            .into_iter()
            .find(|q| q.name() == name)
    }

    /// Its values in rows `from..to` of `trace` (clamped to the rows recorded): the column
    /// itself, or the rows computed from the columns.
    pub fn values(self, trace: &Trace, from: usize, to: usize) -> Cow<'_, [f64]> {
        let to = to.min(trace.len());
        let from = from.min(to);
        let col = |c: Column| &trace.column(c)[from..to];
        let difference = |a: Column, b: Column| -> Cow<'_, [f64]> {
            Cow::Owned(col(a).iter().zip(col(b)).map(|(p, q)| p - q).collect())
        };
        match self {
            Quantity::Column(c) => Cow::Borrowed(col(c)),
            Quantity::Delay1 => difference(Column::Tau, Column::R1),
            Quantity::Delay2 => difference(Column::Tau, Column::R2),
            Quantity::Separation => difference(Column::X1, Column::X2),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Params;
    use crate::simulation::Simulation;

    #[test]
    fn the_names_are_the_csv_headers_then_the_derived_ones() {
        let names = |m| -> Vec<&str> { Quantity::offered(m).iter().map(|q| q.name()).collect() };
        assert_eq!(names(Model::Classical), ["tau", "x1", "v1", "p1", "energy"]);
        assert_eq!(
            names(Model::Combined),
            [
                "tau",
                "x1",
                "v1",
                "p1",
                "energy",
                "x2",
                "v2",
                "p2",
                "r1",
                "r2",
                "delay1",
                "delay2",
                "separation"
            ]
        );
        // The chain's forces are local: no retarded times, so no delays.
        assert_eq!(
            names(Model::Chain),
            [
                "tau",
                "x1",
                "v1",
                "p1",
                "energy",
                "x2",
                "v2",
                "p2",
                "separation"
            ]
        );
        assert_eq!(
            Quantity::named(Model::Delayed, "delay2"),
            Some(Quantity::Delay2)
        );
        assert_eq!(Quantity::named(Model::Relativistic, "x2"), None);
        assert_eq!(Quantity::named(Model::Delayed, "E"), None);
    }

    #[test]
    fn derived_values_are_the_differences_of_the_recorded_columns() {
        let params = Params {
            model: Model::Delayed,
            a: 0.05,
            dt: 0.01,
            ..Params::default()
        };
        let mut sim = Simulation::new(&params).expect("valid");
        let mut trace = Trace::new(1024);
        trace.push(&sim.sample());
        for _ in 0..500 {
            sim.step().expect("a step");
            trace.push(&sim.sample());
        }
        let t = &trace;
        let (tau, r1, x1, x2) = (
            t.column(Column::Tau),
            t.column(Column::R1),
            t.column(Column::X1),
            t.column(Column::X2),
        );
        let delay = Quantity::Delay1.values(t, 100, 400);
        assert_eq!(delay.len(), 300);
        for (k, d) in delay.iter().enumerate() {
            assert_eq!(*d, tau[100 + k] - r1[100 + k]);
        }
        // Late in the run mass 1 feels mass 2 as it was about 2a ago (light crosses 2a).
        let late = delay[delay.len() - 1];
        assert!(late > 0.05 && late < 0.15, "delay {late}");
        let sep = Quantity::Separation.values(t, 0, usize::MAX);
        assert_eq!(sep.len(), t.len());
        assert_eq!(sep[7], x1[7] - x2[7]);
        let p1 = Quantity::Column(Column::P1).values(t, 10, 20);
        assert!(matches!(p1, Cow::Borrowed(_)));
        assert_eq!(&*p1, &t.column(Column::P1)[10..20]);
        assert!(Quantity::Delay2.values(t, 50, 10).is_empty());
    }
}
