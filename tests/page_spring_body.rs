//! The page's chapter 4 (issue 13, point 4), natively: the widget's settings run model R and
//! the chain from one release on one spring, its presets are the table's and respect the
//! chain's step limit, its readouts measure each model against its own period, its CSVs have
//! the command line's columns, and the scene has the chain's shape at every recorded time.
#![cfg(not(target_arch = "wasm32"))]

use relativistic_springs::analysis::delay_mode::constant_delay_root;
use relativistic_springs::csv_parts::run_csv;
use relativistic_springs::experiment::entry::Origin;
use relativistic_springs::models::chain::Chain;
use relativistic_springs::params::{Method, Model};
use relativistic_springs::web::chapter::Chapter;
use relativistic_springs::web::display_units::UnitSystem;
use relativistic_springs::web::readout::run_readouts;
use relativistic_springs::web::runner::Runner;
use relativistic_springs::web::settings::Settings;

#[test]
fn chapter_four_runs_model_r_and_the_chain_on_one_spring() {
    let mut s = Settings::new(Chapter::SpringBody);
    s.set("L", "0.3").expect("L");
    s.set("N", "32").expect("N");
    // "accurate" runs model R adaptively, as every delayed model on the page; the menu's
    // other choice is fixed-step RK4.
    let accurate = Settings::new(Chapter::SpringBody).runs();
    assert_eq!(accurate[0].params.method, Method::Adaptive);
    s.set("method", "rk4").expect("model R's method");
    let runs = s.runs();
    let (r, c) = (&runs[0].params, &runs[1].params);
    assert_eq!((r.model, c.model), (Model::Delayed, Model::Chain));
    assert_eq!((r.length, c.length, r.a, c.a), (0.3, 0.3, 0.01, 0.01));
    assert_eq!((r.beads, c.beads), (None, Some(32)));
    assert_eq!((r.method, c.method), (Method::Rk4, Method::Accurate));
    assert_eq!(
        (s.get("L"), s.get("N")),
        ("0.3".to_string(), "32".to_string())
    );
    // Too many beads for this step: refused (on the step, which the chain cannot take),
    // and nothing changes; so is a chain of length 0 and a count out of range.
    let before = s.clone();
    let e = s.set("N", "1024").expect_err("dt above the limit");
    assert!(
        e.to_string()
            .starts_with("dt = 0.001: above the chain's stability limit"),
        "{e}"
    );
    for (name, text) in [("L", "0"), ("N", "0"), ("N", "1025"), ("N", "2.5")] {
        assert!(s.set(name, text).is_err(), "{name} = {text}");
    }
    assert_eq!(s, before);
    assert_eq!(
        s.changed().len(),
        3,
        "L, N and the method: {:?}",
        s.changed()
    );
    // A smaller step first, then the beads: taken.
    s.set("dt", "0.0002").expect("dt");
    s.set("N", "1024").expect("N after dt");
}

/// Every preset of chapter 4 runs model R and the chain at a step the chain can take, and
/// says it is this project's, not the thesis's.
#[test]
fn chapter_four_presets_respect_the_step_limit_and_are_marked_as_this_apps() {
    let presets = Chapter::SpringBody.presets();
    let ids: Vec<&str> = presets.iter().map(|p| p.id).collect();
    assert_eq!(ids, ["fig4.1", "spring0.2", "spring1", "kick1"]);
    for preset in presets {
        let mut s = Settings::new(Chapter::SpringBody);
        s.set("preset", preset.id).expect("loads");
        let runs = s.runs();
        let models: Vec<Model> = runs.iter().map(|r| r.params.model).collect();
        assert_eq!(models, [Model::Delayed, Model::Chain], "{}", preset.id);
        let chain = &runs[1].params;
        let limit = Chain::checked(chain.length, chain.beads.expect("beads"))
            .expect("chain")
            .largest_step();
        assert!(
            chain.dt <= 0.6 * limit,
            "{}: dt {} of {limit}",
            preset.id,
            chain.dt
        );
        assert_eq!(runs[0].params.length, chain.length, "one spring");
        let note = s.preset_note();
        match preset.origin {
            Origin::PagePreset => assert!(note.contains("This app's preset"), "{note}"),
            Origin::ProjectFigure(n) => assert!(note.starts_with(&format!("Figure {n}"))),
            Origin::ThesisFigure(_) => panic!("{}: chapter 4 has no thesis figure", preset.id),
        }
        // A new rest length leaves the preset, as a new amplitude does.
        s.set("L", "1.5").expect("L");
        assert_eq!((s.preset, s.runs().len()), (None, 2));
    }
    let mut s = Settings::new(Chapter::SpringBody);
    s.set("preset", "kick1").expect("kick");
    let kicked = &s.runs()[1].params;
    assert!(kicked.is_kick() && kicked.v1 == 0.01, "{kicked:?}");
}

