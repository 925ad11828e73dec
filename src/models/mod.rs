//! The equations of motion, one file per model. A model only evaluates derivatives; steppers
//! advance it and the simulation owns both.

pub mod chain;
pub mod classical;
pub mod combined;
pub mod delayed;
pub mod relativistic;
pub mod two_mass_model;

pub use classical::Classical;
pub use combined::Combined;
pub use delayed::Delayed;
pub use relativistic::Relativistic;
pub use two_mass_model::TwoMassModel;

/// gamma = sqrt(1 + p^2) for a unit mass with momentum p (c = 1).
#[inline]
pub fn gamma_of_momentum(p: f64) -> f64 {
    (1.0 + p * p).sqrt()
}

/// Largest speed below 1 in f64: p / gamma rounds to 1 for |p| > 1e8, which must not read as
/// light speed.
pub const MAX_SUBLIGHT_SPEED: f64 = 1.0 - f64::EPSILON / 2.0;

/// v = p / sqrt(1 + p^2), kept below 1 in floating point.
#[inline]
pub fn velocity_of_momentum(p: f64) -> f64 {
    (p / gamma_of_momentum(p)).clamp(-MAX_SUBLIGHT_SPEED, MAX_SUBLIGHT_SPEED)
}

/// p = v / sqrt(1 - v^2), the relativistic momentum of a unit mass at speed v (|v| < 1).
#[inline]
pub fn momentum_of_velocity(v: f64) -> f64 {
    v / (1.0 - v * v).sqrt()
}

/// One mass on a spring fixed to a wall at x = 0. State (x, p, s): position, momentum and the
/// mass's own clock s (proper time for relativistic models, lab time for the classical one).
pub trait OneMass {
    /// dx/dtau as a function of the momentum, as a reader is shown it.
    fn velocity(&self, p: f64) -> f64;
    /// dx/dtau as the steppers use it: [`OneMass::velocity`] unless a model says otherwise.
    #[inline]
    fn rate(&self, p: f64) -> f64 {
        self.velocity(p)
    }
    /// dp/dtau, the spring force (possibly scaled by a stiffness factor).
    fn force(&self, x: f64, p: f64) -> f64;
    /// ds/dtau, the rate of the mass's own clock.
    fn clock_rate(&self, p: f64) -> f64;
    /// The momentum that goes with an initial velocity.
    fn momentum(&self, v: f64) -> f64;
    /// The energy reported for this model (see each model's documentation).
    fn energy(&self, x: f64, p: f64) -> f64;
    /// Solves q = p + h2 * force(x, q) for the leapfrog half kick. Explicit when the force does
    /// not depend on the momentum (the default).
    fn half_kick(&self, x: f64, p: f64, h2: f64) -> f64 {
        p + h2 * self.force(x, p)
    }
    /// The derivative of the state (x, p, s).
    #[inline]
    fn derivs(&self, y: &[f64; 3], dy: &mut [f64; 3]) {
        dy[0] = self.rate(y[1]);
        dy[1] = self.force(y[0], y[1]);
        dy[2] = self.clock_rate(y[1]);
    }
}

/// Two masses joined by a spring whose force travels at light speed. Per mass i the state is
/// (x_i, p_i); the force on mass i depends on its own state and on the other mass's position at
/// the retarded time r_i = tau - |x_i(tau) - x_j(r_i)|.
pub trait TwoMass {
    /// dx/dtau as a function of the momentum.
    fn velocity(&self, p: f64) -> f64;
    /// dt times the velocity, rounded the way the thesis appendix writes it (dt p / gamma).
    fn displacement(&self, p: f64, dt: f64) -> f64 {
        dt * self.velocity(p)
    }
    /// dp/dtau of a test mass at (x, p) whose source was at `source_retarded` at the retarded time.
    fn force(&self, x: f64, p: f64, source_retarded: f64) -> f64;
    /// The momentum that goes with an initial velocity.
    fn momentum(&self, v: f64) -> f64;
    /// The energy reported for this model from (x1, p1, x2, p2) (see the model's documentation).
    fn energy(&self, x1: f64, p1: f64, x2: f64, p2: f64) -> f64;
    /// 1 - |v| for momentum p, computed without the cancellation of 1 - |p / gamma| where the
    /// model caps speeds (negative once a Newtonian mass outruns light).
    fn speed_deficit(&self, p: f64) -> f64 {
        1.0 - self.velocity(p).abs()
    }
}
