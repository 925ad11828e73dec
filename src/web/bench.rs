//! A benchmark entry for the browser: the core's stepping alone, timed in wasm, on the same
//! workloads as the native `cargo bench --bench steps`, so the two can be compared.

use wasm_bindgen::prelude::*;

use crate::params::{Method, Model, Params, Stiffness};
use crate::simulation::Simulation;

/// Steps per second of `steps` steps of `model`/`method` released at `a` with step `dt`
/// (best of `repeats` runs), timed with `performance.now()`.
#[wasm_bindgen]
pub fn core_steps_per_second(
    model: &str,
    method: &str,
    a: f64,
    dt: f64,
    steps: u32,
    repeats: u32,
) -> Result<f64, JsValue> {
    let js = |e: crate::error::SpringsError| JsValue::from(js_sys::Error::new(&e.to_string()));
    let params = Params {
        model: model.parse::<Model>().map_err(js)?,
        method: method.parse::<Method>().map_err(js)?,
        stiffness: Stiffness::Plain,
        a,
        dt,
        ..Params::default()
    };
    let clock = web_sys::window()
        .and_then(|w| w.performance())
        .ok_or_else(|| JsValue::from_str("no performance clock"))?;
    let mut best = f64::INFINITY;
    for _ in 0..repeats.max(1) {
        let mut sim = Simulation::new(&params).map_err(js)?;
        let start = clock.now();
        sim.advance(u64::from(steps)).map_err(js)?;
        best = best.min(clock.now() - start);
        std::hint::black_box(sim.sample());
    }
    Ok(f64::from(steps) / (best.max(1e-3) * 1e-3))
}
