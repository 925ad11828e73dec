//! The widget's state snapshot (issue 9), natively: for each case of the issue, what the page
//! would draw, read from the snapshot's JSON as the page reads it. The same cases run through
//! the exported widget in a browser in `tests/web_state.rs`.
#![cfg(not(target_arch = "wasm32"))]

use relativistic_springs::analysis::crossings::{envelope, periods, zero_crossings_with_velocity};
use relativistic_springs::analysis::exact::two_mass_relativistic_period;
use relativistic_springs::charts::Theme;
use relativistic_springs::experiment::Chapter;
use relativistic_springs::web::display_units::UnitSystem;
use relativistic_springs::web::runner::Runner;
use relativistic_springs::web::settings::Settings;
use relativistic_springs::web::snapshot::Snapshot;
use relativistic_springs::Column;
use serde_json::Value;

/// A widget's settings and runs, driven as the widget drives them.
struct Page {
    settings: Settings,
    runner: Runner,
}

impl Page {
    fn new(chapter: Chapter) -> Page {
        let settings = Settings::new(chapter);
        let runner = Runner::new(settings.runs(), settings.steps).expect("runs");
        Page { settings, runner }
    }

    fn with_preset(chapter: Chapter, id: &str) -> Page {
        let mut page = Page::new(chapter);
        page.set("preset", id);
        page
    }

    fn set(&mut self, name: &str, value: &str) {
        self.settings.set(name, value).expect(value);
        self.runner = Runner::new(self.settings.runs(), self.settings.steps).expect("runs");
    }

    fn state(&self) -> Value {
        let json = Snapshot::take(
            &self.settings,
            &self.runner,
            &Theme::light(),
            &UnitSystem::Natural,
        )
        .to_json();
        serde_json::from_str(&json).expect("the snapshot is JSON")
    }

    /// Plays to the end: frames of 100 ms of wall time until playback stops by itself.
    fn play_to_the_end(&mut self) {
        self.runner.play();
        let mut now = 0.0;
        while self.runner.playing() && now < 1e6 {
            self.runner.frame(now, self.settings.speed);
            now += 100.0;
        }
    }
}

fn readout(state: &Value, run: usize, name: &str) -> String {
    let cols = state["readouts"]["columns"].as_array().expect("columns");
    let i = cols.iter().position(|c| c["name"] == name).expect(name);
    state["readouts"]["rows"][run][i]
        .as_str()
        .unwrap_or("")
        .to_string()
}

fn number(text: &str) -> f64 {
    let first = text.split_whitespace().next().unwrap_or("");
    first
        .parse()
        .unwrap_or_else(|_| panic!("not a number: {text}"))
}

#[test]
fn a_finished_run_says_replay_and_reset_returns_to_the_release() {
    for (chapter, id) in [
        (Chapter::Intro, "fig0.2"),
        (Chapter::Relativistic, "fig1.1"),
        (Chapter::Closing, "all0.5"),
    ] {
        let mut page = Page::with_preset(chapter, id);
        assert_eq!(
            page.state()["play"],
            "Replay",
            "{id}: a figure is shown whole"
        );
        page.runner.seek(0.0);
        assert_eq!(page.state()["play"], "Play", "{id}");
        page.play_to_the_end();
        let s = page.state();
        assert_eq!(
            (s["play"].as_str(), s["playing"].as_bool()),
            (Some("Replay"), Some(false)),
            "{id}"
        );
        assert_eq!(
            s["row"].as_u64().map(|r| r + 1),
            s["rows"].as_u64(),
            "{id}: thumb at the end"
        );
        page.runner.rewind().expect("rewind");
        let s = page.state();
        assert_eq!(
            (s["tau"].as_f64(), s["row"].as_u64(), s["play"].as_str()),
            (Some(0.0), Some(0), Some("Play")),
            "{id}"
        );
        assert_eq!(readout(&s, 0, "tau"), "0.000");
        // Replay from the end starts again at the release.
        page.play_to_the_end();
        page.runner.play();
        assert!(
            page.runner.view_tau() == 0.0 && page.runner.playing(),
            "{id}: replay"
        );
    }
}

