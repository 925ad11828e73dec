//! Browser tests of the pin store (issue 11, points 2 and 7): a kept run is a still copy whose
//! trace equals the run's at keep time, row for row, and stays so as the run goes on; four can
//! be kept and a fifth is refused in one sentence, the store unchanged; a kept run can be
//! removed (past the last is refused) and all of them cleared.
#![cfg(target_arch = "wasm32")]

use relativistic_springs::experiment::{Recording, Run};
use relativistic_springs::trace::Column;
use relativistic_springs::web::chapter::Chapter;
use relativistic_springs::web::kept_runs::{KeptRuns, LIMIT_MESSAGE, MAX_KEPT};
use relativistic_springs::web::settings::Settings;
use wasm_bindgen_test::*;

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
