//! The page's runner (`web::runner`), natively: the clock drives live runs only while
//! playing, a frame takes at most its step budget, the cursor moves through the recording
//! and back to live, the view pages through long runs, and fixed-length runs play to their end.
#![cfg(not(target_arch = "wasm32"))]

use relativistic_springs::params::Method;
use relativistic_springs::web::chapter::Chapter;
use relativistic_springs::web::runner::{Runner, STEP_BUDGET_PER_FRAME};
use relativistic_springs::web::settings::Settings;
use relativistic_springs::Column;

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

/// The Intro chapter at dt = 0.001, playing from a first frame at 0 ms: a frame's step budget
/// is 40 tau.
fn playing_fine_steps() -> Runner {
    let mut s = Settings::new(Chapter::Intro);
    s.set("dt", "0.001").expect("dt");
    let mut r = Runner::new(s.runs(), 0).expect("runner");
    r.set_playing(true);
    r.frame(0.0, 1000.0);
    r
}

fn assert_head(r: &Runner, tau: f64) {
    assert!(
        (r.head_tau() - tau).abs() < 1e-6,
        "head {} not {tau}",
        r.head_tau()
    );
}

#[test]
fn a_frame_takes_at_most_the_step_budget_and_the_next_frames_catch_up() {
    assert!((STEP_BUDGET_PER_FRAME as f64 * 0.001 - 40.0).abs() < 1e-12);
    let mut r = playing_fine_steps();
    r.frame(100.0, 1000.0); // 100 tau owed at 1000 tau/s: 40 stepped, 60 carried
    assert_head(&r, 40.0);
    r.frame(101.0, 1000.0); // 1 more: 40 stepped again
    assert_head(&r, 80.0);
    r.frame(102.0, 1000.0); // caught up with the clock: 102 tau
    assert_head(&r, 102.0);
    r.frame(103.0, 1000.0);
    assert_head(&r, 103.0);
}

