//! Relativistic Springs: a physics core for the relativistic and delayed harmonic oscillator
//! (after D. P. Clark, *Relativistic Springs*, Reed College 2011), with a WebAssembly page on top.
//!
//! The core modules name no web API and run natively; the browser half of `web` exists only on wasm32.

pub mod web;

pub mod analysis;
