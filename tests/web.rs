//! Browser tests of the page's exported `Widget` (run by `wasm-pack test --headless --chrome`):
//! the exported API, that its canvases get drawn, that the model advances, and that bad
//! parameters are rejected with a readable message and without a panic.
#![cfg(target_arch = "wasm32")]

use relativistic_springs::web::Widget;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, HtmlElement};

wasm_bindgen_test_configure!(run_in_browser);

/// Frames at one instant until the loaded figure is computed (a slice a frame, as on the page;
/// the clock owes no time, so playback does not move).
fn computed(w: &mut Widget) {
    while w.computing() {
        w.frame(1000.0).expect("frame");
    }
}

/// A widget root like the page's template: a scene canvas, a plot container, readouts.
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
        r#"<style>.plots canvas { display: block; width: 640px; height: 260px; }</style>
           <canvas class="scene" style="display:block;width:640px;height:150px"></canvas>
           <div class="plots" style="width:640px"></div>"#,
    );
    document
        .body()
        .expect("a body")
        .append_child(&root)
        .expect("attached");
    root
}

/// True when the canvas holds more than one colour.
fn drawn(canvas: &HtmlCanvasElement) -> bool {
    let ctx: CanvasRenderingContext2d = canvas
        .get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into().ok())
        .expect("2d context");
    let (w, h) = (f64::from(canvas.width()), f64::from(canvas.height()));
    let data = ctx
        .get_image_data(0.0, 0.0, w, h)
        .expect("pixels")
        .data()
        .to_vec();
    data.chunks(4).any(|px| px != &data[..4])
}

fn canvases(root: &HtmlElement) -> Vec<HtmlCanvasElement> {
    let list = root.query_selector_all("canvas").expect("query");
    (0..list.length())
        .filter_map(|i| list.item(i))
        .filter_map(|n| n.dyn_into::<HtmlCanvasElement>().ok())
        .collect()
}

/// The widget's snapshot, parsed as the page parses it.
fn state(widget: &Widget) -> JsValue {
    js_sys::JSON::parse(&widget.snapshot()).expect("the snapshot is JSON")
}

