//! What a reader does on a widget's plots, as coarse `Widget` methods the page's
//! `www/plots.js` calls with the plot's index, the panel's and the pointer's CSS px on it:
//! show or hide a run, panels or overlaid runs, log scale, zoom (wheel, pinch, box), pan,
//! the crosshair, a click that moves the playback cursor, and each one's key. The state they
//! change is the widget's (its `Selection`) and the plot view's (`PlotNav`, panel zoom): the
//! page keeps none.

use wasm_bindgen::prelude::*;

use crate::charts::AxisRange;

use super::display_units::Dimension;
use super::layout_bar::show_layout;
use super::plot_nav::KeyEffect;
use super::plots::{PlotView, Stale};
use super::selection::Layout;
use super::widget::Widget;

/// Pixels a pointer may move between press and release and still be a click.
const CLICK_PX: f64 = 4.0;

fn js_error(message: impl std::fmt::Display) -> JsValue {
    js_sys::Error::new(&message.to_string()).into()
}

impl Widget {
    fn plot_at(&mut self, plot: usize) -> Result<&mut PlotView, JsValue> {
        let count = self.plots.len();
        self.plots
            .get_mut(plot)
            .ok_or_else(|| js_error(format!("plot {plot}: this widget has {count} plots")))
    }

    /// Every plot redrawn in full (what they show changed).
    fn refit_all(&mut self) {
        for p in &mut self.plots {
            p.refit();
        }
    }

    /// The data under CSS px (`x`, `y`) of a panel, if its axes are drawn.
    fn data_at(&self, plot: usize, panel: usize, x: f64, y: f64) -> Option<(f64, f64)> {
        let m = self.plots.get(plot)?.panel(panel)?.mapping()?;
        Some(m.to_data(x, y))
    }

    /// The time range a panel shows and the limits on zooming it.
    fn time_range(
        &self,
        plot: usize,
        panel: usize,
    ) -> Option<(AxisRange, crate::charts::ZoomLimits)> {
        let p = self.plots.get(plot).filter(|p| p.kind().is_time_plot())?;
        let shown = p.shown_x(panel)?;
        let limits = PlotView::limits(&self.runner.view(), self.runner.head_tau(), self.per_tau());
        Some((shown, limits))
    }

    /// Units of a time plot's x axis per unit of τ (1 nondimensionally, t0 in seconds in SI).
    fn per_tau(&self) -> f64 {
        self.units.factor(Dimension::Time)
    }

    /// Moves the playback cursor to the time `shown` on a time plot's axis (paused, as the
    /// scrub slider does).
    fn seek_shown(&mut self, shown: f64) {
        let tau = shown / self.per_tau();
        self.seek(tau);
    }

    /// After a change of zoom on `plot`: its ranges refit from the data in the new window.
    fn zoomed(&mut self, plot: usize, changed: bool) {
        if let (true, Some(p)) = (changed, self.plots.get_mut(plot)) {
            p.refit();
        }
    }
}

#[wasm_bindgen]
impl Widget {
    /// Shows or hides run `run` in every plot (from its legend entry). Hiding the last run
    /// shown is refused with a message saying why.
    pub fn toggle_run(&mut self, run: usize) -> Result<(), JsValue> {
        let shown = self.selection.is_shown(run);
        self.selection.set_shown(run, !shown).map_err(js_error)?;
        self.refit_all();
        Ok(())
    }

    /// Whether run `run` is shown.
    pub fn run_shown(&self, run: usize) -> bool {
        self.selection.is_shown(run)
    }

    /// Shows several runs as "panels" side by side or "overlay"; anything else is refused.
    pub fn set_layout(&mut self, layout: &str) -> Result<(), JsValue> {
        self.selection.layout = Layout::parse(layout).map_err(js_error)?;
        show_layout(&self.layout_bar, &self.selection)?;
        self.refit_all();
        Ok(())
    }

    /// "panels" or "overlay".
    pub fn layout(&self) -> String {
        self.selection.layout.name().to_string()
    }

    /// Turns the log y axis of `plot` on or off (plots that offer one).
    pub fn toggle_log(&mut self, plot: usize) -> Result<(), JsValue> {
        let p = self.plot_at(plot)?;
        if !p.kind().offers_log() {
            return Err(js_error(format!(
                "the {} plot has no log scale",
                p.kind().name()
            )));
        }
        p.log = !p.log;
        p.clear_zoom_y();
        p.refit();
        Ok(())
    }

    /// Switches the spacetime diagram `plot` between the whole run and the last periods.
    pub fn toggle_recent(&mut self, plot: usize) -> Result<(), JsValue> {
        let p = self.plot_at(plot)?;
        p.recent = !p.recent;
        p.refit();
        Ok(())
    }

    /// The pointer is at CSS px (`x`, `y`) of a panel: the crosshair follows it on time plots.
    pub fn plot_hover(&mut self, plot: usize, panel: usize, x: f64, y: f64) {
        let tau = self.data_at(plot, panel, x, y).map(|d| d.0);
        if let Some(p) = self.plots.get_mut(plot).filter(|p| p.kind().is_time_plot()) {
            p.nav.hover = tau;
            p.mark(Stale::Overlay);
        }
    }

    /// The pointer left the plot: no crosshair.
    pub fn plot_leave(&mut self, plot: usize) {
        if let Some(p) = self.plots.get_mut(plot) {
            if p.nav.hover.take().is_some() || p.drag.take().is_some() {
                p.mark(Stale::Overlay);
            }
        }
    }

