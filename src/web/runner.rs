//! The runner: a widget's runs (core [`Run`]s, each with its recorded trace), a playback
//! cursor, and the frame clock that advances them. No browser here; the widget only calls in
//! and draws.
//!
//! Open-ended runs are advanced live to the time the clock owes, with a cap on the steps one
//! frame may take; a run never shortens a step to land on that time. Fixed-length runs (presets, `steps` > 0)
//! are computed in one go, and playing then moves the cursor through the recording. In both,
//! the cursor can be moved back (step back, scrub); playing from there replays the recording up
//! to its head and then, for an open run, carries on stepping.

use crate::analysis::reference::reference_period;
use crate::error::SpringsError;
use crate::experiment::{Recording, Run, RunSpec};
use crate::trace::{Column, Trace};

use super::chain_shape::{self, ShapeLog};
use super::clock::{tau_per_frame, Clock};

/// Rows each trace keeps before halving itself (bounded memory however long the run).
pub const TRACE_ROWS: usize = 1 << 15;

/// Most physics steps one frame may take, over all runs together.
pub const STEP_BUDGET_PER_FRAME: u64 = 40_000;

/// Linear interpolation of a trace column at time `tau` (clamped to the recording).
pub fn column_at(trace: &Trace, column: Column, tau: f64) -> f64 {
    let taus = trace.column(Column::Tau);
    let ys = trace.column(column);
    let i = taus.partition_point(|&t| t <= tau);
    match (i.checked_sub(1), taus.get(i)) {
        (Some(j), Some(&t1)) if t1 > taus[j] => {
            let f = (tau - taus[j]) / (t1 - taus[j]);
            ys[j] + f * (ys[i] - ys[j])
        }
        (Some(j), _) => ys[j],
        (None, _) => ys.first().copied().unwrap_or(0.0),
    }
}

/// What the plots show: the cursor time, and the time window of the time plots (whole
/// figures for fixed-length runs; pages that move on by half a window for open runs, so their
/// axes change rarely and a long run stays readable).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Cursor time: nothing after it is shown.
    pub tau: f64,
    /// Start of the time plots' window.
    pub from: f64,
    /// End of the time plots' window.
    pub to: f64,
}

/// The simulations of one widget and where the reader is in them.
pub struct Runner {
    runs: Vec<Run>,
    /// The chain's shapes over each run that is a chain (the scene draws its coils from them).
    shapes: Vec<Option<ShapeLog>>,
    /// Run length in steps (0 = open-ended).
    length: u64,
    /// Cursor time; `None` = live, at the head of the recording.
    view: Option<f64>,
    playing: bool,
    clock: Clock,
    /// The time live runs are advanced to: the clock's owed time added up, so the part of a
    /// step not yet taken carries over to the next frame.
    target: f64,
}

impl Runner {
    /// Starts the runs from release; a fixed-length run is computed to its end at once.
    pub fn new(specs: Vec<RunSpec>, length: u64) -> Result<Runner, SpringsError> {
        let runs = specs
            .into_iter()
            .map(|spec| Run::new(spec, Recording::bounded(TRACE_ROWS)))
            .collect::<Result<Vec<_>, _>>()?;
        let shapes = runs.iter().map(ShapeLog::of).collect();
        let mut runner = Runner {
            runs,
            shapes,
            length,
            view: None,
            playing: false,
            clock: Clock::new(),
            target: 0.0,
        };
        if length > 0 {
            for (run, shape) in runner.runs.iter_mut().zip(&mut runner.shapes) {
                chain_shape::advance(run, shape.as_mut(), length);
            }
            // A figure is shown whole; playing it replays it from the start.
            runner.view = Some(runner.head_tau());
        }
        Ok(runner)
    }

    /// The runs, main run first.
    pub fn runs(&self) -> &[Run] {
        &self.runs
    }

    /// The chain's shapes of each run, in the runs' order (`None` for a run without beads).
    pub fn shapes(&self) -> &[Option<ShapeLog>] {
        &self.shapes
    }

    /// Whether playback is on.
    pub fn playing(&self) -> bool {
        self.playing
    }

