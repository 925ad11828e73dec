//! The browser layer: exported handles the page's JavaScript drives.
//!
//! The plain-data parts (chapters, settings, the fixed-step clock, the runner with its
//! playback cursor) name no browser API and are tested natively; the parts that touch the
//! DOM and canvases exist only on wasm32.

pub mod chain_shape;
pub mod chapter;
pub mod clock;
pub mod csv_export;
pub mod description;
pub mod display_units;
pub mod drag;
pub mod energy_scale;
pub mod event_list;
pub mod export;
pub mod figures;
mod figures_analysis;
mod figures_spacetime;
mod figures_spring;
mod figures_xy;
pub mod frame_budget;
pub mod ghosts;
pub mod json;
pub mod kept_runs;
pub mod messages;
pub mod plot_figure;
pub mod plot_nav;
pub mod plot_units;
pub mod readout;
pub mod recording;
pub mod runner;
pub mod scene_json;
pub mod scene_layout;
pub mod selection;
pub mod setting_specs;
pub mod settings;
pub mod snapshot;
pub mod track;
pub mod view_choice;
pub mod xy_choice;

#[cfg(target_arch = "wasm32")]
mod bench;
#[cfg(target_arch = "wasm32")]
mod drag_held;
#[cfg(target_arch = "wasm32")]
mod layout_bar;
#[cfg(target_arch = "wasm32")]
mod page_clock;
#[cfg(target_arch = "wasm32")]
mod panic;
#[cfg(target_arch = "wasm32")]
mod plot_panel;
#[cfg(target_arch = "wasm32")]
mod plots;
#[cfg(target_arch = "wasm32")]
mod scene;
#[cfg(target_arch = "wasm32")]
mod scene_bars;
#[cfg(target_arch = "wasm32")]
mod scene_handles;
#[cfg(target_arch = "wasm32")]
mod scene_kept;
#[cfg(target_arch = "wasm32")]
mod scene_parts;
#[cfg(target_arch = "wasm32")]
mod surface;
#[cfg(target_arch = "wasm32")]
mod widget;
#[cfg(target_arch = "wasm32")]
mod widget_choice;
#[cfg(target_arch = "wasm32")]
mod widget_drag;
#[cfg(target_arch = "wasm32")]
mod widget_frame;
#[cfg(target_arch = "wasm32")]
mod widget_kept;
#[cfg(target_arch = "wasm32")]
mod widget_plots;
#[cfg(target_arch = "wasm32")]
mod widget_xy;

#[cfg(target_arch = "wasm32")]
pub use bench::core_steps_per_second;
#[cfg(target_arch = "wasm32")]
pub use widget::Widget;

/// Installs the panic hook: a Rust panic is reported in the console and on the page.
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen(start)]
pub fn start() {
    panic::install();
}

/// The page's allocator: talc instead of Rust's default dlmalloc, 3.2 KB less of the gzipped
/// wasm (with realloc-in-place left out: a growing Vec copies, as it does across dlmalloc's
/// chunks anyway); BENCHMARKS.md, "Why the wasm is built for size".
#[cfg(all(target_arch = "wasm32", not(target_feature = "atomics")))]
#[global_allocator]
static ALLOCATOR: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();
