//! One panel of a live plot: two stacked canvases (the axes layer, drawn only when the ranges
//! change, since text is what costs; and the series layer, cleared and redrawn each frame,
//! every series reduced to the plot's pixel columns), the crosshair's readout, and the figure
//! it last drew, kept so that a crosshair or a dragged box redraws only the series layer.

use plotters::prelude::IntoDrawingArea;
use plotters_canvas::CanvasBackend;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{Document, Element, HtmlCanvasElement, HtmlElement};

use crate::charts::{
    crosshair_values, css, data_bounds, draw_axes, draw_series_dashing, labels_json, mark_clipped,
    AxisRange, ChartError, Figure, Frame, GrowingRange, LiveRanges, PlotMapping, Theme,
    CLIPPED_NOTE,
};

use super::display_units::{reading, with_unit};
use super::plot_figure::{fit_bounds, readout_number, PanelFigure};
use super::surface::Surface;

/// What is drawn over a panel's series: the crosshair's time and a box being dragged (CSS px
/// of the panel, corner to corner).
#[derive(Debug, Clone, Copy, Default)]
pub struct Overlay {
    /// The crosshair's time.
    pub hover: Option<f64>,
    /// The box being dragged.
    pub drag: Option<((f64, f64), (f64, f64))>,
}

/// One panel: canvases, readout, frame, growing ranges and the last figure drawn.
pub struct PanelView {
    /// The element holding the canvases (focusable; pointer events land on it).
    pub layers: HtmlElement,
    axes: Surface,
    series: Surface,
    readout: Element,
    frame: Option<Frame>,
    ranges: LiveRanges,
    /// The y label and clipped run last drawn: a change starts the y range afresh.
    y_label: String,
    /// The run drawn clipped, if any.
    pub clipped: Option<usize>,
    /// The figure last drawn (reduced, with its clip marks), for redrawing the series layer.
    pub last: Option<Figure>,
    /// The zoomed y range (a dragged box), in the figure's y units.
    pub zoom_y: Option<AxisRange>,
}

fn canvas(document: &Document, class: &str) -> Result<HtmlCanvasElement, JsValue> {
    let canvas = document
        .create_element("canvas")?
        .dyn_into::<HtmlCanvasElement>()?;
    canvas.set_class_name(class);
    Ok(canvas)
}

/// Grows `range` to hold `bounds`, unless they are a single value (a run's first sample): a
/// range grown around one value would be arbitrary and, never shrinking, would stay so.
fn grow(range: &mut GrowingRange, bounds: Option<(f64, f64)>) {
    if let Some((lo, hi)) = bounds {
        if hi - lo > 1e-12 * lo.abs().max(hi.abs()) {
            range.update(lo, hi);
        }
    }
}

fn js(e: impl std::fmt::Display) -> JsValue {
    js_sys::Error::new(&e.to_string()).into()
}

impl PanelView {
    /// Adds a panel (canvases and readout) for plot `plot`, panel `panel`, to `container`.
    pub fn create(
        container: &Element,
        (plot, panel): (usize, usize),
        caption: &str,
    ) -> Result<PanelView, JsValue> {
        let document = container
            .owner_document()
            .ok_or_else(|| JsValue::from_str("the plot container is not in a document"))?;
        let layers = document.create_element("div")?.dyn_into::<HtmlElement>()?;
        layers.set_class_name("layers");
        layers.set_attribute("data-plot", &plot.to_string())?;
        layers.set_attribute("data-panel", &panel.to_string())?;
        let axes = canvas(&document, "axes")?;
        axes.set_attribute("role", "img")?;
        axes.set_attribute("aria-label", caption)?;
        let series = canvas(&document, "series")?;
        series.set_attribute("aria-hidden", "true")?;
        let readout = document.create_element("div")?;
        readout.set_class_name("crosshair");
        readout.set_attribute("aria-live", "polite")?;
        layers.append_child(&axes)?;
        layers.append_child(&series)?;
        layers.append_child(&readout)?;
        container.append_child(&layers)?;
        Ok(PanelView {
            layers,
            axes: Surface::new(axes)?,
            series: Surface::new(series)?,
            readout,
            frame: None,
            ranges: LiveRanges::new(),
            y_label: String::new(),
            clipped: None,
            last: None,
            zoom_y: None,
        })
    }

    /// Takes the panel off the page.
    pub fn remove(&self) {
        self.layers.remove();
    }

    /// Measures both canvases ([`Surface::measure`]).
    pub fn measure(&mut self) {
        self.axes.measure();
        self.series.measure();
    }

    /// Resizes both canvases as last measured; true (and axes due) if either changed.
    pub fn resize(&mut self) -> bool {
        let changed = self.axes.resize() | self.series.resize();
        if changed {
            self.frame = None;
        }
        changed
    }

    /// Forgets the axes drawn (a new theme): the next draw redraws them.
    pub fn restyle(&mut self) {
        self.frame = None;
    }