    /// Turns playback on or off; either way the clock resyncs, so no catch-up burst follows.
    pub fn set_playing(&mut self, playing: bool) {
        self.playing = playing;
        self.clock.resync();
        self.target = self.head_tau();
    }

    /// The time at the head of the recording: the furthest any run has got (a run that
    /// stopped early stays behind).
    pub fn head_tau(&self) -> f64 {
        self.runs.iter().map(Run::tau).fold(0.0, f64::max)
    }

    /// The run whose recording reaches the head: its rows are the cursor's places.
    fn clock_run(&self) -> Option<&Run> {
        let head = self.head_tau();
        self.runs.iter().find(|r| r.tau() >= head)
    }

    /// The time the reader is looking at.
    pub fn view_tau(&self) -> f64 {
        self.view.unwrap_or_else(|| self.head_tau())
    }

    /// True when the cursor is at the head and the run can still grow.
    fn live(&self) -> bool {
        self.view.is_none() && self.length == 0
    }

    /// Whether nothing is left to show: the cursor at the head of a fixed-length run, or of
    /// open runs that have all stopped. Playing on from here means replaying.
    pub fn ended(&self) -> bool {
        let at_head = self.view.is_none_or(|t| t >= self.head_tau());
        at_head && (self.length > 0 || self.runs.iter().all(|r| r.stopped().is_some()))
    }

    /// Moves the cursor to `tau` (clamped to the recording), paused; at the head of an open
    /// run it goes live again.
    pub fn seek(&mut self, tau: f64) {
        let head = self.head_tau();
        let tau = if tau.is_finite() {
            tau.clamp(0.0, head)
        } else {
            head
        };
        self.view = if tau >= head && self.length == 0 {
            None
        } else {
            Some(tau)
        };
        self.set_playing(false);
    }

    /// Moves the cursor to recorded row `row` of the clock run (its last row: the head).
    pub fn scrub_row(&mut self, row: usize) {
        let tau = self.clock_run().map_or(0.0, |r| {
            let taus = r.trace().column(Column::Tau);
            taus.get(row).or(taus.last()).copied().unwrap_or(0.0)
        });
        self.seek(tau);
    }

    /// The cursor's place in the recording: (its row, the rows recorded) of the clock run.
    pub fn cursor_row(&self) -> (usize, usize) {
        self.clock_run().map_or((0, 1), |r| {
            let rows = r.trace().len();
            if self.view.is_none() {
                (rows.saturating_sub(1), rows)
            } else {
                (r.row_at(self.view_tau()), rows)
            }
        })
    }

    /// Back to the release at tau = 0, paused: a fixed-length run's cursor goes to its start,
    /// open runs start again from their release (what they recorded is dropped).
    pub fn rewind(&mut self) -> Result<(), SpringsError> {
        if self.length > 0 {
            self.view = Some(0.0);
        } else {
            let specs = self.runs.iter().map(|r| r.spec().clone());
            self.runs = specs
                .map(|spec| Run::new(spec, Recording::bounded(TRACE_ROWS)))
                .collect::<Result<Vec<_>, _>>()?;
            self.shapes = self.runs.iter().map(ShapeLog::of).collect();
            self.view = None;
        }
        self.set_playing(false);
        Ok(())
    }

    /// Plays on from the cursor, or, when the run has ended, replays it from its start.
    pub fn play(&mut self) {
        if self.ended() {
            self.view = Some(0.0);
        }
        self.set_playing(true);
    }

    /// One animation frame at wall time `now_ms`: advances by the clock if playing.
    /// Returns whether anything moved.
    pub fn frame(&mut self, now_ms: f64, speed: f64) -> bool {
        if !self.playing {
            return false;
        }
        let owed = self.clock.tau_due(now_ms, speed);
        owed > 0.0 && self.forward(owed)
    }

    /// Advances every run to the target moved on by `owed`, at most [`STEP_BUDGET_PER_FRAME`]
    /// steps over all runs. Time beyond the cap is dropped, not carried: the simulation slows
    /// down instead of falling ever further behind.
    fn advance_live_by(&mut self, owed: f64) {
        let target = self.target + owed;
        let cap = STEP_BUDGET_PER_FRAME / self.runs.len().max(1) as u64;
        for (run, shape) in self.runs.iter_mut().zip(&mut self.shapes) {
            chain_shape::advance_until(run, shape.as_mut(), target, cap);
        }
        let dt = self.runs.first().map_or(0.0, |r| r.params().dt);
        self.target = if self.head_tau() < target - 1e-9 * dt {
            self.head_tau()
        } else {
            target
        };
    }

