//! Browser tests of the widget's state snapshot (issue 9, point 7): each case of the issue
//! through the exported `Widget` in headless Chromium, read from `snapshot()` as the page reads
//! it. (The same cases are checked natively, below the widget, in `tests/page_snapshot.rs`.)
#![cfg(target_arch = "wasm32")]

use relativistic_springs::web::Widget;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;
use web_sys::HtmlElement;

wasm_bindgen_test_configure!(run_in_browser);

/// Frames at one instant until the loaded figure is computed (a slice a frame, as on the page;
/// the clock owes no time, so playback does not move).
fn computed(w: &mut Widget) {
    // Figure 2.2 to tau = 50, just past run (c)'s light speed (48.5): the adaptive method is
    // slow beyond it, and these tests need the figure, not its erratic end.
    if w.preset() == "fig2.2" {
        w.set_param("steps", "10000").expect("steps");
    }
    while w.computing() {
        w.frame(1000.0).expect("frame");
    }
}

/// A widget root like the page's template: a scene canvas and a plot container.
fn widget(chapter: &str) -> Widget {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .expect("a document");
    let root: HtmlElement = document
        .create_element("div")
        .expect("div")
        .dyn_into()
        .expect("an element");
    root.set_inner_html(
        r#"<canvas class="scene" style="display:block;width:480px;height:150px"></canvas>
           <div class="plots" style="width:480px"></div>"#,
    );
    document
        .body()
        .expect("a body")
        .append_child(&root)
        .expect("attached");
    Widget::new(chapter, root).expect("widget")
}

fn state(w: &Widget) -> JsValue {
    js_sys::JSON::parse(&w.snapshot()).expect("the snapshot is JSON")
}