    /// Device pixels per CSS pixel.
    pub fn dpr(&self) -> f64 {
        self.axes.dpr
    }

    /// Forgets the ranges (a new run, a new zoom). The axes on the canvas stay until the new
    /// ranges differ from them: recomputing a figure with the same ranges redraws no text.
    pub fn reset_ranges(&mut self) {
        self.ranges.reset();
    }

    /// The plot's mapping in CSS px of the panel, once its axes are drawn.
    pub fn mapping(&self) -> Option<PlotMapping> {
        let m = self.frame.as_ref()?.mapping();
        let d = self.axes.dpr;
        let (l, t, w, h) = m.rect;
        Some(PlotMapping {
            rect: (l / d, t / d, w / d, h / d),
            ..m
        })
    }

    /// Settles the figure's automatic ranges from the growing ones; true when the axes must
    /// be redrawn. A fixed range is kept (and redrawn when it changes); an automatic one
    /// grows in nice steps and never shrinks.
    fn fit_ranges(&mut self, fig: &mut Figure, clipped: Option<usize>) -> bool {
        if fig.y_label != self.y_label || clipped != self.clipped {
            self.ranges.y.reset();
            self.y_label.clone_from(&fig.y_label);
            self.clipped = clipped;
        }
        // Growing ranges are the view's choice: the axes may round them out to whole ticks.
        if fig.x_range.is_none() {
            let (x, _) = data_bounds(fig, None);
            grow(&mut self.ranges.x, x);
            fig.x_range = self.ranges.x.range();
            fig.soft_ranges.0 = true;
        }
        if fig.y_range.is_none() {
            grow(&mut self.ranges.y, fit_bounds(fig, clipped));
            fig.y_range = self.ranges.y.range();
            fig.soft_ranges.1 = true;
        }
        self.frame.as_ref().is_none_or(|f| !f.matches(fig))
    }

    /// A canvas too small for axes and a plot (a very narrow window) says so instead.
    fn too_small(&mut self, theme: &Theme) -> Result<(), JsValue> {
        self.frame = None;
        self.last = None;
        for surface in [&self.axes, &self.series] {
            let (w, h) = surface.device_size();
            surface.ctx.set_transform(1.0, 0.0, 0.0, 1.0, 0.0, 0.0)?;
            surface.ctx.clear_rect(0.0, 0.0, f64::from(w), f64::from(h));
        }
        self.axes.use_css_pixels()?;
        self.axes.ctx.set_fill_style_str(&css(theme.text));
        self.axes.ctx.set_font("13px sans-serif");
        self.axes
            .ctx
            .fill_text("Too small to plot: widen the window.", 8.0, 20.0)
    }

    /// Draws the axes of `fig` (ranges settled) and records what they say.
    fn draw_axes(&mut self, fig: &Figure, theme: &Theme) -> Result<Option<Frame>, JsValue> {
        let backend = CanvasBackend::with_canvas_object(self.axes.canvas.clone())
            .ok_or_else(|| JsValue::from_str("the plot canvas has no 2d context"))?;
        let frame = match draw_axes(fig, &backend.into_drawing_area(), theme) {
            Ok(frame) => frame,
            Err(ChartError::TooSmall { .. }) => return Ok(None),
            Err(e) => return Err(js(e)),
        };
        // What the axes say and where, for tools and the end-to-end tests.
        let canvas = &self.axes.canvas;
        canvas.set_attribute("data-labels", &labels_json(frame.labels()))?;
        let (l, t, w, h) = frame.plot_rect();
        canvas.set_attribute("data-plot", &format!("{l},{t},{w},{h}"))?;
        let ((x0, x1), (y0, y1)) = (frame.x_range(), frame.y_range());
        canvas.set_attribute("data-x-range", &format!("{x0},{x1}"))?;
        canvas.set_attribute("data-y-range", &format!("{y0},{y1}"))?;
        canvas.set_attribute("data-log", if fig.y_log { "1" } else { "0" })?;
        Ok(Some(frame))
    }

    /// Settles `pf`'s automatic ranges (see `fit_ranges`); true when drawing it would redraw
    /// the axes. Drawing it afterwards settles nothing more.
    pub fn axes_due(&mut self, pf: &mut PanelFigure) -> bool {
        self.fit_ranges(&mut pf.fig, pf.clipped)
    }

    /// Draws `pf` on this panel (axes only if the ranges changed), then `overlay`.
    pub fn draw(
        &mut self,
        pf: PanelFigure,
        theme: &Theme,
        overlay: &Overlay,
    ) -> Result<(), JsValue> {
        let PanelFigure { mut fig, clipped } = pf;
        let legend = fig.legend;
        fig.legend = false; // the page shows the legend beside the canvases
        let due = self.fit_ranges(&mut fig, clipped);
        let frame = match (&self.frame, due) {
            (Some(frame), false) => frame.clone(),
            _ => match self.draw_axes(&fig, theme)? {
                Some(frame) => frame,
                None => return self.too_small(theme),
            },
        };
        self.frame = Some(frame.clone());
        self.axes.canvas.set_attribute(
            "data-clipped",
            &clipped.map_or(String::new(), |c| c.to_string()),
        )?;
        if let Some(run) = clipped {
            mark_clipped(&mut fig, run, frame.x_range(), frame.y_range());
        }
        fig.reduce_to_columns(frame.x_range(), frame.plot_width());
        fig.legend = legend; // what the page's legend lists
        self.last = Some(fig);
        self.redraw_overlay(theme, overlay)
    }