#[test]
fn step_back_and_frame_move_the_thumb_and_an_open_run_resets_to_tau_zero() {
    let mut page = Page::with_preset(Chapter::Relativistic, "fig1.1");
    page.runner.rewind().expect("rewind");
    let row = |p: &Page| p.state()["row"].as_u64().expect("row");
    page.runner.step();
    assert_eq!(row(&page), 1, "Step moves the thumb one row");
    page.runner.one_frame(page.settings.speed);
    let after_frame = row(&page);
    assert!(after_frame > 1, "Frame moves it on");
    page.runner.step_back();
    assert_eq!(row(&page), after_frame - 1);
    // An open run, played for a while then reset: a fresh release, paused, at tau = 0.
    let mut open = Page::new(Chapter::Delayed);
    open.runner.advance_live(2000);
    open.runner.rewind().expect("rewind");
    let s = open.state();
    assert_eq!(
        (s["tau"].as_f64(), s["row"].as_u64(), s["play"].as_str()),
        (Some(0.0), Some(0), Some("Play"))
    );
    assert_eq!(readout(&s, 0, "steps"), "0");
}

#[test]
fn the_runs_listed_are_the_runs_shown_after_every_preset_and_change() {
    let mut page = Page::new(Chapter::Relativistic);
    let labels = |p: &Page| -> Vec<String> {
        let runs = p.state()["runs"].as_array().expect("runs").clone();
        runs.iter()
            .map(|r| r["label"].as_str().unwrap_or("").to_string())
            .collect()
    };
    assert_eq!(labels(&page), ["relativistic", "classical"]);
    page.set("preset", "fig1.1");
    assert_eq!(labels(&page), ["(a) a = 0.3", "(b) a = 1", "(c) a = 1.7"]);
    page.set("a", "0.4");
    assert_eq!(labels(&page), ["relativistic", "classical"]);
    let mut two = Page::with_preset(Chapter::Delayed, "fig2.2");
    assert_eq!(labels(&two).len(), 3);
    two.set("dt", "0.01");
    assert_eq!(labels(&two).len(), 3, "other values keep the preset's runs");
    assert_eq!(
        two.state()["readouts"]["rows"].as_array().map(Vec::len),
        Some(3)
    );
}

#[test]
fn every_run_has_its_readouts_and_the_fast_run_says_so() {
    let page = Page::with_preset(Chapter::Delayed, "fig2.2");
    let s = page.state();
    let headers: Vec<&str> = s["readouts"]["columns"]
        .as_array()
        .expect("columns")
        .iter()
        .filter_map(|c| c["name"].as_str())
        .collect();
    assert_eq!(
        headers,
        ["tau", "denergy", "drel", "period", "exact", "vmax"]
    );
    let vmax: Vec<f64> = (0..3).map(|i| number(&readout(&s, i, "vmax"))).collect();
    // (a) a = 0.001 stays slow; (c) a = 0.05 passes light speed (docs/physics.md §Erratum 3).
    assert!(vmax[0] < 0.01 && vmax[2] > 1.0, "{vmax:?}");
    for i in 0..3 {
        assert!(
            readout(&s, i, "period").parse::<f64>().is_ok(),
            "run {i} has a measured period"
        );
    }
    // One run reads as a list with its steps and energy.
    let one = Page::new(Chapter::Intro).state();
    assert_eq!(one["readouts"]["columns"][1]["name"], "steps");
    assert_eq!(one["readouts"]["columns"][0]["label"], "τ");
}

