//! Charts: plot descriptions (`Figure`) and one renderer generic over plotters' `DrawingBackend`,
//! so the page's canvases, the `springs figures` SVGs and the print export share the same code.
//!
//! Live plots draw in two layers: [`draw_axes`] (title, legend, mesh, labels, reference lines:
//! text is what costs, so only when the ranges change) returns a [`Frame`], and [`draw_series`]
//! redraws the data over that frame every animation frame, on an overlay canvas.
//! [`ColumnReducer`] (or [`reduce_xy`]) keeps long series to a few points per pixel column and
//! [`LiveRanges`] grows the axes in nice steps so they are rarely redrawn.
//!
//! Axes a student can read: `ticks.rs` picks steps of 1, 2, 2.5 or 5 × 10ⁿ and labels them
//! with one number of decimals, a factor ×10ⁿ or an offset in the title when the numbers are
//! huge, tiny or close together (`decimal.rs`, `offset.rs`); `layout.rs` gives each axis as
//! many ticks as its length allows and sizes the gutters from conservatively estimated text
//! extents (`text.rs`, nothing is measured), so no label overlaps another, a title or the plot,
//! or leaves the canvas; `mesh.rs`, `axes.rs` and `reference.rs` sketch it all as plain shapes
//! (`sketch.rs`), painted by one small generic function. [`Frame::labels`] lists every text
//! drawn with its box.
//!
//! Reading and comparing runs: `log_scale.rs` puts a y axis on a log scale labelled in decades,
//! `outliers.rs` fits the axes to the runs shown and clips a run that would bury the others,
//! `zoom.rs` maps pointer pixels to data and does the range arithmetic of zoom and pan, and
//! `crosshair.rs` reads each curve's value at the time under the pointer.
//!
//! A file or an export:
//! ```
//! use relativistic_springs::charts::{position_velocity, to_svg};
//! let tau: Vec<f64> = (0..100).map(|i| i as f64 * 0.1).collect();
//! let x: Vec<f64> = tau.iter().map(|t| t.cos()).collect();
//! let v: Vec<f64> = tau.iter().map(|t| -t.sin()).collect();
//! let svg = to_svg(&position_velocity(&tau, &x, &v), 800, 400).unwrap();
//! assert!(svg.contains("Position and velocity"));
//! ```
//!
//! A live plot, one frame (`axes` and `overlay` are two stacked canvases of the same size;
//! here SVG stands in for `CanvasBackend`):
//! ```
//! use plotters::prelude::*;
//! use relativistic_springs::charts::*;
//! let (tau, x) = (vec![0.0, 0.5, 1.0], vec![0.3, 0.26, 0.16]);
//! let (mut a, mut b) = (String::new(), String::new());
//! let axes = SVGBackend::with_string(&mut a, (800, 400)).into_drawing_area();
//! let overlay = SVGBackend::with_string(&mut b, (800, 400)).into_drawing_area();
//! let theme = Theme::light().with_scale(1.0); // the canvas's devicePixelRatio
//! let (mut live, mut reducer, mut frame) = (LiveRanges::new(), ColumnReducer::new(), None);
//! // every animation frame: grow the x axis first, and reduce over the axis range (stable,
//! // so the reducer only reads new rows), then let the y axis follow the reduced data
//! let grew = live.x.update(tau[0], tau[tau.len() - 1]);
//! let x_range = live.x.range().unwrap_or((0.0, 1.0));
//! let width = frame.as_ref().map_or(800, |f: &Frame| f.plot_width());
//! let mut fig = line_figure("Position", "time τ", "x", &[]);
//! fig.series.push(Series::new("x", reducer.update(&tau, &x, x_range, width), SeriesStyle::solid(0)));
//! if live.fit(&mut fig) || grew || frame.is_none() {
//!     frame = Some(draw_axes(&fig, &axes, &theme).unwrap()); // rare: ranges changed
//! }
//! // clear the overlay canvas here (ctx.clearRect), then:
//! draw_series(&fig, &overlay, frame.as_ref().unwrap(), &theme).unwrap();
//! ```

mod axes;
mod builders;
mod clip;
mod crosshair;
mod decimal;
mod error;
mod figure;
mod labels;
mod layout;
mod log_scale;
mod mesh;
mod offset;
mod outliers;
mod range;
mod reduce;
mod reference;
mod render;
mod sketch;
mod spacetime;
mod style;
mod text;
mod theme;
mod ticks;
mod titles;
mod zoom;

pub use builders::{
    amplitude_envelope, delay, energy, half_period, line_figure, period_amplitude, phase_portrait,
    position_velocity, spectrum, speed_fraction, Curve, Points,
};
pub use crosshair::{crosshair_values, value_at, CrosshairValue};
pub use decimal::{parse_superscript, scientific, superscript, MINUS};
pub use error::ChartError;
pub use figure::{Figure, Marker, Series, SeriesStyle};
pub use labels::{labels_json, LabelBox, LabelKind};
pub use layout::SHORT_CHART_PX;
pub use log_scale::{log_ticks, to_log_y, whole_decades, LOG_DECADES};
pub use outliers::{
    bounds_without, exits, mark_clipped, outlier_run, run_extents, CLIPPED_NOTE, OUTLIER_RATIO,
};
pub use range::{
    data_bounds, nice_bounds, nice_step, paged_window, AxisRange, GrowingRange, LiveRanges,
};
pub use reduce::{reduce_to_columns, reduce_xy, ColumnReducer};
pub use render::{
    draw, draw_axes, draw_series, draw_series_dashing, to_svg, to_svg_with, Frame, NativeDash,
};
pub use spacetime::{light_signals, spacetime, LightSignal};
pub use theme::{contrast_ratio, css, Theme, GHOST_COLOUR, OKABE_ITO, THEMES};
pub use ticks::{
    candidate_steps, compact_ticks_for_step, labelable, nice_ticks, tick_count, ticks_for_step,
    AxisTicks, Step, RESOLVABLE,
};
pub use zoom::{pan_by, zoom_about, PlotMapping, ZoomLimits};
