//! Watching a run step by step for what a reader must be told: a mass passing light speed (or
//! coming within 1e-15 of it), the retarded time losing its uniqueness or jumping far back, a
//! fixed step grown too coarse for the amplitude, the run stopping. Times between steps are
//! the engine's own where it located them on its continuous extension, else interpolated from
//! the states before and after the step, whatever its length.

use crate::error::SpringsError;
use crate::events::{Event, EventKind, LookbackCause};
use crate::history::hermite_zero;
use crate::params::Params;
use crate::watch::{Crossing, Watch};

/// Most events kept; later ones are only counted.
pub const MAX_EVENTS: usize = 10_000;

/// The events of one run so far and what the watch needs to tell the next ones.
#[derive(Debug, Clone)]
pub struct EventWatch {
    events: Vec<Event>,
    dropped: u64,
    prev: Watch,
    /// Two masses whose news travels: watch the retarded times.
    retarded: bool,
    /// Two moving masses (one-mass models keep mass 2, the wall, at rest).
    two_masses: bool,
    /// The spring's rest length L (the separation is L + x1 - x2).
    length: f64,
    /// The thesis's grid-rounded retarded time (its own tolerance for lookbacks).
    thesis_rounding: bool,
    /// Which masses have passed light speed.
    past_light: [bool; 2],
    last_zero: Option<f64>,
    behind: [Option<f64>; 2],
    /// Some bead of the chain was at light speed after the last step.
    bead_was_fast: bool,
    /// The fixed step, for a fixed-step method (`None` for the adaptive ones).
    fixed_step: Option<f64>,
    /// Largest |v| of each mass so far: the speed scale of its turning points.
    top_speed: [f64; 2],
    /// Which masses were reported within 1e-15 of light speed.
    near_light: [bool; 2],
    /// A fixed-step run not yet warned that its step is too coarse.
    watch_turns: bool,
}

/// How a run is stepped, as the watch needs to know it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stepping {
    /// The thesis's grid-rounded retarded time (its own tolerance for lookbacks).
    pub thesis_rounding: bool,
    /// The fixed step, for a fixed-step method (`None` for the adaptive ones).
    pub fixed_step: Option<f64>,
}

impl EventWatch {
    /// A watch of a run of `params`, stepped as `stepping` says, starting from the release
    /// state `first`.
    pub fn new(first: Watch, params: &Params, stepping: Stepping) -> EventWatch {
        EventWatch {
            events: Vec::new(),
            dropped: 0,
            prev: first,
            retarded: params.model.is_retarded(),
            two_masses: params.is_two_mass(),
            length: params.length,
            thesis_rounding: stepping.thesis_rounding,
            past_light: [false; 2],
            last_zero: None,
            behind: [None, None],
            bead_was_fast: false,
            fixed_step: stepping.fixed_step,
            top_speed: [first.v1.abs(), first.v2.abs()],
            near_light: [false; 2],
            watch_turns: stepping.fixed_step.is_some(),
        }
    }

    /// The events so far (at most [`MAX_EVENTS`]).
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// Events not kept because [`MAX_EVENTS`] were already stored.
    pub fn dropped(&self) -> u64 {
        self.dropped
    }

    /// The state after the last step looked at (the release before any).
    pub fn last_seen(&self) -> &Watch {
        &self.prev
    }

    /// Largest |v| of any mass seen so far.
    pub fn max_speed(&self) -> f64 {
        self.top_speed[0].max(self.top_speed[1])
    }

