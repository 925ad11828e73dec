//! Browser tests of setting a release by hand (issue 11, points 1, 6 and 7): the widget maps
//! scene pixels to positions and speeds and back (`scene_px_of`, a drag to that pixel sets
//! the value) at a phone's and two desktop widths, for mass 1, mass 2 and a speed arrow, and at
//! pixel ratios 1, 1.5, 2 and 3 (the same CSS px, a backing store scaled by the ratio); a drag
//! past light speed stops short of it and says why; a release with nothing to move cannot be
//! made and the last good settings stay; the keys move a handle by snap steps.
#![cfg(target_arch = "wasm32")]

use relativistic_springs::web::Widget;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;
use web_sys::HtmlElement;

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
           <div class="plots" style="width:{width}px"></div>"#
    ));
    document
        .body()
        .expect("a body")
        .append_child(&root)
        .expect("attached");
    root
}

/// A paused widget of `chapter`, drawn once, offering the handles of `fields`, and its root.
fn widget(chapter: &str, width: u32, fields: &str) -> (Widget, HtmlElement) {
    let root = root(width);
    let mut w = Widget::new(chapter, root.clone()).expect("widget");
    w.set_playing(false);
    w.offer_handles(fields);
    w.frame(0.0).expect("drawn");
    (w, root)
}

/// The height (CSS px) of a handle on the scene of `root`, from the layout the scene exports:
/// the rail of its mass, or its arrow's row 17 layout px above mass 1 or below mass 2.
fn row(root: &HtmlElement, id: &str) -> f64 {
    let canvas = root
        .query_selector("canvas.scene")
        .ok()
        .flatten()
        .expect("the scene");
    let json =
        js_sys::JSON::parse(&canvas.get_attribute("data-scene").expect("layout")).expect("JSON");
    let get = |v: &JsValue, k: &str| js_sys::Reflect::get(v, &k.into()).expect("field");
    let item = |v: &JsValue, i: u32| js_sys::Reflect::get_u32(v, i).expect("item");
    let masses = get(&item(&get(&json, "lanes"), 0), "masses");
    let zoom = get(&json, "zoom").as_f64().expect("zoom");
    let mass_y = |k: u32| item(&item(&masses, k), 1).as_f64().expect("y") * zoom;
    match id {
        "mass1" => mass_y(0),
        "mass2" => mass_y(1),
        "speed1" => mass_y(0) - 17.0 * zoom,
        _ => mass_y(1) + 17.0 * zoom,
    }
}

/// The setting being dragged, as the snapshot says ("" for none).
fn dragged(w: &Widget) -> String {
    let state = js_sys::JSON::parse(&w.snapshot()).expect("JSON");
    let drag = js_sys::Reflect::get(&state, &"drag".into()).expect("drag");
    js_sys::Reflect::get(&drag, &"setting".into())
        .ok()
        .and_then(|s| s.as_string())
        .unwrap_or_default()
}

/// Drags handle `id` from where it is now (`from`, its value) to where `to` is drawn.
fn drag(w: &mut Widget, root: &HtmlElement, id: &str, from: f64, to: f64) -> Result<bool, JsValue> {
    let y = row(root, id);
    assert!(
        w.grab(w.scene_px_of(id, from), y, false, true),
        "{id} taken at {from}"
    );
    let px = w.scene_px_of(id, to);
    w.drag_move(px, y);
    w.drag_end(false, true)
}

#[wasm_bindgen_test]
fn pixels_map_to_positions_and_back_at_several_widths() {
    for width in [390, 800, 1340] {
        let (mut w, r) = widget("2", width, "a,x2,v1,v2");
        // Mass 1 from 0.05 to 0.03; mass 2 from -0.05 to -0.02 (round at every width).
        assert_eq!(drag(&mut w, &r, "mass1", 0.05, 0.03), Ok(true), "{width}");
        assert_eq!(w.param("a"), "0.03", "{width}");
        w.frame(1.0).expect("drawn");
        assert_eq!(drag(&mut w, &r, "mass2", -0.03, -0.02), Ok(true), "{width}");
        assert_eq!(w.param("x2"), "-0.02", "{width}");
        w.frame(2.0).expect("drawn");
        // Mass 1 at rest: its speed handle is the ring over it; dragged to half light speed.
        assert_eq!(drag(&mut w, &r, "speed1", 0.0, 0.5), Ok(true), "{width}");
        assert_eq!(w.param("v1"), "0.5", "{width}");
        // And the map back: a value's pixel moves in proportion to the value.
        w.frame(3.0).expect("drawn");
        let (p0, p1, p2) = (
            w.scene_px_of("mass1", 0.0),
            w.scene_px_of("mass1", 0.01),
            w.scene_px_of("mass1", 0.02),
        );
        assert!(
            ((p2 - p1) - (p1 - p0)).abs() < 1e-9 && p1 > p0,
            "{width}: linear"
        );
        assert!(w.scene_px_of("mass3", 0.0).is_nan());
    }
}

