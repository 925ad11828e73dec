//! The switch above a widget's plots between its runs side by side in panels and overlaid in
//! one plot, drawn from the widget's `Selection` (hidden with fewer than two runs).

use wasm_bindgen::JsValue;
use web_sys::Element;

use super::selection::{Layout, Selection};

/// Adds the switch between panels and overlaid runs at the top of `container`.
pub fn layout_bar(container: &Element) -> Result<Element, JsValue> {
    let document = container
        .owner_document()
        .ok_or_else(|| JsValue::from_str("the plot container is not in a document"))?;
    let bar = document.create_element("div")?;
    bar.set_class_name("plots-bar");
    bar.set_attribute("role", "group")?;
    bar.set_attribute("aria-label", "How several runs are shown")?;
    let text = document.create_element("span")?;
    text.set_text_content(Some("Runs:"));
    bar.append_child(&text)?;
    for (layout, label) in [
        (Layout::Panels, "Side by side"),
        (Layout::Overlay, "Overlaid"),
    ] {
        let b = document.create_element("button")?;
        b.set_attribute("type", "button")?;
        b.set_attribute("data-layout", layout.name())?;
        b.set_text_content(Some(label));
        bar.append_child(&b)?;
    }
    container.append_child(&bar)?;
    Ok(bar)
}

/// Shows the layout in the switch (hidden with fewer than two runs).
pub fn show_layout(bar: &Element, selection: &Selection) -> Result<(), JsValue> {
    bar.toggle_attribute_with_force("hidden", selection.runs() < 2)?;
    let list = bar.query_selector_all("[data-layout]")?;
    for i in 0..list.length() {
        if let Some(b) = list
            .item(i)
            .and_then(|n| wasm_bindgen::JsCast::dyn_into::<Element>(n).ok())
        {
            let on = b.get_attribute("data-layout").as_deref() == Some(selection.layout.name());
            b.set_attribute("aria-pressed", if on { "true" } else { "false" })?;
        }
    }
    Ok(())
}
