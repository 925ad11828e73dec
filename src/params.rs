//! Run parameters: which model, which method, the initial state and the time step, with validation.

use crate::analysis::chain_modes::BEADS_ALLOWED;
use crate::error::SpringsError;
use crate::history::PreHistory;
use crate::models::chain::Chain;
use std::fmt;
use std::str::FromStr;

/// Cap on the number of steps of one run (checked by [`crate::simulation::Simulation::advance`]).
pub const MAX_STEPS: u64 = 100_000_000;
/// Largest allowed time step. Every method is stable and meaningful below it
/// (leapfrog needs dt < 2/omega with omega <= sqrt(2); the thesis bisection tolerance is 10 dt).
pub const MAX_DT: f64 = 0.1;
/// Smallest allowed time step: it bounds the number of history points a lookback spans.
pub const MIN_DT: f64 = 1e-5;
/// Largest allowed |position| at release (in units of x0 = c sqrt(m/k)).
pub const MAX_AMPLITUDE: f64 = 20.0;
/// Smallest tolerance the adaptive methods accept: below it the local error estimates are
/// rounding noise for states of order one.
pub const MIN_TOL: f64 = 1e-13;
/// Largest tolerance the adaptive methods accept: above it their steps follow nothing.
pub const MAX_TOL: f64 = 1e-2;
/// Largest allowed rest length L of the spring (same units; the lookback grows with it).
pub const MAX_LENGTH: f64 = 20.0;

/// The equations of motion, one per chapter of the thesis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Model {
    /// x'' = -x: the classical oscillator, one mass on a wall spring (introduction).
    Classical,
    /// Relativistic momentum, one mass on a wall spring (chapter 1).
    Relativistic,
    /// Two masses, retarded Hooke force, Newtonian momentum (chapter 2).
    Delayed,
    /// Two masses, retarded force and relativistic momentum (chapter 3).
    Combined,
    /// Two masses joined by a spring with a body: N beads, Newtonian (beyond the thesis).
    Chain,
}

/// How the spring constant depends on the test mass's motion (relativistic models only).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Stiffness {
    /// kappa = 1: the spring constant is the same in every frame.
    Plain,
    /// kappa = sqrt(1 - v^2) = 1/gamma: the stiffness is constant in the test mass's rest frame
    /// (thesis section 3.4).
    RestFrame,
}

/// The integration method. `Accurate` picks the model's best default.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    /// The model's best default: leapfrog for one-mass models, RK4 with Hermite history for
    /// two-mass models.
    Accurate,
    /// The thesis's own scheme: Verlet with a grid-rounded retarded time (chapter 2), momentum
    /// Verlet (chapter 3); for one-mass models, which the thesis integrated with Mathematica's
    /// adaptive NDSolve, it means the adaptive method.
    Thesis,
    /// Störmer–Verlet (kick-drift-kick), one-mass models only.
    Leapfrog,
    /// Classical fourth-order Runge–Kutta (with Hermite history for two-mass models).
    Rk4,
    /// Adaptive Dormand–Prince 5(4), one-mass models only.
    Adaptive,
}

macro_rules! named_enum {
    ($ty:ident, $what:literal, $( $var:ident => $name:literal ),+ $(,)?) => {
        impl $ty {
            /// Every variant, in display order.
            pub const ALL: &'static [$ty] = &[$( $ty::$var ),+];
            /// The lower-case name used on the command line and in the page.
            pub fn as_str(&self) -> &'static str {
                match self { $( $ty::$var => $name ),+ }
            }
        }
        impl FromStr for $ty {
            type Err = SpringsError;
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                let t = s.trim().to_ascii_lowercase();
                $( if t == $name { return Ok($ty::$var); } )+
                let names: Vec<&str> = vec![$( $name ),+];
                Err(SpringsError::invalid($what, s, format!("must be one of {}", names.join(", "))))
            }
        }
        impl fmt::Display for $ty {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

named_enum!(Model, "model", Classical => "classical", Relativistic => "relativistic",
            Delayed => "delayed", Combined => "combined", Chain => "chain");
named_enum!(Stiffness, "stiffness", Plain => "plain", RestFrame => "rest-frame");
named_enum!(Method, "method", Accurate => "accurate", Thesis => "thesis", Leapfrog => "leapfrog",
            Rk4 => "rk4", Adaptive => "adaptive");

impl Model {
    /// True for the models with two masses (the delayed ones and the chain).
    pub fn is_two_mass(&self) -> bool {
        matches!(self, Model::Delayed | Model::Combined | Model::Chain)
    }
    /// True for the models whose force is retarded (delayed, combined).
    pub fn is_retarded(&self) -> bool {
        matches!(self, Model::Delayed | Model::Combined)
    }
    /// True for the models with relativistic momentum (speeds stay below 1).
    pub fn is_relativistic(&self) -> bool {
        matches!(self, Model::Relativistic | Model::Combined)
    }
    /// The methods this model accepts, as typed by a user.
    pub fn allowed_methods(&self) -> &'static str {
        if *self == Model::Chain {
            "accurate, leapfrog"
        } else if self.is_two_mass() {
            "accurate, adaptive, rk4, thesis"
        } else {
            "accurate, thesis, leapfrog, rk4, adaptive"
        }
    }
}

