//! A run: its parameters, its simulation, the trace it records, the typed error that stopped
//! it (if one did) and the events it raised, advanced by steps or to a time with a cap on work.
//!
//! This is the one step-record-stop loop: `springs simulate` streams from it, `springs figures`
//! records with it, the page advances its runs with it each frame. Time always comes from the
//! simulation (steps need not be even), and a run never shortens a step to land on a time: it
//! stops at the first step that reaches it, so the physics never depends on who asks.

use crate::error::SpringsError;
use crate::events::{Event, RunEvent};
use crate::order::sort_by_time;
use crate::params::Params;
use crate::sample::Sample;
use crate::simulation::Simulation;
use crate::swings::SwingLog;
use crate::trace::{Column, Trace};

/// What a run is and how it is labelled.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSpec {
    /// Its parameters.
    pub params: Params,
    /// Its name in a legend or a note.
    pub label: String,
    /// A comparison run beside the one the reader set (drawn dashed).
    pub comparison: bool,
}

impl RunSpec {
    /// A run that is not a comparison.
    pub fn new(params: Params, label: impl Into<String>) -> RunSpec {
        RunSpec {
            params,
            label: label.into(),
            comparison: false,
        }
    }
}

/// What a run keeps of its states: the release, then one row every `every` steps, in a trace
/// of at most `max_rows` rows (which thins itself to every other row when full).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Recording {
    /// A row every this many steps; 0 records nothing at all (a run streamed elsewhere).
    pub every: u64,
    /// Rows the trace holds before it thins itself.
    pub max_rows: usize,
}

impl Recording {
    /// Records nothing (`springs simulate` writes each row as it goes).
    pub const OFF: Recording = Recording {
        every: 0,
        max_rows: 2,
    };

    /// Every step, in a trace bounded to `max_rows` rows.
    pub fn bounded(max_rows: usize) -> Recording {
        Recording { every: 1, max_rows }
    }

    /// Every step, in a trace that never holds more than `bytes` bytes.
    pub fn within_bytes(bytes: usize) -> Recording {
        Recording::bounded(bytes / crate::trace::ROW_BYTES)
    }

    /// A row every `every` steps over `steps` steps, all of them kept.
    pub fn complete(steps: u64, every: u64) -> Recording {
        let every = every.max(1);
        let rows = usize::try_from(steps / every + 2).unwrap_or(usize::MAX);
        Recording {
            every,
            max_rows: rows,
        }
    }
}

/// One run in progress or finished.
pub struct Run {
    spec: RunSpec,
    sim: Simulation,
    trace: Trace,
    every: u64,
    since_row: u64,
    stopped: Option<SpringsError>,
    /// A recorded copy's head as the run had it when copied (its own simulation stays at the
    /// release): what the readouts ask of a run besides its trace.
    frozen: Option<Frozen>,
}

/// The head of a run at the moment it was copied.
#[derive(Debug, Clone)]
struct Frozen {
    tau: f64,
    steps: u64,
    max_speed: f64,
    swings: SwingLog,
}

impl Run {
    /// Validates the parameters and starts the run at its release (recorded as the first row).
    pub fn new(spec: RunSpec, recording: Recording) -> Result<Run, SpringsError> {
        let sim = Simulation::new(&spec.params)?;
        let mut trace = Trace::new(recording.max_rows);
        if recording.every > 0 {
            trace.push(&sim.sample());
        }
        Ok(Run {
            spec,
            sim,
            trace,
            every: recording.every,
            since_row: 0,
            stopped: None,
            frozen: None,
        })
    }

    /// Takes up to `steps` steps, recording as set up; stops for good at the first error,
    /// which is kept. Returns the number of steps taken.
    pub fn advance(&mut self, steps: u64) -> u64 {
        let mut taken = 0;
        while taken < steps && self.step() {
            taken += 1;
        }
        taken
    }

