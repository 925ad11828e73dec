//! The runner: a widget's runs (core [`Run`]s, each with its recorded trace), a playback
//! cursor, and the frame clock that advances them. No browser here; the widget only calls in
//! and draws.
//!
//! Everything here runs on time (tau), never on counts of steps: the adaptive method of the
//! two-mass models takes uneven steps. Open-ended runs are advanced live to the time the clock
//! owes, with a cap on the steps one frame may take; a run never shortens a step to land on
//! that time, so a run may be up to one step ahead of the cursor, which shows the clock's time.
//! Fixed-length runs (presets, `steps` > 0: a length of steps x dt in time) are computed
//! first, and playing then moves the cursor through the recording. In both, the cursor can be
//! moved back (step back, scrub); playing from there replays the recording up to its head and
//! then, for an open run, carries on stepping.

use crate::analysis::reference::reference_period;
use crate::error::SpringsError;
use crate::experiment::{Recording, Run, RunSpec};
use crate::params::Method;
use crate::trace::{Column, Trace};

use super::chain_shape::{self, ShapeLog};
use super::clock::{tau_per_frame, Clock};

/// Rows each trace keeps before halving itself (bounded memory however long the run).
pub const TRACE_ROWS: usize = 1 << 15;

/// Most physics steps one frame may take, over all runs together.
pub const STEP_BUDGET_PER_FRAME: u64 = 40_000;

/// How far behind the clock live runs may fall and still catch up (ms of playback): a frame
/// whose step budget ran out leaves up to this much for the frames after it, beyond it the
/// time is dropped. Model R's steps past light speed come in bursts (a third of a time unit
/// costs 0.01-9 ms natively, its mean 0.34 ms), so a short budget a frame keeps up on average.
pub const CATCH_UP_MS: f64 = 250.0;

/// Steps a fixed-step run takes between two looks at the clock while it is computed or
/// stepped live (a look is one clock reading: cheap beside 32 steps).
pub const COMPUTE_CHUNK: u64 = 32;

/// The same for an uneven (adaptive) run: one adaptive step past light speed can cost half a
/// millisecond natively (its retarded times are searched for over a long lookback), so the
/// clock is read after every step.
pub const UNEVEN_CHUNK: u64 = 1;

/// Steps `run` takes between two looks at the clock.
fn chunk(run: &Run) -> u64 {
    if uneven(run) {
        UNEVEN_CHUNK
    } else {
        COMPUTE_CHUNK
    }
}

/// Whether a run's steps are uneven in time (the adaptive method of the delayed and combined
/// models): its length is then a time to reach, not a count of steps.
pub fn uneven(run: &Run) -> bool {
    let p = run.params();
    p.model.is_retarded() && p.resolved_method() == Ok(Method::Adaptive)
}

/// Whether `run` has reached the end of a fixed-length run of `length` steps of dt (for an
/// uneven run: the time `length` x dt), or has stopped.
fn finished(run: &Run, length: u64, end: f64) -> bool {
    if run.stopped().is_some() {
        return true;
    }
    if uneven(run) {
        run.tau() >= end - 1e-9 * run.params().dt
    } else {
        run.steps() >= length
    }
}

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
    /// Run length in steps of dt (0 = open-ended).
    length: u64,
    /// The time a fixed-length run ends at: `length` x dt (uneven runs run to it).
    end: f64,
    /// Cursor time; `None` = live, at the head of the recording.
    view: Option<f64>,
    playing: bool,
    clock: Clock,
    /// The time live runs are advanced to: the clock's owed time added up, so the part of a
    /// step not yet taken carries over to the next frame.
    target: f64,
    /// Owed time a frame could not step, carried to the next (at most [`CATCH_UP_MS`] of it).
    behind: f64,
    /// Where the computation of a fixed-length run was cut short (the slowest run's time), if
    /// it took longer than the page allows ([`Runner::cut`]).
    cut: Option<f64>,
}

impl Runner {
    /// Starts the runs from release; a fixed-length run is computed to its end at once.
    pub fn new(specs: Vec<RunSpec>, length: u64) -> Result<Runner, SpringsError> {
        let mut runner = Runner::started(specs, length)?;
        runner.compute(&mut || true);
        Ok(runner)
    }

    /// Starts the runs from release without computing anything yet: a fixed-length run is
    /// then computed by [`Runner::compute`], a slice at a time.
    pub fn started(specs: Vec<RunSpec>, length: u64) -> Result<Runner, SpringsError> {
        let runs = specs
            .into_iter()
            .map(|spec| Run::new(spec, Recording::bounded(TRACE_ROWS)))
            .collect::<Result<Vec<_>, _>>()?;
        let dt = runs.first().map_or(0.0, |r| r.params().dt);
        let shapes = runs.iter().map(ShapeLog::of).collect();
        Ok(Runner {
            runs,
            shapes,
            length,
            end: length as f64 * dt,
            view: None,
            playing: false,
            clock: Clock::new(),
            target: 0.0,
            behind: 0.0,
            cut: None,
        })
    }