fn at(v: &JsValue, path: &str) -> JsValue {
    path.split('.').fold(v.clone(), |v, key| {
        js_sys::Reflect::get(&v, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
    })
}

fn text(v: &JsValue, path: &str) -> String {
    at(v, path).as_string().unwrap_or_default()
}

fn num(v: &JsValue, path: &str) -> f64 {
    at(v, path).as_f64().unwrap_or(f64::NAN)
}

fn len(v: &JsValue, path: &str) -> u32 {
    js_sys::Array::from(&at(v, path)).length()
}

fn readout(v: &JsValue, run: usize, name: &str) -> String {
    let columns = js_sys::Array::from(&at(v, "readouts.columns"));
    let i = columns
        .iter()
        .position(|c| text(&c, "name") == name)
        .expect(name);
    text(v, &format!("readouts.rows.{run}.{i}"))
}

/// Frames 100 ms apart until playback stops by itself (at most `frames`).
fn play_out(w: &mut Widget, frames: u32) {
    for i in 0..frames {
        if !w.playing() {
            return;
        }
        w.frame(f64::from(i) * 100.0).expect("frame");
    }
}

fn message(err: JsValue) -> String {
    String::from(js_sys::Error::from(err).message())
}

#[wasm_bindgen_test]
fn a_run_that_ends_says_replay_is_not_pressed_and_replays_from_the_start() {
    let mut w = widget("1");
    w.load_preset("fig1.1").expect("preset");
    computed(&mut w);
    assert_eq!(
        text(&state(&w), "play"),
        "Replay",
        "a figure is shown whole"
    );
    w.seek(29.0);
    w.press_play();
    assert_eq!(text(&state(&w), "play"), "Pause");
    play_out(&mut w, 200);
    let s = state(&w);
    assert_eq!(
        (text(&s, "play"), at(&s, "playing").as_bool()),
        ("Replay".to_string(), Some(false))
    );
    assert_eq!(
        num(&s, "row") + 1.0,
        num(&s, "rows"),
        "the thumb at the end"
    );
    w.press_play();
    let s = state(&w);
    assert_eq!(
        (text(&s, "play"), num(&s, "tau")),
        ("Pause".to_string(), 0.0),
        "Replay starts over"
    );
}

#[wasm_bindgen_test]
fn reset_returns_to_the_release_paused_from_any_state() {
    let mut w = widget("2");
    w.load_preset("fig2.2").expect("preset");
    computed(&mut w);
    w.reset().expect("reset"); // finished and paused
    let s = state(&w);
    assert_eq!(
        (num(&s, "tau"), num(&s, "row"), text(&s, "play")),
        (0.0, 0.0, "Play".to_string())
    );
    assert_eq!(readout(&s, 0, "tau"), "0.000");
    w.press_play();
    w.frame(0.0).expect("frame");
    w.frame(500.0).expect("frame");
    w.reset().expect("reset while playing");
    let s = state(&w);
    assert_eq!(
        (num(&s, "tau"), at(&s, "playing").as_bool()),
        (0.0, Some(false))
    );
    let mut open = widget("intro");
    open.advance(500);
    open.reset().expect("reset an open run");
    let s = state(&open);
    assert_eq!(
        (num(&s, "tau"), readout(&s, 0, "steps")),
        (0.0, "0".to_string())
    );
}

#[wasm_bindgen_test]
fn step_step_back_and_frame_move_the_thumb() {
    let mut w = widget("3");
    w.load_preset("fig3.2").expect("preset");
    computed(&mut w);
    w.reset().expect("reset");
    w.step();
    assert_eq!(num(&state(&w), "row"), 1.0);
    w.one_frame();
    let row = num(&state(&w), "row");
    assert!(row > 1.0, "{row}");
    w.step_back();
    assert_eq!(num(&state(&w), "row"), row - 1.0);
    // The scrub slider is a place in time (uneven steps): half way is half the run's time.
    w.scrub(0.5);
    let s = state(&w);
    assert_eq!(num(&s, "scrub"), num(&s, "scrubMax") / 2.0);
    assert!((w.tau() - 15.0).abs() < 0.1, "{}", w.tau());
}

#[wasm_bindgen_test]
fn the_runs_listed_for_csv_are_the_runs_shown_and_each_exports_its_own() {
    let mut w = widget("1");
    assert_eq!(len(&state(&w), "runs"), 2, "relativistic and classical");
    for (id, count) in [("fig1.1", 3)] {
        w.load_preset(id).expect("preset");
        computed(&mut w);
        let s = state(&w);
        assert_eq!(len(&s, "runs"), count);
        for (i, a) in ["0.3", "1", "1.7"].iter().enumerate() {
            assert!(text(&s, &format!("runs.{i}.label")).ends_with(&format!("a = {a}")));
            let csv = w.export_csv(i).expect("csv");
            let first = csv.lines().nth(1).expect("a data row");
            let x1: f64 = first
                .split(',')
                .nth(1)
                .and_then(|v| v.parse().ok())
                .expect("x1");
            assert_eq!(
                x1,
                a.parse::<f64>().expect("a"),
                "run {i} exports its own release"
            );
        }
    }
    w.set_param("a", "0.4").expect("a");
    assert_eq!(len(&state(&w), "runs"), 2, "back to the chapter's own runs");
}

#[wasm_bindgen_test]
fn every_run_has_its_readouts() {
    let mut w = widget("2");
    w.load_preset("fig2.2").expect("preset");
    computed(&mut w);
    let s = state(&w);
    assert_eq!(len(&s, "readouts.rows"), 3);
    let vmax = |i| readout(&s, i, "vmax").parse::<f64>().expect("a number");
    assert!(
        vmax(0) < 0.01 && vmax(2) > 1.0,
        "(c) passes light speed, (a) does not"
    );
}

#[wasm_bindgen_test]
fn a_long_combined_run_gives_the_period_at_its_current_amplitude() {
    let mut w = widget("3");
    w.advance_to(2000.0); // a million steps of dt = 0.002 with fixed RK4
    let s = state(&w);
    let measured: f64 = readout(&s, 0, "period").parse().expect("measured");
    let exact = readout(&s, 0, "exact");
    let predicted: f64 = exact
        .split(' ')
        .next()
        .and_then(|v| v.parse().ok())
        .expect("predicted");
    assert!(exact.contains("current A"), "{exact}");
    assert!(
        measured > 10.0 && (predicted - measured).abs() < 0.3 * measured,
        "{predicted} vs {measured}"
    );
}

#[wasm_bindgen_test]
fn events_show_only_once_reached_and_a_stopped_open_run_ends() {
    let mut w = widget("2");
    w.load_preset("fig2.2").expect("preset");
    computed(&mut w);
    assert!(len(&state(&w), "events") > 0);
    w.seek(0.0);
    assert_eq!(
        len(&state(&w), "events"),
        0,
        "a preset scrubbed to tau = 0 shows no event"
    );
    let mut open = widget("2");
    open.set_param("dt", "0.01").expect("dt");
    open.set_param("method", "thesis").expect("method");
    open.press_play();
    open.advance(20_000); // the thesis's scheme at a = 0.05, dt = 0.01 runs away near tau = 53
    play_out(&mut open, 10);
    let s = state(&open);
    assert_eq!(
        (text(&s, "play"), at(&s, "playing").as_bool()),
        ("Replay".to_string(), Some(false))
    );
    let last = len(&s, "events") - 1;
    assert!(text(&s, &format!("events.{last}.text")).contains("the run stopped"));
}

#[wasm_bindgen_test]
fn presets_run_accurately_the_thesis_scheme_is_one_click_and_the_note_follows() {
    let mut w = widget("2");
    w.load_preset("fig2.2").expect("preset");
    computed(&mut w);
    let s = state(&w);
    assert_eq!(text(&s, "values.method"), "accurate");
    assert!(text(&s, "note").contains("with the accurate method"));
    assert_eq!(text(&s, "presets.1.method"), "thesis");
    w.load_preset_with("fig2.2", "thesis")
        .expect("the companion");
    computed(&mut w);
    let s = state(&w);
    assert!(text(&s, "note").contains("with the thesis's scheme"));
    assert_eq!(at(&s, "presets.1.pressed").as_bool(), Some(true));
    w.set_param("method", "accurate").expect("method");
    assert!(
        text(&state(&w), "note").contains("with the accurate method"),
        "the note follows the menu"
    );
}

#[wasm_bindgen_test]
fn numbers_as_people_type_them_and_plain_refusals() {
    let mut w = widget("2");
    w.set_param("x2", "\u{2212}0.05")
        .expect("the placeholder's own minus");
    w.set_param("a", "0,03").expect("a decimal comma");
    assert_eq!(
        (w.param("x2"), w.param("a")),
        ("-0.05".to_string(), "0.03".to_string())
    );
    let m = message(w.set_param("a", "1,000").expect_err("ambiguous"));
    assert!(
        m.starts_with("Amplitude a must be a number") && m.contains("ambiguous"),
        "{m}"
    );
    let m = message(w.set_param("a", "1,5.2").expect_err("both"));
    assert!(m.contains("mixes a decimal comma and a dot"), "{m}");
    w.set_param("x2", "").expect("the symmetric release again");
    w.set_param("a", "-0.05").expect("a");
    let m = message(
        w.set_param("x2", "-0.05")
            .expect_err("at rest, unstretched"),
    );
    assert!(
        m.starts_with("Mass 2 start x₂ must differ from the amplitude a = −0.05"),
        "{m}"
    );
    assert_eq!(text(&state(&w), "speedText"), "2 τ per second");
}
