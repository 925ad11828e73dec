//! `Widget`: the one exported handle per chapter. It owns the settings, the runner (simulations,
//! traces, cursor, clock) and the canvases, and the page's JavaScript calls its coarse methods:
//! `frame(now)` from requestAnimationFrame, the transport buttons, and `set_param` with the
//! strings the controls hold. Errors reach JavaScript as exceptions with a readable message.

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Element, HtmlCanvasElement, HtmlElement};

use crate::charts::{Theme, THEMES};
use crate::error::SpringsError;

use super::chapter::{Chapter, PlotKind};
use super::display_units::UnitSystem;
use super::drag_held::Held;
use super::frame_budget::{Budget, COMPUTE_MS, FRAME_MS, LIVE_MS};
use super::kept_runs::KeptRuns;
use super::layout_bar::{layout_bar, show_layout};
use super::messages::field_message;
use super::page_clock::{budget_left, page_clock, PageBudget};
use super::plot_figure::PanelAsk;
use super::plots::{graph_axes, start_graphs, PlotView};
use super::readout::readout_table;
use super::runner::Runner;
use super::scene::Scene;
use super::selection::{Layout, Selection};
use super::settings::Settings;
use super::snapshot::{PlayAction, Snapshot};
use super::view_choice::choose_plots;
use crate::experiment::Run;

fn js_error(e: SpringsError) -> JsValue {
    js_sys::Error::new(&e.to_string()).into()
}

/// One chapter's live model: simulations, animation canvas, plots and readouts.
#[wasm_bindgen]
pub struct Widget {
    pub(super) settings: Settings,
    pub(super) runner: Runner,
    pub(super) scene: Scene,
    pub(super) plots: Vec<PlotView>,
    /// How the canvases look.
    pub(super) theme: Theme,
    /// The units readouts, plots and scene show.
    pub(super) units: UnitSystem,
    /// The runs the plots show and how (the one copy every legend and panel is drawn from).
    pub(super) selection: Selection,
    /// The switch between panels and overlaid runs.
    pub(super) layout_bar: Element,
    /// Something changed that the canvases do not show yet.
    pub(super) dirty: bool,
    pub(super) last_readout_ms: f64,
    /// When the scene was last drawn (ms; it waits between frames while a figure grows).
    pub(super) scene_drawn_ms: f64,
    /// The plot of the present whose turn to be redrawn comes next in a busy frame.
    pub(super) present_turn: usize,
    /// Time spent computing the current figure (ms), against its limit.
    pub(super) computed_ms: f64,
    /// The page computes figures in tasks of their own between frames
    /// ([`Widget::compute_slice`]), so a frame only draws.
    apart: bool,
    /// Whether such a slice computed anything since the last frame.
    sliced: bool,
    /// A new figure not drawn by any frame yet.
    pub(super) fresh: bool,
    /// A CSV export under way (written in parts).
    pub(super) csv: Option<crate::csv_parts::CsvExport>,
    /// The state the page draws its controls from, its JSON and how often it has changed.
    pub(super) snapshot: Snapshot,
    json: String,
    version: u32,
    /// A release being set by hand on the scene (`widget_drag.rs`).
    pub(super) held: Option<Held>,
    /// The runs kept to compare with (`widget_kept.rs`).
    pub(super) kept: KeptRuns,
}

fn find(root: &HtmlElement, selector: &str) -> Result<Element, JsValue> {
    root.query_selector(selector)?
        .ok_or_else(|| JsValue::from_str(&format!("the widget has no {selector} element")))
}

#[wasm_bindgen]
impl Widget {
    /// Builds the widget of `chapter` ("intro", "1", "2", "3", "4", "closing") inside `root`, which
    /// holds a copy of the page's widget template (a `canvas.scene` and a `.plots` container).
    /// The plots are the chapter's, or those `root`'s `data-plots` names (`view_choice`).
    #[wasm_bindgen(constructor)]
    pub fn new(chapter: &str, root: HtmlElement) -> Result<Widget, JsValue> {
        let chapter: Chapter = chapter.parse().map_err(js_error)?;
        let settings = Settings::new(chapter);
        let runner = Runner::new(settings.runs(), settings.steps).map_err(js_error)?;
        let scene = Scene::new(find(&root, "canvas.scene")?.dyn_into::<HtmlCanvasElement>()?)?;
        let container = find(&root, ".plots")?;
        let layout_bar = layout_bar(&container)?;
        // A compact embed's link may choose the plots (the page puts them in `data-plots`).
        let asked = root.get_attribute("data-plots").unwrap_or_default();
        let plots = choose_plots(chapter, &asked)
            .0
            .iter()
            .enumerate()
            .map(|(i, &kind)| PlotView::create(&container, kind, i))
            .collect::<Result<Vec<_>, _>>()?;
        let count = runner.runs().len();
        let selection = Selection::new(count, Layout::for_widget(chapter, settings.preset, count));
        show_layout(&layout_bar, &selection)?;
        let snapshot = Snapshot::take(&settings, &runner, &Theme::light(), &UnitSystem::Natural);
        let mut widget = Widget {
            settings,
            runner,
            scene,
            plots,
            theme: Theme::light(),
            units: UnitSystem::Natural,
            selection,
            layout_bar,
            dirty: true,
            last_readout_ms: f64::NEG_INFINITY,
            scene_drawn_ms: f64::NEG_INFINITY,
            present_turn: 0,
            computed_ms: 0.0,
            apart: false,
            sliced: false,
            fresh: false,
            csv: None,
            snapshot,
            json: String::new(),
            version: 0,
            held: None,
            kept: KeptRuns::new(),
        };
        start_graphs(&mut widget.plots, chapter);
        widget.refresh();
        Ok(widget)
    }

