//! The plain-data description of a chart: a `Figure` holds labelled `Series` and reference lines,
//! and knows nothing about how or where it is drawn.

/// The shape drawn at each point of a marker series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// A filled circle.
    Circle,
    /// A filled square.
    Square,
    /// A diagonal cross.
    Cross,
    /// A filled triangle pointing up (a run clipped at the plot's top edge).
    Up,
    /// A filled triangle pointing down (a run clipped at the plot's bottom edge).
    Down,
}

/// How one series is drawn. Sizes are CSS px (the `Theme` scales them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeriesStyle {
    /// Index into the theme's palette (taken modulo its length).
    pub colour: usize,
    /// Line width in CSS px.
    pub width: f64,
    /// Dashed instead of solid.
    pub dashed: bool,
    /// Join the points with a line (false: markers only).
    pub line: bool,
    /// A marker at every point, if any.
    pub marker: Option<Marker>,
    /// Marker radius in CSS px.
    pub marker_size: f64,
}

impl Default for SeriesStyle {
    fn default() -> Self {
        SeriesStyle::solid(0)
    }
}

impl SeriesStyle {
    /// A solid 2 px line in palette colour `colour`.
    pub fn solid(colour: usize) -> SeriesStyle {
        SeriesStyle {
            colour,
            width: 2.0,
            dashed: false,
            line: true,
            marker: None,
            marker_size: 4.0,
        }
    }

    /// A dashed 2 px line in palette colour `colour` (for limits, laws and predictions).
    pub fn dashed(colour: usize) -> SeriesStyle {
        SeriesStyle {
            dashed: true,
            ..SeriesStyle::solid(colour)
        }
    }

    /// Markers only, no line (for a current state or measured points).
    pub fn markers(colour: usize, marker: Marker) -> SeriesStyle {
        SeriesStyle {
            line: false,
            marker: Some(marker),
            ..SeriesStyle::solid(colour)
        }
    }

    /// The same style with another line width (CSS px).
    pub fn with_width(self, width: f64) -> SeriesStyle {
        SeriesStyle { width, ..self }
    }

    /// The same style with a marker at every point.
    pub fn with_marker(self, marker: Marker) -> SeriesStyle {
        SeriesStyle {
            marker: Some(marker),
            ..self
        }
    }
}

/// One labelled set of points. Non-finite points break the line (a gap), so a series can hold
/// several disjoint segments separated by `(f64::NAN, f64::NAN)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text; an empty label keeps the series out of the legend.
    pub label: String,
    /// Data points (x, y).
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub style: SeriesStyle,
    /// The run it shows (the run's index in its widget or figure), if it belongs to one: a
    /// legend can then hide the run's series together, and the range fit can tell one run's
    /// data from another's (see `outliers.rs`).
    pub run: Option<usize>,
}

impl Series {
    /// A series from points.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>, style: SeriesStyle) -> Series {
        Series {
            label: label.into(),
            points,
            style,
            run: None,
        }
    }

    /// The same series, marked as showing run `run`.
    pub fn of_run(self, run: usize) -> Series {
        Series {
            run: Some(run),
            ..self
        }
    }

    /// A series from two columns; the longer one is cut to the shorter's length.
    pub fn from_xy(label: impl Into<String>, x: &[f64], y: &[f64], style: SeriesStyle) -> Series {
        Series::new(
            label,
            x.iter().copied().zip(y.iter().copied()).collect(),
            style,
        )
    }
}

/// A whole chart: title, axis labels, series, reference lines and ranges.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Figure {
    /// Caption above the plot (empty: none).
    pub title: String,
    /// Description of the x axis.
    pub x_label: String,
    /// Description of the y axis.
    pub y_label: String,
    /// Data, drawn in order (later series on top).
    pub series: Vec<Series>,
    /// Vertical reference lines: (x, label).
    pub vlines: Vec<(f64, String)>,
    /// Horizontal reference lines: (y, label).
    pub hlines: Vec<(f64, String)>,
    /// Explicit x range; `None` fits the data and reference lines with 5 % padding.
    pub x_range: Option<(f64, f64)>,
    /// Explicit y range; `None` fits the data in the x range and reference lines, padded.
    pub y_range: Option<(f64, f64)>,
    /// Draw a legend of the labelled series above the plot.
    pub legend: bool,
    /// Same data units per pixel on both axes (a spacetime diagram's light lines at 45°).
    pub equal_aspect: bool,
    /// Whether the explicit x and y ranges are a view's choice (a live plot's growing range)
    /// rather than bounds that matter: the axes may then widen them to whole tick steps, as
    /// they do automatic ranges, when a short axis would otherwise get too few ticks.
    pub soft_ranges: (bool, bool),
    /// The y values (points, reference lines, range) are log10 of the data, and the y axis is
    /// labelled in decades (10⁻³, 2×10⁻³, ...): set by [`to_log_y`](super::to_log_y).
    pub y_log: bool,
}

impl Figure {
    /// An empty figure with a legend and automatic ranges.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Figure {
        Figure {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            legend: true,
            ..Figure::default()
        }
    }

    /// Adds a series.
    pub fn with_series(mut self, series: Series) -> Figure {
        self.series.push(series);
        self
    }

    /// Adds a vertical reference line at `x`.
    pub fn with_vline(mut self, x: f64, label: impl Into<String>) -> Figure {
        self.vlines.push((x, label.into()));
        self
    }

    /// Adds a horizontal reference line at `y`.
    pub fn with_hline(mut self, y: f64, label: impl Into<String>) -> Figure {
        self.hlines.push((y, label.into()));
        self
    }

    /// Fixes the x range.
    pub fn with_x_range(mut self, lo: f64, hi: f64) -> Figure {
        self.x_range = Some((lo, hi));
        self
    }

    /// Fixes the y range.
    pub fn with_y_range(mut self, lo: f64, hi: f64) -> Figure {
        self.y_range = Some((lo, hi));
        self
    }

    /// Turns the legend on or off.
    pub fn with_legend(mut self, legend: bool) -> Figure {
        self.legend = legend;
        self
    }

    /// Asks for equal units per pixel on both axes.
    pub fn with_equal_aspect(mut self) -> Figure {
        self.equal_aspect = true;
        self
    }

    /// Reduces every series with [`reduce_to_columns`](super::reduce_to_columns) for a plot
    /// `pixel_width` device pixels wide showing `x_range` (e.g. `frame.x_range()`).
    pub fn reduce_to_columns(&mut self, x_range: (f64, f64), pixel_width: u32) {
        for s in &mut self.series {
            s.points = super::reduce_to_columns(&s.points, x_range, pixel_width);
        }
    }

    /// The labelled series, in the order the legend lists them.
    pub fn legend_entries(&self) -> impl Iterator<Item = &Series> {
        self.series.iter().filter(|s| !s.label.is_empty())
    }
}
