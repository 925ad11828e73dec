//! A run's CSV written in parts, so that the page can export a long recording one part a task
//! without blocking (issue 12): the run's trace is copied when the export starts, so the parts
//! add up to the CSV of that moment even while the run goes on (a trace that fills up thins
//! itself, which would shift the rows under a reader of the live one). The page's side is
//! `web/csv_export.rs`.

use crate::csv::{sample_columns, trace_csv_rows, CHAIN_COLUMNS};
use crate::experiment::Run;
use crate::params::Model;
use crate::trace::Trace;

/// An export under way: the trace as it was, what kind of CSV it makes, the next row.
pub struct CsvExport {
    trace: Trace,
    chain: bool,
    two_mass: bool,
    /// The next row to write; `None` once every row has been given.
    next: Option<usize>,
}

impl CsvExport {
    /// Starts the CSV of `run` as it is now.
    pub fn new(run: &Run) -> CsvExport {
        CsvExport {
            trace: run.trace().clone(),
            chain: run.params().model == Model::Chain,
            two_mass: run.params().is_two_mass(),
            next: Some(0),
        }
    }

    /// The rows the CSV has (besides its header).
    pub fn rows(&self) -> usize {
        self.trace.len()
    }

    /// The next part: at most `rows` rows (at least one), the header with the first; `None`
    /// once every row has been given.
    pub fn part(&mut self, rows: usize) -> Option<String> {
        let start = self.next?;
        let end = start.saturating_add(rows.max(1)).min(self.trace.len());
        self.next = (end < self.trace.len()).then_some(end);
        let columns = if self.chain {
            CHAIN_COLUMNS
        } else {
            sample_columns(self.two_mass)
        };
        Some(trace_csv_rows(&self.trace, columns, self.chain, start..end))
    }
}

/// The CSV of one run: the columns `springs simulate` writes for its model (the chain's with
/// its energy split), whole.
pub fn run_csv(run: &Run) -> String {
    CsvExport::new(run).part(usize::MAX).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::{Recording, RunSpec};
    use crate::params::Params;

    #[test]
    fn the_parts_add_up_to_the_csv_of_the_moment_the_export_started() {
        for model in [Model::Classical, Model::Delayed, Model::Chain] {
            let params = Params {
                model,
                beads: (model == Model::Chain).then_some(4),
                length: if model == Model::Chain { 1.0 } else { 0.0 },
                ..Params::default()
            };
            let mut run = Run::new(RunSpec::new(params, "r"), Recording::bounded(64)).expect("run");
            run.advance(300); // past the trace's 64 rows: it has thinned itself
            let whole = run_csv(&run);
            let mut export = CsvExport::new(&run);
            run.advance(300); // the run goes on (and thins again) while the parts are written
            let mut text = String::new();
            while let Some(part) = export.part(7) {
                text.push_str(&part);
            }
            assert_eq!(text, whole, "{model:?}");
            assert_eq!(whole.lines().count(), 1 + export.rows());
            assert_ne!(whole, run_csv(&run), "{model:?}: the run has moved on");
            assert_eq!(export.part(7), None, "done");
        }
    }
}
