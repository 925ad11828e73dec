//! A widget's animation frame, after its work: what is redrawn and when. Each frame first
//! computes a slice of a figure being computed and steps the live runs (`Widget::frame`), then
//! draws within its share of the frame (web::frame_budget): the scene and the plots of the
//! present every frame; the plots of the whole recording (analyses, long series) one at a time
//! when the budget is spent, the others on the frames that follow.

use wasm_bindgen::prelude::*;

use super::frame_budget::COMPUTE_MS;
use super::page_clock::{budget_left, page_clock, PageBudget};
use super::plots::{AxesBudget, Stale};
use super::snapshot::Snapshot;
use super::widget::Widget;

/// Readouts and events refresh at most this often while playing (ms); the cursor, every frame.
pub(super) const READOUT_MS: f64 = 150.0;
/// Each plot of the whole recording refreshes at most this often while playing (ms), and at
/// most one of them per frame, so their analyses never pile up on one frame.
const HISTORY_MS: f64 = 500.0;

/// How often each plot of the present is redrawn at most while a figure grows (ms).
const GROWING_MS: f64 = 100.0;

/// Most panels of the plots of the present one frame redraws while playing (one plot at
/// least), in turn round the page; the others keep their picture until a later frame. Each
/// redrawn canvas is copied by the browser for its compositor: playing figure 2.2 while it
/// computed redrew 6-16 of its 49 canvases a frame, and Canvas2DResourceProvider's copies
/// took 12-21 ms of a frame's 30 ms of CPU (Chromium trace at 1x). Chapter 4's position
/// (two panels) and graph are then each redrawn every other frame, 30 times a second.
const PRESENT_PANELS: usize = 2;

/// The most time (ms of slices) one figure may be computed for: beyond it the figure stops
/// where it has got and says so. A run past light speed under the adaptive method can be
/// slow (its retarded times are searched for over a long lookback): figure 2.2's run (c).
const FIGURE_WORK_MS: f64 = 6000.0;

#[wasm_bindgen]
impl Widget {
    /// How many plots wait for a full redraw that a busy frame left for later (0 once every
    /// plot shows what the widget holds): for tests and benchmarks, which frame until it is 0.
    pub fn plots_waiting(&self) -> usize {
        self.plots
            .iter()
            .filter(|p| p.stale() == Stale::Full)
            .count()
    }
}

impl Widget {
    /// The plots of the present whose turn it is to be redrawn in a busy frame, as bits by
    /// index: in turn round the page from the one after the last drawn, as many as
    /// [`PRESENT_PANELS`] panels hold, one at least; while a figure grows, one plot, and only
    /// once it is [`GROWING_MS`] old.
    fn present_turns(&mut self, now_ms: f64, growing: bool) -> u64 {
        let n = self.plots.len().min(64);
        let (mut panels, mut turns) = (0, 0u64);
        for k in 0..n {
            let i = (self.present_turn + k) % n;
            let plot = &self.plots[i];
            if plot.is_history() {
                continue;
            }
            let more = plot.panel_count().max(1);
            let full = if growing {
                panels > 0 || now_ms - plot.drawn_ms() < GROWING_MS
            } else {
                panels > 0 && panels + more > PRESENT_PANELS
            };
            if full {
                break;
            }
            panels += more;
            turns |= 1 << i;
            self.present_turn = i + 1;
        }
        turns
    }

    /// A slice of the figure being computed, if one is; true if it computed anything (once it
    /// is done, the whole figure is due).
    pub(super) fn work(&mut self) -> bool {
        if !self.runner.computing() {
            return false;
        }
        let start = page_clock();
        let computed = self.runner.compute(&mut budget_left(COMPUTE_MS));
        self.computed_ms += page_clock() - start;
        if self.computed_ms > FIGURE_WORK_MS {
            self.runner.cut();
        }
        if !self.runner.computing() {
            self.dirty = true;
        }
        computed
    }

    /// Nothing moved: redraws only what the reader did on a plot (crosshair, zoom) or plots a
    /// busy frame left for later, one at least, more while the frame has time.
    pub(super) fn redraw_stale(
        &mut self,
        now_ms: f64,
        budget: &mut PageBudget,
    ) -> Result<(), JsValue> {
        let view = self.runner.view();
        let mut first = true;
        let mut axes = AxesBudget::new(budget);
        for plot in self.plots.iter_mut() {
            if plot.stale() == Stale::No {
                continue;
            }
            if !(first || axes.left()) {
                break;
            }
            first = false;
            plot.refresh(
                self.runner.runs(),
                &view,
                &self.selection,
                (now_ms, &self.theme),
                &mut axes,
            )?;
        }
        Ok(())
    }

