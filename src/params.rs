//! Run parameters: which model, which method, the initial state and the time step, with validation.

use crate::error::SpringsError;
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
            Delayed => "delayed", Combined => "combined");
named_enum!(Stiffness, "stiffness", Plain => "plain", RestFrame => "rest-frame");
named_enum!(Method, "method", Accurate => "accurate", Thesis => "thesis", Leapfrog => "leapfrog",
            Rk4 => "rk4", Adaptive => "adaptive");

impl Model {
    /// True for the models with two masses and a retarded force.
    pub fn is_two_mass(&self) -> bool {
        matches!(self, Model::Delayed | Model::Combined)
    }
    /// True for the models with relativistic momentum (speeds stay below 1).
    pub fn is_relativistic(&self) -> bool {
        matches!(self, Model::Relativistic | Model::Combined)
    }
    /// The methods this model accepts, as typed by a user.
    pub fn allowed_methods(&self) -> &'static str {
        if self.is_two_mass() {
            "accurate, rk4, thesis"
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
    /// from rest, held at its release point); the thesis schemes never look before tau = 0,
    /// which amounts to holding the mass at its release point.
    pub v1: f64,
    /// Release position of mass 2; `None` is the symmetric release x2 = -a (two-mass models only).
    pub x2: Option<f64>,
    /// Initial velocity of mass 2 (two-mass models only).
    pub v2: f64,
    /// Fixed time step.
    pub dt: f64,
    /// Integration method.
    pub method: Method,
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

    /// The concrete method used (never `Accurate`), or an error naming the allowed methods.
    pub fn resolved_method(&self) -> Result<Method, SpringsError> {
        let two = self.is_two_mass();
        match (self.method, two) {
            (Method::Accurate, false) => Ok(Method::Leapfrog),
            (Method::Accurate, true) => Ok(Method::Rk4),
            (Method::Thesis, false) => Ok(Method::Adaptive),
            (Method::Leapfrog | Method::Adaptive, true) => Err(SpringsError::UnsupportedMethod {
                model: self.model.as_str(),
                method: self.method.as_str(),
                allowed: self.model.allowed_methods(),
            }),
            (m, _) => Ok(m),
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
            if let Some(x2) = self.x2 {
                return Err(SpringsError::invalid(
                    "x2",
                    x2,
                    "only the two-mass models (delayed, combined) have a second mass",
                ));
            }
            if self.v2 != 0.0 {
                return Err(SpringsError::invalid(
                    "v2",
                    self.v2,
                    "only the two-mass models (delayed, combined) have a second mass",
                ));
            }
        }
        let extension = self.a - self.release_x2();
        if extension == 0.0 && self.v1 == 0.0 && self.v2 == 0.0 {
            return Err(SpringsError::invalid(
                "a",
                self.a,
                "the spring must start stretched (a != x2, or a != 0 for one mass) \
                 or a mass must move: nothing would happen",
            ));
        }
        self.resolved_method().map(|_| ())
    }
}

fn check_dt(dt: f64) -> Result<(), SpringsError> {
    if dt.is_finite() && (MIN_DT..=MAX_DT).contains(&dt) {
        Ok(())
    } else {
        Err(SpringsError::invalid(
            "dt",
            dt,
            format!("must be a finite number in [{MIN_DT:e}, {MAX_DT}]"),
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
            format!("must be a finite number with |{name}| <= {MAX_AMPLITUDE}"),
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
            format!("must be a finite speed with |{name}| < 1 (a fraction of light speed)"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for m in Model::ALL {
            assert_eq!(m.as_str().parse::<Model>(), Ok(*m));
        }
        for m in Method::ALL {
            assert_eq!(m.as_str().parse::<Method>(), Ok(*m));
        }
        for s in Stiffness::ALL {
            assert_eq!(s.as_str().parse::<Stiffness>(), Ok(*s));
        }
        let e = "newton".parse::<Model>().unwrap_err().to_string();
        assert_eq!(
            e,
            "model = newton: must be one of classical, relativistic, delayed, combined"
        );
    }

    #[test]
    fn default_is_valid_and_bad_values_are_named() {
        assert_eq!(Params::default().validate(), Ok(()));
        let bad = |p: Params, name: &str| {
            let e = p.validate().unwrap_err().to_string();
            assert!(e.starts_with(&format!("{name} = ")), "{e}");
        };
        bad(
            Params {
                dt: 0.0,
                ..Params::default()
            },
            "dt",
        );
        bad(
            Params {
                dt: f64::NAN,
                ..Params::default()
            },
            "dt",
        );
        bad(
            Params {
                dt: 0.5,
                ..Params::default()
            },
            "dt",
        );
        bad(
            Params {
                a: f64::INFINITY,
                ..Params::default()
            },
            "a",
        );
        bad(
            Params {
                a: 25.0,
                ..Params::default()
            },
            "a",
        );
        bad(
            Params {
                a: 0.0,
                ..Params::default()
            },
            "a",
        );
        bad(
            Params {
                v1: 1.0,
                ..Params::default()
            },
            "v1",
        );
        bad(
            Params {
                x2: Some(0.5),
                ..Params::default()
            },
            "x2",
        );
        let two = Params {
            model: Model::Delayed,
            ..Params::default()
        };
        bad(
            Params {
                x2: Some(1.0),
                ..two.clone()
            },
            "a",
        );
        bad(
            Params {
                method: Method::Leapfrog,
                ..two.clone()
            },
            "method",
        );
        assert_eq!(two.release_x2(), -1.0);
        assert_eq!(two.resolved_method(), Ok(Method::Rk4));
    }
}
