//! A simulation: the engine (model + scheme + state) for validated parameters, stepped one step
//! at a time, with the events a reader should be told about (see [`crate::events`]).

use crate::engines::build_engine;
use crate::error::SpringsError;
use crate::event_watch::Stepping;
use crate::events::Event;
use crate::models::chain::EnergySplit;
use crate::params::{Method, Params, MAX_STEPS};
use crate::sample::Sample;
use crate::step_log::StepLog;
use crate::steppers::work::Work;
use crate::steppers::Engine;
use crate::swings::SwingLog;

/// A run in progress: owns the engine and what happened so far.
pub struct Simulation {
    params: Params,
    engine: Box<dyn Engine>,
    log: StepLog,
}

impl Simulation {
    /// Validates the parameters and sets the run up at tau = 0.
    pub fn new(params: &Params) -> Result<Simulation, SpringsError> {
        params.validate()?;
        let engine = build_engine(params)?;
        let method = params.resolved_method()?;
        let stepping = Stepping {
            thesis_rounding: method == Method::Thesis,
            fixed_step: (method != Method::Adaptive).then_some(params.dt),
        };
        let log = StepLog::new(engine.watch(), params, stepping, engine.history_points());
        Ok(Simulation {
            params: params.clone(),
            engine,
            log,
        })
    }

    /// The parameters of this run.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Advances one step. An error stops the run: it is also recorded as an event (the state
    /// ran away, the history or the step count reached its cap).
    pub fn step(&mut self) -> Result<(), SpringsError> {
        if self.log.steps() >= MAX_STEPS {
            let e = SpringsError::TooManySteps {
                requested: self.log.steps() + 1,
                max: MAX_STEPS,
            };
            self.log.stopped(&e, self.engine.tau());
            return Err(e);
        }
        self.engine.advance_logged(1, &mut self.log)
    }

    /// Advances `steps` fixed steps (refused up front if the run would pass [`MAX_STEPS`]).
    pub fn advance(&mut self, steps: u64) -> Result<(), SpringsError> {
        let total = self.log.steps().saturating_add(steps);
        if total > MAX_STEPS {
            return Err(SpringsError::TooManySteps {
                requested: total,
                max: MAX_STEPS,
            });
        }
        self.engine.advance_logged(steps, &mut self.log)
    }

    /// Current time, as the engine keeps it.
    pub fn tau(&self) -> f64 {
        self.engine.tau()
    }

    /// Steps taken so far.
    pub fn steps(&self) -> u64 {
        self.log.steps()
    }

    /// The current state, all columns.
    pub fn sample(&self) -> Sample {
        self.engine.sample()
    }

    /// The events so far, in order (at most [`crate::event_watch::MAX_EVENTS`]).
    pub fn events(&self) -> &[Event] {
        self.log.events().events()
    }

    /// Events not kept because [`crate::event_watch::MAX_EVENTS`] were already stored.
    pub fn events_dropped(&self) -> u64 {
        self.log.events().dropped()
    }

    /// The swings so far, seen at every step (zero crossings and turning points).
    pub fn swings(&self) -> &SwingLog {
        self.log.swings()
    }

    /// Largest |v| of any mass seen so far (a fraction of c).
    pub fn max_speed(&self) -> f64 {
        self.log.events().max_speed()
    }

    /// History points stored for the retarded times (0 for one-mass models): bounded by the
    /// lookback, not by the length of the run.
    pub fn history_points(&self) -> usize {
        self.engine.history_points()
    }

    /// Proper time of the mass, for the one-mass relativistic model (`None` otherwise).
    pub fn proper_time(&self) -> Option<f64> {
        self.engine.proper_time()
    }

    /// The energy split between the masses and the spring, for the chain (`None` otherwise).
    pub fn energy_split(&self) -> Option<EnergySplit> {
        self.engine.energy_split()
    }

    /// The chain's displacements now, mass 1 first, then the beads, then mass 2 (`None` for
    /// the other models).
    pub fn chain_positions(&self) -> Option<&[f64]> {
        self.engine.chain_positions()
    }