    /// One animation frame at `now_ms` (requestAnimationFrame's timestamp): advances the model
    /// to the clock if playing (and computes a slice of a figure being computed, unless the
    /// page computes between frames), then redraws what changed, each within its share of
    /// the frame (web::frame_budget).
    pub fn frame(&mut self, now_ms: f64) -> Result<(), JsValue> {
        let start = page_clock();
        let moved = if self.apart {
            std::mem::take(&mut self.sliced)
        } else {
            self.work()
        };
        let moved =
            self.runner
                .frame_within(now_ms, self.settings.speed, &mut budget_left(LIVE_MS))
                || moved;
        let mut budget: PageBudget = Budget::new(page_clock, FRAME_MS - (page_clock() - start));
        // Every canvas is measured before any is resized: one page layout, not one each.
        self.scene.measure();
        self.plots.iter_mut().for_each(PlotView::measure);
        let resized = self
            .plots
            .iter_mut()
            .fold(self.scene.resize(), |r, p| p.resize() | r);
        if !(moved || resized || self.dirty) {
            return self.redraw_stale(now_ms, &mut budget);
        }
        self.draw_frame(now_ms, resized, &mut budget)
    }

    /// Whether the model is playing.
    pub fn playing(&self) -> bool {
        self.runner.playing()
    }

    /// Plays or pauses (the clock resyncs either way: no catch-up after a pause); playing a
    /// run that has ended replays it from its start.
    pub fn set_playing(&mut self, playing: bool) {
        if playing {
            self.runner.play();
        } else {
            self.runner.set_playing(false);
        }
        self.changed();
    }

    /// What the play button says it does: Pause while playing, Replay once the run has ended,
    /// Play otherwise.
    pub fn press_play(&mut self) {
        let action = self.snapshot.play();
        self.set_playing(action != PlayAction::Pause);
    }

    /// One physics step (or one recorded row when looking back).
    pub fn step(&mut self) {
        self.runner.set_playing(false);
        self.runner.step();
        self.changed();
    }

    /// One recorded row back.
    pub fn step_back(&mut self) {
        self.runner.step_back();
        self.changed();
    }

    /// Advances by one 60 Hz frame's worth of simulated time.
    pub fn one_frame(&mut self) {
        self.runner.set_playing(false);
        self.runner.one_frame(self.settings.speed);
        self.changed();
    }

    /// Back to the release at tau = 0, paused, keeping the settings (open runs start again).
    pub fn reset(&mut self) -> Result<(), JsValue> {
        self.held = None;
        self.scene.preview = None;
        self.runner.rewind().map_err(js_error)?;
        for plot in &mut self.plots {
            plot.reset();
        }
        self.changed();
        Ok(())
    }

    /// Moves the cursor to `fraction` (0..1) of the recorded run, in time (the scrub slider).
    pub fn scrub(&mut self, fraction: f64) {
        self.runner.set_playing(false);
        self.runner.scrub(fraction);
        self.changed();
    }

    /// Moves the cursor to time `tau` (an event's), paused.
    pub fn seek(&mut self, tau: f64) {
        self.runner.seek(tau);
        self.changed();
    }

    /// The widget's state as JSON (see `snapshot.rs`): what every control shows.
    pub fn snapshot(&self) -> String {
        self.json.clone()
    }

    /// Goes up by one each time the snapshot changes, so the page redraws only then.
    pub fn snapshot_version(&self) -> u32 {
        self.version
    }

    /// The cursor's position in the recorded run (0..1).
    pub fn scrub_position(&self) -> f64 {
        self.runner.position()
    }

