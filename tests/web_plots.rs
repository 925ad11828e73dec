//! Browser tests of reading the plots (run by `wasm-pack test --headless --chrome`): the
//! mapping from a pointer's CSS px to data, and the zoom, pan, box, click and key state the
//! widget keeps, checked against what the plot then draws (`plot_x_range`, the canvases' own
//! `data-x-range`), plus runs shown and hidden and panels.
#![cfg(target_arch = "wasm32")]

use relativistic_springs::web::Widget;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{Element, HtmlElement};

wasm_bindgen_test_configure!(run_in_browser);

/// Frames at one instant until the loaded figure is computed (a slice a frame, as on the page;
/// the clock owes no time, so playback does not move).
fn computed(w: &mut Widget) {
    while w.computing() {
        w.frame(1000.0).expect("frame");
    }
}

/// A widget root like the page's template, plots 640 × 260 CSS px.
fn root() -> HtmlElement {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .expect("a document");
    let root: HtmlElement = document
        .create_element("div")
        .expect("div")
        .dyn_into()
        .expect("an element");
    root.set_inner_html(
        r#"<style>.plots canvas { display: block; width: 640px; height: 260px; }
                  .layers { position: relative; } .layers canvas.series { position: absolute; inset: 0; }</style>
           <canvas class="scene" style="display:block;width:640px;height:150px"></canvas>
           <div class="plots" style="width:640px"></div>
           <span data-readout="tau"></span><span data-readout="steps"></span>
           <span data-readout="energy"></span><span data-readout="denergy"></span>
           <span data-readout="period"></span><span data-readout="exact"></span>
           <span data-readout="vmax"></span><span data-readout="warning"></span>"#,
    );
    document
        .body()
        .expect("a body")
        .append_child(&root)
        .expect("attached");
    root
}

/// Figure 1.1 (three releases, 30 τ), paused and drawn.
fn figure_one_one() -> (Widget, HtmlElement) {
    let root = root();
    let mut w = Widget::new("1", root.clone()).expect("widget");
    w.load_preset("fig1.1").expect("preset");
    computed(&mut w);
    w.set_playing(false);
    settled(&mut w); // (a frame redraws the axes of as many plots as it has time for)
    (w, root)
}

fn axes(root: &HtmlElement, plot: usize, panel: usize) -> Element {
    let selector =
        format!("[data-plot-index=\"{plot}\"] .layers[data-panel=\"{panel}\"] canvas.axes");
    root.query_selector(&selector)
        .ok()
        .flatten()
        .expect("the panel's axes")
}