#[test]
fn a_long_combined_run_predicts_the_period_at_its_current_amplitude() {
    // Issue 9: after a long chapter 3 run the period at the current amplitude, not at the
    // release, stands beside the measured one, read from the adaptive run's uneven rows.
    let mut page = Page::new(Chapter::Combined);
    // Chapter 3's accurate method is the adaptive one: to tau = 6000 (3 million steps of
    // dt = 0.002 with fixed RK4), in uneven steps.
    page.runner.advance_live_until(6000.0, u64::MAX);
    let run = &page.runner.runs()[0];
    assert!(
        run.tau() >= 6000.0 && run.stopped().is_none(),
        "{} {:?} after {} steps",
        run.tau(),
        run.stopped(),
        run.steps()
    );
    assert!(
        run.steps() < 100_000,
        "uneven steps: {} of them (RK4: 3 million)",
        run.steps()
    );
    let s = page.state();
    let measured = number(&readout(&s, 0, "period"));
    let predicted = number(&readout(&s, 0, "exact"));
    let at_release = two_mass_relativistic_period(0.5);
    assert!(
        measured > 3.0 * at_release,
        "the period has grown: {measured}"
    );
    // Independently, from the recorded rows (symmetric release: x1 is the half extension).
    let t = run.trace();
    let (tau, x1, v1) = (
        t.column(Column::Tau),
        t.column(Column::X1),
        t.column(Column::V1),
    );
    let last_turn = envelope(tau, x1, v1).last().copied().expect("turns").1;
    let expected = two_mass_relativistic_period(last_turn);
    assert!(
        (predicted - expected).abs() < 1e-3 * expected,
        "{predicted} vs T2({last_turn}) = {expected}"
    );
    let crossings = zero_crossings_with_velocity(tau, x1, v1);
    let last_period = periods(&crossings).last().copied().expect("periods").1;
    assert!(
        (measured - last_period).abs() < 1e-3 * last_period,
        "{measured} vs {last_period}"
    );
    // The swing still grows by several per cent a period here, so the period of the swing
    // just measured falls short of the one at the amplitude reached since.
    assert!(
        predicted > measured && predicted < 1.3 * measured,
        "{predicted} vs {measured}"
    );
}

#[test]
fn events_are_listed_only_once_the_cursor_has_reached_them() {
    let mut page = Page::with_preset(Chapter::Delayed, "fig2.2");
    let events = |p: &Page| p.state()["events"].as_array().expect("events").clone();
    let all = events(&page);
    assert!(!all.is_empty());
    let first = all[0]["tau"].as_f64().expect("tau");
    assert!(all[0]["text"]
        .as_str()
        .is_some_and(|t| t.contains("τ = ") && !t.contains("tau")));
    page.runner.seek(0.0);
    assert!(
        events(&page).is_empty(),
        "a preset scrubbed to tau = 0 shows no event"
    );
    page.runner.seek(10.0);
    assert!(events(&page).is_empty(), "nothing happens before tau = 10");
    page.runner.seek(first);
    assert_eq!(
        events(&page)[0]["tau"].as_f64(),
        Some(first),
        "an event's button goes there"
    );
}

#[test]
fn presets_run_the_accurate_method_with_the_thesis_scheme_one_click_away() {
    let mut page = Page::with_preset(Chapter::Delayed, "fig2.2");
    let s = page.state();
    assert_eq!(s["values"]["method"], "accurate");
    assert!(s["note"]
        .as_str()
        .is_some_and(|n| n.contains("with the accurate method")));
    let presets = s["presets"].as_array().expect("presets").clone();
    assert_eq!(presets.len(), 2, "the figure and its thesis companion");
    assert_eq!(
        (
            presets[0]["pressed"].as_bool(),
            presets[1]["method"].as_str()
        ),
        (Some(true), Some("thesis"))
    );
    page.set("method", "thesis");
    let s = page.state();
    assert!(
        s["note"]
            .as_str()
            .is_some_and(|n| n.contains("with the thesis's scheme")),
        "the note follows the menu"
    );
    assert_eq!(
        (
            s["presets"][0]["pressed"].as_bool(),
            s["presets"][1]["pressed"].as_bool()
        ),
        (Some(false), Some(true))
    );
    assert_eq!(
        Page::new(Chapter::Intro).state()["speedText"],
        "2 τ per second"
    );
}

#[test]
fn the_minus_the_placeholder_shows_is_a_minus() {
    let mut page = Page::new(Chapter::Delayed);
    page.set("x2", "\u{2212}0.05");
    assert_eq!(page.state()["values"]["x2"], "-0.05");
    page.set("a", " +0,03 ");
    assert_eq!(page.state()["values"]["a"], "0.03");
}