    /// The state at a time inside the last step from the engine's continuous extension (the
    /// adaptive two-mass method's; `None` for engines without one, and outside the last step).
    pub fn sample_at(&self, tau: f64) -> Option<Sample> {
        self.engine.sample_at(tau)
    }

    /// What the run cost so far: steps, rejections, evaluations, retarded-time solves, the
    /// peak of history points and the bytes the history holds.
    pub fn work(&self) -> Work {
        Work {
            peak_history_points: self.log.peak_history_points(),
            ..self.engine.work()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::events::EventKind;
    use crate::params::{Model, Stiffness};

    fn run(params: Params, steps: u64) -> Simulation {
        let mut sim = Simulation::new(&params).expect("valid params");
        sim.advance(steps).expect("run");
        sim
    }

    #[test]
    fn classical_follows_cosine() {
        for method in [Method::Leapfrog, Method::Rk4, Method::Adaptive] {
            let p = Params {
                model: Model::Classical,
                a: 0.5,
                dt: 0.001,
                method,
                ..Params::default()
            };
            let sim = run(p, 10_000);
            let s = sim.sample();
            assert!((s.tau - 10.0).abs() < 1e-12);
            assert!(
                (s.x1 - 0.5 * 10f64.cos()).abs() < 1e-6,
                "{method:?} {}",
                s.x1
            );
            assert!((s.energy - 0.125).abs() < 1e-7);
            assert_eq!((s.x2, s.r1), (0.0, s.tau));
        }
    }

    #[test]
    fn classical_outruns_light_and_is_flagged() {
        let p = Params {
            model: Model::Classical,
            a: 2.0,
            dt: 0.001,
            ..Params::default()
        };
        let sim = run(p, 2000);
        // |v| = 2 sin(tau) reaches 1 at tau = pi/6.
        let Some(Event { tau, mass, .. }) = sim.events().first().copied() else {
            panic!("no light-speed event")
        };
        assert!(matches!(sim.events()[0].kind, EventKind::LightSpeed { speed } if speed >= 1.0));
        assert_eq!(mass, Some(1));
        assert!((tau - std::f64::consts::FRAC_PI_6).abs() < 1e-5, "{tau}");
        assert!((sim.max_speed() - 2.0).abs() < 1e-5);
    }

    #[test]
    fn relativistic_conserves_energy_and_stays_below_light() {
        let p = Params {
            model: Model::Relativistic,
            a: 1.7,
            dt: 0.001,
            ..Params::default()
        };
        let e0 = 1.0 + 0.5 * 1.7 * 1.7;
        let sim = run(p, 20_000);
        assert!((sim.sample().energy - e0).abs() < 1e-6);
        assert!(sim.max_speed() < 1.0);
        assert!(sim.events().is_empty());
    }

    #[test]
    fn rest_frame_keeps_the_proper_time_circle() {
        for method in [Method::Leapfrog, Method::Rk4, Method::Adaptive] {
            let p = Params {
                model: Model::Relativistic,
                stiffness: Stiffness::RestFrame,
                a: 1.0,
                dt: 0.001,
                method,
                ..Params::default()
            };
            let sim = run(p, 10_000);
            let s = sim.sample();
            assert!((s.energy - 0.5).abs() < 1e-6, "{method:?} {}", s.energy);
            let phase = s.p1.atan2(s.x1);
            let proper = sim.proper_time().expect("proper time");
            // x = cos s, p = -sin s on the circle.
            let wrapped = (phase + proper).rem_euclid(std::f64::consts::TAU);
            assert!(
                wrapped.min(std::f64::consts::TAU - wrapped) < 1e-6,
                "{wrapped}"
            );
        }
    }

    #[test]
    fn step_cap_is_enforced() {
        let mut sim = Simulation::new(&Params::default()).expect("valid");
        let e = sim.advance(MAX_STEPS + 1).unwrap_err();
        assert!(matches!(e, SpringsError::TooManySteps { .. }));
        assert_eq!(sim.steps(), 0);
    }
}
