//! The graph-anything plot's axes as `Widget` methods: a link or the two menus set them
//! (`set_xy`, with what a link left out for its note), and the link is written back from them
//! (`xy_value`).

use wasm_bindgen::prelude::*;

use super::chapter::PlotKind;
use super::plots::{graph_axes, PlotView};
use super::widget::Widget;
use super::xy_choice::{choose_axes, xy_value};

impl Widget {
    fn graphs(&mut self) -> impl Iterator<Item = &mut PlotView> {
        self.plots.iter_mut().filter(|p| p.kind() == PlotKind::Xy)
    }
}

#[wasm_bindgen]
impl Widget {
    /// Sets the graphs' axes from an `xy` value (`x1,p1`: across, then up; a link's, or the
    /// two menus' after a change) and returns what it left out as [name, reason] pairs, for
    /// the link's note (a menu offers only names the widget takes).
    pub fn set_xy(&mut self, text: &str) -> js_sys::Array {
        let chapter = self.settings.chapter;
        let out = js_sys::Array::new();
        // A widget has one graph at most (a chapter names each plot once).
        match self.graphs().next() {
            Some(p) => {
                let (axes, left_out) = choose_axes(chapter, text, p.xy);
                if axes != p.xy {
                    p.xy = axes;
                    p.reset();
                }
                for l in left_out {
                    out.push(&js_sys::Array::of2(&l.name.into(), &l.reason.into()));
                }
            }
            None => {
                let why = "this widget shows no graph (add graph to its plots)";
                out.push(&js_sys::Array::of2(&text.into(), &why.into()));
            }
        }
        self.refresh();
        out
    }

    /// The first graph's axes as a link's `xy` value: "" for the chapter's own (or no graph).
    pub fn xy_value(&self) -> String {
        let chapter = self.settings.chapter;
        graph_axes(&self.plots).map_or_else(String::new, |axes| xy_value(chapter, axes))
    }
}
