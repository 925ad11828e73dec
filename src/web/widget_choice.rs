//! The parts of a widget a link may leave out for a compact embed (`view_choice`): the plots
//! it shows (`&plots=...`, read by `Widget::new` from its root's `data-plots`) and what of that
//! list was left out. The control set (`&controls=basic`) is the page's: it builds only the
//! controls the description's set keeps.

use wasm_bindgen::prelude::*;

use super::chapter::Chapter;
use super::view_choice::{choose_plots, plots_value};
use super::widget::Widget;

/// What a link's `plots` value `names` leaves out for `chapter`, as an array of [name, reason]
/// pairs (empty for an unknown chapter: the widget itself says so).
#[wasm_bindgen]
pub fn plots_left_out(chapter: &str, names: &str) -> js_sys::Array {
    let out = js_sys::Array::new();
    if let Ok(chapter) = chapter.parse::<Chapter>() {
        for l in choose_plots(chapter, names).1 {
            out.push(&js_sys::Array::of2(&l.name.into(), &l.reason.into()));
        }
    }
    out
}

#[wasm_bindgen]
impl Widget {
    /// The plots shown, as a link's `plots` value: "" for the chapter's own list.
    pub fn plots_value(&self) -> String {
        plots_value(self.settings.chapter, &self.export_plot_kinds())
    }
}
