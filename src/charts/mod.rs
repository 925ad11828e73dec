//! Charts: plot descriptions (`Figure`) and one renderer generic over plotters' `DrawingBackend`,
//! so the page's canvases, the `springs figures` SVGs and the print export share the same code.
//!
//! Live plots draw in two layers: [`draw_axes`] (title, legend, mesh, labels, reference lines:
//! text is what costs, so only when the ranges change) returns a [`Frame`], and [`draw_series`]
//! redraws the data over that frame every animation frame, on an overlay canvas.
//! [`reduce_to_columns`] keeps long series to a few points per pixel column and
//! [`LiveRanges`] grows the axes in nice steps so they are rarely redrawn.

mod axes;
mod builders;
mod clip;
mod error;
mod figure;
mod range;
mod reduce;
mod render;
mod spacetime;
mod theme;

pub use builders::{
    amplitude_envelope, delay, energy, half_period, line_figure, period_amplitude, phase_portrait,
    position_velocity, spectrum, speed_fraction, Curve, Points, COUPLED_FREQUENCY,
};
pub use error::ChartError;
pub use figure::{Figure, Marker, Series, SeriesStyle};
pub use range::{data_bounds, nice_bounds, nice_step, AxisRange, GrowingRange, LiveRanges};
pub use reduce::{reduce_to_columns, reduce_xy};
pub use render::{draw, draw_axes, draw_series, to_svg, to_svg_with, Frame};
pub use spacetime::{light_signals, spacetime, LightSignal, WINDOW_CROSSINGS};
pub use theme::{contrast_ratio, Theme, OKABE_ITO};