    /// Moves `owed` simulated time forward: through the recording, then (open runs) live.
    fn forward(&mut self, owed: f64) -> bool {
        if self.live() {
            self.advance_live_by(owed);
            if self.runs.iter().all(|r| r.stopped().is_some()) {
                self.playing = false; // every run has stopped: nothing more to play
            }
            return true;
        }
        let head = self.head_tau();
        let next = self.view_tau() + owed;
        if next < head {
            self.view = Some(next);
        } else if self.length == 0 {
            self.view = None;
            self.target = head;
        } else {
            self.view = Some(head);
            self.playing = false; // the end of a fixed-length run
        }
        true
    }

    /// One step forward: one physics step live, else one recorded row.
    pub fn step(&mut self) {
        if self.live() {
            for (run, shape) in self.runs.iter_mut().zip(&mut self.shapes) {
                chain_shape::advance(run, shape.as_mut(), 1);
            }
            self.target = self.head_tau();
            return;
        }
        let Some(clock) = self.clock_run() else {
            return;
        };
        let taus = clock.trace().column(Column::Tau);
        let row = clock.row_at(self.view_tau());
        match taus.get(row + 1) {
            Some(&t) => self.view = Some(t),
            None if self.length == 0 => {
                self.view = None;
                self.target = self.head_tau();
            }
            None => {}
        }
    }

    /// One step backward through the recording (stops at the release).
    pub fn step_back(&mut self) {
        let Some(clock) = self.clock_run() else {
            return;
        };
        let taus = clock.trace().column(Column::Tau);
        let row = clock.row_at(self.view_tau());
        self.view = Some(taus.get(row.saturating_sub(1)).copied().unwrap_or(0.0));
        self.set_playing(false);
    }

    /// Moves forward by what one 60 Hz frame covers at `speed`.
    pub fn one_frame(&mut self, speed: f64) {
        self.forward(tau_per_frame(speed));
    }

    /// Moves the cursor to `fraction` (0 = release, 1 = head) of the recording.
    pub fn scrub(&mut self, fraction: f64) {
        let f = if fraction.is_finite() {
            fraction.clamp(0.0, 1.0)
        } else {
            1.0
        };
        self.view = if f >= 1.0 && self.length == 0 {
            self.target = self.head_tau();
            None
        } else {
            Some(f * self.head_tau())
        };
    }

    /// What the plots show now: the cursor, and the time plots' window (the whole run when it
    /// has a fixed length; else pages of eight reference periods that move on by half a page).
    pub fn view(&self) -> View {
        let tau = self.view_tau();
        if self.length > 0 {
            // The time the runs reached: steps need not be even, so never length x dt.
            let to = self.runs.iter().map(Run::tau).fold(0.0, f64::max);
            return View { tau, from: 0.0, to };
        }
        let width = self.runs.first().map_or(50.0, |r| {
            let p = r.params();
            8.0 * reference_period(p, p.a.abs()).0
        });
        let width = if width.is_finite() && width > 0.0 {
            width
        } else {
            50.0
        };
        let half = width / 2.0;
        let from = (((tau / half).floor() - 1.0) * half).max(0.0);
        View {
            tau,
            from,
            to: from + width,
        }
    }

    /// Advances every run by `steps` at the head at once (benchmarks, tests); an open run's
    /// cursor goes live.
    pub fn advance_live(&mut self, steps: u64) {
        for (run, shape) in self.runs.iter_mut().zip(&mut self.shapes) {
            chain_shape::advance(run, shape.as_mut(), steps);
        }
        if self.length == 0 {
            self.view = None;
        }
        self.target = self.head_tau();
    }

    /// Where the cursor is, as a fraction of the recording (0 at the release, also before
    /// anything is recorded).
    pub fn position(&self) -> f64 {
        let head = self.head_tau();
        if head > 0.0 {
            (self.view_tau() / head).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }
}