    /// Paused, or something changed: draws everything, except that the plots after the first
    /// wait for the next frames once the budget is spent (a figure just computed, every panel
    /// with new axes, appears over a few frames instead of freezing the page in one).
    /// Playing: the plots of the present in turns, [`PRESENT_PANELS`] panels a frame;
    /// computing: one of them in turn, each at most every [`GROWING_MS`]. Either, and the
    /// stalest plot of the whole recording if it is due. A plot whose axes must be redrawn
    /// (their text is what costs) also waits, showing what it showed, once the frame's budget
    /// is spent and some plot's axes were redrawn in it.
    pub(super) fn draw_frame(
        &mut self,
        now_ms: f64,
        resized: bool,
        budget: &mut PageBudget,
    ) -> Result<(), JsValue> {
        let busy = self.runner.playing() || self.runner.computing();
        let all = self.dirty || resized || !busy;
        let stalest = self
            .plots
            .iter()
            .enumerate()
            .filter(|(_, p)| p.is_history() && now_ms - p.drawn_ms() >= HISTORY_MS)
            .min_by(|a, b| a.1.drawn_ms().total_cmp(&b.1.drawn_ms()))
            .map(|(i, _)| i);
        // While a figure grows (computed, not played), plots of the present take turns: one a
        // frame, each at most every GROWING_MS. Redrawing every canvas every frame cost more
        // than the slice (the browser copies each changed canvas for its compositor: 30-60 ms
        // a frame for figure 2.2's 24 panels under 4x CPU throttling).
        let growing = !all && !self.runner.playing();
        let turns = self.present_turns(now_ms, growing);
        let view = self.runner.view();
        // A figure that grows moves its scene a little at a time: it is redrawn as often as
        // a plot is (the scene is the page's largest canvas).
        if !growing || now_ms - self.scene_drawn_ms >= GROWING_MS {
            self.scene_drawn_ms = now_ms;
            self.scene.draw(
                self.runner.runs(),
                self.runner.shapes(),
                view.tau,
                &self.theme,
                &self.units,
            )?;
        }
        let mut axes = AxesBudget::new(budget);
        // A new figure's first frame lays out its new panels: once that has spent the budget,
        // even the first plot waits for the next frame.
        let mut due_drawn = std::mem::take(&mut self.fresh) && !axes.left();
        // From the first plot left waiting by an earlier frame, round the page: it redraws
        // its axes first, so every waiting plot gets its turn.
        let n = self.plots.len();
        let start = self.plots.iter().position(|p| p.stale() == Stale::Full);
        for i in (0..n).map(|k| (k + start.unwrap_or(0)) % n) {
            let plot = &mut self.plots[i];
            // The stalest plot of the whole recording waits for a frame with time left for it
            // (stepping comes in bursts), up to twice its refresh time.
            let waits =
                stalest == Some(i) && now_ms - plot.drawn_ms() < 2.0 * HISTORY_MS && !axes.left();
            let due = all || (stalest == Some(i) && !waits) || plot.stale() == Stale::Full;
            // A plot due for a whole redraw waits once the frame's budget is spent on others:
            // a new figure's first frame drew all of figure 2.2's 24 new panels at once
            // (widget.frame 265 ms of a 404 ms task under 4x CPU throttling, Chromium trace).
            if due && due_drawn && !axes.left() {
                plot.mark(Stale::Full);
                continue;
            }
            due_drawn |= due;
            let runs = self.runner.runs();
            let at = (now_ms, &self.theme);
            if due || turns & (1 << i) != 0 {
                plot.draw(runs, &view, &self.selection, at, &mut axes)?;
            } else {
                plot.refresh(runs, &view, &self.selection, at, &mut axes)?;
            }
        }
        if all || now_ms - self.last_readout_ms >= READOUT_MS {
            self.last_readout_ms = now_ms;
            self.refresh();
        } else {
            // Between readouts only the cursor moves, and the page moves the scrub thumb
            // itself every frame (`scrub_position`): the snapshot is written again only when
            // playback stops or starts, a run ends or a computation starts or ends. Writing
            // and reading the whole snapshot every frame (its JSON, then the page's render of
            // every control from it) was 14 % of chapter 4's frames (CPU profile).
            let state = |s: &Snapshot| (s.playing, s.ended, s.computing.is_some(), s.cut);
            let before = state(&self.snapshot);
            self.snapshot.follow(&self.runner);
            if state(&self.snapshot) != before {
                self.publish();
            }
        }
        self.dirty = false;
        Ok(())
    }
}