    /// Looks at the state after a step (and, for the chain, its fastest bead if that one is at
    /// light speed or faster), with the crossings the engine located inside the step. Called
    /// after every step: the common case (nothing happened) is a few comparisons, and whatever
    /// records an event is out of line.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    pub fn observe(&mut self, now: Watch, fast_bead: Option<(usize, f64)>, located: &[Crossing]) {
        let times = (self.prev.tau, now.tau);
        self.observe_mass(0, (self.prev.v1, now.v1), times, located);
        // One-mass models hold mass 2 (the wall) at rest: nothing to watch there.
        if self.two_masses {
            self.observe_mass(1, (self.prev.v2, now.v2), times, located);
        }
        if !located.is_empty() {
            self.near_light_speed(located);
        }
        if self.retarded {
            self.watch_lookbacks(now);
        }
        if fast_bead.is_some() != self.bead_was_fast {
            self.bead_changed(times.1, fast_bead);
        }
        self.prev = now;
    }

    /// The chain's fastest bead reached light speed (an event) or fell back below it.
    #[cold]
    fn bead_changed(&mut self, tau: f64, fast_bead: Option<(usize, f64)>) {
        if let Some((bead, speed)) = fast_bead {
            self.record(Event {
                tau,
                mass: None,
                kind: EventKind::BeadLightSpeed { bead, speed },
            });
        }
        self.bead_was_fast = fast_bead.is_some();
    }

    /// Mass i's speed across the step: light speed passed (at the engine's located time if it
    /// has one), its turning points.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn observe_mass(
        &mut self,
        i: usize,
        (v0, v1): (f64, f64),
        (t0, t1): (f64, f64),
        located: &[Crossing],
    ) {
        let s1 = v1.abs();
        // A plain comparison rather than f64::max: a NaN speed is not kept either way, and this
        // runs twice a step.
        if s1 > self.top_speed[i] {
            self.top_speed[i] = s1;
        }
        if s1 >= 1.0 && v0.abs() < 1.0 {
            self.passed_light_speed(i, (v0.abs(), s1), (t0, t1), located);
        }
        // A turning point (the velocity changed sign during the step) of a fixed-step run.
        if self.watch_turns && v0 * v1 < 0.0 && t1 > t0 {
            self.watch_turning(i, (v0, v1), (t0, t1));
        }
    }

    /// Mass i passed light speed during the step: at the engine's located time if it has one,
    /// else where the speed's chord across the step reaches 1.
    #[cold]
    fn passed_light_speed(
        &mut self,
        i: usize,
        (s0, s1): (f64, f64),
        (t0, t1): (f64, f64),
        located: &[Crossing],
    ) {
        let mass = i as u8 + 1;
        let when = located
            .iter()
            .find_map(|c| match *c {
                Crossing::LightSpeed { tau, mass: m } if m == mass => Some(tau),
                _ => None,
            })
            .unwrap_or(t0 + (t1 - t0) * (1.0 - s0) / (s1 - s0));
        self.light_speed(i, when, s1);
    }

    /// Once per mass: the engine located 1 - |v| falling below 1e-15.
    #[cold]
    fn near_light_speed(&mut self, located: &[Crossing]) {
        for c in located {
            if let Crossing::NearLightSpeed { tau, mass } = *c {
                let i = usize::from(mass.clamp(1, 2) - 1);
                if !self.near_light[i] {
                    self.near_light[i] = true;
                    let kind = EventKind::NearLightSpeed;
                    self.record(Event {
                        tau,
                        mass: Some(mass),
                        kind,
                    });
                }
            }
        }
    }

    /// A fixed-step run at a turning point of mass i: the turning lasts about
    /// |v|max / |dv/dtau|, dv/dtau taken across the step; under 10 dt the step is too coarse.
    #[cold]
    fn watch_turning(&mut self, i: usize, (v0, v1): (f64, f64), (t0, t1): (f64, f64)) {
        let Some(dt) = self.fixed_step else { return };
        let rate = (v1 - v0).abs() / (t1 - t0);
        let turning_time = self.top_speed[i] / rate;
        if turning_time < 10.0 * dt {
            self.watch_turns = false;
            self.record(Event {
                tau: t1,
                mass: Some(i as u8 + 1),
                kind: EventKind::StepTooCoarse { turning_time, dt },
            });
        }
    }

    fn light_speed(&mut self, i: usize, tau: f64, speed: f64) {
        let mass = Some(i as u8 + 1);
        self.record(Event {
            tau,
            mass,
            kind: EventKind::LightSpeed { speed },
        });
        // Once a mass has passed light speed the retarded times may branch.
        if self.retarded && !self.past_light.iter().any(|&p| p) {
            self.record(Event {
                tau,
                mass: None,
                kind: EventKind::NotUnique,
            });
        }
        self.past_light[i] = true;
    }

    /// Forced inline natively like [`EventWatch::observe`]: a call here cost the thesis schemes,
    /// whose step is cheap, about 4 % of their instructions.
    #[cfg_attr(not(target_arch = "wasm32"), inline(always))]
    fn watch_lookbacks(&mut self, now: Watch) {
        let (t0, h) = (self.prev.tau, now.tau - self.prev.tau);
        // The separation L + x1 - x2 (for L = 0 exactly x1 - x2: adding +0 changes no sign).
        let d0 = self.length + (self.prev.x1 - self.prev.x2);
        let d1 = self.length + (now.x1 - now.x2);
        if d1 == 0.0 || (d0 != 0.0 && d0.signum() != d1.signum()) {
            let slopes = (self.prev.v1 - self.prev.v2, now.v1 - now.v2);
            self.last_zero = Some(t0 + h * hermite_zero(d0, d1, slopes.0, slopes.1, h));
        }
        let Some(zero) = self.last_zero else { return };
        for (i, (r, v_source)) in [(now.r1, now.v2), (now.r2, now.v1)].into_iter().enumerate() {
            // The tolerance is never negative: most steps are decided before computing it.
            if r >= zero || self.behind[i] == Some(zero) {
                continue;
            }
            let allowed = self.lookback_tolerance(v_source, h, now.tau);
            if r < zero - allowed {
                self.behind[i] = Some(zero);
                let cause = if self.past_light.iter().any(|&p| p) {
                    LookbackCause::PastLightSpeed
                } else if self.thesis_rounding {
                    LookbackCause::ThesisRounding
                } else {
                    LookbackCause::Numerical
                };
                let kind = EventKind::LookbackJump {
                    retarded_time: r,
                    last_zero: zero,
                    cause,
                };
                self.record(Event {
                    tau: now.tau,
                    mass: Some(i as u8 + 1),
                    kind,
                });
            }
        }
    }

    /// How far behind the last zero a retarded time may be found without the motion being
    /// at fault. The thesis's BisectWhile accepts any index with |F| < 10 dt, and F changes by
    /// dt (1 - sigma v_source) per index, so its rounding reaches 10 dt / (1 - |v_source|). The
    /// accurate solve is exact up to the rounding of its residual, a few ulps of tau, which the
    /// slope 1 - sigma v_source of tau - s - |x_test - x_source(s)| turns into a spread of the
    /// root of ulps / (1 - |v_source|): next to a meeting at nearly light speed (1 - v = 4.5e-7
    /// in the combined run a = 0.5 at tau = 220) that is 1e-7, more than a landing step's 1e-3 dt.
    fn lookback_tolerance(&self, v_source: f64, dt: f64, tau: f64) -> f64 {
        if self.thesis_rounding {
            dt * (1.0 + 10.0 / (1.0 - v_source.abs().min(0.99)))
        } else {
            let slope = (1.0 - v_source.abs()).abs().max(f64::EPSILON);
            1e-3 * dt + 16.0 * f64::EPSILON * tau.abs().max(1.0) / slope
        }
    }

    /// Records why the run stopped at `tau` (errors that stop a run in mid-course only).
    pub fn stopped(&mut self, e: &SpringsError, tau: f64) {
        let (tau, kind) = match *e {
            SpringsError::NonFinite { tau } => (tau, EventKind::NonFinite),
            SpringsError::HistoryOverflow { tau, points } => {
                (tau, EventKind::HistoryCap { points })
            }
            SpringsError::TooManySteps { max, .. } => (tau, EventKind::StepCap { max }),
            SpringsError::StepTooSmall { tau, .. } => (tau, EventKind::StepCollapsed),
            SpringsError::InvalidParam { .. }
            | SpringsError::NothingMoves { .. }
            | SpringsError::UnsupportedMethod { .. } => return,
        };
        self.record(Event {
            tau,
            mass: None,
            kind,
        });
    }

    fn record(&mut self, e: Event) {
        if self.events.len() < MAX_EVENTS {
            self.events.push(e);
        } else {
            self.dropped += 1;
        }
    }
}
