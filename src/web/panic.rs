//! The panic hook: a Rust panic goes to the console (with its message and location) and into
//! the page's `#panic` box, so the reader sees that the simulation stopped and why.

use std::sync::Once;

/// Installs the hook once (later calls do nothing).
pub fn install() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            console_error_panic_hook::hook(info);
            show_on_page(&format!(
                "The simulation stopped on an internal error: {info}"
            ));
        }));
    });
}

/// Writes `message` into the page's `#panic` element and unhides it (if the page has one).
fn show_on_page(message: &str) {
    let Some(panel) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("panic"))
    else {
        return;
    };
    panel.set_text_content(Some(message));
    let _ = panel.remove_attribute("hidden");
}
