//! Kept runs (issue 11, point 2): up to four runs the reader pinned to compare later runs
//! with, each a still copy of a run's parameters and recorded trace, drawn as a thin grey
//! ghost in the scene and every plot and listed with its label in the legends, the readouts
//! and the CSV menu. Plain data, no browser: the widget owns one store, the plots share it.
//!
//! A kept run survives parameter changes and reruns (it is a copy: the runs it came from are
//! replaced, it is not), and lives as long as its chapter's widget. Kept runs are not put in
//! the permalink: a link carries settings, which rebuild a run, while a kept run is a
//! recording; rebuilding four of them on opening a link would cost up to four figures'
//! computing for a comparison the reader can make again in two clicks.

use std::rc::Rc;

use crate::error::SpringsError;
use crate::experiment::Run;
use crate::number::compact;
use crate::trace::{Column, Trace};

use crate::charts::GHOST_COLOUR;

use super::runner::column_at;
use super::snapshot::RunKey;

/// Most runs kept at once.
pub const MAX_KEPT: usize = 4;

/// What removing a kept run that is not kept says.
pub const NO_SUCH_KEPT: &str = "There is no such kept run: the list shows those kept.";

/// What a fifth keep says.
pub const LIMIT_MESSAGE: &str = "At most four runs can be kept: remove one (or clear kept \
                                 runs) before keeping another.";

/// One kept run: its number (1, 2, ... in the order kept, never reused while the store holds
/// runs), its label and its still copy.
pub struct KeptRun {
    /// Its number, as its label says ("kept 2"): 1, 2, ... in the order kept, never reused
    /// while the store holds runs.
    pub number: usize,
    /// Its label in legends, readouts and the CSV menu ("kept 1: a = 0.5, relativistic").
    pub label: String,
    /// The copy: the spec and trace of the run at the time it was kept.
    pub run: Run,
}

impl KeptRun {
    /// Its recorded trace.
    pub fn trace(&self) -> &Trace {
        self.run.trace()
    }

    /// The time of its last recorded row.
    pub fn end(&self) -> f64 {
        self.trace()
            .column(Column::Tau)
            .last()
            .copied()
            .unwrap_or(0.0)
    }

    /// Mass 1's position at `tau` (its last one past its end), interpolated in its trace.
    pub fn x1_at(&self, tau: f64) -> f64 {
        column_at(self.trace(), Column::X1, tau.min(self.end()))
    }

    /// Mass 2's position at `tau`, for the two-mass models.
    pub fn x2_at(&self, tau: f64) -> Option<f64> {
        let two = self.run.params().is_two_mass();
        two.then(|| column_at(self.trace(), Column::X2, tau.min(self.end())))
    }
}

/// The label of kept run `number` made from its parameters: its release a and its model.
pub fn kept_label(number: usize, run: &Run) -> String {
    let p = run.params();
    let mut label = String::from("kept ");
    label.push_str(&number.to_string());
    label.push_str(": a = ");
    label.push_str(&compact(p.a));
    label.push_str(", ");
    label.push_str(p.model.as_str());
    label
}

/// The store: the kept runs in the order kept, shared cheaply with the plots (a clone shares
/// the copies).
#[derive(Clone, Default)]
pub struct KeptRuns {
    runs: Vec<Rc<KeptRun>>,
    next: usize,
}

/// Why a keep or a removal was refused, in one plain sentence.
#[derive(Debug, Clone, PartialEq)]
pub struct KeptRefused(pub String);

impl From<SpringsError> for KeptRefused {
    fn from(e: SpringsError) -> Self {
        KeptRefused(e.to_string())
    }
}

impl KeptRuns {
    /// No kept runs.
    pub fn new() -> KeptRuns {
        KeptRuns::default()
    }

    /// Keeps a still copy of `run` as it is now; returns its number. A fifth is refused with
    /// [`LIMIT_MESSAGE`], and the store stays as it was.
    pub fn keep(&mut self, run: &Run) -> Result<usize, KeptRefused> {
        if self.runs.len() >= MAX_KEPT {
            return Err(KeptRefused(LIMIT_MESSAGE.to_string()));
        }
        let number = self.next + 1;
        let label = kept_label(number, run);
        let copy = run.recorded_copy(label.clone())?;
        self.runs.push(Rc::new(KeptRun {
            number,
            label,
            run: copy,
        }));
        self.next = number;
        Ok(number)
    }

    /// Removes the `i`-th kept run (from 0, in the order kept); past the last is refused.
    pub fn remove(&mut self, i: usize) -> Result<(), KeptRefused> {
        if i >= self.runs.len() {
            return Err(KeptRefused(NO_SUCH_KEPT.to_string()));
        }
        self.runs.remove(i);
        if self.runs.is_empty() {
            self.next = 0;
        }
        Ok(())
    }

    /// Removes every kept run (numbering starts again at 1).
    pub fn clear(&mut self) {
        self.runs.clear();
        self.next = 0;
    }

    /// The kept runs, in the order kept.
    pub fn runs(&self) -> impl Iterator<Item = &KeptRun> {
        self.runs.iter().map(|k| k.as_ref())
    }

    /// How many are kept.
    pub fn len(&self) -> usize {
        self.runs.len()
    }

    /// Whether none is.
    pub fn is_empty(&self) -> bool {
        self.runs.is_empty()
    }

    /// Kept run `i` in the order kept (the CSV menu lists them after the runs shown).
    pub fn get(&self, i: usize) -> Option<&KeptRun> {
        self.runs.get(i).map(|k| k.as_ref())
    }

    /// Whether the store can take another.
    pub fn full(&self) -> bool {
        self.runs.len() >= MAX_KEPT
    }

    /// Bytes the kept traces hold.
    pub fn bytes(&self) -> usize {
        self.runs().map(|k| k.trace().bytes()).sum()
    }
}

/// The kept runs as the snapshot lists them (after the runs shown: the CSV menu's order), each
/// keyed as a run is, in the ghosts' grey `css`, every second one dashed as its ghost is.
pub fn kept_keys(kept: &KeptRuns, css: &str) -> Vec<RunKey> {
    kept.runs()
        .enumerate()
        .map(|(i, k)| {
            let p = k.run.params();
            RunKey {
                label: k.label.clone(),
                colour: GHOST_COLOUR,
                css: css.to_string(),
                dashed: i % 2 == 1,
                a: p.a,
                x2: p.is_two_mass().then(|| p.release_x2()),
            }
        })
        .collect()
}
