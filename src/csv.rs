//! CSV output, shared by `springs simulate` and the page's export: a header naming the columns
//! and rows of numbers at full precision.
//!
//! Numbers are written with Rust's shortest round-trip formatting (`{:?}`), so parsing a field
//! back gives exactly the `f64` the core computed, with no trailing noise digits.

use crate::sample::Sample;
use crate::trace::{Column, Trace};
use std::io::{self, Write};
use std::ops::Range;

/// The columns of the one-mass models' CSV.
const ONE_MASS: &[Column] = &[
    Column::Tau,
    Column::X1,
    Column::V1,
    Column::P1,
    Column::Energy,
];

/// The columns of the two-mass models' CSV: the retarded times last.
const TWO_MASS: &[Column] = &[
    Column::Tau,
    Column::X1,
    Column::V1,
    Column::P1,
    Column::Energy,
    Column::X2,
    Column::V2,
    Column::P2,
    Column::R1,
    Column::R2,
];

/// The columns `simulate` writes: `tau,x1,v1,p1,energy`, and for two-mass models also
/// `x2,v2,p2,r1,r2` (positions, velocities, momenta of mass 2 and both retarded times).
pub fn sample_columns(two_mass: bool) -> &'static [Column] {
    if two_mass {
        TWO_MASS
    } else {
        ONE_MASS
    }
}

/// The sample columns of the chain's CSV, before the [`ENERGY_SPLIT`] ones: the two-mass
/// columns without the retarded times (its forces are local).
pub const CHAIN_COLUMNS: &[Column] = TWO_MASS.split_at(TWO_MASS.len() - 2).0;

/// The chain's last two columns: the masses' kinetic energy, and the spring's (beads' kinetic
/// plus segments' elastic); `energy` is their sum.
pub const ENERGY_SPLIT: [&str; 2] = ["masses_energy", "spring_energy"];

/// Writes a header line from column names.
pub fn write_header(out: &mut dyn Write, names: &[&str]) -> io::Result<()> {
    writeln!(out, "{}", names.join(","))
}

/// Writes one row of numbers at full precision.
pub fn write_row(out: &mut dyn Write, values: &[f64]) -> io::Result<()> {
    for (i, v) in values.iter().enumerate() {
        if i > 0 {
            out.write_all(b",")?;
        }
        write!(out, "{v:?}")?;
    }
    out.write_all(b"\n")
}

/// Writes the chosen columns of one sample as a row.
pub fn write_sample(out: &mut dyn Write, columns: &[Column], s: &Sample) -> io::Result<()> {
    let mut values = [0.0; 10];
    for (slot, c) in values.iter_mut().zip(columns) {
        *slot = c.of(s);
    }
    write_row(out, &values[..columns.len()])
}

/// Writes the chosen columns of one sample followed by `more` values (at most two) as a row.
pub fn write_sample_and(
    out: &mut dyn Write,
    columns: &[Column],
    s: &Sample,
    more: &[f64],
) -> io::Result<()> {
    let mut values = [0.0; 12];
    for (slot, c) in values.iter_mut().zip(columns) {
        *slot = c.of(s);
    }
    let n = columns.len();
    for (slot, m) in values[n..].iter_mut().zip(more) {
        *slot = *m;
    }
    write_row(out, &values[..n + more.len().min(12 - n)])
}

/// The CSV of a recorded trace: a header naming `columns`, then one row per recorded sample, each
/// number in Rust's shortest round-trip form (parsing it gives back the exact `f64`).
pub fn trace_csv(trace: &Trace, columns: &[Column]) -> String {
    trace_csv_rows(trace, columns, false, 0..trace.len())
}

/// The CSV of a recorded chain run, with the columns `springs simulate --model chain` writes:
/// [`CHAIN_COLUMNS`], then [`ENERGY_SPLIT`].
pub fn chain_trace_csv(trace: &Trace) -> String {
    trace_csv_rows(trace, CHAIN_COLUMNS, true, 0..trace.len())
}