/// The readouts' reference period: model R's own mode (2π/ω, s = σ + iω the root of
/// s² + 1 + e^(−sL) = 0), not the undelayed 2π/√2; the chain's lowest mode.
#[test]
fn each_model_is_measured_against_its_own_period() {
    let runner = Runner::new(Settings::new(Chapter::SpringBody).runs(), 100).expect("runs");
    let natural = UnitSystem::Natural;
    let r = run_readouts(&runner.runs()[0], 0.1, &natural);
    let want = std::f64::consts::TAU / constant_delay_root(0.5).im;
    let shown: f64 = r.exact.parse().expect("a plain number");
    assert!(
        (shown / want - 1.0).abs() < 1e-5,
        "{} against {want}",
        r.exact
    );
    assert!(r.exact_what.contains("model R"), "{}", r.exact_what);
    let c = run_readouts(&runner.runs()[1], 0.1, &natural);
    let omega = Chain::checked(0.5, 64).expect("chain").lowest_frequency();
    let shown: f64 = c.exact.parse().expect("a plain number");
    assert!((shown * omega / std::f64::consts::TAU - 1.0).abs() < 1e-5);
    assert!(c.exact_what.contains("lowest mode"), "{}", c.exact_what);
}

/// Model R's CSV has the two-mass columns, the chain's those of `springs simulate --model
/// chain`, its energy split adding up to the total.
#[test]
fn the_chains_csv_has_the_clis_chain_columns() {
    let runner = Runner::new(Settings::new(Chapter::SpringBody).runs(), 300).expect("runs");
    let r = run_csv(&runner.runs()[0]);
    assert!(
        r.starts_with("tau,x1,v1,p1,energy,x2,v2,p2,r1,r2\n"),
        "{}",
        &r[..60]
    );
    let c = run_csv(&runner.runs()[1]);
    let mut lines = c.lines();
    assert_eq!(
        lines.next(),
        Some("tau,x1,v1,p1,energy,x2,v2,p2,masses_energy,spring_energy")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
        .collect();
    assert_eq!(rows.len(), 301);
    for row in &rows {
        assert!(
            (row[8] + row[9] - row[4]).abs() <= 1e-15 * row[4],
            "{row:?}"
        );
    }
    // Released at rest: all the energy in the spring, (x1 - x2)^2/2 = 2e-4.
    assert_eq!(rows[0][8], 0.0);
    assert!((rows[0][9] - 2e-4).abs() < 1e-18, "{}", rows[0][9]);
}

/// The runner keeps the chain's shape (and only the chain's), from the release on, and
/// rewinding an open run starts it again.
#[test]
fn the_runner_keeps_the_chains_shape_for_the_scene() {
    let mut runner = Runner::new(Settings::new(Chapter::SpringBody).runs(), 0).expect("runs");
    assert!(runner.shapes()[0].is_none() && runner.shapes()[1].is_some());
    runner.advance_live(500);
    let log = runner.shapes()[1].as_ref().expect("the chain's");
    assert!(log.len() >= 40, "{}", log.len());
    let head = log.at(runner.head_tau()).expect("newest");
    let x1 = runner.runs()[1].sample().x1;
    assert_eq!(head.x[0], x1, "the newest shape is the chain now");
    runner.rewind().expect("rewind");
    assert_eq!(runner.shapes()[1].as_ref().map(|l| l.len()), Some(1));
}
