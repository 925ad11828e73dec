//! Live plots on the page: each plot is a `<figure>` with its legend (real buttons for the
//! runs, beside the canvases), its tools (log scale, reset zoom, the spacetime window) and one
//! panel per group of runs it shows (all shown runs overlaid, or one run each side by side).
//! What it shows is drawn from the widget's [`Selection`] and the plot's own [`PlotNav`]
//! (zoom and crosshair): the page's JavaScript only forwards pointer and key events.

use wasm_bindgen::{JsCast, JsValue};
use web_sys::{Document, Element};

use crate::charts::{css, AxisRange, Figure, Theme, ZoomLimits};
use crate::experiment::Run;

use super::chapter::{Chapter, PlotKind};
use super::display_units::UnitSystem;
use super::figures::{caption, is_history, Options};
use super::ghosts::{ghost_entries, ghosted_figure};
use super::kept_runs::KeptRuns;
use super::page_clock::PageBudget;
use super::plot_figure::{legend, LegendEntry, PanelAsk};
use super::plot_nav::PlotNav;
use super::plot_panel::{Overlay, PanelView};
use super::runner::View;
use super::selection::Selection;
use super::xy_choice::XyAxes;

/// What a plot must redraw at the next frame, beyond what the frame draws anyway.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Stale {
    /// Nothing.
    No,
    /// The series layer only (crosshair, dragged box).
    Overlay,
    /// Everything (zoom, log scale, runs shown).
    Full,
}

/// A frame's permission to redraw axes (their text is what costs): the first plot of a frame
/// that needs new axes may always draw them, the others while the frame's budget lasts.
pub struct AxesBudget<'a> {
    budget: &'a mut PageBudget,
    drawn: bool,
}

impl<'a> AxesBudget<'a> {
    /// No axes redrawn yet in a frame whose time is `budget`.
    pub fn new(budget: &'a mut PageBudget) -> AxesBudget<'a> {
        AxesBudget {
            budget,
            drawn: false,
        }
    }

    /// Whether the frame has time left.
    pub fn left(&mut self) -> bool {
        self.budget.left()
    }

    /// Whether a plot may redraw its axes now (if so, counted as done).
    fn may_redraw(&mut self) -> bool {
        let may = !self.drawn || self.budget.left();
        self.drawn |= may;
        may
    }
}

/// A box being dragged on a plot: its panel and two corners (CSS px of the panel).
pub type DraggedBox = (usize, (f64, f64), (f64, f64));

/// One live plot: its elements, panels, the reader's zoom and crosshair, and its options.
pub struct PlotView {
    kind: PlotKind,
    index: usize,
    legend: Element,
    tools: Element,
    panel_box: Element,
    panels: Vec<PanelView>,
    /// The runs of each panel as last laid out.
    ids: Vec<Vec<usize>>,
    /// Zoom and crosshair.
    pub nav: PlotNav,
    /// The box being dragged: its panel and corners (CSS px of the panel).
    pub drag: Option<DraggedBox>,
    /// A log y axis (where offered).
    pub log: bool,
    /// The spacetime diagram's last few periods instead of the whole run.
    pub recent: bool,
    /// The graph-anything plot's axes (its menus show them from the snapshot).
    pub xy: XyAxes,
    /// The legend entries last shown (Debug-formatting them into a key cost the wasm its
    /// string escaping code).
    legend_shown: Vec<LegendEntry>,
    /// The units the page shows (set by the widget; zoom ranges are in them).
    pub units: UnitSystem,
    /// The kept runs drawn as ghosts (the widget's store, shared; set by the widget).
    pub kept: KeptRuns,
    drawn_ms: f64,
    stale: Stale,
    /// The panel the next draw starts at: a plot of the whole recording whose frame ran out of
    /// time after some of its panels goes on from the next one (0 otherwise).
    resume: usize,
}

fn element(document: &Document, tag: &str, class: &str) -> Result<Element, JsValue> {
    let e = document.create_element(tag)?;
    e.set_class_name(class);
    Ok(e)
}

fn button(document: &Document, action: &str, text: &str) -> Result<Element, JsValue> {
    let b = element(document, "button", "plot-tool")?;
    b.set_attribute("type", "button")?;
    b.set_attribute("data-plot-action", action)?;
    b.set_text_content(Some(text));
    Ok(b)
}

impl PlotView {
    /// Adds plot number `index` of kind `kind` (a `<figure>`: legend, tools, panels,
    /// caption) to `container`.
    pub fn create(container: &Element, kind: PlotKind, index: usize) -> Result<PlotView, JsValue> {
        let document = container
            .owner_document()
            .ok_or_else(|| JsValue::from_str("the plot container is not in a document"))?;
        let figure = element(&document, "figure", "plot")?;
        figure.set_attribute("data-plot-index", &index.to_string())?;
        figure.set_attribute("data-plot-kind", kind.name())?;
        let legend = element(&document, "div", "legend")?;
        legend.set_attribute("role", "group")?;
        legend.set_attribute("aria-label", &format!("Legend of the {} plot", kind.name()))?;
        let tools = element(&document, "div", "plot-tools")?;
        let mut wanted = Vec::new();
        if kind.offers_log() {
            wanted.push(("log", "Log scale"));
        }
        if kind == PlotKind::Spacetime {
            wanted.push(("recent", "Last 3 periods only"));
        }
        if kind.is_time_plot() {
            wanted.push(("reset", "Reset zoom"));
        }
        for (action, text) in wanted {
            let b = button(&document, action, text)?;
            tools.append_child(&b)?;
        }
        let panel_box = element(&document, "div", "panels")?;
        let text = document.create_element("figcaption")?;
        text.set_text_content(Some(caption(kind)));
        let head = element(&document, "div", "plot-head")?;
        head.append_child(&legend)?;
        head.append_child(&tools)?;
        for part in [&head, &panel_box, &text] {
            figure.append_child(part)?;
        }
        container.append_child(&figure)?;
        Ok(PlotView {
            kind,
            index,
            legend,
            tools,
            panel_box,
            panels: Vec::new(),
            ids: Vec::new(),
            nav: PlotNav::default(),
            drag: None,
            log: false,
            recent: false,
            xy: XyAxes::default(),
            legend_shown: Vec::new(),
            drawn_ms: f64::NEG_INFINITY,
            stale: Stale::Full,
            resume: 0,
            units: UnitSystem::Natural,
            kept: KeptRuns::new(),
        })
    }