    /// Sets one named value from text (see `Settings::set`). On a bad value this throws an
    /// Error with a readable message and the last good run keeps going.
    pub fn set_param(&mut self, name: &str, value: &str) -> Result<(), JsValue> {
        let refused = |e: SpringsError| -> JsValue {
            js_sys::Error::new(&field_message(name, value, &e)).into()
        };
        let mut next = self.settings.clone();
        next.set(name, value).map_err(refused)?;
        if name == "speed" {
            self.settings = next;
            self.refresh();
            return Ok(());
        }
        self.restart(next).map_err(refused)
    }

    /// Loads one of this chapter's thesis figures (`fig1.1`, `fig2.2`, `fig3.2`).
    pub fn load_preset(&mut self, id: &str) -> Result<(), JsValue> {
        self.set_param("preset", id)
    }

    /// Loads a preset run with `method` (a preset's companion button: the thesis's scheme).
    pub fn load_preset_with(&mut self, id: &str, method: &str) -> Result<(), JsValue> {
        let mut next = self.settings.clone();
        next.set("preset", id)
            .map_err(|e| JsValue::from(js_sys::Error::new(&field_message("preset", id, &e))))?;
        next.set("method", method)
            .map_err(|e| JsValue::from(js_sys::Error::new(&field_message("method", method, &e))))?;
        self.restart(next).map_err(js_error)
    }

    /// The current text of one named value.
    pub fn param(&self, name: &str) -> String {
        self.settings.get(name)
    }

    /// The loaded preset's id, or "".
    pub fn preset(&self) -> String {
        self.settings.get("preset")
    }

    /// What the reader should know about the loaded preset (errata included), or "".
    pub fn note(&self) -> String {
        self.settings.preset_note()
    }

    /// This chapter's presets as an array of [id, label] pairs.
    pub fn presets(&self) -> js_sys::Array {
        let out = js_sys::Array::new();
        for p in self.settings.chapter.presets() {
            out.push(&js_sys::Array::of2(&p.id.into(), &p.button_label().into()));
        }
        out
    }

    /// The values that differ from the chapter's defaults, as an array of [name, value]
    /// pairs: what a permalink to this state must carry.
    pub fn state_pairs(&self) -> js_sys::Array {
        let out = js_sys::Array::new();
        for (name, value) in self.settings.changed() {
            out.push(&js_sys::Array::of2(&name.into(), &value.into()));
        }
        out
    }

    /// Time at the cursor.
    pub fn tau(&self) -> f64 {
        self.runner.view_tau()
    }

    /// Number of simulations this widget runs.
    pub fn run_count(&self) -> usize {
        self.runner.runs().len()
    }

    /// How many of the runs have stopped (an error: a runaway, a cap), for tests.
    pub fn stopped_runs(&self) -> usize {
        self.runner
            .runs()
            .iter()
            .filter(|r| r.stopped().is_some())
            .count()
    }

    /// Whether a figure is still being computed (a slice each frame).
    pub fn computing(&self) -> bool {
        self.runner.computing()
    }

    /// From now on a figure is computed only by [`Widget::compute_slice`], which the page
    /// calls in a task of its own after each frame, and a frame only draws. Computed inside
    /// the frame, the slice made each of figure 2.2's frames one task of ~26 ms of CPU at 1x
    /// (10 ms of slice, the rest drawing and the browser's commit of the canvases), 45-55 ms
    /// long on the loaded 2-core machine; the reader's input waits for the whole task.
    pub fn compute_apart(&mut self) {
        self.apart = true;
    }

    /// A slice of the figure being computed (about [`COMPUTE_MS`]); true while more is left.
    pub fn compute_slice(&mut self) -> bool {
        self.sliced |= self.work();
        self.runner.computing()
    }

    /// Steps recorded by the main run (the head of the recording).
    pub fn head_steps(&self) -> f64 {
        self.runner.runs().first().map_or(0.0, |r| r.steps() as f64)
    }

    /// Draws the canvases in the theme called `name` (`light`, `dark` or `projector`, as
    /// `charts::THEMES` lists them); an unknown name is an error and the theme stays.
    pub fn set_theme(&mut self, name: &str) -> Result<(), JsValue> {
        let theme = Theme::named(name).ok_or_else(|| {
            let allowed = format!("must be one of {}", THEMES.join(", "));
            js_error(SpringsError::invalid("theme", name, allowed))
        })?;
        if theme != self.theme {
            self.theme = theme;
            for plot in &mut self.plots {
                plot.restyle();
            }
            self.changed(); // the readouts' colour keys follow the canvases
        }
        Ok(())
    }

    /// Shows readouts, plots and the scene in the system called `system` ("natural" or "si"),
    /// for a mass of `mass` kg on a spring of `k` N/m as typed (empty: 1; ignored when
    /// natural). A bad value is an error saying what is allowed, and the units stay.
    pub fn set_units(&mut self, system: &str, mass: &str, k: &str) -> Result<(), JsValue> {
        let units = UnitSystem::parse(system, mass, k).map_err(js_error)?;
        if units != self.units {
            self.units = units;
            for plot in &mut self.plots {
                plot.units = units;
                plot.reset();
                plot.restyle();
            }
            self.changed(); // the readouts and their labels follow
        }
        Ok(())
    }

