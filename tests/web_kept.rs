//! Browser tests of the pin store (issue 11, points 2 and 7): a kept run is a still copy whose
//! trace equals the run's at keep time (row for row, and as CSV after a rerun); four can be
//! kept and a fifth is refused in one sentence, the store unchanged; a kept run can be removed
//! (past the last is refused), all of them cleared, and they survive parameter changes and
//! reruns; the snapshot lists them and the CSV menu's labels end with them.
#![cfg(target_arch = "wasm32")]

use relativistic_springs::experiment::{Recording, Run};
use relativistic_springs::trace::Column;
use relativistic_springs::web::chapter::Chapter;
use relativistic_springs::web::kept_runs::{KeptRuns, LIMIT_MESSAGE, MAX_KEPT};
use relativistic_springs::web::settings::Settings;
use relativistic_springs::web::Widget;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::HtmlElement;

wasm_bindgen_test_configure!(run_in_browser);

/// Chapter 1's main run at amplitude `a`, advanced `steps` steps.
fn run(a: &str, steps: u64) -> Run {
    let mut s = Settings::new(Chapter::Relativistic);
    s.set("a", a).expect("a valid amplitude");
    let spec = s.runs().remove(0);
    let mut run = Run::new(spec, Recording::bounded(1 << 15)).expect("a run");
    run.advance(steps);
    run
}

/// A widget root with the page template's parts.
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
        r#"<canvas class="scene" style="display:block;width:800px;height:150px"></canvas>
           <div class="plots" style="width:800px"></div>"#,
    );
    document
        .body()
        .expect("a body")
        .append_child(&root)
        .expect("attached");
    root
}

/// The labels of the snapshot's kept runs.
fn kept_labels(w: &Widget) -> Vec<String> {
    let state = js_sys::JSON::parse(&w.snapshot()).expect("JSON");
    let runs: js_sys::Array = js_sys::Reflect::get(&state, &"kept".into())
        .expect("kept")
        .dyn_into()
        .expect("a list");
    runs.iter()
        .map(|k| {
            js_sys::Reflect::get(&k, &"label".into())
                .ok()
                .and_then(|l| l.as_string())
                .unwrap_or_default()
        })
        .collect()
}

#[wasm_bindgen_test]
fn a_kept_run_is_a_still_copy_of_the_trace_at_keep_time() {
    let mut live = run("0.5", 700);
    let mut store = KeptRuns::new();
    assert_eq!(store.keep(&live), Ok(1));
    let before: Vec<Vec<f64>> = Column::ALL
        .iter()
        .map(|&c| live.column(c).to_vec())
        .collect();
    live.advance(300); // the run goes on; the copy does not
    let kept = store.get(0).expect("kept");
    assert_eq!(kept.label, "kept 1: a = 0.5, relativistic");
    assert_eq!(kept.trace().len(), 701, "the release and 700 steps");
    for (c, rows) in Column::ALL.iter().zip(&before) {
        assert_eq!(kept.run.column(*c), &rows[..], "{c:?}, bit for bit");
    }
    assert_eq!(kept.x1_at(0.0), 0.5);
    assert_eq!(kept.end(), before[0][700]);
    // Past its end it stays at its last place.
    assert_eq!(kept.x1_at(1e6), before[1][700]);
    assert!(store.bytes() <= kept.trace().len() * 10 * 8 + 64);
}

#[wasm_bindgen_test]
fn four_are_kept_a_fifth_is_refused_and_removal_and_clear_work() {
    let live = run("0.3", 100);
    let mut store = KeptRuns::new();
    for n in 1..=MAX_KEPT {
        assert_eq!(store.keep(&live), Ok(n));
    }
    let refused = store.keep(&live).expect_err("a fifth");
    assert_eq!(refused.0, LIMIT_MESSAGE);
    assert!(refused.0.starts_with("At most four runs can be kept"));
    assert_eq!(store.len(), 4);
    store.remove(1).expect("the second, kept 2, removed");
    let numbers: Vec<usize> = store.runs().map(|k| k.number).collect();
    assert_eq!(numbers, [1, 3, 4]);
    assert!(store.remove(3).is_err(), "only three are kept");
    assert_eq!(store.len(), 3);
    assert_eq!(
        store.keep(&live),
        Ok(5),
        "numbers are not reused while runs are kept"
    );
    store.clear();
    assert!(store.is_empty());
    assert_eq!(store.keep(&live), Ok(1), "cleared: numbering starts again");
}

#[wasm_bindgen_test]
fn kept_runs_survive_reruns_and_their_csv_is_the_run_at_keep_time() {
    let mut w = Widget::new("1", root()).expect("widget");
    w.set_playing(false);
    w.set_param("a", "0.5").expect("a = 0.5");
    w.advance(500);
    let main_csv = w.export_csv(0).expect("the main run's CSV");
    assert_eq!(w.keep_run(0).expect("kept"), 1);
    w.set_param("a", "0.3").expect("a rerun at a = 0.3");
    w.advance(200);
    w.frame(0.0).expect("drawn with the ghost");
    assert_eq!(kept_labels(&w), ["kept 1: a = 0.5, relativistic"]);
    let runs = w.run_count();
    assert_eq!(w.export_csv(runs).expect("the kept run's CSV"), main_csv);
    assert_ne!(w.export_csv(0).expect("the new run"), main_csv);
    let labels = w.export_run_labels();
    assert_eq!(
        labels.last().map(String::as_str),
        Some("kept 1: a = 0.5, relativistic")
    );
    assert_eq!(labels.len(), runs + 1);
    // The comparison run (the menu's second), then two more: a fifth is refused.
    assert_eq!(w.keep_run(1).expect("kept"), 2);
    assert_eq!(kept_labels(&w)[1], "kept 2: a = 0.3, classical");
    w.keep_run(0).expect("kept 3");
    w.keep_run(0).expect("kept 4");
    let fifth = w.keep_run(0).expect_err("a fifth is refused");
    let message = js_sys::Reflect::get(&fifth, &"message".into()).expect("a message");
    assert_eq!(message.as_string().as_deref(), Some(LIMIT_MESSAGE));
    assert!(w.keep_run(7).is_err(), "no run 7");
    assert!(w.export_csv(runs + 4).is_err(), "no fifth kept run");
    w.remove_kept(0).expect("kept 1 removed");
    assert_eq!(kept_labels(&w)[0], "kept 2: a = 0.3, classical");
    assert_eq!(kept_labels(&w).len(), 3);
    assert!(w.remove_kept(3).is_err(), "only three are kept");
    w.set_param("dt", "0.005")
        .expect("a new time step: another rerun");
    w.reset().expect("reset");
    assert_eq!(kept_labels(&w).len(), 3, "kept through reruns and reset");
    w.clear_kept();
    assert!(kept_labels(&w).is_empty());
    w.frame(1.0).expect("drawn without ghosts");
}