    /// Its kind.
    pub fn kind(&self) -> PlotKind {
        self.kind
    }

    /// Refits every panel's canvases; true (and axes due) if any changed.
    pub fn fit(&mut self) -> bool {
        self.measure();
        self.resize()
    }

    /// Measures every panel's canvases, before any is resized: one page layout for all (see
    /// [`Surface::measure`](super::surface::Surface::measure)).
    pub fn measure(&mut self) {
        self.panels.iter_mut().for_each(PanelView::measure);
    }

    /// Resizes the panels' canvases as last measured; true if any changed.
    pub fn resize(&mut self) -> bool {
        self.panels.iter_mut().fold(false, |r, p| p.resize() | r)
    }

    /// Forgets ranges, zoom and crosshair (a new run).
    pub fn reset(&mut self) {
        for p in &mut self.panels {
            p.reset_ranges();
            p.zoom_y = None;
        }
        self.nav = PlotNav::default();
        self.drag = None;
        self.stale = Stale::Full;
    }

    /// Whether this plot shows the whole recording (refreshed a few times a second).
    pub fn is_history(&self) -> bool {
        is_history(self.kind)
    }

    /// What it must redraw beyond what the frame draws anyway.
    pub fn stale(&self) -> Stale {
        self.stale
    }

    /// Asks for a redraw of at least `what` at the next frame.
    pub fn mark(&mut self, what: Stale) {
        self.stale = self.stale.max(what);
        if what == Stale::Full {
            self.resume = 0; // all of it
        }
    }

    /// When it was last drawn (ms), or -inf if its canvases hold nothing valid.
    pub fn drawn_ms(&self) -> f64 {
        if self.panels.iter().all(|p| p.last.is_some()) && !self.panels.is_empty() {
            self.drawn_ms
        } else {
            f64::NEG_INFINITY
        }
    }

    /// How many panels it has (0 before its first drawing).
    pub fn panel_count(&self) -> usize {
        self.panels.len()
    }

    /// Panel `panel`, if it exists.
    pub fn panel(&self, panel: usize) -> Option<&PanelView> {
        self.panels.get(panel)
    }

    /// Panel `panel`, if it exists, to change its zoom.
    pub fn panel_mut(&mut self, panel: usize) -> Option<&mut PanelView> {
        self.panels.get_mut(panel)
    }