    /// The theme the canvases are drawn in.
    pub fn theme(&self) -> String {
        THEMES
            .into_iter()
            .find(|&n| Theme::named(n).as_ref() == Some(&self.theme))
            .unwrap_or("light")
            .to_string()
    }

    /// For benchmarks and tests: advances every open-ended run to time `tau` at once (at most
    /// the page's longest run in steps).
    pub fn advance_to(&mut self, tau: f64) {
        self.runner
            .advance_live_until(tau, super::setting_specs::max_run_steps());
        self.changed();
    }

    /// For benchmarks and tests: advances every open-ended run by `steps` steps at once.
    pub fn advance(&mut self, steps: u32) {
        self.runner.advance_live(u64::from(steps));
        self.changed();
    }
}

impl Widget {
    /// The runs, main one first, for export (`export.rs`).
    pub(super) fn export_runs(&self) -> &[crate::experiment::Run] {
        self.runner.runs()
    }

    /// What the plots show now (cursor and time window), for export (`export.rs`).
    pub(super) fn export_view(&self) -> super::runner::View {
        self.runner.view()
    }

    /// The plots' kinds in page order, for export (`export.rs`).
    pub(super) fn export_plot_kinds(&self) -> Vec<PlotKind> {
        self.plots.iter().map(PlotView::kind).collect()
    }

    /// Plot `plot`'s kind and what each of its panels is asked to show, for export.
    pub(super) fn export_plot(&self, plot: usize) -> Option<(PlotKind, Vec<PanelAsk>)> {
        self.plots.get(plot).map(|p| (p.kind(), p.asks()))
    }

    /// The theme the canvases are drawn in, for export (`export.rs`).
    pub(super) fn export_theme(&self) -> &Theme {
        &self.theme
    }

    /// The kept runs, for export.
    pub(super) fn export_kept(&self) -> &KeptRuns {
        &self.kept
    }

    /// The runs shown and how, for export.
    pub(super) fn export_selection(&self) -> &Selection {
        &self.selection
    }

    /// Replaces the runs with fresh ones for `settings`; on error nothing changes.
    fn restart(&mut self, settings: Settings) -> Result<(), SpringsError> {
        // A figure is computed a slice at a time: the first now (a short one is done at
        // once), the rest in the frames that follow, while the reader carries on.
        let mut runner = Runner::started(settings.runs(), settings.steps)?;
        runner.compute(&mut budget_left(COMPUTE_MS));
        if self.runner.playing() && settings.steps > 0 {
            runner.scrub(0.0); // while playing, a new figure plays from its start
        }
        runner.set_playing(self.runner.playing());
        // The same runs (a new time step, say) keep what is shown; a new preset or set of runs
        // starts from its own default layout with every run shown.
        let count = runner.runs().len();
        let same_runs = settings.preset.map(|p| p.id) == self.settings.preset.map(|p| p.id)
            && count == self.selection.runs();
        if !same_runs {
            let layout = Layout::for_widget(settings.chapter, settings.preset, count);
            self.selection = Selection::new(count, layout);
            let _ = show_layout(&self.layout_bar, &self.selection);
        }
        self.runner = runner;
        self.fresh = true;
        self.computed_ms = 0.0;
        self.settings = settings;
        for plot in &mut self.plots {
            plot.reset();
        }
        self.scene.reset();
        self.changed();
        Ok(())
    }

    /// Something changed: the canvases are due, and the snapshot is taken again now.
    pub(super) fn changed(&mut self) {
        self.dirty = true;
        self.refresh();
    }

    /// Takes the whole snapshot again.
    pub(super) fn refresh(&mut self) {
        self.snapshot = Snapshot::take(&self.settings, &self.runner, &self.theme, &self.units);
        if let Some(held) = &self.held {
            let (value, note) = held.note();
            self.snapshot.set_drag(value, note);
        }
        self.snapshot.xy = graph_axes(&self.plots).map(|a| [a.x.name(), a.y.name()]);
        self.snapshot.kept = self.kept_keys();
        if !self.kept.is_empty() {
            let kept = self.kept.runs().map(|k| &k.run);
            let all: Vec<&Run> = self.runner.runs().iter().chain(kept).collect();
            let tau = self.runner.view_tau();
            self.snapshot.readouts = readout_table(&all, tau, &self.units);
        }
        self.publish();
    }

    /// Writes the snapshot's JSON; a new text is a new version.
    pub(super) fn publish(&mut self) {
        let json = self.snapshot.to_json();
        if json != self.json {
            self.json = json;
            self.version = self.version.wrapping_add(1);
        }
    }
}