#[test]
fn a_backlog_beyond_catch_up_ms_is_dropped_and_a_pause_drops_it_all() {
    let mut r = playing_fine_steps();
    // Frames 100 ms apart owe 100 tau each and step 40: the backlog grows by 60 a frame
    // until CATCH_UP_MS (250 ms of playback: 250 tau) holds it.
    for k in 1..=5 {
        r.frame(100.0 * k as f64, 1000.0);
    }
    assert_head(&r, 200.0);
    // Then 1 ms frames: the 250 carried are caught up 40 a frame; the 50 beyond are dropped.
    for ms in 501..=508 {
        r.frame(ms as f64, 1000.0);
    }
    assert_head(&r, 458.0);
    // A backlog does not survive a pause.
    r.frame(600.0, 1000.0); // 92 owed, 40 stepped
    r.frame(700.0, 1000.0); // 100 more, 40 stepped: 112 carried...
    assert_head(&r, 538.0);
    r.set_playing(false);
    r.set_playing(true);
    r.frame(800.0, 1000.0); // ...and dropped: the first frame after a resync owes nothing
    r.frame(801.0, 1000.0);
    assert_head(&r, 539.0);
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

/// Chapter 3 as it opens: "accurate" is the adaptive method, whose steps are uneven.
fn adaptive_open_run() -> Runner {
    let s = Settings::new(Chapter::Combined);
    let runs = s.runs();
    assert!(runs.iter().all(|r| r.params.method == Method::Adaptive));
    Runner::new(runs, 0).expect("runner")
}

#[test]
fn an_adaptive_run_plays_on_the_clock_however_long_its_steps() {
    // 60 frames a second for 20 s at 2 tau per second: the cursor moves by the time owed
    // every frame (no stall, no jump of a whole step), and every run is at or past it.
    let mut r = adaptive_open_run();
    r.set_playing(true);
    r.frame(0.0, 2.0);
    let mut shown = r.view_tau();
    for k in 1..=1200 {
        r.frame(f64::from(k) * 1000.0 / 60.0, 2.0);
        let now = r.view_tau();
        assert!(
            (now - shown - 2.0 / 60.0).abs() < 1e-9,
            "frame {k}: {shown} -> {now}"
        );
        assert!(r.runs().iter().all(|run| run.tau() >= now - 1e-12));
        shown = now;
    }
    assert!((shown - 40.0).abs() < 1e-6, "{shown}");
    let main = &r.runs()[0];
    assert!(
        main.steps() < 40_000 / 2,
        "uneven steps, fewer than dt = 0.002 would take: {}",
        main.steps()
    );
    let taus = main.trace().column(Column::Tau);
    let steps: Vec<f64> = taus.windows(2).map(|w| w[1] - w[0]).collect();
    let (short, long) = steps
        .iter()
        .fold((f64::MAX, 0.0_f64), |(a, b), &h| (a.min(h), b.max(h)));
    assert!(long > 3.0 * short, "the steps vary: {short} to {long}");
}

#[test]
fn step_takes_one_accepted_step_of_the_main_run_and_brings_the_others_up() {
    let mut r = adaptive_open_run();
    r.step();
    let first = r.runs()[0].tau();
    assert_eq!(r.runs()[0].steps(), 1);
    assert!(
        (first - 0.002).abs() < 1e-12,
        "the first step is dt: {first}"
    );
    for _ in 0..20 {
        r.step();
    }
    let main = r.runs()[0].tau();
    assert_eq!(r.view_tau(), main, "the cursor is at the main run's step");
    assert!(
        r.runs()[1].tau() >= main - 1e-12,
        "the comparison run keeps up"
    );
    assert!(main > 21.0 * 0.002, "the steps grew past dt: {main}");
}

#[test]
fn a_fixed_length_adaptive_figure_runs_to_its_time_not_its_step_count() {
    // Figure 3.2: 30 000 steps of 0.001 = tau 30, with uneven steps.
    let mut s = Settings::new(Chapter::Combined);
    s.set("preset", "fig3.2").expect("preset");
    let r = Runner::new(s.runs(), s.steps).expect("runner");
    for run in r.runs() {
        assert!(
            run.tau() >= 30.0 - 1e-9 && run.tau() < 30.5,
            "{}",
            run.tau()
        );
        assert!(run.steps() < 30_000, "{} steps", run.steps());
    }
    assert!(!r.computing() && r.progress() == 1.0);
    assert_eq!(r.view_tau(), r.head_tau(), "shown whole");
    assert_eq!(r.view().to, r.head_tau());
}

#[test]
fn a_figure_computed_in_slices_is_the_figure_computed_at_once() {
    let mut s = Settings::new(Chapter::Closing);
    s.set("preset", "all0.5").expect("preset");
    let whole = Runner::new(s.runs(), s.steps).expect("runner");
    let mut sliced = Runner::started(s.runs(), s.steps).expect("runner");
    assert!(sliced.computing() && sliced.progress() == 0.0);
    assert_eq!(sliced.view().to, 30.0, "the figure's axes from the start");
    let mut last = 0.0;
    let mut slices = 0;
    while sliced.computing() {
        let mut chunks = 3;
        assert!(sliced.compute(&mut || {
            chunks -= 1;
            chunks > 0
        }));
        let p = sliced.progress();
        assert!(p >= last, "progress only grows: {last} -> {p}");
        last = p;
        slices += 1;
        assert!(!sliced.ended() || !sliced.computing());
    }
    assert!(slices > 5, "{slices} slices");
    assert!(!sliced.compute(&mut || true), "nothing left to compute");
    for (a, b) in whole.runs().iter().zip(sliced.runs()) {
        assert_eq!((a.steps(), a.tau()), (b.steps(), b.tau()));
        assert_eq!(a.column(Column::X1), b.column(Column::X1));
    }
    assert_eq!(
        sliced.view_tau(),
        sliced.head_tau(),
        "shown whole once done"
    );
    assert!(sliced.ended());
}

#[test]
fn playing_a_figure_still_being_computed_waits_at_its_head() {
    let mut s = Settings::new(Chapter::Combined);
    s.set("preset", "fig3.2").expect("preset");
    let mut r = Runner::started(s.runs(), s.steps).expect("runner");
    r.compute(&mut || false); // one chunk
    r.play();
    assert!(r.playing(), "not ended while computing");
    assert_eq!(r.view_tau(), 0.0, "played from its start");
    r.frame(0.0, 50.0);
    r.frame(200.0, 50.0); // 10 tau owed, more than is computed
    assert!(r.playing(), "waits for the rest");
    assert!(r.view_tau() <= r.head_tau());
    while r.computing() {
        r.compute(&mut || true);
    }
    r.frame(400.0, 50.0);
    assert!(r.view_tau() > 10.0 - 1e-9, "{}", r.view_tau());
}

#[test]
fn a_figure_cut_short_is_shown_whole_as_far_as_it_got() {
    let mut s = Settings::new(Chapter::Delayed);
    s.set("preset", "fig2.2").expect("preset");
    let mut r = Runner::started(s.runs(), s.steps).expect("runner");
    let mut chunks = 40;
    r.compute(&mut || {
        chunks -= 1;
        chunks > 0
    });
    let got = r.progress() * 175.0;
    r.cut();
    assert!(
        !r.computing() && r.cut_at() == Some(got),
        "{:?}",
        r.cut_at()
    );
    assert_eq!(r.view_tau(), r.head_tau(), "shown whole");
    assert!(r.ended(), "nothing left to play");
    r.play();
    assert_eq!(r.view_tau(), 0.0, "replays from the start");
}
