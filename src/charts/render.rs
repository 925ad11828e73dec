//! Drawing a `Figure` on any plotters backend, in two layers: the axes (once per range change)
//! and the series (every frame, over the saved `Frame`), plus SVG output for files and export.

use plotters::chart::ChartState;
use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;

use std::sync::Arc;

use super::axes;
use super::clip::clipped_pieces;
use super::error::{backend, ChartError};
use super::figure::{Figure, Series};
use super::labels::LabelBox;
use super::layout::{self, MeshLayout};
use super::mesh;
use super::range::{resolve_ranges, AxisRange};
use super::reference;
use super::sketch::Sketch;
use super::style::{draw_markers, line_style, Coord};
use super::text::Rect;
use super::theme::Theme;
use super::zoom::PlotMapping;

/// What `draw_axes` laid out: the plot rectangle and the data-to-pixel mapping, so that
/// `draw_series` can draw over it (on the same or another, same-sized area) without any text.
#[derive(Clone)]
pub struct Frame {
    state: ChartState<Coord>,
    area: (u32, u32),
    top: u32,
    plot: (i32, i32, u32, u32),
    x_range: (f64, f64),
    y_range: (f64, f64),
    /// The figure's own ranges it was drawn for (the drawn ones may be wider).
    requested: (Option<AxisRange>, Option<AxisRange>),
    labels: Arc<[LabelBox]>,
}

impl Frame {
    /// The x range drawn.
    pub fn x_range(&self) -> (f64, f64) {
        self.x_range
    }

    /// The y range drawn.
    pub fn y_range(&self) -> (f64, f64) {
        self.y_range
    }

    /// The plot rectangle (left, top, width, height) in device pixels within the area.
    pub fn plot_rect(&self) -> (i32, i32, u32, u32) {
        self.plot
    }

    /// The plot rectangle and the ranges it shows, for mapping pointer pixels (device px of
    /// the area) to data and back.
    pub fn mapping(&self) -> PlotMapping {
        let (l, t, w, h) = self.plot;
        PlotMapping {
            rect: (f64::from(l), f64::from(t), f64::from(w), f64::from(h)),
            x: self.x_range,
            y: self.y_range,
        }
    }

    /// The plot's width in device pixels: the `pixel_width` to give `reduce_to_columns`.
    pub fn plot_width(&self) -> u32 {
        self.plot.2
    }

    /// The size of the area the frame was laid out on.
    pub fn area_size(&self) -> (u32, u32) {
        self.area
    }

    /// Every text the axes layer drew (title, legend, tick labels, axis titles, reference
    /// labels) with the box it is estimated to take (device px of the area).
    pub fn labels(&self) -> &[LabelBox] {
        &self.labels
    }

    /// Whether `fig`'s explicit ranges are the ones this frame was drawn for (if not, the
    /// axes need redrawing). Automatic ranges always count as changed.
    pub fn matches(&self, fig: &Figure) -> bool {
        let given = (fig.x_range, fig.y_range);
        given.0.is_some() && given.1.is_some() && given == self.requested
    }
}

/// Draws the axes layer: background, title, legend, grid and frame with tick labels and axis
/// titles, and reference lines. Returns the `Frame` for `draw_series`.
pub fn draw_axes<DB: DrawingBackend>(
    fig: &Figure,
    area: &DrawingArea<DB, Shift>,
    theme: &Theme,
) -> Result<Frame, ChartError> {
    let dims = area.dim_in_pixel();
    layout::guess_plot_size(theme, dims, 0)?;
    let (mut sketch, top, mesh) = above_and_layout(fig, theme, dims)?;
    let (x, y) = mesh.ranges;
    let (_, chart_area) = area.split_vertically(top);
    let chart = ChartBuilder::on(&chart_area)
        .margin_top(mesh.top_margin)
        .margin_right(mesh.right)
        .x_label_area_size(mesh.bottom)
        .y_label_area_size(mesh.left)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(backend)?;
    let base = area.get_base_pixel();
    let coord = chart.as_coord_spec().clone();
    let to_px = |vx: f64, vy: f64| {
        let (px, py) = coord.translate(&(vx, vy));
        (px - base.0, py - base.1)
    };
    sketch_chart(&mut sketch, fig, theme, &mesh, (&to_px, dims));
    area.fill(&theme.background).map_err(backend)?;
    sketch.paint(area, theme)?;
    let plot_base = chart.plotting_area().get_base_pixel();
    let (pw, ph) = chart.plotting_area().dim_in_pixel();
    Ok(Frame {
        state: chart.into_chart_state(),
        area: dims,
        top,
        plot: (plot_base.0 - base.0, plot_base.1 - base.1, pw, ph),
        x_range: x,
        y_range: y,
        requested: (fig.x_range, fig.y_range),
        labels: Arc::from(sketch.boxes),
    })
}

/// The title and legend sketched, the height they take, and the mesh laid out below them.
fn above_and_layout(
    fig: &Figure,
    theme: &Theme,
    dims: (u32, u32),
) -> Result<(Sketch, u32, MeshLayout), ChartError> {
    let mut sketch = Sketch::default();
    let title_h = axes::sketch_title(&mut sketch, fig, theme, dims.0);
    let top = title_h + axes::sketch_legend(&mut sketch, fig, theme, (dims.0, title_h));
    let taken: Vec<Rect> = sketch.boxes.iter().map(|l| l.rect).collect();
    let room = layout::Room {
        area: dims,
        top,
        taken: &taken,
    };
    let mesh = lay_out(fig, theme, room)?;
    Ok((sketch, top, mesh))
}