/// A field of a parsed snapshot, by a path of keys and indices ("readouts.rows.0.0").
fn at(state: &JsValue, path: &str) -> JsValue {
    path.split('.').fold(state.clone(), |v, key| {
        js_sys::Reflect::get(&v, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
    })
}

/// The text of readout `name` of run `run` in a snapshot.
fn readout(state: &JsValue, run: usize, name: &str) -> String {
    let columns = js_sys::Array::from(&at(state, "readouts.columns"));
    let i = columns
        .iter()
        .position(|c| at(&c, "name").as_string().as_deref() == Some(name))
        .expect(name);
    at(state, &format!("readouts.rows.{run}.{i}"))
        .as_string()
        .unwrap_or_default()
}

#[wasm_bindgen_test]
fn every_chapter_builds_and_draws_its_scene_and_plots() {
    for (chapter, plots) in [("intro", 5), ("1", 6), ("2", 8), ("3", 8), ("closing", 4)] {
        let root = root();
        let mut widget = Widget::new(chapter, root.clone()).expect("widget");
        widget.frame(0.0).expect("first frame");
        assert_eq!(readout(&state(&widget), 0, "tau"), "0.000");
        widget.advance(400); // enough recorded for every plot (a spectrum needs 16 rows)
                             // A frame draws the plots of the whole recording one after another within its budget:
                             // a few frames draw them all.
        for k in 1..=8 {
            widget.frame(16.0 * f64::from(k)).expect("a frame");
        }
        let all = canvases(&root);
        assert_eq!(
            all.len(),
            1 + 2 * plots,
            "chapter {chapter}: scene + two layers per plot"
        );
        for canvas in &all {
            assert!(
                drawn(canvas),
                "chapter {chapter}: canvas {} is drawn",
                canvas.class_name()
            );
        }
    }
}

#[wasm_bindgen_test]
fn the_graph_takes_its_axes_from_a_link_and_the_snapshot_carries_them() {
    let mut widget = Widget::new("2", root()).expect("widget");
    assert_eq!(
        widget.xy_value(),
        "",
        "the chapter's own axes: nothing in the link"
    );
    assert!(widget.snapshot().contains("\"xy\":[\"x1\",\"delay1\"]"));
    assert_eq!(widget.set_xy("x1,p1").length(), 0);
    assert_eq!(widget.xy_value(), "x1,p1");
    assert!(widget.snapshot().contains("\"xy\":[\"x1\",\"p1\"]"));
    let left = widget.set_xy("tau,zz");
    assert_eq!(left.length(), 1);
    let pair = js_sys::Array::from(&left.get(0));
    assert_eq!(pair.get(0).as_string().as_deref(), Some("zz"));
    assert_eq!(
        widget.xy_value(),
        "tau,p1",
        "the known name is taken, the other axis stays"
    );
    widget.frame(0.0).expect("a frame with the graph");
}

#[wasm_bindgen_test]
fn unknown_chapter_is_an_error_not_a_panic() {
    let Err(err) = Widget::new("9", root()) else {
        panic!("chapter 9 was accepted");
    };
    let message = js_sys::Error::from(err).message();
    assert!(String::from(message).contains("chapter"));
}

#[wasm_bindgen_test]
fn playing_advances_the_model_and_pausing_holds_it() {
    let mut widget = Widget::new("1", root()).expect("widget");
    widget.set_playing(true);
    widget.frame(1000.0).expect("frame");
    widget.frame(1100.0).expect("frame"); // 0.1 s at 2 tau/s = 0.2 tau = 20 steps of 0.01
    assert!((widget.tau() - 0.2).abs() < 1e-6, "tau = {}", widget.tau());
    widget.set_playing(false);
    widget.frame(1200.0).expect("frame");
    assert!((widget.tau() - 0.2).abs() < 1e-6);
    widget.step();
    assert!(widget.tau() > 0.2);
    widget.step_back();
    assert!((widget.tau() - 0.2).abs() < 1e-6);
}

#[wasm_bindgen_test]
fn bad_parameters_are_rejected_with_a_message_and_the_run_goes_on() {
    let root = root();
    let mut widget = Widget::new("1", root.clone()).expect("widget");
    widget.advance(100);
    for (name, value, expect) in [
        (
            "a",
            "abc",
            "Amplitude a must be a number from −20 to 20; “abc” is not a number.",
        ),
        (
            "dt",
            "0",
            "Time step dτ must be a number from 0.00001 to 0.1, not 0.",
        ),
        (
            "a",
            "NaN",
            "Amplitude a must be a number from −20 to 20; “NaN” is not a finite number.",
        ),
    ] {
        let Err(err) = widget.set_param(name, value) else {
            panic!("{name} = {value} was accepted");
        };
        let message = String::from(js_sys::Error::from(err).message());
        assert!(message.contains(expect), "{message}");
    }
    assert_eq!(widget.param("a"), "1", "the last good value stays");
    assert!(
        widget.head_steps() >= 100.0,
        "the last good run was not restarted"
    );
    widget.frame(0.0).expect("frame");
    assert!(readout(&state(&widget), 0, "tau").parse::<f64>().is_ok());
}

#[wasm_bindgen_test]
fn presets_load_the_thesis_figures() {
    let mut widget = Widget::new("2", root()).expect("widget");
    widget.load_preset("fig2.2").expect("preset");
    computed(&mut widget);
    assert_eq!(widget.run_count(), 3);
    assert_eq!(
        (widget.param("dt"), widget.param("steps")),
        ("0.005".into(), "35000".into())
    );
    assert!(
        widget.tau() >= 175.0 && !widget.computing(),
        "the figure is computed to its time, 35 000 steps of 0.005: {}",
        widget.tau()
    );
    assert!(widget.note().contains("swap"));
    assert!(widget.load_preset("fig9").is_err());
    let pairs = widget.state_pairs();
    assert_eq!(pairs.length(), 1, "a preset is one permalink value");
}

#[wasm_bindgen_test]
fn figure_one_one_shows_three_releases() {
    let mut widget = Widget::new("1", root()).expect("widget");
    widget.load_preset("fig1.1").expect("preset");
    computed(&mut widget);
    assert_eq!(widget.run_count(), 3, "figure 1.1 shows three releases");
    assert_eq!(widget.param("a"), "0.3");
    assert_eq!(
        widget.head_steps(),
        3000.0,
        "a figure is computed in one go"
    );
    assert!(widget.note().contains("square wave"));
    widget.frame(0.0).expect("the figure draws");
}
