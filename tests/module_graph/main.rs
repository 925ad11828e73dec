//! The crate's module graph (issue 8, point 4): no import cycle between files, no core module
//! reaching the page (`web`), the command-line tool (`cli`) or the thesis figures (`figures`),
//! and no `#[path]` includes.
//!
//! Every path the code writes is read, not only `use` lines: `crate::`, `super::`, `self::`
//! and paths through a child module, in code and in `use` items, each resolved to the file
//! that defines what it names (a `pub use` re-export is followed to its source, so a module
//! that only re-exports its children is not a dependency of theirs). Comments and strings
//! are not code: a doc link to a module above is not a dependency on it.
#![cfg(not(target_arch = "wasm32"))]

mod graph;
mod lex;
mod own_loops;
mod parse;

use graph::{problems, Graph};
use own_loops::own_loops;
use std::collections::HashMap;
use std::path::Path;

/// A crate given as (path under src/, source) pairs.
fn crate_of(files: &[(&str, &str)]) -> Graph {
    let files: HashMap<String, String> = files
        .iter()
        .map(|(p, s)| (p.to_string(), s.to_string()))
        .collect();
    Graph::load(&|p| files.get(p).cloned())
}

#[test]
fn the_crate_has_no_cycle_no_core_module_above_its_layer_and_no_path_include() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let g = Graph::load(&|p| std::fs::read_to_string(src.join(p)).ok());
    assert!(g.files().len() > 50, "read {} files", g.files().len());
    let found = problems(&g);
    assert!(
        found.is_empty(),
        "module graph problems:\n{}",
        found.join("\n")
    );
}

/// Issue 8, point 2: `springs simulate`, `springs figures` and the page step their runs
/// through `experiment::Run` only (see own_loops.rs).
#[test]
fn the_layers_above_the_core_step_runs_only_through_the_run_type() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let g = Graph::load(&|p| std::fs::read_to_string(src.join(p)).ok());
    let files: Vec<(String, String)> = g
        .files()
        .into_iter()
        .filter_map(|f| Some((f.clone(), std::fs::read_to_string(src.join(&f)).ok()?)))
        .collect();
    let users = ["cli/simulate.rs", "figures/runs.rs", "web/runner.rs"];
    for user in users {
        let (_, source) = files.iter().find(|(f, _)| f == user).expect(user);
        assert!(
            source.contains("Run::new("),
            "{user} records its runs with Run"
        );
    }
    let found = own_loops(&files);
    assert!(found.is_empty(), "{}", found.join("\n"));
}

#[test]
fn a_loop_of_its_own_is_found_outside_test_modules_only() {
    let file = |name: &str, source: &str| (name.to_string(), source.to_string());
    let files = [
        file("cli/simulate.rs", "fn f() { let s = Simulation::new(&p); }"),
        file(
            "web/runner.rs",
            "// Simulation::new in a comment\nfn f() {}\n#[cfg(test)]\nmod tests { fn t() { Simulation::new(&p); } }",
        ),
        file("web/bench.rs", "fn f() { Simulation::new(&p); }"),
        file("simulation.rs", "fn f() { Simulation::new(&p); }"),
        file(
            "figures/runs.rs",
            "#[cfg(test)]\nuse x::y;\nfn g() { crate::simulation::Simulation::new(&p); }",
        ),
    ];
    let found = own_loops(&files);
    assert_eq!(found.len(), 2, "{found:?}");
    assert!(found[0].starts_with("cli/simulate.rs:"), "{found:?}");
    assert!(found[1].starts_with("figures/runs.rs:"), "{found:?}");
}

#[test]
fn a_cycle_through_a_parent_module_is_found() {
    // mod.rs calls into its child and the child uses a type mod.rs defines.
    let g = crate_of(&[
        ("lib.rs", "pub mod cli;"),
        (
            "cli/mod.rs",
            "pub mod run;\npub struct Error;\nfn main() { run::go(); }",
        ),
        ("cli/run.rs", "use super::Error;\npub fn go() {}"),
    ]);
    assert_eq!(
        problems(&g),
        ["import cycle: cli/mod.rs -> cli/run.rs -> cli/mod.rs"]
    );
}

#[test]
fn a_facade_that_only_reexports_is_not_a_dependency_of_its_children() {
    let g = crate_of(&[
        ("lib.rs", "pub mod models;\npub mod sim;\npub use sim::Sim;"),
        ("models/mod.rs", "mod a;\npub use a::A;\npub trait Model {}"),
        (
            "models/a.rs",
            "use super::Model;\npub struct A;\nimpl Model for A {}",
        ),
        (
            "sim.rs",
            "use crate::models::A;\n/// Runs a [`crate::web::View`].\npub struct Sim(A);",
        ),
    ]);
    assert!(problems(&g).is_empty(), "{:?}", problems(&g));
    assert!(
        g.edges["sim.rs"].contains("models/a.rs"),
        "resolved through the re-export"
    );
}

#[test]
fn a_core_module_reaching_the_page_is_found_even_through_code_paths() {
    let g = crate_of(&[
        ("lib.rs", "pub mod web;\npub mod trace;\npub mod sample;"),
        ("web/mod.rs", "pub mod view;"),
        ("web/view.rs", "pub fn draw() {}"),
        ("sample.rs", "pub struct S;"),
        (
            "trace.rs",
            "fn f() { let _ = crate::sample::S; crate::web::view::draw(); }",
        ),
    ]);
    assert_eq!(
        problems(&g),
        ["core module reaches a layer above it: trace.rs -> web/view.rs"]
    );
}

#[test]
fn super_in_an_inline_module_and_a_path_include_are_handled() {
    let g = crate_of(&[
        ("lib.rs", "pub mod web;\npub mod cli;"),
        ("web/mod.rs", "pub mod export;\npub mod widget;"),
        ("web/widget.rs", "pub struct Widget;"),
        (
            "web/export.rs",
            "#[path = \"../cli/csv.rs\"] mod csv;\nmod wasm { use super::super::widget::Widget; }\n\
             #[cfg(test)] mod tests { use super::*; }",
        ),
        ("web/csv.rs", ""),
        ("cli/mod.rs", ""),
    ]);
    assert!(g.edges["web/export.rs"].contains("web/widget.rs"));
    assert_eq!(
        problems(&g),
        ["#[path] include in web/export.rs: make the included code a module of its own"]
    );
}
