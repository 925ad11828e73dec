//! Relativistic Springs: a physics core for the relativistic and delayed harmonic oscillator
//! (after D. P. Clark, *Relativistic Springs*, Reed College 2011), with a WebAssembly page on top.
//!
//! The core modules name no web API and run natively; the browser half of `web` exists only on wasm32.

pub mod web;

pub mod analysis;
pub mod charts;
/// The `springs` command-line tool (native only: it writes files and streams to stdout).
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod csv;
pub mod csv_parts;
pub mod dense_history;
pub mod engines;
pub mod error;
pub mod event_watch;
pub mod events;
pub mod experiment;
/// The thesis's figures recomputed and written as CSV and SVG (native only: it writes files).
#[cfg(not(target_arch = "wasm32"))]
pub mod figures;
pub mod history;
pub mod models;
pub mod number;
pub mod order;
pub mod params;
pub mod path_bounds;
pub mod quantity;
pub mod resample;
pub mod retarded;
pub mod sample;
pub mod simulation;
pub mod step_log;
pub mod steppers;
pub mod swings;
pub mod trace;
pub mod watch;

pub use error::SpringsError;
pub use events::{Event, EventKind};
pub use params::{Method, Model, Params, Stiffness, MAX_STEPS};
pub use sample::Sample;
pub use simulation::Simulation;
pub use trace::{Column, Trace};
