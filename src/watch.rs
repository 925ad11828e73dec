//! What a run looks at after every step: the few watched values of the state, and the
//! crossings an engine located inside the step. A leaf module, so that the engines
//! (`steppers`) and what observes them (`event_watch`, `step_log`) can both name these types
//! without depending on each other.

/// The few values the simulation watches after every step (speeds, positions, retarded times).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Watch {
    /// Time at this state.
    pub tau: f64,
    /// Position of mass 1.
    pub x1: f64,
    /// Velocity of mass 1.
    pub v1: f64,
    /// Position of mass 2 (the wall, 0, for one-mass models).
    pub x2: f64,
    /// Velocity of mass 2.
    pub v2: f64,
    /// Retarded time of mass 1 (tau for one-mass models).
    pub r1: f64,
    /// Retarded time of mass 2 (tau for one-mass models).
    pub r2: f64,
}

/// Something located inside an adaptive step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Crossing {
    /// |v| of `mass` (1 or 2) reached 1 at `tau`.
    LightSpeed {
        /// When.
        tau: f64,
        /// Which mass.
        mass: u8,
    },
    /// 1 - |v| of `mass` fell below [`crate::steppers::dense_step::NEAR_LIGHT_DEFICIT`] at `tau`.
    NearLightSpeed {
        /// When.
        tau: f64,
        /// Which mass.
        mass: u8,
    },
}
