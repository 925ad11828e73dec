//! CSV output: a header naming the columns and rows of numbers at full precision.
//!
//! Numbers are written with Rust's shortest round-trip formatting (`{:?}`), so parsing a field
//! back gives exactly the `f64` the core computed, with no trailing noise digits.

use crate::trace::Column;
use crate::Sample;
use std::io::{self, Write};

/// The columns `simulate` writes: `tau,x1,v1,p1,energy`, and for two-mass models also
/// `x2,v2,p2,r1,r2` (positions, velocities, momenta of mass 2 and both retarded times).
pub fn sample_columns(two_mass: bool) -> &'static [Column] {
    const ONE: &[Column] = &[
        Column::Tau,
        Column::X1,
        Column::V1,
        Column::P1,
        Column::Energy,
    ];
    const TWO: &[Column] = &[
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
    if two_mass {
        TWO
    } else {
        ONE
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;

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