    /// The time range panel `panel` shows now (its drawn x range).
    pub fn shown_x(&self, panel: usize) -> Option<AxisRange> {
        self.panels.get(panel)?.mapping().map(|m| m.x)
    }

    /// Forgets every panel's growing ranges (after a zoom or a change of what is shown).
    pub fn refit(&mut self) {
        for p in &mut self.panels {
            p.reset_ranges();
        }
        self.mark(Stale::Full);
    }

    /// Clears every panel's box zoom.
    pub fn clear_zoom_y(&mut self) -> bool {
        let mut any = false;
        for p in &mut self.panels {
            any |= p.zoom_y.take().is_some();
        }
        any
    }

    /// The panels' asks: what each is asked to show.
    pub fn asks(&self) -> Vec<PanelAsk> {
        let panelled = self.ids.len() > 1;
        let ask = |zoom_y| PanelAsk {
            options: Options {
                log: self.log,
                recent: self.recent,
                xy: self.xy,
            },
            zoom_x: self.nav.zoom_x,
            zoom_y,
            panelled,
            units: self.units,
        };
        if self.panels.is_empty() {
            return vec![ask(None)];
        }
        self.panels.iter().map(|p| ask(p.zoom_y)).collect()
    }

    /// Limits on zooming a time plot: no narrower than a thousandth of the view's window, and
    /// inside the recording (from release to the later of the head and the window's end), in
    /// the units shown (`per_tau` of them per unit of τ).
    pub fn limits(view: &View, head: f64, per_tau: f64) -> ZoomLimits {
        let window = (view.to - view.from).max(1e-9);
        ZoomLimits {
            min_span: window * 1e-3 * per_tau,
            bounds: Some((0.0, head.max(view.to) * per_tau)),
        }
    }

    /// Lays the panels out for `groups` (the run ids of each): new panels when their number
    /// changed (true then: the caller sizes them).
    fn lay_out(&mut self, groups: Vec<Vec<usize>>) -> Result<bool, JsValue> {
        if groups == self.ids && !self.panels.is_empty() {
            return Ok(false);
        }
        if groups.len() == self.panels.len() {
            // As many panels as before (a run shown or hidden, overlaid): the panels stay,
            // showing their last picture until their turn to redraw comes, their ranges and
            // box zoom forgotten as a new panel's would be.
            for p in &mut self.panels {
                p.reset_ranges();
                p.zoom_y = None;
            }
            self.ids = groups;
            return Ok(false);
        }
        for p in self.panels.drain(..) {
            p.remove();
        }
        for i in 0..groups.len() {
            let panel = PanelView::create(&self.panel_box, (self.index, i), caption(self.kind))?;
            panel.layers.set_attribute(
                "tabindex",
                if self.kind.is_time_plot() { "0" } else { "-1" },
            )?;
            if self.kind.is_time_plot() {
                panel.layers.set_attribute("aria-keyshortcuts", "ArrowLeft ArrowRight Home End Enter + - 0 Shift+ArrowLeft Shift+ArrowRight Escape")?;
                panel.layers.set_attribute("title", "Click or Enter: move the playback cursor here. Drag: zoom to a box; wheel (once the plot has focus) or pinch: zoom in time; Shift+drag: pan; double-click or 0: reset. Keys: ← → crosshair, Shift+← → pan, + − zoom.")?;
            }
            self.panels.push(panel);
        }
        let several = groups.len() > 1;
        self.panel_box.set_class_name(if several {
            "panels side-by-side"
        } else {
            "panels"
        });
        if let Some(figure) = self.panel_box.parent_element() {
            figure.set_class_name(if several { "plot panelled" } else { "plot" });
        }
        self.ids = groups;
        Ok(true)
    }

    /// What panel `i` draws over its series.
    fn overlay(&self, i: usize) -> Overlay {
        Overlay {
            hover: self.nav.hover,
            drag: self.drag.filter(|d| d.0 == i).map(|d| (d.1, d.2)),
        }
    }

    /// Forgets the axes drawn (a new theme): the next draw redraws them.
    pub fn restyle(&mut self) {
        for p in &mut self.panels {
            p.restyle();
        }
        self.legend_shown.clear();
        self.mark(Stale::Full);
    }

