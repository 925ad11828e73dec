//! A simulation: the engine (model + scheme + state) for validated parameters, stepped one step
//! at a time, with the events a reader should be told about (see [`crate::events`]).

use crate::engines::build_engine;
use crate::error::SpringsError;
use crate::event_watch::EventWatch;
use crate::event_watch::Stepping;
use crate::events::Event;
use crate::models::chain::EnergySplit;
use crate::params::{Method, Model, Params, MAX_STEPS};
use crate::sample::Sample;
use crate::steppers::work::Work;
use crate::steppers::{Engine, Watch};
use crate::swings::SwingLog;

/// A run in progress: owns the engine and what happened so far.
pub struct Simulation {
    params: Params,
    engine: Box<dyn Engine>,
    steps: u64,
    watch: EventWatch,
    peak_history_points: usize,
    swings: SwingLog,
    asks: Asks,
}

/// Which of the engine's optional answers a run reads after each step (the others are the
/// trait's defaults for this engine: no beads, no located crossings, no history).
#[derive(Debug, Clone, Copy)]
struct Asks {
    beads: bool,
    crossings: bool,
    history: bool,
}

/// The displacement the swing log follows, and its rate: mass 1's for one mass, half the
/// extension for two (see [`crate::swings`]).
fn swing(params: &Params, w: &Watch) -> (f64, f64) {
    if params.is_two_mass() {
        (0.5 * (w.x1 - w.x2), 0.5 * (w.v1 - w.v2))
    } else {
        (w.x1, w.v1)
    }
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
        let first = engine.watch();
        let watch = EventWatch::new(first, params, stepping);
        let mut swings = SwingLog::new();
        let (d, rate) = swing(params, &first);
        swings.observe(first.tau, d, rate);
        Ok(Simulation {
            params: params.clone(),
            steps: 0,
            watch,
            peak_history_points: engine.history_points(),
            swings,
            engine,
            asks: Asks {
                beads: params.model == Model::Chain,
                crossings: method == Method::Adaptive && params.is_two_mass(),
                history: params.is_two_mass(),
            },
        })
    }

    /// The parameters of this run.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Advances one step. An error stops the run: it is also recorded as an event (the state
    /// ran away, the history or the step count reached its cap).
    pub fn step(&mut self) -> Result<(), SpringsError> {
        let result = if self.steps >= MAX_STEPS {
            Err(SpringsError::TooManySteps {
                requested: self.steps + 1,
                max: MAX_STEPS,
            })
        } else {
            self.engine.step()
        };
        if let Err(e) = result {
            self.watch.stopped(&e, self.engine.tau());
            return Err(e);
        }
        self.steps += 1;
        let e = &self.engine;
        let now = e.watch();
        // Each dynamic call costs a few nanoseconds of a one-mass step that takes about 15:
        // ask only the engines that can answer something other than the default.
        let asks = self.asks;
        let fast_bead = if asks.beads { e.fast_bead() } else { None };
        let located = if asks.crossings { e.crossings() } else { &[] };
        self.watch.observe(now, fast_bead, located);
        if asks.history {
            self.peak_history_points = self.peak_history_points.max(e.history_points());
        }
        let (d, rate) = swing(&self.params, &now);
        self.swings.observe(now.tau, d, rate);
        Ok(())
    }

    /// Advances `steps` fixed steps (refused up front if the run would pass [`MAX_STEPS`]).
    pub fn advance(&mut self, steps: u64) -> Result<(), SpringsError> {
        let total = self.steps.saturating_add(steps);
        if total > MAX_STEPS {
            return Err(SpringsError::TooManySteps {
                requested: total,
                max: MAX_STEPS,
            });
        }
        for _ in 0..steps {
            self.step()?;
        }
        Ok(())
    }

    /// Current time, as the engine keeps it.
    pub fn tau(&self) -> f64 {
        self.engine.tau()
    }

    /// Steps taken so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The current state, all columns.
    pub fn sample(&self) -> Sample {
        self.engine.sample()
    }

    /// The events so far, in order (at most [`crate::event_watch::MAX_EVENTS`]).
    pub fn events(&self) -> &[Event] {
        self.watch.events()
    }

    /// Events not kept because [`crate::event_watch::MAX_EVENTS`] were already stored.
    pub fn events_dropped(&self) -> u64 {
        self.watch.dropped()
    }

    /// The swings so far, seen at every step (zero crossings and turning points).
    pub fn swings(&self) -> &SwingLog {
        &self.swings
    }

    /// Largest |v| of any mass seen so far (a fraction of c).
    pub fn max_speed(&self) -> f64 {
        self.watch.max_speed()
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
            peak_history_points: self.peak_history_points,
            ..self.engine.work()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::events::EventKind;
    use crate::params::{Model, Stiffness};

    /// The answers a run does not ask for (see `Asks`) are the trait's defaults at every step,
    /// for every model and method, at releases that reach light speed, lookback jumps and (for
    /// the chain) fast beads: skipping them loses nothing.
    #[test]
    fn unasked_engine_answers_are_the_defaults() {
        for &model in Model::ALL {
            for &method in Method::ALL {
                let (a, beads, length) = match model {
                    Model::Chain => (0.9, Some(4), 0.5),
                    _ => (0.9, None, 0.0),
                };
                let p = Params {
                    model,
                    method,
                    a,
                    dt: 0.01,
                    beads,
                    length,
                    ..Params::default()
                };
                let Ok(mut sim) = Simulation::new(&p) else {
                    continue;
                };
                for _ in 0..2000 {
                    if sim.step().is_err() {
                        break;
                    }
                    let (e, asks) = (&sim.engine, sim.asks);
                    let label = format!("{model:?} {method:?} at tau = {}", e.tau());
                    assert!(asks.beads || e.fast_bead().is_none(), "{label}: fast bead");
                    assert!(
                        asks.crossings || e.crossings().is_empty(),
                        "{label}: crossings"
                    );
                    assert!(asks.history || e.history_points() == 0, "{label}: history");
                }
            }
        }
    }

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
