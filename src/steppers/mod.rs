//! How to advance: the integration schemes, and the engines that pair a model with a scheme.
//! A stepper only steps; it keeps its scratch buffers so a step allocates nothing.
//!
//! | model                      | accurate                 | thesis               | leapfrog, rk4, adaptive |
//! |----------------------------|--------------------------|----------------------|-------------------------|
//! | classical, relativistic    | [`leapfrog`]             | [`dopri`] (adaptive) | [`leapfrog`], [`rk4`], [`dopri`] |
//! | delayed                    | [`rk4_retarded`]         | [`thesis_verlet`]    | rk4 = accurate, adaptive = [`adaptive_retarded`]; leapfrog refused |
//! | combined                   | [`rk4_retarded`]         | [`momentum_verlet`]  | rk4 = accurate, adaptive = [`adaptive_retarded`]; leapfrog refused |
//! | chain                      | [`chain_verlet`]         | refused              | leapfrog = accurate; others refused |
//!
//! The delayed and combined models with a rest length L > 0 (model R) run on [`rk4_retarded`]
//! and [`adaptive_retarded`]; the thesis's schemes refuse a rest length. The adaptive methods
//! take a tolerance (`Params::tol`: 1e-12 for one mass, 1e-9 for two by default); the two-mass
//! one steps unevenly, its continuous extension being its history ([`crate::dense_history`]).

pub mod adaptive_config;
pub mod adaptive_engine;
pub mod adaptive_retarded;
pub mod bisect_while;
pub mod bracket;
pub mod breaks;
pub mod chain_verlet;
pub mod dense_step;
pub mod dopri;
pub mod dp5;
pub mod grid_history;
pub mod leapfrog;
pub mod momentum_verlet;
pub mod one_mass;
pub mod rk4;
pub mod rk4_breaks;
pub mod rk4_retarded;
pub mod step_size;
pub mod thesis_verlet;
pub mod work;

use crate::error::SpringsError;
use crate::models::chain::EnergySplit;
use crate::models::OneMass;
use crate::sample::Sample;
use crate::step_log::StepLog;
pub use crate::watch::Watch;
use dense_step::Crossing;
use work::Work;

/// A one-mass scheme: advances the state (x, p, s) of `model` by exactly `h`.
pub trait OneMassStepper<M: OneMass> {
    /// One step of size h (an adaptive scheme may take internal sub-steps).
    fn step(&mut self, model: &M, y: &mut [f64; 3], h: f64);
}

impl Watch {
    /// The whole sample of an engine with Newtonian momentum (p = v) at this state, with
    /// `energy` as its model defines it.
    pub fn newtonian_sample(&self, energy: f64) -> Sample {
        Sample {
            tau: self.tau,
            x1: self.x1,
            v1: self.v1,
            p1: self.v1,
            x2: self.x2,
            v2: self.v2,
            p2: self.v2,
            r1: self.r1,
            r2: self.r2,
            energy,
        }
    }
}

/// A model paired with a scheme, owning the state: what [`crate::simulation::Simulation`] drives.
pub trait Engine {
    /// Advances by exactly one fixed step dt.
    fn step(&mut self) -> Result<(), SpringsError>;
    /// Time at the current state (an engine with uneven steps keeps its own; never assume
    /// steps x dt).
    fn tau(&self) -> f64;
    /// Steps taken so far.
    fn steps(&self) -> u64;
    /// The current state, all columns.
    fn sample(&self) -> Sample;
    /// The values watched for events, cheaper than a full sample.
    fn watch(&self) -> Watch;
    /// Stored history points (both masses), the memory that grows with the lookback.
    fn history_points(&self) -> usize {
        0
    }
    /// The mass's proper time, for one-mass relativistic models.
    fn proper_time(&self) -> Option<f64> {
        None
    }
    /// For the chain: the fastest bead and its speed when some bead moves at light speed or
    /// faster now (`None` otherwise, and for models without beads).
    fn fast_bead(&self) -> Option<(usize, f64)> {
        None
    }
    /// The energy split between the masses and the spring, for models that keep one.
    fn energy_split(&self) -> Option<EnergySplit> {
        None
    }
    /// For the chain: the displacements of every point now, mass 1, the beads, mass 2
    /// (`None` for models without beads). The page draws the spring's coil through them.
    fn chain_positions(&self) -> Option<&[f64]> {
        None
    }
    /// The state at a time inside the last step from the engine's continuous extension, for
    /// engines that have one (`None` otherwise, and outside the last step).
    fn sample_at(&self, _tau: f64) -> Option<Sample> {
        None
    }
    /// Light-speed crossings the engine located inside the last step, if it locates them.
    fn crossings(&self) -> &[Crossing] {
        &[]
    }
    /// Steps, rejections, evaluations, retarded-time solves and history bytes so far (the
    /// peak of history points is the simulation's to track).
    fn work(&self) -> Work {
        Work {
            accepted: self.steps(),
            ..Work::default()
        }
    }
    /// Takes `steps` steps, handing the state after each to `log`; the first error stops it
    /// (and is logged). A provided method, so each engine has its own copy in which `step`,
    /// `watch` and the optional answers are direct calls the compiler can inline (their
    /// defaults fold away): one dynamic call per batch instead of several per step, which a
    /// one-mass step of about 15 ns notices (BENCHMARKS.md).
    fn advance_logged(&mut self, steps: u64, log: &mut StepLog) -> Result<(), SpringsError> {
        for _ in 0..steps {
            if let Err(e) = self.step() {
                log.stopped(&e, self.tau());
                return Err(e);
            }
            let located = self.crossings();
            log.after_step(
                self.watch(),
                self.fast_bead(),
                located,
                self.history_points(),
            );
        }
        Ok(())
    }
}