    /// Redraws the plot for the runs as `view` shows them, at frame time `now_ms`, in `theme`.
    /// When a panel's axes must be redrawn (the text is what costs), `axes` is asked first:
    /// if the frame has no time left for them, that panel keeps what it showed and the plot
    /// is marked for a full redraw at the next frame. A plot of the whole recording draws
    /// its panels while the frame has time (one at least) and the next draw goes on from the
    /// first it left: chapter 4's energy plot took 6-8 ms for its two panels, beyond a frame's
    /// budget with the rest of the frame. Returns whether it drew every panel it was due to.
    pub fn draw(
        &mut self,
        runs: &[Run],
        view: &View,
        selection: &Selection,
        (now_ms, theme): (f64, &Theme),
        axes: &mut AxesBudget,
    ) -> Result<bool, JsValue> {
        let groups = selection.panels(self.kind, runs);
        let ids: Vec<Vec<usize>> = groups
            .iter()
            .map(|g| g.iter().map(|p| p.id).collect())
            .collect();
        // Where an earlier frame left off, unless the panels changed since.
        let from = if ids == self.ids {
            std::mem::take(&mut self.resume)
        } else {
            0
        };
        if self.lay_out(ids)? {
            self.fit(); // new canvases, sized before they are drawn on
        }
        let asks = self.asks();
        self.drawn_ms = now_ms;
        self.stale = Stale::No;
        let (mut skipped, mut cut) = (None, None);
        for (i, picks) in groups.iter().enumerate().skip(from) {
            if i > from && self.is_history() && !axes.left() {
                cut = Some(i); // this panel and the next keep their picture until a later frame
                break;
            }
            let mut pf = ghosted_figure(self.kind, picks, Some(&self.kept), view, &asks[i]);
            if self.panels[i].axes_due(&mut pf) && !axes.may_redraw() {
                skipped = skipped.or(Some(i)); // this panel keeps its picture until the next frame
                continue;
            }
            let scaled = theme.clone().with_scale(self.panels[i].dpr());
            let overlay = self.overlay(i);
            self.panels[i].draw(pf, &scaled, &overlay)?;
        }
        let drew = skipped.is_none() && cut.is_none();
        if !drew {
            self.mark(Stale::Full);
            // A panel left for its axes is redrawn with every one after it; else from the cut.
            self.resume = if skipped.is_some() {
                0
            } else {
                cut.unwrap_or(0)
            };
        }
        let figs: Vec<&Figure> = self.panels.iter().filter_map(|p| p.last.as_ref()).collect();
        let clipped = self.panels.first().and_then(|p| p.clipped);
        let mut entries = legend(&figs, runs, selection, clipped);
        ghost_entries(&mut entries, &self.kept, &figs);
        self.show_legend(&entries, theme)?;
        self.show_tools()?;
        Ok(drew)
    }

    /// Redraws what is stale: everything (asking `axes` as [`PlotView::draw`] does), or only the series layers from the last figures.
    pub fn refresh(
        &mut self,
        runs: &[Run],
        view: &View,
        selection: &Selection,
        (now_ms, theme): (f64, &Theme),
        axes: &mut AxesBudget,
    ) -> Result<(), JsValue> {
        match self.stale {
            Stale::No => Ok(()),
            Stale::Full => self
                .draw(runs, view, selection, (now_ms, theme), axes)
                .map(|_| ()),
            Stale::Overlay => {
                self.stale = Stale::No;
                for i in 0..self.panels.len() {
                    let scaled = theme.clone().with_scale(self.panels[i].dpr());
                    let overlay = self.overlay(i);
                    self.panels[i].redraw_overlay(&scaled, &overlay)?;
                }
                Ok(())
            }
        }
    }

    /// The legend's entries as buttons (runs) and keys. Rebuilt only when the entries are
    /// other ones; when only their state changed (a run hidden, a label) the elements are
    /// updated in place, so a legend button keeps the keyboard focus it was pressed with.
    fn show_legend(&mut self, entries: &[LegendEntry], theme: &Theme) -> Result<(), JsValue> {
        if entries == self.legend_shown.as_slice() && !entries.is_empty() {
            return Ok(());
        }
        self.legend_shown = entries.to_vec();
        let list = self.legend.query_selector_all(":scope > *")?;
        let items: Vec<Element> = (0..list.length())
            .filter_map(|i| list.item(i).and_then(|n| n.dyn_into::<Element>().ok()))
            .collect();
        let same_shape = items.len() == entries.len()
            && items
                .iter()
                .zip(entries)
                .all(|(el, e)| el.get_attribute("data-run") == e.run.map(|r| r.to_string()));
        if !same_shape {
            self.legend.set_inner_html("");
        }
        let document = self
            .legend
            .owner_document()
            .ok_or_else(|| JsValue::from_str("the legend is not in a document"))?;
        for (i, e) in entries.iter().enumerate() {
            let item = match items.get(i).filter(|_| same_shape) {
                Some(item) => item.clone(),
                None => {
                    let item = legend_item(&document, e)?;
                    self.legend.append_child(&item)?;
                    item
                }
            };
            show_entry(&item, e, theme)?;
        }
        self.legend
            .toggle_attribute_with_force("hidden", entries.is_empty())?;
        Ok(())
    }