/// Rows `rows` of a trace's CSV (clamped to the trace), with the header when they start at
/// row 0, so that a long CSV can be written in parts whose concatenation is the whole: the
/// `columns`, then with `split` the chain's [`ENERGY_SPLIT`]. A chain's row records the
/// masses' velocities and the conserved total, so the masses' energy is (v1² + v2²)/2
/// (Newtonian) and the spring's the total less it.
pub fn trace_csv_rows(
    trace: &Trace,
    columns: &[Column],
    split: bool,
    rows: Range<usize>,
) -> String {
    let rows = rows.start.min(trace.len())..rows.end.min(trace.len());
    let mut names: Vec<&str> = columns.iter().map(|c| c.as_str()).collect();
    if split {
        names.extend(ENERGY_SPLIT);
    }
    let data: Vec<&[f64]> = columns.iter().map(|&c| trace.column(c)).collect();
    let [v1, v2, energy] = [Column::V1, Column::V2, Column::Energy].map(|c| trace.column(c));
    let mut out: Vec<u8> = Vec::with_capacity(32 + rows.len() * names.len() * 22);
    let mut row = Vec::with_capacity(names.len());
    // Writing to a Vec cannot fail, and the CSV writer writes only ASCII.
    if rows.start == 0 {
        let _ = write_header(&mut out, &names);
    }
    for i in rows {
        row.clear();
        row.extend(data.iter().map(|column| column[i]));
        if split {
            let masses = 0.5 * (v1[i] * v1[i] + v2[i] * v2[i]);
            row.extend([masses, energy[i] - masses]);
        }
        let _ = write_row(&mut out, &row);
    }
    String::from_utf8(out).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{Model, Params};
    use crate::simulation::Simulation;

    fn recorded(model: Model, steps: usize) -> Trace {
        let params = Params {
            model,
            ..Params::default()
        };
        let mut sim = Simulation::new(&params).expect("default parameters are valid");
        let mut trace = Trace::new(1024);
        trace.push(&sim.sample());
        for _ in 0..steps {
            sim.step().expect("a short run steps");
            trace.push(&sim.sample());
        }
        trace
    }

    #[test]
    fn csv_has_the_simulate_header_and_one_exact_row_per_sample() {
        let trace = recorded(Model::Classical, 10);
        let text = trace_csv(&trace, sample_columns(false));
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "tau,x1,v1,p1,energy");
        assert_eq!(lines.len(), 1 + 11);
        let last: Vec<f64> = lines[11]
            .split(',')
            .map(|f| f.parse().expect("a number"))
            .collect();
        let expected: Vec<f64> = [
            Column::Tau,
            Column::X1,
            Column::V1,
            Column::P1,
            Column::Energy,
        ]
        .iter()
        .map(|&c| trace.column(c)[10])
        .collect();
        assert_eq!(last, expected, "numbers round-trip exactly");
    }

    #[test]
    fn two_mass_csv_adds_the_second_mass_and_retarded_times() {
        let trace = recorded(Model::Delayed, 3);
        let text = trace_csv(&trace, sample_columns(true));
        assert_eq!(
            text.lines().next(),
            Some("tau,x1,v1,p1,energy,x2,v2,p2,r1,r2")
        );
        assert!(text.lines().skip(1).all(|l| l.split(',').count() == 10));
    }

    #[test]
    fn parts_of_rows_add_up_to_the_whole_csv_with_one_header() {
        let trace = recorded(Model::Delayed, 40);
        let columns = sample_columns(true);
        let cuts = [0, 1, 7, 7, 30, 41, 60];
        let parts = |csv: &dyn Fn(Range<usize>) -> String| -> String {
            cuts.windows(2).map(|w| csv(w[0]..w[1])).collect()
        };
        let whole = trace_csv(&trace, columns);
        assert_eq!(parts(&|r| trace_csv_rows(&trace, columns, false, r)), whole);
        assert_eq!(whole.lines().count(), 1 + 41);
        assert_eq!(
            parts(&|r| trace_csv_rows(&trace, CHAIN_COLUMNS, true, r)),
            chain_trace_csv(&trace)
        );
        assert_eq!(
            trace_csv_rows(&trace, columns, false, 41..50),
            "",
            "past the end"
        );
        let (from, to) = (9, 3);
        assert_eq!(
            trace_csv_rows(&trace, columns, false, from..to),
            "",
            "a reversed range"
        );
    }

    #[test]
    fn rows_round_trip_exactly() {
        let values = [0.1 + 0.2, -1e-300, 1.0 / 3.0, 0.0, 123456789.125];
        let mut out = Vec::new();
        write_row(&mut out, &values).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(text.ends_with('\n'));
        let back: Vec<f64> = text
            .trim_end()
            .split(',')
            .map(|f| f.parse().unwrap())
            .collect();
        assert_eq!(back, values);
    }

    #[test]
    fn two_mass_columns_extend_the_one_mass_ones() {
        let names = |two| -> Vec<&str> { sample_columns(two).iter().map(|c| c.as_str()).collect() };
        assert_eq!(names(false).join(","), "tau,x1,v1,p1,energy");
        assert_eq!(names(true).join(","), "tau,x1,v1,p1,energy,x2,v2,p2,r1,r2");
    }
}
