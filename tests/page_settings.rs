//! The page's settings against the core and the table of experiments: every preset the page
//! offers is a table entry that the page's settings reproduce (issue 8, point 1), every setting
//! the page can offer is one the core takes, with the limits it enforces (point 5).
#![cfg(not(target_arch = "wasm32"))]

use relativistic_springs::experiment::{table, Chapter, Experiment};
use relativistic_springs::params::{Method, Stiffness, MIN_DT};
use relativistic_springs::web::setting_specs::{setting_names, Input, MIN_SPEED, SETTINGS};
use relativistic_springs::web::settings::{page_method, Settings};

/// Issue 8, point 1: the page offers no preset of its own making. Each one is an entry of
/// the table, and what the page's settings build from it has the entry's releases, step,
/// length and page method (compared with the entry's fields, not with restated numbers).
#[test]
fn every_preset_the_page_offers_comes_from_the_table_and_reproduces_it() {
    let mut offered = 0;
    for chapter in Chapter::ALL {
        for preset in chapter.presets() {
            let entry = table::find(preset.id).expect("a table entry");
            assert!(
                std::ptr::eq(entry, preset),
                "{} is the table's own",
                entry.id
            );
            let page = entry.page.expect("offered by the page");
            assert_eq!(page.chapter, chapter);
            let mut s = Settings::new(chapter);
            s.set("preset", entry.id).expect("loads");
            // The entry's note, and after it what the page's "accurate" means where it is the
            // adaptive method (issue 12).
            assert!(s.preset_note().starts_with(&entry.reader_note(page.method)));
            let runs = s.runs();
            assert!(runs.len() >= entry.releases.len(), "{}", entry.id);
            for (run, release) in runs.iter().zip(entry.releases) {
                let p = &run.params;
                let what = format!("{} {}", entry.id, run.label);
                assert_eq!(
                    (p.model, p.stiffness, p.a),
                    (release.model, release.stiffness, release.a),
                    "{what}"
                );
                // The release as the table's entry makes it: at rest, or kicked (chapter 4),
                // on the entry's spring (its rest length, the chain's beads), run with the
                // page's method for it.
                let want = entry.params(release, page.method);
                assert_eq!((p.dt, p.method), (entry.dt, page_method(&want)), "{what}");
                assert_eq!((p.x2, p.v1, p.v2), (want.x2, want.v1, want.v2), "{what}");
                assert_eq!((p.length, p.beads), (want.length, want.beads), "{what}");
                assert_eq!(run.label, Experiment::label(release), "{what}");
                assert_eq!(s.steps, entry.steps(release), "{what}");
                assert!(!run.comparison, "{what}");
            }
            // Beyond the entry's runs only the chapter's comparisons (chapter 3's other
            // stiffness, chapter 1's classical run).
            assert!(runs[entry.releases.len()..].iter().all(|r| r.comparison));
            offered += 1;
        }
    }
    let in_table = table::EXPERIMENTS.iter().filter(|e| e.page.is_some());
    assert_eq!(
        offered,
        in_table.count(),
        "every page preset of the table is offered"
    );
}

/// Every setting the page can offer is one `Settings::set` takes, and its current text
/// reads back; every choice a menu offers is a value the core accepts.
#[test]
fn the_core_takes_every_setting_and_every_offered_choice() {
    for chapter in Chapter::ALL {
        let mut s = Settings::new(chapter);
        for spec in SETTINGS.iter().filter(|s| s.input != Input::Preset) {
            let text = s.get(spec.name);
            s.set(spec.name, &text)
                .unwrap_or_else(|e| panic!("{chapter:?} {}: {e}", spec.name));
            if let Input::Choice(own) = spec.input {
                // The setting's own menu, and the chapter's where it has one of its own.
                let choices = own.iter().chain(chapter.choices(spec.name).unwrap_or(&[]));
                for (value, _) in choices {
                    let known = match spec.name {
                        "method" => value.parse::<Method>().is_ok(),
                        _ => value.parse::<Stiffness>().is_ok(),
                    };
                    assert!(known, "{}: {value}", spec.name);
                }
                // What the chapter's own menu offers, the chapter's widget takes.
                for (value, _) in chapter.choices(spec.name).unwrap_or(&[]) {
                    let taken = s.clone().set(spec.name, value);
                    assert!(
                        taken.is_ok(),
                        "{chapter:?} {}: {value}: {taken:?}",
                        spec.name
                    );
                }
            }
        }
    }
    let err = Settings::new(Chapter::Intro)
        .set("colour", "red")
        .expect_err("unknown");
    assert!(err.to_string().contains(&setting_names()), "{err}");
}

/// Each setting's limits are the ones `Settings::set` enforces: a value past a maximum is
/// refused, the smallest step and the slowest speed are taken.
#[test]
fn limits_are_the_ones_enforced() {
    let mut s = Settings::new(Chapter::Delayed);
    for spec in SETTINGS.iter().filter(|s| s.min.is_finite()) {
        let beyond = if spec.max.is_finite() {
            spec.max * 2.0 + 1.0
        } else {
            continue;
        };
        assert!(
            s.set(spec.name, &beyond.to_string()).is_err(),
            "{} = {beyond}",
            spec.name
        );
    }
    assert!(s.set("dt", &MIN_DT.to_string()).is_ok());
    assert!(s.set("dt", &(MIN_DT / 2.0).to_string()).is_err());
    assert!(s.set("speed", &MIN_SPEED.to_string()).is_ok());
}
