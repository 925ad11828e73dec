//! Browser tests of the scene (run by `wasm-pack test --headless --chrome`): the layout it
//! exports in `data-scene` is what it drew (the masses' pixels hold their colours), positions go
//! to pixels through the track map, two masses at a = 0.05 (chapter 2) stay apart as the swing
//! grows, and the arrows stay on the canvas and off the gauge, at a phone's and a desktop's
//! width.
#![cfg(target_arch = "wasm32")]

use relativistic_springs::web::track::TrackMap;
use relativistic_springs::web::Widget;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, HtmlElement};

wasm_bindgen_test_configure!(run_in_browser);

/// A widget root of `width` CSS px with the page template's parts.
fn root(width: u32) -> HtmlElement {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .expect("a document");
    let root: HtmlElement = document
        .create_element("div")
        .expect("div")
        .dyn_into()
        .expect("an element");
    root.set_inner_html(&format!(
        r#"<canvas class="scene" style="display:block;width:{width}px;height:150px"></canvas>
           <div class="plots" style="width:{width}px"></div>
           <span data-readout="tau"></span><span data-readout="steps"></span>
           <span data-readout="energy"></span><span data-readout="denergy"></span>
           <span data-readout="period"></span><span data-readout="exact"></span>
           <span data-readout="vmax"></span><span data-readout="warning"></span>"#
    ));
    document
        .body()
        .expect("a body")
        .append_child(&root)
        .expect("attached");
    root
}

fn scene_canvas(root: &HtmlElement) -> HtmlCanvasElement {
    root.query_selector("canvas.scene")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into().ok())
        .expect("the scene canvas")
}

fn get(v: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(v, &key.into()).expect("a field")
}

fn at(v: &JsValue, i: u32) -> JsValue {
    js_sys::Reflect::get_u32(v, i).expect("an item")
}

fn n(v: &JsValue) -> f64 {
    v.as_f64().expect("a number")
}

/// The scene's exported layout.
fn scene(root: &HtmlElement) -> JsValue {
    let text = scene_canvas(root)
        .get_attribute("data-scene")
        .expect("the scene exports its layout");
    js_sys::JSON::parse(&text).expect("valid JSON")
}

/// The colour of the scene's pixel at CSS px (x, y), as "#rrggbb".
fn pixel(root: &HtmlElement, x: f64, y: f64) -> String {
    let canvas = scene_canvas(root);
    let ctx: CanvasRenderingContext2d = canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into().ok())
        .expect("2d");
    let dpr = f64::from(canvas.width()) / f64::from(canvas.client_width().max(1));
    let data = ctx
        .get_image_data((x * dpr).round(), (y * dpr).round(), 1.0, 1.0)
        .expect("pixels")
        .data();
    format!("#{:02x}{:02x}{:02x}", data[0], data[1], data[2])
}

/// Checks one lane: masses apart, arrows on the canvas and off the gauge and the bars.
fn check_lane(lane: &JsValue, width: f64) {
    let masses = get(lane, "masses");
    let r = n(&get(lane, "r"));
    assert!(2.0 * r >= 14.0, "masses at least 14 px across");
    let (m1, m2) = (at(&masses, 0), at(&masses, 1));
    let (dx, dy) = (
        n(&at(&m1, 0)) - n(&at(&m2, 0)),
        n(&at(&m1, 1)) - n(&at(&m2, 1)),
    );
    assert!(
        dx.hypot(dy) >= 2.0 * r + 4.0,
        "the masses overlap: {dx}, {dy}"
    );
    let gauge = get(lane, "gauge");
    let (gx, gy, gw, gh) = (
        n(&at(&gauge, 0)),
        n(&at(&gauge, 1)),
        n(&at(&gauge, 2)),
        n(&at(&gauge, 3)),
    );
    let arrows = get(lane, "arrows");
    for i in 0..js_sys::Array::from(&arrows).length() {
        let a = at(&arrows, i);
        let (from, tip, y) = (n(&at(&a, 0)), n(&at(&a, 1)), n(&at(&a, 2)));
        assert!(
            tip >= 0.0 && tip <= width && from >= 0.0 && from <= width,
            "arrow off the canvas"
        );
        let inside_gauge = tip.max(from) > gx && tip.min(from) < gx + gw && y > gy && y < gy + gh;
        assert!(!inside_gauge, "arrow over the gauge");
    }
}

#[wasm_bindgen_test]
fn masses_are_drawn_where_the_track_map_puts_them() {
    for width in [390, 1200] {
        let root = root(width);
        let mut widget = Widget::new("2", root.clone()).expect("widget"); // a = 0.05
        widget.frame(0.0).expect("first frame");
        let s = scene(&root);
        assert_eq!(n(&get(&s, "width")), f64::from(width));
        let lane = at(&get(&s, "lanes"), 0);
        let track = get(&lane, "track");
        let map = TrackMap::new(
            n(&at(&track, 0)),
            n(&at(&track, 1)),
            n(&get(&lane, "extent")),
        );
        // At release the track shows exactly the swing: x1 = a = 0.05, x2 = −a.
        assert!((map.extent - 0.05).abs() < 1e-12, "{}", map.extent);
        let masses = get(&lane, "masses");
        let (m1, m2) = (at(&masses, 0), at(&masses, 1));
        assert!(
            (n(&at(&m1, 0)) - map.to_px(0.05)).abs() < 1e-6,
            "{width}: mass 1"
        );
        assert!(
            (n(&at(&m2, 0)) - map.to_px(-0.05)).abs() < 1e-6,
            "{width}: mass 2"
        );
        // The pixels at the centres hold the masses' colours (one pair: blue and vermillion).
        assert_eq!(pixel(&root, n(&at(&m1, 0)), n(&at(&m1, 1))), "#0072b2");
        assert_eq!(pixel(&root, n(&at(&m2, 0)), n(&at(&m2, 1))), "#d55e00");
        // The spring spans the whole swing at release: not squashed.
        let spring = get(&lane, "spring");
        let span = (n(&at(&at(&spring, 0), 0)) - n(&at(&at(&spring, 1), 0))).abs();
        assert!(
            span >= 0.8 * (map.right - map.left - 24.0),
            "{width}: spring {span} px"
        );
        check_lane(&lane, f64::from(width));
        // The canvas is as tall as its lanes.
        let canvas = scene_canvas(&root);
        assert!((f64::from(canvas.client_height()) - n(&get(&s, "height"))).abs() <= 1.0);
    }
}

#[wasm_bindgen_test]
fn chapter_two_masses_stay_apart_and_the_bars_go_log_as_the_swing_grows() {
    for width in [390, 1200] {
        let root = root(width);
        let mut widget = Widget::new("2", root.clone()).expect("widget");
        let mut went_log = false;
        for (k, tau) in [2.0, 12.0, 27.0, 42.0, 50.0].into_iter().enumerate() {
            widget.advance_to(tau); // up to τ = 50, past light speed near 48.5
            widget.frame(16.0 * (k as f64 + 1.0)).expect("frame");
            let lane = at(&get(&scene(&root), "lanes"), 0);
            check_lane(&lane, f64::from(width));
            let energy = get(&lane, "energy");
            let (total, release) = (n(&get(&energy, "total")), n(&get(&energy, "release")));
            assert!((release - 0.005).abs() < 1e-12, "2a² at release");
            assert!(total >= 0.99 * release, "the total only grows: {total}");
            went_log |= get(&energy, "log").as_bool() == Some(true);
        }
        assert!(
            went_log,
            "grown by more than a decade, the bars are on a log axis"
        );
    }
}