    /// Whether it is zoomed, in time or by a box.
    pub fn is_zoomed(&self) -> bool {
        self.nav.zoom_x.is_some() || self.panels.iter().any(|p| p.zoom_y.is_some())
    }

    /// The tools' states: log and window pressed or not, reset enabled when zoomed.
    fn show_tools(&self) -> Result<(), JsValue> {
        let zoomed = self.is_zoomed();
        let list = self.tools.query_selector_all("[data-plot-action]")?;
        for i in 0..list.length() {
            let Some(b) = list.item(i).and_then(|n| n.dyn_into::<Element>().ok()) else {
                continue;
            };
            match b.get_attribute("data-plot-action").as_deref() {
                Some("log") => {
                    b.set_attribute("aria-pressed", if self.log { "true" } else { "false" })?
                }
                Some("recent") => {
                    b.set_attribute("aria-pressed", if self.recent { "true" } else { "false" })?
                }
                Some("reset") => b
                    .toggle_attribute_with_force("disabled", !zoomed)
                    .map(|_| ())?,
                _ => {}
            }
        }
        Ok(())
    }
}

/// The first graph-anything plot's axes, if there is one (the snapshot carries them).
pub fn graph_axes(plots: &[PlotView]) -> Option<XyAxes> {
    plots.iter().find(|p| p.kind == PlotKind::Xy).map(|p| p.xy)
}

/// Gives each graph-anything plot of a `chapter` widget the chapter's own axes.
pub fn start_graphs(plots: &mut [PlotView], chapter: Chapter) {
    for p in plots.iter_mut().filter(|p| p.kind == PlotKind::Xy) {
        p.xy = XyAxes::default_for(chapter);
    }
}

/// A legend entry's element: a button for a run, a key for anything else, with a swatch and a
/// label (filled in by [`show_entry`]).
fn legend_item(document: &Document, e: &LegendEntry) -> Result<Element, JsValue> {
    let item = match e.run {
        Some(id) => {
            let b = element(document, "button", "legend-run")?;
            b.set_attribute("type", "button")?;
            b.set_attribute("data-run", &id.to_string())?;
            b
        }
        None => element(document, "span", "legend-key")?,
    };
    let swatch = element(document, "span", "swatch")?;
    swatch.set_attribute("aria-hidden", "true")?;
    item.append_child(&swatch)?;
    let label = element(document, "span", "label")?;
    item.append_child(&label)?;
    Ok(item)
}

/// Shows entry `e` on its element: pressed or not, its label, its sample's style.
fn show_entry(item: &Element, e: &LegendEntry, theme: &Theme) -> Result<(), JsValue> {
    if e.run.is_some() {
        item.set_attribute("aria-pressed", if e.shown { "true" } else { "false" })?;
        let verb = if e.shown { "Hide" } else { "Show" };
        item.set_attribute("title", &format!("{verb} this run in every plot"))?;
    }
    if let Some(label) = item.query_selector(".label")? {
        label.set_text_content(Some(&e.label));
    }
    if let Some(swatch) = item.query_selector(".swatch")? {
        let css = e.style.map_or_else(
            || "display: none".to_string(),
            |style| {
                let colour = css(theme.colour(style.colour));
                if style.line {
                    let kind = if style.dashed { "dashed" } else { "solid" };
                    format!("border-top: {:.1}px {kind} {colour}", style.width.max(1.5))
                } else {
                    format!(
                        "background: {colour}; border-radius: 50%; height: 0.5rem; width: 0.5rem"
                    )
                }
            },
        );
        swatch.set_attribute("style", &css)?;
    }
    Ok(())
}