    /// Steps until the run's time reaches `tau` (the last step may pass it: steps are never
    /// shortened to land on it), taking at most `max_steps` steps. Returns the steps taken.
    pub fn advance_until(&mut self, tau: f64, max_steps: u64) -> u64 {
        // A billionth of a step: tau = n dt computed another way must not cost a step more.
        let target = tau - 1e-9 * self.spec.params.dt;
        let mut taken = 0;
        while taken < max_steps && self.sim.tau() < target && self.step() {
            taken += 1;
        }
        taken
    }

    /// One step; false (and nothing done) once the run has stopped.
    fn step(&mut self) -> bool {
        if self.stopped.is_some() {
            return false;
        }
        match self.sim.step() {
            Ok(()) => {
                self.since_row += 1;
                if self.every > 0 && self.since_row >= self.every {
                    self.since_row = 0;
                    self.trace.push(&self.sim.sample());
                }
                true
            }
            Err(e) => {
                self.stopped = Some(e);
                false
            }
        }
    }

    /// A still copy of what this run has recorded, to show beside later runs (a kept run):
    /// the same spec and a copy of its trace (its rows only, so no more bytes than the trace
    /// holds), labelled `label` and drawn as the main run is (not as a comparison), with a
    /// simulation at the release that is never advanced. Its events and the error that
    /// stopped it (if one did) are not copied: the copy is a recording to compare with, not a
    /// run to replay.
    pub fn recorded_copy(&self, label: impl Into<String>) -> Result<Run, SpringsError> {
        let spec = RunSpec {
            label: label.into(),
            comparison: false,
            ..self.spec.clone()
        };
        Ok(Run {
            sim: Simulation::new(&spec.params)?,
            spec,
            trace: self.trace.clone(),
            every: 0,
            since_row: 0,
            stopped: None,
            frozen: Some(Frozen {
                tau: self.tau(),
                steps: self.steps(),
                max_speed: self.max_speed(),
                swings: self.swings().clone(),
            }),
        })
    }

    /// What the run is.
    pub fn spec(&self) -> &RunSpec {
        &self.spec
    }

    /// Its parameters.
    pub fn params(&self) -> &Params {
        &self.spec.params
    }

    /// The simulation, at the newest state.
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// The recorded rows, release first.
    pub fn trace(&self) -> &Trace {
        &self.trace
    }

    /// One recorded column.
    pub fn column(&self, c: Column) -> &[f64] {
        self.trace.column(c)
    }

    /// Recorded points (column x, column y), for a chart series.
    pub fn xy(&self, x: Column, y: Column) -> Vec<(f64, f64)> {
        let (xs, ys) = (self.column(x), self.column(y));
        xs.iter().copied().zip(ys.iter().copied()).collect()
    }

    /// Index of the last recorded row at or before `tau` (0 if none).
    pub fn row_at(&self, tau: f64) -> usize {
        let taus = self.trace.column(Column::Tau);
        taus.partition_point(|&t| t <= tau).saturating_sub(1)
    }

    /// The error that stopped the run, if one did.
    pub fn stopped(&self) -> Option<&SpringsError> {
        self.stopped.as_ref()
    }

    /// The events raised so far (stopping included), in order.
    pub fn events(&self) -> &[Event] {
        self.sim.events()
    }

    /// When a mass first reached light speed, if one did.
    pub fn light_speed_at(&self) -> Option<f64> {
        let light = |e: &&Event| matches!(e.kind, crate::events::EventKind::LightSpeed { .. });
        self.events().iter().find(light).map(|e| e.tau)
    }

    /// Time at the newest state.
    pub fn tau(&self) -> f64 {
        self.frozen
            .as_ref()
            .map_or_else(|| self.sim.tau(), |f| f.tau)
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.frozen
            .as_ref()
            .map_or_else(|| self.sim.steps(), |f| f.steps)
    }

    /// The swings seen at every step (a recorded copy: those seen until it was copied).
    pub fn swings(&self) -> &SwingLog {
        self.frozen
            .as_ref()
            .map_or_else(|| self.sim.swings(), |f| &f.swings)
    }

    /// The newest state.
    pub fn sample(&self) -> Sample {
        self.sim.sample()
    }