    /// A click (or tap) at CSS px (`x`, `y`) of a panel: on a time plot the playback cursor
    /// moves to that time (and the crosshair shows there). Returns whether it moved.
    pub fn plot_click(&mut self, plot: usize, panel: usize, x: f64, y: f64) -> bool {
        let Some((tau, _)) = self.data_at(plot, panel, x, y) else {
            return false;
        };
        if !self
            .plots
            .get(plot)
            .is_some_and(|p| p.kind().is_time_plot())
        {
            return false;
        }
        self.seek_shown(tau);
        if let Some(p) = self.plots.get_mut(plot) {
            p.nav.hover = Some(tau);
        }
        true
    }

    /// Zooms a time plot by `factor` in time (< 1: in) about the time under CSS px `x`.
    pub fn plot_zoom(&mut self, plot: usize, panel: usize, x: f64, y: f64, factor: f64) {
        let (Some((shown, limits)), Some((centre, _))) = (
            self.time_range(plot, panel),
            self.data_at(plot, panel, x, y),
        ) else {
            return;
        };
        let changed = self.plots[plot].nav.zoom(shown, centre, factor, &limits);
        self.zoomed(plot, changed);
    }

    /// Pans a time plot by `dx` CSS px (positive: the data moves right, earlier times come in).
    pub fn plot_pan(&mut self, plot: usize, panel: usize, dx: f64) {
        let Some((shown, limits)) = self.time_range(plot, panel) else {
            return;
        };
        let Some(m) = self.plots[plot].panel(panel).and_then(|p| p.mapping()) else {
            return;
        };
        let delta = -dx / m.rect.2.max(1.0) * (shown.1 - shown.0);
        let changed = self.plots[plot].nav.pan(shown, delta, &limits);
        self.zoomed(plot, changed);
    }

    /// A box being dragged from (`x0`, `y0`) to (`x1`, `y1`) CSS px: drawn over the plot.
    pub fn plot_drag(&mut self, plot: usize, panel: usize, x0: f64, y0: f64, x1: f64, y1: f64) {
        if let Some(p) = self.plots.get_mut(plot).filter(|p| p.kind().is_time_plot()) {
            p.drag = Some((panel, (x0, y0), (x1, y1)));
            p.mark(Stale::Overlay);
        }
    }

    /// A box dropped: a time plot zooms to it (time, and that panel's y). A box smaller than
    /// a click changes nothing. Returns whether it zoomed.
    pub fn plot_box(
        &mut self,
        plot: usize,
        panel: usize,
        x0: f64,
        y0: f64,
        x1: f64,
        y1: f64,
    ) -> bool {
        let limits = self.time_range(plot, panel).map(|t| t.1);
        let Some(p) = self.plots.get_mut(plot) else {
            return false;
        };
        p.drag = None;
        p.mark(Stale::Overlay);
        let (Some(limits), Some(m)) = (limits, p.panel(panel).and_then(|q| q.mapping())) else {
            return false;
        };
        let Some((x, y)) = m.box_ranges((x0, y0), (x1, y1), CLICK_PX) else {
            return false;
        };
        let changed = p.nav.zoom_to(x, &limits);
        if let Some(q) = p.panel_mut(panel) {
            q.zoom_y = Some(y);
        }
        p.refit();
        changed
    }

    /// Back to the view's own window and fitted y ranges.
    pub fn reset_zoom(&mut self, plot: usize) -> Result<(), JsValue> {
        let p = self.plot_at(plot)?;
        let changed = p.nav.reset() | p.clear_zoom_y();
        if changed {
            p.refit();
        }
        Ok(())
    }

    /// Whether `plot` is zoomed (in time or by a box).
    pub fn plot_zoomed(&self, plot: usize) -> bool {
        self.plots.get(plot).is_some_and(PlotView::is_zoomed)
    }

    /// A key on a focused time plot (see `plot_nav.rs` for the keys). Returns whether the plot
    /// took it (the page then leaves it alone).
    pub fn plot_key(&mut self, plot: usize, panel: usize, key: &str, shift: bool) -> bool {
        let Some((shown, limits)) = self.time_range(plot, panel) else {
            return false;
        };
        let cursor = self.runner.view_tau() * self.per_tau();
        let p = &mut self.plots[plot];
        let before = p.nav.zoom_x;
        match p.nav.key(key, shift, shown, cursor, &limits) {
            KeyEffect::Ignored => false,
            KeyEffect::Redraw => {
                if p.nav.zoom_x != before {
                    p.refit();
                } else {
                    p.mark(Stale::Overlay);
                }
                true
            }
            KeyEffect::Seek(shown) => {
                self.seek_shown(shown);
                true
            }
        }
    }

    /// The data (x, y) under CSS px (`x`, `y`) of a panel, as the plot maps it (y as drawn:
    /// its log10 on a log axis); empty before the axes are drawn. For tests and tools.
    pub fn plot_data_at(&self, plot: usize, panel: usize, x: f64, y: f64) -> Vec<f64> {
        self.data_at(plot, panel, x, y)
            .map_or_else(Vec::new, |(a, b)| vec![a, b])
    }

    /// The x range panel `panel` of `plot` shows now, [from, to]; empty before it is drawn.
    pub fn plot_x_range(&self, plot: usize, panel: usize) -> Vec<f64> {
        self.plots
            .get(plot)
            .and_then(|p| p.shown_x(panel))
            .map_or_else(Vec::new, |(a, b)| vec![a, b])
    }
}
