//! The one error type of the charts module.

use std::fmt;

/// What can go wrong while laying out or drawing a chart. Bad data points are not errors
/// (non-finite points are skipped); only what makes a chart impossible to draw is.
#[derive(Debug, Clone, PartialEq)]
pub enum ChartError {
    /// An explicit axis range that is not finite or not increasing, or data too wide to map.
    InvalidRange {
        /// `"x"` or `"y"`.
        axis: &'static str,
        /// Lower bound as given or found.
        lo: f64,
        /// Upper bound as given or found.
        hi: f64,
    },
    /// A drawing area too small to hold the axes and a plot.
    TooSmall {
        /// Width in device pixels.
        width: u32,
        /// Height in device pixels.
        height: u32,
    },
    /// An SVG size over the limit (20 000 px a side).
    TooLarge {
        /// Width asked for.
        width: u32,
        /// Height asked for.
        height: u32,
    },
    /// `draw_series` was given an area of another size than the one its `Frame` was made on.
    FrameMismatch {
        /// Size the frame was laid out for.
        expected: (u32, u32),
        /// Size of the area passed now.
        found: (u32, u32),
    },
    /// The drawing backend failed (canvas or SVG writer).
    Backend(String),
}

impl fmt::Display for ChartError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ChartError::InvalidRange { axis, lo, hi } => write!(
                f,
                "{axis} range [{lo}, {hi}]: bounds must be finite numbers with lower < upper"
            ),
            ChartError::TooSmall { width, height } => {
                write!(
                    f,
                    "chart area {width}x{height} px is too small to draw a plot"
                )
            }
            ChartError::TooLarge { width, height } => {
                write!(
                    f,
                    "chart size {width}x{height} px is over the limit of 20000 px a side"
                )
            }
            ChartError::FrameMismatch { expected, found } => write!(
                f,
                "series area is {}x{} px but the axes were laid out for {}x{} px",
                found.0, found.1, expected.0, expected.1
            ),
            ChartError::Backend(msg) => write!(f, "drawing failed: {msg}"),
        }
    }
}

impl std::error::Error for ChartError {}

/// Converts any plotters drawing error into a `ChartError::Backend` with its message.
pub(crate) fn backend<E: fmt::Display>(err: E) -> ChartError {
    ChartError::Backend(err.to_string())
}