/// Sketches the mesh and the reference lines below what `sketch` holds (title and legend).
fn sketch_chart(
    sketch: &mut Sketch,
    fig: &Figure,
    theme: &Theme,
    mesh: &MeshLayout,
    (to_px, dims): (mesh::ToPixel, (u32, u32)),
) {
    let taken: Vec<Rect> = sketch.boxes.iter().map(|l| l.rect).collect();
    let placement = mesh::Placement {
        to_px,
        area: dims,
        taken: &taken,
    };
    mesh::sketch_mesh(sketch, mesh, theme, &placement);
    reference::sketch_reference_lines(sketch, fig, to_px, theme, mesh.ranges);
}

/// The ranges and the mesh around them. With equal aspect the ranges depend on the plot's
/// size, which depends on the labels: settle both (it takes a pass or two).
fn lay_out(fig: &Figure, theme: &Theme, room: layout::Room) -> Result<MeshLayout, ChartError> {
    let mut plot_px = layout::guess_plot_size(theme, room.area, room.top)?;
    let mut mesh = layout::layout(fig, theme, room, resolve_ranges(fig, plot_px)?)?;
    for _ in 0..3 {
        let now = mesh.plot_size(room.area, room.top)?;
        if !fig.equal_aspect || now == plot_px {
            break;
        }
        plot_px = now;
        mesh = layout::layout(fig, theme, room, resolve_ranges(fig, plot_px)?)?;
    }
    Ok(mesh)
}

/// Draws the series layer over `frame`: lines clipped to the plot, then markers. Draws no
/// text and does not clear: on an overlay canvas, clear it (`clearRect`) first. `area` must
/// have the size `frame` was laid out on.
pub fn draw_series<DB: DrawingBackend>(
    fig: &Figure,
    area: &DrawingArea<DB, Shift>,
    frame: &Frame,
    theme: &Theme,
) -> Result<(), ChartError> {
    draw_series_dashing(fig, area, frame, theme, None)
}

/// Sets the backend's own dash pattern for the lines drawn next (px of dash and gap; empty
/// for solid lines), where the backend has one: a canvas strokes a dashed path in one call,
/// where plotters draws each dash as a line of its own (hundreds of calls for a dense curve).
pub type NativeDash<'a> = &'a mut dyn FnMut(&[f64]);

/// [`draw_series`], dashed lines drawn with the backend's own dashes when `dash` is given.
pub fn draw_series_dashing<DB: DrawingBackend>(
    fig: &Figure,
    area: &DrawingArea<DB, Shift>,
    frame: &Frame,
    theme: &Theme,
    mut dash: Option<NativeDash>,
) -> Result<(), ChartError> {
    let found = area.dim_in_pixel();
    if found != frame.area {
        return Err(ChartError::FrameMismatch {
            expected: frame.area,
            found,
        });
    }
    let (_, chart_area) = area.split_vertically(frame.top);
    let mut chart = frame.state.clone().restore(&chart_area);
    let rect = (frame.x_range, frame.y_range);
    for series in &fig.series {
        draw_one(series, &mut chart, theme, rect, &mut dash)?;
    }
    Ok(())
}

/// One series: its clipped line pieces (solid or dashed) and its markers inside the plot.
fn draw_one<DB: DrawingBackend>(
    series: &Series,
    chart: &mut ChartContext<'_, DB, Coord>,
    theme: &Theme,
    rect: ((f64, f64), (f64, f64)),
    native: &mut Option<NativeDash>,
) -> Result<(), ChartError> {
    let style = line_style(theme, &series.style);
    if series.style.line {
        let (dash, space) = (theme.px_i(7.0, 1), theme.px_i(5.0, 1));
        let dashed = series.style.dashed;
        if let (true, Some(set)) = (dashed, native.as_mut()) {
            set(&[f64::from(dash), f64::from(space)]);
        }
        for piece in clipped_pieces(&series.points, rect) {
            if dashed && native.is_none() {
                chart
                    .draw_series(DashedLineSeries::new(piece, dash, space, style))
                    .map_err(backend)?;
            } else {
                chart
                    .draw_series(std::iter::once(PathElement::new(piece, style)))
                    .map_err(backend)?;
            }
        }
        if let (true, Some(set)) = (dashed, native.as_mut()) {
            set(&[]);
        }
    }
    if let Some(marker) = series.style.marker {
        let ((x0, x1), (y0, y1)) = rect;
        let r = theme.px_i(series.style.marker_size, 1);
        let inside = series
            .points
            .iter()
            .filter(|(x, y)| *x >= x0 && *x <= x1 && *y >= y0 && *y <= y1);
        draw_markers(chart.plotting_area(), inside.copied(), marker, r, style)?;
    }
    Ok(())
}

/// Draws the whole figure (axes, then series) on one area; returns the `Frame`.
pub fn draw<DB: DrawingBackend>(
    fig: &Figure,
    area: &DrawingArea<DB, Shift>,
    theme: &Theme,
) -> Result<Frame, ChartError> {
    let frame = draw_axes(fig, area, theme)?;
    draw_series(fig, area, &frame, theme)?;
    Ok(frame)
}

/// The figure as an SVG document of `width` × `height` px, with the light theme at scale 1.
pub fn to_svg(fig: &Figure, width: u32, height: u32) -> Result<String, ChartError> {
    to_svg_with(fig, width, height, &Theme::light())
}

/// The figure as an SVG document with a given theme (its text sized as on a canvas).
pub fn to_svg_with(
    fig: &Figure,
    width: u32,
    height: u32,
    theme: &Theme,
) -> Result<String, ChartError> {
    if width > 20_000 || height > 20_000 {
        return Err(ChartError::TooLarge { width, height });
    }
    let theme = theme.clone().with_svg_fonts();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        draw(fig, &root, &theme)?;
        root.present().map_err(backend)?;
    }
    Ok(out)
}
