//! Live plots on canvas: each plot is two stacked canvases, the axes layer (title, legend,
//! mesh, labels: drawn only when the ranges change, since text is what costs) and the series
//! layer (cleared and redrawn each frame, every series reduced to the plot's pixel columns).

use plotters::prelude::IntoDrawingArea;
use plotters_canvas::CanvasBackend;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{Element, HtmlCanvasElement};

use crate::charts::{
    css, data_bounds, draw_axes, draw_series, labels_json, reduce_to_columns, ChartError, Figure,
    Frame, GrowingRange, LiveRanges, Theme,
};

use super::chapter::PlotKind;
use super::figures::{build, caption, is_history};
use super::runner::View;
use super::surface::Surface;
use crate::experiment::Run;

/// One live plot: its canvases, the frame its axes were drawn with, and its growing ranges.
pub struct PlotView {
    kind: PlotKind,
    axes: Surface,
    series: Surface,
    frame: Option<Frame>,
    ranges: LiveRanges,
    /// When it was last drawn (ms, the frame clock).
    drawn_ms: f64,
    /// The y label last drawn: a new one (a new unit) starts the y range afresh.
    y_label: String,
}

fn canvas(document: &web_sys::Document, class: &str) -> Result<HtmlCanvasElement, JsValue> {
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

impl PlotView {
    /// Adds the plot's `<figure>` (two canvases and a caption) to `container`.
    pub fn create(container: &Element, kind: PlotKind) -> Result<PlotView, JsValue> {
        let document = container
            .owner_document()
            .ok_or_else(|| JsValue::from_str("the plot container is not in a document"))?;
        let figure = document.create_element("figure")?;
        let layers = document.create_element("div")?;
        layers.set_class_name("layers");
        let axes = canvas(&document, "axes")?;
        axes.set_attribute("role", "img")?;
        axes.set_attribute("aria-label", caption(kind))?;
        let series = canvas(&document, "series")?;
        series.set_attribute("aria-hidden", "true")?;
        layers.append_child(&axes)?;
        layers.append_child(&series)?;
        let text = document.create_element("figcaption")?;
        text.set_text_content(Some(caption(kind)));
        figure.append_child(&layers)?;
        figure.append_child(&text)?;
        container.append_child(&figure)?;
        Ok(PlotView {
            kind,
            axes: Surface::new(axes)?,
            series: Surface::new(series)?,
            frame: None,
            ranges: LiveRanges::new(),
            drawn_ms: f64::NEG_INFINITY,
            y_label: String::new(),
        })
    }

    /// Refits both canvases to their CSS size × dpr; true (and axes due) if either changed.
    pub fn fit(&mut self) -> bool {
        let changed = self.axes.fit() | self.series.fit();
        if changed {
            self.frame = None;
        }
        changed
    }

    /// Forgets the ranges (a new run). The axes on the canvas stay until the new run's ranges
    /// differ from them: recomputing a figure with the same ranges redraws no text.
    pub fn reset(&mut self) {
        self.ranges.reset();
    }

    /// Settles the figure's ranges; true when the axes must be redrawn. A fixed range is kept
    /// (and redrawn when it changes); an automatic one grows in nice steps and never shrinks.
    fn fit_ranges(&mut self, fig: &mut Figure) -> bool {
        if fig.y_label != self.y_label {
            self.ranges.y.reset();
            self.y_label.clone_from(&fig.y_label);
        }
        // Growing ranges are the view's choice: the axes may round them out to whole ticks.
        if fig.x_range.is_none() {
            let (x, _) = data_bounds(fig, None);
            grow(&mut self.ranges.x, x);
            fig.x_range = self.ranges.x.range();
            fig.soft_ranges.0 = true;
        }
        if fig.y_range.is_none() {
            let (_, y) = data_bounds(fig, fig.x_range);
            grow(&mut self.ranges.y, y);
            fig.y_range = self.ranges.y.range();
            fig.soft_ranges.1 = true;
        }
        self.frame.as_ref().is_none_or(|f| !f.matches(fig))
    }

    /// A canvas too small for axes and a plot (a very narrow window) says so instead.
    fn too_small(&mut self, theme: &Theme) -> Result<(), JsValue> {
        self.frame = None;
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

    /// Whether this plot shows the whole recording (refreshed a few times a second).
    pub fn is_history(&self) -> bool {
        is_history(self.kind)
    }

    /// When it was last drawn (ms), or -inf if its canvases hold nothing valid.
    pub fn drawn_ms(&self) -> f64 {
        if self.frame.is_some() {
            self.drawn_ms
        } else {
            f64::NEG_INFINITY
        }
    }

    /// Forgets the axes drawn (a new theme): the next draw redraws them.
    pub fn restyle(&mut self) {
        self.frame = None;
    }

    /// Redraws the plot for the runs as `view` shows them, at frame time `now_ms`, in `theme`.
    pub fn draw(
        &mut self,
        runs: &[Run],
        view: &View,
        now_ms: f64,
        theme: &Theme,
    ) -> Result<(), JsValue> {
        self.drawn_ms = now_ms;
        let theme = theme.clone().with_scale(self.axes.dpr);
        let mut fig = build(self.kind, runs, view);
        let grew = self.fit_ranges(&mut fig);
        let frame = match (&self.frame, grew) {
            (Some(frame), false) => frame.clone(),
            _ => {
                let backend = CanvasBackend::with_canvas_object(self.axes.canvas.clone())
                    .ok_or_else(|| JsValue::from_str("the plot canvas has no 2d context"))?;
                let frame = match draw_axes(&fig, &backend.into_drawing_area(), &theme) {
                    Ok(frame) => frame,
                    Err(ChartError::TooSmall { .. }) => return self.too_small(&theme),
                    Err(e) => return Err(js(e)),
                };
                // What the axes say and where, for tools and the end-to-end tests.
                let canvas = &self.axes.canvas;
                canvas.set_attribute("data-labels", &labels_json(frame.labels()))?;
                let (l, t, w, h) = frame.plot_rect();
                canvas.set_attribute("data-plot", &format!("{l},{t},{w},{h}"))?;
                self.frame = Some(frame.clone());
                frame
            }
        };
        for s in &mut fig.series {
            s.points = reduce_to_columns(&s.points, frame.x_range(), frame.plot_width());
        }
        let (w, h) = self.series.device_size();
        self.series
            .ctx
            .set_transform(1.0, 0.0, 0.0, 1.0, 0.0, 0.0)?;
        self.series
            .ctx
            .clear_rect(0.0, 0.0, f64::from(w), f64::from(h));
        let backend = CanvasBackend::with_canvas_object(self.series.canvas.clone())
            .ok_or_else(|| JsValue::from_str("the plot canvas has no 2d context"))?;
        draw_series(&fig, &backend.into_drawing_area(), &frame, &theme).map_err(js)
    }
}
