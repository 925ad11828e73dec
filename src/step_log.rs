//! What a run notes after every step: its events (through the event watch), its swings, the
//! steps taken and the peak of stored history points. An engine hands its state over from
//! `Engine::advance_logged`, which each engine compiles for itself, so the per-step path
//! from the scheme to these notes has no dynamic call in it.

use crate::error::SpringsError;
use crate::event_watch::{EventWatch, Stepping};
use crate::params::Params;
use crate::swings::{SwingLog, SwingState};
use crate::watch::{Crossing, Watch};

/// The per-step notes of one run.
#[derive(Debug, Clone)]
pub struct StepLog {
    events: EventWatch,
    swings: SwingLog,
    steps: u64,
    peak_history_points: usize,
    two_mass: bool,
}

impl StepLog {
    /// Starts the notes at the release `first`, with the history the engine holds then.
    pub fn new(first: Watch, params: &Params, stepping: Stepping, history_points: usize) -> Self {
        let two_mass = params.is_two_mass();
        StepLog {
            events: EventWatch::new(first, params, stepping),
            swings: SwingLog::new(swing(two_mass, &first)),
            steps: 0,
            peak_history_points: history_points,
            two_mass,
        }
    }

    /// One more step taken: the state after it, the chain's fastest bead if it is at light
    /// speed or past it, the crossings located inside the step, the history points held now.
    /// Forced inline natively, into each engine's `advance_logged` loop (a call here cost a
    /// one-mass step a third of its time); the page's wasm is built for size and keeps one copy.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub fn after_step(
        &mut self,
        now: Watch,
        fast_bead: Option<(usize, f64)>,
        located: &[Crossing],
        history_points: usize,
    ) {
        self.steps += 1;
        let before = swing(self.two_mass, self.events.last_seen());
        self.events.observe(now, fast_bead, located);
        self.peak_history_points = self.peak_history_points.max(history_points);
        self.swings.step(before, swing(self.two_mass, &now));
    }

    /// The run stopped at `tau` on `e` (recorded as an event).
    pub fn stopped(&mut self, e: &SpringsError, tau: f64) {
        self.events.stopped(e, tau);
    }

    /// Steps taken so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The events watched for.
    pub fn events(&self) -> &EventWatch {
        &self.events
    }

    /// The swings seen so far.
    pub fn swings(&self) -> &SwingLog {
        &self.swings
    }

    /// The most history points the engine held after any step.
    pub fn peak_history_points(&self) -> usize {
        self.peak_history_points
    }
}

/// The state the swing log follows: the time, the displacement and its rate, mass 1's for one
/// mass, half the extension for two (see [`crate::swings`]).
#[inline(always)]
fn swing(two_mass: bool, w: &Watch) -> SwingState {
    if two_mass {
        (w.tau, 0.5 * (w.x1 - w.x2), 0.5 * (w.v1 - w.v2))
    } else {
        (w.tau, w.x1, w.v1)
    }
}