    /// Whether a fixed-length run is still being computed.
    pub fn computing(&self) -> bool {
        self.length > 0
            && self.cut.is_none()
            && !self.runs.iter().all(|r| finished(r, self.length, self.end))
    }

    /// Stops computing a fixed-length run where it has got (the page's limit on the work one
    /// figure may take): what is computed is shown whole, and [`Runner::cut_at`] says where
    /// it ends.
    pub fn cut(&mut self) {
        if self.computing() {
            let slowest = self.progress() * self.end;
            self.cut = Some(slowest);
            if self.view.is_none() {
                self.view = Some(self.head_tau());
            }
        }
    }

    /// Where the computation was cut short, if it was.
    pub fn cut_at(&self) -> Option<f64> {
        self.cut
    }

    /// How far the computation of a fixed-length run has got, from 0 to 1 (1 for open runs
    /// and once it is done): the time the slowest run has reached over the run's length.
    pub fn progress(&self) -> f64 {
        if !self.computing() || self.end <= 0.0 {
            return 1.0;
        }
        let slowest = self
            .runs
            .iter()
            .filter(|r| !finished(r, self.length, self.end))
            .map(Run::tau)
            .fold(f64::INFINITY, f64::min);
        (slowest / self.end).clamp(0.0, 1.0)
    }

