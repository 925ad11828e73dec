//! The page's runner (`web::runner`), natively: the clock drives live runs only while
//! playing, a frame takes at most its step budget, the cursor moves through the recording
//! and back to live, the view pages through long runs, and fixed-length runs play to their end.
#![cfg(not(target_arch = "wasm32"))]

use relativistic_springs::web::chapter::Chapter;
use relativistic_springs::web::runner::{Runner, STEP_BUDGET_PER_FRAME};
use relativistic_springs::web::settings::Settings;

fn runner(chapter: Chapter, length: u64) -> Runner {
    Runner::new(Settings::new(chapter).runs(), length).expect("valid defaults")
}

#[test]
fn live_run_advances_with_the_clock_only_when_playing() {
    let mut r = runner(Chapter::Intro, 0);
    assert!(!r.frame(0.0, 1.0));
    r.set_playing(true);
    r.frame(1000.0, 1.0);
    r.frame(1100.0, 1.0); // 0.1 tau at dt = 0.01: 10 steps
    assert!((r.head_tau() - 0.1).abs() < 1e-9, "{}", r.head_tau());
    r.set_playing(false);
    assert!(!r.frame(1200.0, 1.0));
    assert!((r.view_tau() - 0.1).abs() < 1e-9);
}

#[test]
fn a_frame_takes_at_most_the_step_budget_and_drops_the_backlog() {
    let mut s = Settings::new(Chapter::Intro);
    s.set("dt", "0.001").expect("dt");
    let mut r = Runner::new(s.runs(), 0).expect("runner");
    r.set_playing(true);
    r.frame(0.0, 1000.0);
    r.frame(250.0, 1000.0); // 250 tau owed = 250 000 steps, capped at the budget
    let capped = STEP_BUDGET_PER_FRAME as f64 * 0.001;
    assert!((r.head_tau() - capped).abs() < 1e-9, "{}", r.head_tau());
    r.frame(251.0, 1000.0); // 1 tau more: the dropped backlog is not caught up
    assert!(
        (r.head_tau() - capped - 1.0).abs() < 1e-9,
        "{}",
        r.head_tau()
    );
}

#[test]
fn step_back_and_scrub_move_through_the_recording_then_back_to_live() {
    let mut r = runner(Chapter::Intro, 0);
    for _ in 0..10 {
        r.step();
    }
    r.step_back();
    assert!((r.view_tau() - 0.09).abs() < 1e-9);
    r.scrub(0.5);
    assert!((r.view_tau() - 0.05).abs() < 1e-9);
    r.step();
    assert!((r.view_tau() - 0.06).abs() < 1e-9);
    r.scrub(1.0);
    r.step(); // live again: a new physics step
    assert!((r.head_tau() - 0.11).abs() < 1e-9);
}

#[test]
fn the_view_pages_by_half_a_window_and_a_figure_shows_all_of_its_run() {
    let mut r = runner(Chapter::Intro, 0); // window: 8 classical periods = 16 pi
    let width = 8.0 * relativistic_springs::analysis::exact::classical_period();
    assert_eq!((r.view().from, r.view().to), (0.0, width));
    r.advance_live(6000); // tau = 60, in the third half page [8 pi, 16 pi + 8 pi]
    let v = r.view();
    assert!(
        (v.from - width / 2.0).abs() < 1e-9 && v.from < v.tau && v.tau < v.to,
        "{v:?}"
    );
    let r = runner(Chapter::Relativistic, 500);
    assert_eq!((r.view().from, r.view().to), (0.0, 5.0));
}

#[test]
fn fixed_length_runs_are_computed_at_once_and_play_to_their_end() {
    let mut r = runner(Chapter::Relativistic, 500);
    assert!((r.head_tau() - 5.0).abs() < 1e-9, "{}", r.head_tau());
    assert_eq!(r.view_tau(), r.head_tau(), "a figure is shown whole");
    r.scrub(0.0);
    r.set_playing(true);
    r.frame(0.0, 100.0);
    r.frame(100.0, 100.0); // 10 tau owed, more than the run holds
    assert!((r.view_tau() - 5.0).abs() < 1e-9);
    assert!(
        !r.playing(),
        "playback stops at the end of a fixed-length run"
    );
}