/// Everything that defines a run. Positions in units of x0 = c sqrt(m/k), speeds in units of c,
/// time in units of t0 = sqrt(m/k).
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// The equations of motion.
    pub model: Model,
    /// Spring-constant variant (used by the relativistic models only).
    pub stiffness: Stiffness,
    /// Release position of mass 1 (for one-mass models, the distance from the wall's rest point).
    pub a: f64,
    /// Initial velocity of mass 1 (fraction of c, |v1| < 1). Before tau = 0 the accurate
    /// two-mass method takes each mass in uniform motion at its initial velocity (so, released
    /// from rest, held at its release point), except after a kick ([`Params::is_kick`]), when
    /// everything was at rest; the thesis schemes never look before tau = 0, which amounts to
    /// holding the mass at its release point. The chain starts with its beads at rest.
    pub v1: f64,
    /// Release position of mass 2; `None` is the symmetric release x2 = -a (two-mass models only).
    pub x2: Option<f64>,
    /// Initial velocity of mass 2 (two-mass models only).
    pub v2: f64,
    /// Fixed time step.
    pub dt: f64,
    /// Integration method.
    pub method: Method,
    /// Rest length L of the spring between the two masses (delayed and combined models: model
    /// R, 0 being the thesis's models; the chain: L > 0). Positions are then displacements from
    /// each mass's place, +L/2 for mass 1 and -L/2 for mass 2.
    pub length: f64,
    /// Number of beads of the chain (in [`crate::analysis::chain_modes::BEADS`]); `None` for
    /// every other model.
    pub beads: Option<usize>,
    /// Tolerance of the adaptive methods, relative and absolute, per step; `None` for the
    /// method's default (1e-9 for the two-mass models, 1e-12 for one mass).
    pub tol: Option<f64>,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            model: Model::Relativistic,
            stiffness: Stiffness::Plain,
            a: 1.0,
            v1: 0.0,
            x2: None,
            v2: 0.0,
            dt: 0.005,
            method: Method::Accurate,
            length: 0.0,
            beads: None,
            tol: None,
        }
    }
}

impl Params {
    /// True when the model has two masses.
    pub fn is_two_mass(&self) -> bool {
        self.model.is_two_mass()
    }

    /// Mass 2's release position: `x2`, or -a for the symmetric release (0, the wall, for one-mass
    /// models).
    pub fn release_x2(&self) -> f64 {
        if self.is_two_mass() {
            self.x2.unwrap_or(-self.a)
        } else {
            0.0
        }
    }

    /// A kick: both masses start at their equilibrium places (a = x2 = 0) and only their
    /// velocities set them going. Everything is at rest before tau = 0 and the velocities jump
    /// at tau = 0, so nothing reaches mass 2 before a signal can; every other release has the
    /// masses in uniform motion before tau = 0 (docs/physics.md §Pre-history).
    pub fn is_kick(&self) -> bool {
        self.is_two_mass() && self.a == 0.0 && self.release_x2() == 0.0
    }

    /// What the masses did before tau = 0, for the retarded models' history.
    pub fn pre_history(&self) -> PreHistory {
        if self.is_kick() {
            PreHistory::Rest
        } else {
            PreHistory::UniformMotion
        }
    }

    /// The chain of the chain model (`None` for other models or invalid length and beads).
    pub fn chain(&self) -> Option<Chain> {
        let beads = self.beads.filter(|_| self.model == Model::Chain)?;
        Chain::checked(self.length, beads).ok()
    }

    /// The concrete method used (never `Accurate`), or an error naming the allowed methods.
    pub fn resolved_method(&self) -> Result<Method, SpringsError> {
        if self.model == Model::Chain {
            return match self.method {
                Method::Accurate | Method::Leapfrog => Ok(Method::Leapfrog),
                _ => Err(self.unsupported()),
            };
        }
        let two = self.is_two_mass();
        match (self.method, two) {
            (Method::Accurate, false) => Ok(Method::Leapfrog),
            (Method::Accurate, true) => Ok(Method::Rk4),
            (Method::Thesis, false) => Ok(Method::Adaptive),
            (Method::Leapfrog, true) => Err(self.unsupported()),
            (m, _) => Ok(m),
        }
    }