#[test]
fn a_release_set_by_hand_shows_its_value_and_note_until_the_drag_ends() {
    use relativistic_springs::web::snapshot::DragNote;
    let page = Page::new(Chapter::Delayed);
    let mut snapshot = Snapshot::take(
        &page.settings,
        &page.runner,
        &Theme::light(),
        &UnitSystem::Natural,
    );
    let none: Value = serde_json::from_str(&snapshot.to_json()).expect("JSON");
    assert!(none["drag"].is_null(), "no drag: null");
    let note = DragNote {
        setting: "v1",
        message: "Mass 1 start speed v₁ must be … The drag stops at 0.95.".into(),
        releasable: true,
    };
    snapshot.set_drag("0.95".into(), note);
    let state: Value = serde_json::from_str(&snapshot.to_json()).expect("JSON");
    assert_eq!(
        state["values"]["v1"], "0.95",
        "the field shows the dragged value"
    );
    assert_eq!(state["values"]["a"], "0.05", "the others keep theirs");
    assert_eq!(state["drag"]["setting"], "v1");
    assert_eq!(state["drag"]["releasable"], true);
    assert!(state["drag"]["message"]
        .as_str()
        .is_some_and(|m| m.ends_with("stops at 0.95.")));
}

#[test]
fn figures_two_point_two_and_three_point_two_open_adaptive_and_their_readouts_agree_with_rk4() {
    // "accurate" is the adaptive method here (issue 12); its rows are uneven in time, and the
    // readouts read them as they read fixed steps: the measured period, the exact or predicted
    // one and the fastest speed of each run agree with fixed-step RK4 on the same preset.
    // Figure 2.2 read at tau = 40, before run (c) passes light speed and turns erratic.
    for (chapter, id, end, at) in [
        (Chapter::Delayed, "fig2.2", 175.0, 40.0),
        (Chapter::Combined, "fig3.2", 30.0, 30.0),
    ] {
        let mut adaptive = Page::with_preset(chapter, id);
        let s = adaptive.state();
        assert_eq!(s["values"]["method"], "accurate", "{id}");
        let note = s["note"].as_str().unwrap_or("");
        assert!(
            note.contains("adaptive") && note.contains(&format!("τ = {end}")),
            "{id}: the note says what runs: {note}"
        );
        for run in adaptive.runner.runs() {
            assert_eq!(run.params().method, relativistic_springs::Method::Adaptive);
            assert!(run.tau() >= end - 1e-9 && run.tau() < end + 1.0, "{id}");
        }
        let mut rk4 = Page::with_preset(chapter, id);
        rk4.set("method", "rk4");
        adaptive.runner.seek(at);
        rk4.runner.seek(at);
        let (a, r) = (adaptive.state(), rk4.state());
        for run in 0..adaptive.runner.runs().len() {
            for name in ["period", "exact", "vmax"] {
                let (x, y) = (readout(&a, run, name), readout(&r, run, name));
                if x == "–" || y == "–" {
                    assert_eq!(x, y, "{id} run {run} {name}");
                    continue;
                }
                let (x, y) = (number(&x), number(&y));
                assert!(
                    (x - y).abs() <= 2e-3 * y.abs(),
                    "{id} run {run} {name}: adaptive {x}, RK4 {y}"
                );
            }
        }
    }
}

/// Kept runs are read after the runs shown, as a run is: a copy kept at some time gives the
/// row the run gave then, and the table takes its several-runs form.
#[test]
fn kept_runs_are_read_after_the_runs_shown() {
    use relativistic_springs::web::readout::{readout_table, Readout};
    let settings = Settings::new(Chapter::Intro);
    let mut runner = Runner::new(settings.runs(), settings.steps).expect("runs");
    runner.advance_live(3000);
    let tau = runner.view_tau();
    let units = UnitSystem::Natural;
    let alone = readout_table(&[&runner.runs()[0]], tau, &units);
    let copy = runner.runs()[0].recorded_copy("kept 1").expect("a copy");
    let with = readout_table(&[&runner.runs()[0], &copy], tau, &units);
    assert_eq!((alone.rows.len(), with.rows.len()), (1, 2));
    assert_eq!(
        (alone.columns.as_slice(), with.columns.as_slice()),
        (&Readout::ONE_RUN[..], &Readout::TABLE[..])
    );
    assert_eq!(
        with.rows[0], with.rows[1],
        "the copy reads as the run it was taken from"
    );
}