    /// Redraws the series layer from the last figure, with `overlay` over it.
    pub fn redraw_overlay(&mut self, theme: &Theme, overlay: &Overlay) -> Result<(), JsValue> {
        let (Some(fig), Some(frame)) = (&self.last, &self.frame) else {
            return Ok(());
        };
        let (w, h) = self.series.device_size();
        let ctx = &self.series.ctx;
        ctx.set_transform(1.0, 0.0, 0.0, 1.0, 0.0, 0.0)?;
        ctx.clear_rect(0.0, 0.0, f64::from(w), f64::from(h));
        let backend = CanvasBackend::with_canvas_object(self.series.canvas.clone())
            .ok_or_else(|| JsValue::from_str("the plot canvas has no 2d context"))?;
        // The canvas dashes a path itself: one stroke per dashed curve, not one per dash.
        let mut dash = |pattern: &[f64]| {
            let pattern = match *pattern {
                [dash, gap] => js_sys::Array::of2(&dash.into(), &gap.into()),
                _ => js_sys::Array::new(), // solid
            };
            let _ = ctx.set_line_dash(&pattern);
        };
        let area = backend.into_drawing_area();
        draw_series_dashing(fig, &area, frame, theme, Some(&mut dash)).map_err(js)?;
        self.draw_crosshair(theme, overlay.hover)?;
        self.draw_box(theme, overlay.drag)
    }

    /// The crosshair at time `hover`: a line across the plot, a dot on each curve, and the
    /// readout of each labelled curve's value there (hidden when there is no crosshair).
    fn draw_crosshair(&self, theme: &Theme, hover: Option<f64>) -> Result<(), JsValue> {
        let (Some(fig), Some(m)) = (&self.last, self.mapping()) else {
            return Ok(());
        };
        let Some(t) = hover.filter(|t| *t >= m.x.0 && *t <= m.x.1) else {
            self.readout.set_attribute("hidden", "")?;
            return Ok(());
        };
        self.series.use_css_pixels()?;
        let ctx = &self.series.ctx;
        let (px, _) = m.to_px(t, m.y.0);
        ctx.set_stroke_style_str(&css(theme.reference));
        ctx.set_line_width(1.0);
        ctx.begin_path();
        ctx.move_to(px, m.rect.1);
        ctx.line_to(px, m.rect.1 + m.rect.3);
        ctx.stroke();
        let mut parts = vec![reading(&fig.x_label, &readout_number(t))];
        for v in crosshair_values(fig, t) {
            if v.y >= m.y.0 && v.y <= m.y.1 {
                let (_, py) = m.to_px(t, v.y);
                ctx.set_fill_style_str(&css(theme.colour(v.colour)));
                ctx.begin_path();
                ctx.arc(px, py, 3.5, 0.0, std::f64::consts::TAU)?;
                ctx.fill();
            }
            let value = if fig.y_log { 10f64.powf(v.y) } else { v.y };
            let label = v.label.trim_end_matches(CLIPPED_NOTE).trim_end();
            parts.push(format!(
                "{label}: {}",
                with_unit(&fig.y_label, &readout_number(value))
            ));
        }
        self.readout.set_text_content(Some(&parts.join("  ·  ")));
        // Over the plot's top corner away from the crosshair.
        let side = if px < m.rect.0 + m.rect.2 / 2.0 {
            "right"
        } else {
            "left"
        };
        let style = format!("top: {:.0}px; {side}: 0.4rem", m.rect.1 + 2.0);
        self.readout.set_attribute("style", &style)?;
        self.readout.remove_attribute("hidden")
    }

    /// The box being dragged (CSS px corners), outlined over the plot.
    fn draw_box(
        &self,
        theme: &Theme,
        drag: Option<((f64, f64), (f64, f64))>,
    ) -> Result<(), JsValue> {
        let Some(((x0, y0), (x1, y1))) = drag else {
            return Ok(());
        };
        self.series.use_css_pixels()?;
        let ctx = &self.series.ctx;
        let (l, t, w, h) = (x0.min(x1), y0.min(y1), (x1 - x0).abs(), (y1 - y0).abs());
        ctx.set_fill_style_str("rgba(0, 90, 140, 0.12)");
        ctx.fill_rect(l, t, w, h);
        ctx.set_stroke_style_str(&css(theme.axis));
        ctx.set_line_width(1.0);
        ctx.stroke_rect(l, t, w, h);
        Ok(())
    }
}