    fn unsupported(&self) -> SpringsError {
        SpringsError::UnsupportedMethod {
            model: self.model.as_str(),
            method: self.method.as_str(),
            allowed: self.model.allowed_methods(),
        }
    }

    /// Checks every value; the error names the first wrong one and what is allowed.
    pub fn validate(&self) -> Result<(), SpringsError> {
        check_dt(self.dt)?;
        check_position("a", self.a)?;
        check_speed("v1", self.v1)?;
        if self.is_two_mass() {
            if let Some(x2) = self.x2 {
                check_position("x2", x2)?;
            }
            check_speed("v2", self.v2)?;
        } else {
            let only = "only the two-mass models (delayed, combined, chain) have a second mass";
            if let Some(x2) = self.x2 {
                return Err(SpringsError::invalid("x2", x2, only));
            }
            if self.v2 != 0.0 {
                return Err(SpringsError::invalid("v2", self.v2, only));
            }
        }
        let extension = self.a - self.release_x2();
        if extension == 0.0 && self.v1 == 0.0 && self.v2 == 0.0 {
            return Err(SpringsError::NothingMoves {
                two_mass: self.is_two_mass(),
                a: self.a,
                x2: self.release_x2(),
            });
        }
        self.check_tolerance()?;
        self.check_spring()
    }

    /// The tolerance: a sane number, and only for a run whose method has one.
    fn check_tolerance(&self) -> Result<(), SpringsError> {
        let method = self.resolved_method()?;
        let Some(tol) = self.tol else { return Ok(()) };
        if !(tol.is_finite() && (MIN_TOL..=MAX_TOL).contains(&tol)) {
            let allowed = format!(
                "must be a finite tolerance in [{MIN_TOL:e}, {MAX_TOL}] (relative and absolute, \
                 per step of the adaptive method)"
            );
            return Err(SpringsError::invalid("tol", tol, allowed));
        }
        if method != Method::Adaptive {
            let allowed = format!(
                "only the adaptive method has a tolerance (this run's method is {method}; \
                 choose method adaptive)"
            );
            return Err(SpringsError::invalid("tol", tol, allowed));
        }
        Ok(())
    }

    /// The rest length and the beads: which models have them, and the chain's step limit.
    fn check_spring(&self) -> Result<(), SpringsError> {
        let length = self.length;
        if !(length.is_finite() && (0.0..=MAX_LENGTH).contains(&length)) {
            let allowed = format!("must be a rest length from 0 to {MAX_LENGTH}");
            return Err(SpringsError::invalid("length", length, allowed));
        }
        if length != 0.0 && !self.is_two_mass() {
            let allowed = "only the two-mass models (delayed, combined, chain) have a rest length";
            return Err(SpringsError::invalid("length", length, allowed));
        }
        if length != 0.0 && self.method == Method::Thesis {
            let allowed = "the thesis's schemes have no rest length (use method accurate or rk4)";
            return Err(SpringsError::invalid("length", length, allowed));
        }
        match (self.model, self.beads) {
            (Model::Chain, None) => Err(SpringsError::invalid(
                "beads",
                "none",
                format!("the chain model needs a number of beads, {BEADS_ALLOWED}"),
            )),
            (Model::Chain, Some(beads)) => {
                Chain::checked(length, beads)?.check_step(self.dt, MIN_DT)
            }
            (_, Some(beads)) => Err(SpringsError::invalid(
                "beads",
                beads,
                "only the chain model has beads",
            )),
            (_, None) => Ok(()),
        }
    }
}

fn check_dt(dt: f64) -> Result<(), SpringsError> {
    if dt.is_finite() && (MIN_DT..=MAX_DT).contains(&dt) {
        Ok(())
    } else {
        Err(SpringsError::invalid(
            "dt",
            dt,
            format!("must be a number from {MIN_DT:e} to {MAX_DT}"),
        ))
    }
}

fn check_position(name: &'static str, x: f64) -> Result<(), SpringsError> {
    if x.is_finite() && x.abs() <= MAX_AMPLITUDE {
        Ok(())
    } else {
        Err(SpringsError::invalid(
            name,
            x,
            format!("must be a number from -{MAX_AMPLITUDE} to {MAX_AMPLITUDE}"),
        ))
    }
}

fn check_speed(name: &'static str, v: f64) -> Result<(), SpringsError> {
    // Every model starts below light speed: the retarded-time pre-history needs it, and for the
    // relativistic models p = v/sqrt(1 - v^2) must exist.
    if v.is_finite() && v.abs() < 1.0 {
        Ok(())
    } else {
        Err(SpringsError::invalid(
            name,
            v,
            "must be a speed strictly between -1 and 1 (a fraction of light speed)".to_string(),
        ))
    }
}