    /// Largest |v| of any mass over every step so far (the trace may be thinned).
    pub fn max_speed(&self) -> f64 {
        self.frozen
            .as_ref()
            .map_or_else(|| self.sim.max_speed(), |f| f.max_speed)
    }
}

/// The events of several runs in one list, in order of time, each with its run's index.
pub fn run_events(runs: &[Run]) -> Vec<RunEvent> {
    let mut out: Vec<RunEvent> = runs
        .iter()
        .enumerate()
        .flat_map(|(run, r)| r.events().iter().map(move |&event| RunEvent { run, event }))
        .collect();
    sort_by_time(&mut out, |e| e.event.tau);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::events::EventKind;
    use crate::params::{Method, Model};

    fn spec(model: Model, a: f64, dt: f64) -> RunSpec {
        spec_with(model, a, dt, Method::Accurate)
    }

    fn spec_with(model: Model, a: f64, dt: f64, method: Method) -> RunSpec {
        let params = Params {
            model,
            a,
            dt,
            method,
            ..Params::default()
        };
        RunSpec::new(params, "test")
    }

    #[test]
    fn records_every_nth_step_from_the_release() {
        let mut run = Run::new(
            spec(Model::Classical, 0.5, 0.01),
            Recording::complete(1000, 10),
        )
        .expect("valid");
        assert_eq!(run.advance(1000), 1000);
        assert_eq!(run.trace().len(), 101);
        let tau = run.column(Column::Tau);
        assert_eq!(tau[0], 0.0);
        assert!((tau[100] - 10.0).abs() < 1e-12);
        assert!((run.column(Column::X1)[100] - 0.5 * 10f64.cos()).abs() < 1e-4);
        assert!(run.stopped().is_none() && run.events().is_empty());
    }

    #[test]
    fn advance_until_stops_at_the_first_step_that_reaches_the_time_and_obeys_the_cap() {
        let mut run = Run::new(spec(Model::Classical, 0.5, 0.01), Recording::OFF).expect("valid");
        assert_eq!(
            run.advance_until(0.1, 1000),
            10,
            "0.1 is ten steps, not eleven"
        );
        assert_eq!(
            run.advance_until(0.105, 1000),
            1,
            "one more step passes 0.105"
        );
        assert!((run.tau() - 0.11).abs() < 1e-12);
        assert_eq!(run.advance_until(100.0, 7), 7, "at most the cap");
        assert_eq!(run.advance_until(0.0, 10), 0, "already past");
        assert!(run.trace().is_empty(), "nothing recorded");
    }

    #[test]
    fn a_run_that_runs_away_keeps_the_typed_error_and_its_event() {
        // The thesis scheme at a = 0.05, dt = 0.01 passes light speed and then runs away
        // (measured: light speed at tau = 39.7, a non-finite state near tau = 53).
        let spec = spec_with(Model::Delayed, 0.05, 0.01, Method::Thesis);
        let mut run = Run::new(spec, Recording::bounded(1 << 12)).expect("valid");
        let taken = run.advance(20_000);
        let Some(&SpringsError::NonFinite { tau }) = run.stopped() else {
            panic!("expected a runaway, got {:?}", run.stopped())
        };
        assert!(taken < 20_000 && tau > 40.0 && tau < 60.0, "{taken} {tau}");
        assert_eq!(run.advance(10), 0, "a stopped run stays stopped");
        let last = run.events().last().copied().expect("events");
        assert_eq!((last.kind, last.tau), (EventKind::NonFinite, tau));
        let light = run.light_speed_at().expect("light speed first");
        assert!(light < tau, "{light}");
        let kinds: Vec<bool> = run
            .events()
            .iter()
            .map(|e| e.kind == EventKind::NotUnique)
            .collect();
        assert_eq!(kinds.iter().filter(|&&k| k).count(), 1, "raised once");
        let all = run_events(std::slice::from_ref(&run));
        assert!(all.iter().all(|e| e.run == 0) && all.len() == run.events().len());
    }
}
