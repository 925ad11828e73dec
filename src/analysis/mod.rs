//! Analysis of oscillator runs and the analytic results they are checked against.
//!
//! Everything here is a pure function of numbers or slices: nothing depends on the
//! simulation, so views, the CLI and tests can use it on any recorded trace.
//!
//! - [`exact`]: exact periods (quadrature and elliptic integrals) of the models without delay.
//! - [`reference`]: the period a run of a model is measured against.
//! - [`quadrature`]: Gauss–Legendre rules used by `exact` and `prediction`.
//! - [`crossings`]: zero crossings, turning points, half-periods and the amplitude envelope.
//! - [`spectrum`]: windowed power spectrum of a sampled position and its peak frequency.
//! - [`growth`]: the first-order growth law of the delayed (Newtonian) model.
//! - [`period_law`]: the undelayed two-mass period T(A) and a point of a predicted growth.
//! - [`prediction`]: chapter 3's period predictions for the combined model.
//! - [`adiabatic`]: the first-order adiabatic growth law behind one of those predictions.
//! - [`chain_modes`]: the chain's vibration frequencies (model C) and their continuum limit.
//! - [`energy_parts`]: where a run's energy sits at one instant (each mass, the spring).
//! - [`delay_mode`]: model R's exponential growth rate at small amplitude.
//! - [`units`]: conversion of nondimensional values to SI for a chosen mass and spring.

pub mod adiabatic;
pub mod chain_modes;
pub mod crossings;
pub mod delay_mode;
pub mod energy_parts;
pub mod exact;
pub mod fft;
pub mod growth;
pub mod period_law;
pub mod prediction;
pub mod quadrature;
pub mod reference;
pub mod spectrum;
pub mod units;
