//! A widget's animation frame, after its work: what is redrawn and when. Each frame first
//! computes a slice of a figure being computed and steps the live runs (`Widget::frame`), then
//! draws within its share of the frame (web::frame_budget): the scene and the plots of the
//! present every frame; the plots of the whole recording (analyses, long series) one at a time
//! when the budget is spent, the others on the frames that follow.

use wasm_bindgen::prelude::*;

use super::frame_budget::COMPUTE_MS;
use super::page_clock::{budget_left, page_clock, PageBudget};
use super::plots::{AxesBudget, Stale};
use super::widget::Widget;

/// Readouts and events refresh at most this often while playing (ms); the cursor, every frame.
pub(super) const READOUT_MS: f64 = 150.0;
/// Each plot of the whole recording refreshes at most this often while playing (ms), and at
/// most one of them per frame, so their analyses never pile up on one frame.
const HISTORY_MS: f64 = 500.0;

/// How often each plot of the present is redrawn at most while a figure grows (ms).
const GROWING_MS: f64 = 100.0;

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

    /// Paused, or something changed: draws everything, except that plots of the whole
    /// recording (the costly ones: analyses, long series) after the first wait for the next
    /// frames once the budget is spent. Playing: every plot of the present; computing: one of
    /// them in turn. Either, and the stalest plot of the whole recording if it is due. Either
    /// way, a plot whose axes must be redrawn (their text is what costs) waits, showing what it showed, once the
    /// frame's budget is spent and some plot's axes were redrawn in it: a figure just computed
    /// (every panel with new axes) appears over a few frames instead of freezing the page in
    /// one.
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
        let mut present_drawn = false;
        // While playing, the plots of the present take turns too: half of them a frame, each
        // every other frame (30 times a second at 60 frames a second), while the scene moves
        // every frame. Redrawing every plot every frame was half of chapter 4's frame (7
        // panels beside two runs stepping), and its frames ran to 14-18 ms at the 95th
        // percentile against the 8 ms the other chapters keep.
        let turns = !all && self.runner.playing();
        self.turn ^= 1;
        let view = self.runner.view();
        self.scene.draw(
            self.runner.runs(),
            self.runner.shapes(),
            view.tau,
            &self.theme,
            &self.units,
        )?;
        let mut history_drawn = false;
        let mut axes = AxesBudget::new(budget);
        // From the first plot left waiting by an earlier frame, round the page: it redraws
        // its axes first, so every waiting plot gets its turn.
        let n = self.plots.len();
        let start = self.plots.iter().position(|p| p.stale() == Stale::Full);
        for i in (0..n).map(|k| (k + start.unwrap_or(0)) % n) {
            // The plot's place among the plots of the present, which sets its turn.
            let rank = self.plots[..i].iter().filter(|p| !p.is_history()).count();
            let plot = &mut self.plots[i];
            let history = plot.is_history();
            let due = all || stalest == Some(i) || plot.stale() == Stale::Full;
            if history && due && history_drawn && !axes.left() {
                plot.mark(Stale::Full);
                continue;
            }
            history_drawn |= history && due;
            let runs = self.runner.runs();
            let at = (now_ms, &self.theme);
            let waits = (growing && (present_drawn || now_ms - plot.drawn_ms() < GROWING_MS))
                || (turns && !history && rank % 2 != self.turn);
            if due || !(history || waits) {
                present_drawn |= !history;
                plot.draw(runs, &view, &self.selection, at, &mut axes)?;
            } else {
                plot.refresh(runs, &view, &self.selection, at, &mut axes)?;
            }
        }
        if all || now_ms - self.last_readout_ms >= READOUT_MS {
            self.last_readout_ms = now_ms;
            self.refresh();
        } else {
            self.snapshot.follow(&self.runner);
            self.publish();
        }
        self.dirty = false;
        Ok(())
    }
}