    /// Computes a fixed-length run on towards its end, [`COMPUTE_CHUNK`] steps of each run at
    /// a time for as long as `more()` says there is time left (it is asked after each chunk).
    /// Once every run is done the figure is shown whole, its cursor at the end. Returns
    /// whether anything was computed.
    pub fn compute(&mut self, more: &mut dyn FnMut() -> bool) -> bool {
        let (length, end) = (self.length, self.end);
        let mut worked = false;
        'slices: while self.computing() {
            let runs = self.runs.iter_mut().zip(&mut self.shapes);
            for (run, shape) in runs.filter(|(r, _)| !finished(r, length, end)) {
                if uneven(run) {
                    chain_shape::advance_until(run, shape.as_mut(), end, UNEVEN_CHUNK);
                } else {
                    let n = COMPUTE_CHUNK.min(length - run.steps());
                    chain_shape::advance(run, shape.as_mut(), n);
                }
                worked = true;
                if !more() {
                    break 'slices;
                }
            }
        }
        if worked && !self.computing() && self.view.is_none() {
            // A figure is shown whole; playing it replays it from the start.
            self.view = Some(self.head_tau());
        }
        worked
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
        self.settle(self.target.min(self.head_tau()));
    }

    /// Live runs are to be at `tau` now, with nothing owed from earlier frames.
    fn settle(&mut self, tau: f64) {
        self.target = tau;
        self.behind = 0.0;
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

    /// The time the reader is looking at: live, the clock's time (a run may be up to one
    /// uneven step ahead of it), never past the head.
    pub fn view_tau(&self) -> f64 {
        match self.view {
            Some(tau) => tau,
            None if self.length == 0 => self.target.clamp(0.0, self.head_tau()),
            None => self.head_tau(),
        }
    }

    /// True when the cursor is at the head and the run can still grow.
    fn live(&self) -> bool {
        self.view.is_none() && self.length == 0
    }

    /// Whether nothing is left to show: the cursor at the head of a fixed-length run, or of
    /// open runs that have all stopped. Playing on from here means replaying.
    pub fn ended(&self) -> bool {
        let at_head = self.view.is_none_or(|t| t >= self.head_tau());
        at_head
            && !self.computing()
            && (self.length > 0 || self.runs.iter().all(|r| r.stopped().is_some()))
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
        self.view = if tau >= head && (self.length == 0 || self.computing()) {
            None
        } else {
            Some(tau)
        };
        self.set_playing(false);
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

    /// Plays on from the cursor, or, when the run has ended (or is a figure being computed,
    /// followed at its head), plays it from its start.
    pub fn play(&mut self) {
        // A figure still being computed, shown at its head, plays from its start too.
        if self.ended() || (self.computing() && self.view.is_none()) {
            self.view = Some(0.0);
        }
        self.set_playing(true);
    }

    /// One animation frame at wall time `now_ms`: advances by the clock if playing.
    /// Returns whether anything moved.
    pub fn frame(&mut self, now_ms: f64, speed: f64) -> bool {
        self.frame_within(now_ms, speed, &mut || true)
    }

    /// [`Runner::frame`] with a budget: live runs step [`COMPUTE_CHUNK`] steps at a time and
    /// stop early once `more()` says the frame's time is up.
    pub fn frame_within(
        &mut self,
        now_ms: f64,
        speed: f64,
        more: &mut dyn FnMut() -> bool,
    ) -> bool {
        if !self.playing {
            return false;
        }
        let owed = self.clock.tau_due(now_ms, speed);
        let carry = speed * CATCH_UP_MS * 1e-3;
        owed > 0.0 && self.forward(owed, carry, more)
    }

    /// Advances every run to the target moved on by `owed` (and what earlier frames left),
    /// at most [`STEP_BUDGET_PER_FRAME`] steps over all runs, and no longer than `more()`
    /// allows. What is left is carried to the next frame up to `carry`, beyond it dropped:
    /// the simulation slows down instead of falling ever further behind.
    fn advance_live_by(&mut self, owed: f64, carry: f64, more: &mut dyn FnMut() -> bool) {
        let target = self.target + self.behind + owed;
        let cap = STEP_BUDGET_PER_FRAME / self.runs.len().max(1) as u64;
        let mut taken = vec![0; self.runs.len()];
        loop {
            let mut left = false;
            let runs = self.runs.iter_mut().zip(&mut self.shapes);
            for ((run, shape), taken) in runs.zip(&mut taken) {
                let most = chunk(run).min(cap - *taken);
                let steps = chain_shape::advance_until(run, shape.as_mut(), target, most);
                *taken += steps;
                left |= steps == most && most > 0;
            }
            if !left || !more() {
                break;
            }
        }
        // The cursor goes no further than every running run has got.
        let reached = self
            .runs
            .iter()
            .filter(|r| r.stopped().is_none())
            .map(Run::tau)
            .fold(f64::INFINITY, f64::min);
        let reached = if reached.is_finite() {
            reached
        } else {
            self.head_tau()
        };
        let dt = self.runs.first().map_or(0.0, |r| r.params().dt);
        self.target = if reached < target - 1e-9 * dt {
            reached
        } else {
            target
        };
        self.behind = (target - self.target).min(carry).max(0.0);
    }

    /// Moves `owed` simulated time forward: through the recording, then (open runs) live.
    fn forward(&mut self, owed: f64, carry: f64, more: &mut dyn FnMut() -> bool) -> bool {
        if self.live() {
            self.advance_live_by(owed, carry, more);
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
            self.settle(head);
        } else if self.computing() {
            self.view = Some(head); // waits at the head for the rest of the figure
        } else {
            self.view = Some(head);
            self.playing = false; // the end of a fixed-length run
        }
        true
    }

    /// One step forward: live, one step of the main run (one accepted step of the adaptive
    /// method, however long; one dt of a fixed-step one), the other runs brought up to its
    /// time; looking back, one recorded row.
    pub fn step(&mut self) {
        if self.live() {
            let mut runs = self.runs.iter_mut().zip(&mut self.shapes);
            if let Some((main, shape)) = runs.next() {
                chain_shape::advance(main, shape.as_mut(), 1);
                let tau = main.tau();
                for (run, shape) in runs {
                    chain_shape::advance_until(run, shape.as_mut(), tau, STEP_BUDGET_PER_FRAME);
                }
            }
            self.settle(self.runs.first().map_or(0.0, Run::tau));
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
                self.settle(self.head_tau());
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
        self.forward(tau_per_frame(speed), 0.0, &mut || true);
    }

    /// Moves the cursor to `fraction` (0 = release, 1 = head) of the recording.
    pub fn scrub(&mut self, fraction: f64) {
        let f = if fraction.is_finite() {
            fraction.clamp(0.0, 1.0)
        } else {
            1.0
        };
        // At the head of an open run, or of a figure still being computed: follow the head.
        self.view = if f >= 1.0 && (self.length == 0 || self.computing()) {
            self.settle(self.head_tau());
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
            let mut to = self.runs.iter().map(Run::tau).fold(0.0, f64::max);
            if self.computing() {
                to = to.max(self.end); // the axes of the whole figure while it is computed
            }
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
        let (from, to) = crate::charts::paged_window(tau, width);
        View { tau, from, to }
    }

    /// Advances every open run to time `tau` at the head at once (benchmarks, tests), at most
    /// `max_steps` steps each; the cursor goes live there.
    pub fn advance_live_until(&mut self, tau: f64, max_steps: u64) {
        if self.length > 0 {
            return;
        }
        for (run, shape) in self.runs.iter_mut().zip(&mut self.shapes) {
            chain_shape::advance_until(run, shape.as_mut(), tau, max_steps);
        }
        self.view = None;
        self.settle(tau.min(self.head_tau()));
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
        self.settle(self.head_tau());
    }

    /// Where the cursor is, as a fraction of the recording (0 at the release, also before
    /// anything is recorded).
    pub fn position(&self) -> f64 {
        let head = self.head_tau();
        if self.view.is_none() && head > 0.0 {
            1.0 // live, or a figure being computed: at the head
        } else if head > 0.0 {
            (self.view_tau() / head).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }
}