/// Sets the window's devicePixelRatio (a replaceable attribute) to `dpr`.
fn set_pixel_ratio(dpr: f64) {
    let window = web_sys::window().expect("a window");
    js_sys::Reflect::set(&window, &"devicePixelRatio".into(), &dpr.into()).expect("replaced");
    assert_eq!(window.device_pixel_ratio(), dpr);
}

#[wasm_bindgen_test]
fn pixels_map_to_positions_and_back_at_several_pixel_ratios() {
    // The map is in CSS px: at every ratio a value is drawn at the same CSS px, a drag to that
    // px sets that value, and the canvas's backing store is its CSS size times the ratio.
    for width in [390, 1340] {
        let mut drawn_at: Option<(f64, f64)> = None;
        for dpr in [1.0, 1.5, 2.0, 3.0] {
            set_pixel_ratio(dpr);
            let (mut w, r) = widget("2", width, "a,x2,v1,v2");
            let canvas: web_sys::HtmlCanvasElement = r
                .query_selector("canvas.scene")
                .ok()
                .flatten()
                .and_then(|c| c.dyn_into().ok())
                .expect("the scene");
            let css_w = f64::from(canvas.client_width());
            assert_eq!(
                f64::from(canvas.width()),
                (css_w * dpr).round(),
                "{width} at {dpr}"
            );
            let px = (w.scene_px_of("mass1", 0.02), w.scene_px_of("speed1", 0.5));
            match drawn_at {
                None => drawn_at = Some(px),
                Some(first) => {
                    assert!(
                        (px.0 - first.0).abs() < 1e-9,
                        "{width} at {dpr}: {px:?} {first:?}"
                    );
                    assert!(
                        (px.1 - first.1).abs() < 1e-9,
                        "{width} at {dpr}: {px:?} {first:?}"
                    );
                }
            }
            assert_eq!(
                drag(&mut w, &r, "mass1", 0.05, 0.02),
                Ok(true),
                "{width} at {dpr}"
            );
            assert_eq!(w.param("a"), "0.02", "{width} at {dpr}");
            w.frame(1.0).expect("drawn");
            assert_eq!(
                drag(&mut w, &r, "speed1", 0.0, 0.5),
                Ok(true),
                "{width} at {dpr}"
            );
            assert_eq!(w.param("v1"), "0.5", "{width} at {dpr}");
        }
    }
    set_pixel_ratio(1.0);
}

#[wasm_bindgen_test]
fn a_drag_past_light_speed_stops_short_and_says_why() {
    let (mut w, r) = widget("1", 800, "a,v1");
    let y = row(&r, "speed1");
    assert!(w.grab(w.scene_px_of("speed1", 0.0), y, false, true));
    w.drag_move(w.scene_px_of("speed1", 1.4), y);
    let snapshot = js_sys::JSON::parse(&w.snapshot()).expect("JSON");
    let drag = js_sys::Reflect::get(&snapshot, &"drag".into()).expect("drag");
    let message = js_sys::Reflect::get(&drag, &"message".into())
        .ok()
        .and_then(|m| m.as_string())
        .expect("a message");
    assert!(
        message.contains("v₁") && message.contains("stops at 0.95"),
        "{message}"
    );
    assert_eq!(w.drag_end(false, true), Ok(true));
    assert_eq!(w.param("v1"), "0.95");
    assert_eq!(dragged(&w), "");
}

#[wasm_bindgen_test]
fn a_release_with_nothing_to_move_is_refused_and_the_settings_stay() {
    let (mut w, r) = widget("intro", 800, "a,v1"); // a = 1.2
    let y = row(&r, "mass1");
    assert!(w.grab(w.scene_px_of("mass1", 1.2), y, false, true));
    w.drag_move(w.scene_px_of("mass1", 0.0), y);
    let refused = w.drag_end(false, true).expect_err("nothing moves at a = 0");
    let text = js_sys::Error::from(refused)
        .message()
        .as_string()
        .unwrap_or_default();
    assert!(
        text.contains("must not be 0") && text.contains("Not released there"),
        "{text}"
    );
    assert_eq!(w.param("a"), "1.2");
}

#[wasm_bindgen_test]
fn keys_move_a_handle_by_snap_steps_and_escape_drops_it() {
    let (mut w, r) = widget("2", 800, "a,x2");
    // Over mass 1 without taking it: the page's cursor only.
    let (x, y) = (w.scene_px_of("mass1", 0.05), row(&r, "mass1"));
    assert!(w.grab(x, y, false, false) && dragged(&w).is_empty());
    assert!(
        !w.grab(x, y + 40.0, false, false),
        "nothing 40 px under mass 1"
    );
    assert!(w.drag_key("mass1", 10.0));
    assert_eq!(dragged(&w), "a");
    assert_eq!(w.drag_end(false, false), Ok(false));
    assert_eq!(w.param("a"), "0.05", "a cancelled drag changes nothing");
    assert!(w.drag_key("mass1", -1.0));
    assert_eq!(w.drag_end(false, true), Ok(true));
    let a: f64 = w.param("a").parse().expect("a number");
    assert!(a < 0.05 && a > 0.049, "one step down: {a}");
    assert!(!w.drag_key("speed1", 1.0), "v1 is not offered here");
    assert!(!w.drag_key("nonsense", 1.0));
}