/// The plot rectangle of a panel in CSS px (the canvas records it in device px).
fn plot_rect(root: &HtmlElement, plot: usize, panel: usize) -> (f64, f64, f64, f64) {
    let dpr = web_sys::window().map_or(1.0, |w| w.device_pixel_ratio());
    let text = axes(root, plot, panel)
        .get_attribute("data-plot")
        .expect("data-plot");
    let v: Vec<f64> = text
        .split(',')
        .map(|s| s.parse::<f64>().expect("a number") / dpr)
        .collect();
    (v[0], v[1], v[2], v[3])
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[wasm_bindgen_test]
fn pointer_pixels_map_to_the_data_the_plot_shows() {
    let (w, root) = figure_one_one();
    let (l, t, width, height) = plot_rect(&root, 0, 0);
    let x = w.plot_x_range(0, 0);
    let y: Vec<f64> = axes(&root, 0, 0)
        .get_attribute("data-y-range")
        .expect("y range")
        .split(',')
        .map(|s| s.parse().expect("a number"))
        .collect();
    let at = |fx: f64, fy: f64| w.plot_data_at(0, 0, l + fx * width, t + fy * height);
    let px = (x[1] - x[0]) / width; // data per CSS px: the tolerance of one pixel
    let py = (y[1] - y[0]) / height;
    let bottom_left = at(0.0, 1.0);
    assert!(
        close(bottom_left[0], x[0], px) && close(bottom_left[1], y[0], py),
        "{bottom_left:?}"
    );
    let top_right = at(1.0, 0.0);
    assert!(
        close(top_right[0], x[1], px) && close(top_right[1], y[1], py),
        "{top_right:?}"
    );
    let quarter = at(0.25, 0.5);
    assert!(
        close(quarter[0], x[0] + 0.25 * (x[1] - x[0]), px),
        "{quarter:?}"
    );
    assert!(close(quarter[1], (y[0] + y[1]) / 2.0, py));
    assert!(
        w.plot_data_at(9, 0, 10.0, 10.0).is_empty(),
        "no such plot: no data"
    );
}

#[wasm_bindgen_test]
fn wheel_pinch_pan_and_box_zoom_change_what_the_plot_draws_and_reset_restores_it() {
    let (mut w, root) = figure_one_one();
    let (l, t, width, height) = plot_rect(&root, 0, 0);
    let full = w.plot_x_range(0, 0);
    let span = full[1] - full[0];
    // Zoom in by half about the middle.
    w.plot_zoom(0, 0, l + width / 2.0, t + height / 2.0, 0.5);
    assert!(w.plot_zoomed(0));
    w.frame(16.0).expect("redrawn");
    let z = w.plot_x_range(0, 0);
    let middle = (full[0] + full[1]) / 2.0;
    assert!(close(z[1] - z[0], span / 2.0, 1e-6 * span), "{z:?}");
    assert!(
        close((z[0] + z[1]) / 2.0, middle, span / width),
        "about the pointer: {z:?}"
    );
    assert_eq!(
        axes(&root, 0, 0)
            .get_attribute("data-x-range")
            .expect("drawn"),
        format!("{},{}", z[0], z[1]),
        "the canvas drew that range"
    );
    // Pan by a tenth of the plot's width to the left (later times come in). The zoomed axes
    // may have other labels, so the plot's rectangle is read again.
    let (_, _, width, _) = plot_rect(&root, 0, 0);
    w.plot_pan(0, 0, -width / 10.0);
    w.frame(32.0).expect("redrawn");
    let p = w.plot_x_range(0, 0);
    assert!(
        close(p[0] - z[0], (z[1] - z[0]) / 10.0, 1e-6 * span),
        "{z:?} -> {p:?}"
    );
    // A box from 10 % to 40 % of the width.
    let (l, t, width, _) = plot_rect(&root, 0, 0);
    let (m, n) = (l + 0.1 * width, l + 0.4 * width);
    let before = w.plot_data_at(0, 0, m, t + 10.0)[0];
    let after = w.plot_data_at(0, 0, n, t + 100.0)[0];
    assert!(w.plot_box(0, 0, m, t + 10.0, n, t + 100.0));
    w.frame(48.0).expect("redrawn");
    let b = w.plot_x_range(0, 0);
    assert!(
        close(b[0], before, 1e-9) && close(b[1], after, 1e-9),
        "{b:?}"
    );
    assert!(
        !w.plot_box(0, 0, m, t, m + 2.0, t + 2.0),
        "a click-sized box zooms nothing"
    );
    w.reset_zoom(0).expect("reset");
    w.frame(64.0).expect("redrawn");
    assert!(!w.plot_zoomed(0));
    assert_eq!(w.plot_x_range(0, 0), full);
}

#[wasm_bindgen_test]
fn a_click_and_the_enter_key_move_the_playback_cursor() {
    let (mut w, root) = figure_one_one();
    let (l, t, width, height) = plot_rect(&root, 1, 0); // the velocity plot
    let x = w.plot_x_range(1, 0);
    assert!(w.plot_click(1, 0, l + 0.25 * width, t + height / 2.0));
    let expected = x[0] + 0.25 * (x[1] - x[0]);
    assert!(
        close(w.tau(), expected, 0.02),
        "τ = {} for {expected}",
        w.tau()
    );
    assert!(!w.playing(), "the cursor moved, paused");
    w.frame(16.0).expect("redrawn");
    // Ten steps of the crosshair to the right (1 % of the range each), then Enter.
    for _ in 0..10 {
        assert!(w.plot_key(1, 0, "ArrowRight", false));
    }
    assert!(w.plot_key(1, 0, "Enter", false));
    let moved = expected + 0.1 * (x[1] - x[0]);
    assert!(close(w.tau(), moved, 0.03), "τ = {} for {moved}", w.tau());
    assert!(!w.plot_key(1, 0, "q", false), "not a plot key");
    assert!(w.plot_key(1, 0, "+", false));
    assert!(w.plot_zoomed(1));
    // The phase portrait is not a time plot: a click there moves nothing.
    let before = w.tau();
    assert!(!w.plot_click(3, 0, 100.0, 100.0));
    assert_eq!(w.tau(), before);
}

#[wasm_bindgen_test]
fn runs_are_shown_and_hidden_and_split_into_panels() {
    let root = root();
    let mut w = Widget::new("2", root.clone()).expect("widget");
    w.load_preset("fig2.2").expect("preset");
    computed(&mut w);
    w.set_playing(false);
    w.frame(0.0).expect("drawn");
    assert_eq!(w.layout(), "panels", "figure 2.2 starts in panels");
    let panels = |root: &HtmlElement| {
        root.query_selector_all("[data-plot-index=\"0\"] .layers")
            .expect("query")
            .length()
    };
    assert_eq!(panels(&root), 3);
    w.toggle_run(1).expect("hide (b)");
    w.frame(16.0).expect("drawn");
    assert_eq!(panels(&root), 2);
    assert!(!w.run_shown(1));
    w.toggle_run(0).expect("hide (a)");
    let Err(e) = w.toggle_run(2) else {
        panic!("the last run shown was hidden");
    };
    assert!(String::from(js_sys::Error::from(e).message()).contains("only run shown"));
    assert!(w.run_shown(2));
    w.set_layout("overlay").expect("overlay");
    w.frame(32.0).expect("drawn");
    assert_eq!(panels(&root), 1);
    assert!(w.set_layout("grid").is_err());
    assert_eq!(w.layout(), "overlay");
    let legend = root
        .query_selector("[data-plot-index=\"0\"] .legend [data-run=\"1\"]")
        .ok()
        .flatten()
        .expect("a legend entry for (b)");
    assert_eq!(
        legend.get_attribute("aria-pressed").as_deref(),
        Some("false")
    );
}

/// Frames at one instant until no plot waits for a redraw a busy frame left for later;
/// returns how many it took.
fn settled(w: &mut Widget) -> usize {
    for frames in 1..=100 {
        w.frame(1000.0).expect("frame");
        if w.plots_waiting() == 0 {
            return frames;
        }
    }
    panic!("plots still waiting after 100 frames");
}

/// Every canvas of the plots, in page order, as its pixels.
fn plot_pixels(root: &HtmlElement) -> Vec<Vec<u8>> {
    let list = root.query_selector_all(".plots canvas").expect("query");
    (0..list.length())
        .filter_map(|i| list.item(i)?.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        .map(|c| {
            let ctx: web_sys::CanvasRenderingContext2d = c
                .get_context("2d")
                .ok()
                .flatten()
                .and_then(|x| x.dyn_into().ok())
                .expect("2d context");
            let (w, h) = (f64::from(c.width()), f64::from(c.height()));
            ctx.get_image_data(0.0, 0.0, w, h)
                .expect("pixels")
                .data()
                .to_vec()
        })
        .collect()
}

/// A widget on figure 1.1, computed, paused.
fn figure_one_one_paused(root: &HtmlElement) -> Widget {
    let mut w = Widget::new("1", root.clone()).expect("widget");
    w.load_preset("fig1.1").expect("preset");
    computed(&mut w);
    w.set_playing(false);
    w
}

#[wasm_bindgen_test]
fn plots_whose_axes_wait_for_later_frames_end_as_a_fresh_draw() {
    let page = root();
    let mut w = figure_one_one_paused(&page);
    let plots = page
        .query_selector_all("[data-plot-index]")
        .expect("query")
        .length() as usize;
    assert!(plots >= 3, "{plots} plots");
    settled(&mut w);
    let fresh = plot_pixels(&page);
    // A theme change redraws every plot's axes, as many a frame as the frame has time for.
    w.set_theme("dark").expect("dark");
    assert!(settled(&mut w) <= plots, "at least one plot a frame");
    let dark = plot_pixels(&page);
    assert_eq!(dark.len(), fresh.len());
    assert!(
        dark.iter().zip(&fresh).step_by(2).all(|(d, f)| d != f),
        "every axes layer was redrawn in the dark theme"
    );
    w.set_theme("light").expect("light");
    settled(&mut w);
    assert!(
        plot_pixels(&page) == fresh,
        "back to light: the first drawing"
    );
    // A resize redraws them at the new size; back to the old size, the first drawing again.
    let style = page.query_selector("style").ok().flatten().expect("style");
    let wide = style.text_content().unwrap_or_default();
    style.set_text_content(Some(&wide.replace("width: 640px", "width: 520px")));
    settled(&mut w);
    let narrow = plot_pixels(&page);
    assert!(
        narrow
            .iter()
            .zip(&fresh)
            .step_by(2)
            .all(|(n, f)| n.len() < f.len()),
        "every axes layer was redrawn narrower"
    );
    style.set_text_content(Some(&wide));
    settled(&mut w);
    assert!(
        plot_pixels(&page) == fresh,
        "back to 640 px: the first drawing"
    );
    // A second widget drawn afresh the same way draws the same pixels.
    let other = root();
    let mut fresh_widget = figure_one_one_paused(&other);
    settled(&mut fresh_widget);
    assert!(
        plot_pixels(&other) == fresh,
        "a fresh widget draws the same"
    );
    page.remove();
    other.remove();
}
