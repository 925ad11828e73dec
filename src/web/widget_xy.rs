//! The graph-anything plot's axes as `Widget` methods: the menus set one axis
//! (`set_xy_axis`), a link sets both (`set_xy`, with what it left out for the link's note),
//! and the link is written back from them (`xy_value`).

use wasm_bindgen::prelude::*;

use super::chapter::{Chapter, PlotKind};
use super::plots::PlotView;
use super::widget::Widget;
use super::xy_choice::{choose_axes, offered, xy_value, XyAxes};
use super::xy_menus::axis_menus;

/// Gives each graph-anything plot of a `chapter` widget its menus and the chapter's axes.
pub(super) fn prepare(plots: &mut [PlotView], chapter: Chapter) -> Result<(), JsValue> {
    for p in plots.iter_mut().filter(|p| p.kind() == PlotKind::Xy) {
        axis_menus(p.tools(), &offered(chapter))?;
        p.xy = XyAxes::default_for(chapter);
    }
    Ok(())
}

impl Widget {
    fn graphs(&mut self) -> impl Iterator<Item = &mut PlotView> {
        self.plots.iter_mut().filter(|p| p.kind() == PlotKind::Xy)
    }
}

#[wasm_bindgen]
impl Widget {
    /// Puts the quantity called `name` (a CSV column name, `delay1`, `delay2`, `separation`)
    /// across (`axis` "x") or up ("y") on graph `plot`. A name the chapter's runs lack is
    /// refused with a sentence saying which they have.
    pub fn set_xy_axis(&mut self, plot: usize, axis: &str, name: &str) -> Result<(), JsValue> {
        let chapter = self.settings.chapter;
        let quantities = offered(chapter);
        let found = quantities.iter().copied().find(|q| q.name() == name);
        let p = self
            .plots
            .get_mut(plot)
            .filter(|p| p.kind() == PlotKind::Xy)
            .ok_or_else(|| JsValue::from(js_sys::Error::new(&format!("plot {plot} is not a graph whose axes can be chosen"))))?;
        let Some(q) = found else {
            let names: Vec<&str> = quantities.iter().map(|q| q.name()).collect();
            let message = format!(
                "The quantity must be one of this chapter's columns ({}), not “{name}”.",
                names.join(", ")
            );
            return Err(js_sys::Error::new(&message).into());
        };
        match axis {
            "x" => p.xy.x = q,
            "y" => p.xy.y = q,
            _ => return Err(js_sys::Error::new("The axis must be x (across) or y (up).").into()),
        }
        p.reset();
        Ok(())
    }

    /// Sets the graphs' axes from a link's `xy` value (`x1,p1`: across, then up) and returns
    /// what it left out as [name, reason] pairs, for the link's note.
    pub fn set_xy(&mut self, text: &str) -> js_sys::Array {
        let chapter = self.settings.chapter;
        let out = js_sys::Array::new();
        let mut any = false;
        for p in self.graphs() {
            let (axes, left_out) = choose_axes(chapter, text, p.xy);
            p.xy = axes;
            p.reset();
            if !any {
                for l in left_out {
                    out.push(&js_sys::Array::of2(&l.name.into(), &l.reason.into()));
                }
            }
            any = true;
        }
        if !any {
            let why = "this widget shows no graph (add graph to its plots)";
            out.push(&js_sys::Array::of2(&text.into(), &why.into()));
        }
        out
    }

    /// The first graph's axes as a link's `xy` value: "" for the chapter's own (or no graph).
    pub fn xy_value(&self) -> String {
        let chapter = self.settings.chapter;
        self.plots
            .iter()
            .find(|p| p.kind() == PlotKind::Xy)
            .map_or_else(String::new, |p| xy_value(chapter, p.xy))
    }
}
