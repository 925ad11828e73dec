//! Keeping runs to compare with (issue 11, point 2), as coarse `Widget` methods the page's
//! controls call: keep a run shown (the main one, or the one the menu picks), remove one kept
//! run, clear them all. The store is the widget's (`kept_runs.rs`); the plots share it to draw
//! the ghosts, the scene draws their masses, and the snapshot lists them for the controls and
//! the CSV menu.

use wasm_bindgen::prelude::*;

use crate::charts::GHOST_COLOUR;

use super::kept_runs::{kept_keys, KeptRefused};
use super::snapshot::{css, RunKey};

/// What keeping a run the widget does not show says (the page's menu offers only those shown).
const NO_SUCH_RUN: &str = "This widget shows no such run to keep: pick one of the runs shown.";
use super::widget::Widget;

fn refused(e: KeptRefused) -> JsValue {
    js_sys::Error::new(&e.0).into()
}

#[wasm_bindgen]
impl Widget {
    /// Keeps run `run` (0: the main run) as it is now: its parameters and recorded trace, a
    /// ghost from then on. Returns its number. A fifth keep, or a run this widget does not
    /// have, throws an Error saying why, and nothing changes.
    pub fn keep_run(&mut self, run: usize) -> Result<usize, JsValue> {
        let Some(r) = self.runner.runs().get(run) else {
            return Err(refused(KeptRefused(NO_SUCH_RUN.to_string())));
        };
        let number = self.kept.keep(r).map_err(refused)?;
        self.kept_changed();
        Ok(number)
    }

    /// Removes the `i`-th kept run (from 0, as the snapshot lists them); past the last throws
    /// an Error saying so.
    pub fn remove_kept(&mut self, i: usize) -> Result<(), JsValue> {
        self.kept.remove(i).map_err(refused)?;
        self.kept_changed();
        Ok(())
    }

    /// Removes every kept run.
    pub fn clear_kept(&mut self) {
        if !self.kept.is_empty() {
            self.kept.clear();
            self.kept_changed();
        }
    }
}

impl Widget {
    /// The kept runs changed: the plots share the new store and redraw in full (their ranges
    /// take the ghosts in), and the snapshot lists them.
    fn kept_changed(&mut self) {
        for plot in &mut self.plots {
            plot.kept = self.kept.clone();
            plot.refit();
        }
        self.scene.kept = self.kept.clone();
        self.changed();
    }

    /// The snapshot's keys of the kept runs.
    pub(super) fn kept_keys(&self) -> Vec<RunKey> {
        kept_keys(&self.kept, &css(&self.theme, GHOST_COLOUR))
    }
}
