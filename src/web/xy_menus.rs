//! The graph-anything plot's two menus in its tools, one per axis (across, up), offering the
//! chapter's quantities by their CSV names. Their choice is the plot view's (`PlotView::xy`):
//! the page forwards a change (`www/plots.js`) and the menus are set from it at each draw.

use wasm_bindgen::{JsCast, JsValue};
use web_sys::Element;

use crate::quantity::Quantity;

use super::xy_choice::{label, XyAxes};

/// Puts the two menus at the start of `tools`, each offering `offered`.
pub fn axis_menus(tools: &Element, offered: &[Quantity]) -> Result<(), JsValue> {
    let document = tools
        .owner_document()
        .ok_or_else(|| JsValue::from_str("the plot tools are not in a document"))?;
    let first = tools.first_child();
    for (axis, text, name) in [("x", "Across", "across"), ("y", "Up", "up")] {
        let wrap = document.create_element("label")?;
        wrap.set_class_name("plot-axis");
        let words = document.create_element("span")?;
        words.set_text_content(Some(text));
        wrap.append_child(&words)?;
        let menu = document.create_element("select")?;
        menu.set_attribute("data-plot-axis", axis)?;
        menu.set_attribute("aria-label", &format!("Quantity {name}"))?;
        for q in offered {
            let option = document.create_element("option")?;
            option.set_attribute("value", q.name())?;
            option.set_text_content(Some(label(*q)));
            menu.append_child(&option)?;
        }
        wrap.append_child(&menu)?;
        tools.insert_before(&wrap, first.as_ref())?;
    }
    Ok(())
}

/// Sets the menus in `tools` to `axes` (where they differ, so an open menu is left alone).
pub fn show_axes(tools: &Element, axes: XyAxes) -> Result<(), JsValue> {
    let list = tools.query_selector_all("select[data-plot-axis]")?;
    for i in 0..list.length() {
        let Some(menu) = list.item(i).and_then(|n| n.dyn_into::<Element>().ok()) else {
            continue;
        };
        let q = match menu.get_attribute("data-plot-axis").as_deref() {
            Some("x") => axes.x,
            _ => axes.y,
        };
        let value = JsValue::from_str("value");
        let now = js_sys::Reflect::get(&menu, &value)?;
        if now.as_string().as_deref() != Some(q.name()) {
            js_sys::Reflect::set(&menu, &value, &JsValue::from_str(q.name()))?;
        }
    }
    Ok(())
}
