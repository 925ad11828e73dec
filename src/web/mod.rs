//! The browser layer: exported handles the page's JavaScript drives.

use wasm_bindgen::prelude::*;

/// Installs the panic hook so a Rust panic is reported in the console instead of freezing silently.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}
