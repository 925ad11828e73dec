//! Issue 8, point 2: the layers above the core record and advance a run only through the one
//! run type, `experiment::Run`. A file of `cli/`, `figures/` or `web/` that builds a
//! `Simulation` itself is writing a second step/record/stop loop; this finds it.
//!
//! Test modules (`#[cfg(test)]` items) may build what they check, and `web/bench.rs` times the
//! bare stepping in the browser on purpose (as `benches/steps.rs` does natively).

use crate::graph::is_above_core;
use crate::lex::{tokens, Token};

/// The one file above the core allowed to step a `Simulation` of its own, and why.
pub const BARE_STEPPING: [&str; 1] = ["web/bench.rs"];

/// Files above the core (outside test items) that construct a `Simulation`, as
/// "file: builds a Simulation of its own ..." lines.
pub fn own_loops(files: &[(String, String)]) -> Vec<String> {
    let mut out = Vec::new();
    for (file, source) in files {
        if !is_above_core(file) || BARE_STEPPING.contains(&file.as_str()) {
            continue;
        }
        if builds_simulation(&without_test_items(tokens(source))) {
            out.push(format!(
                "{file}: builds a Simulation of its own; record and advance runs with experiment::Run"
            ));
        }
    }
    out
}

/// True when the tokens contain `Simulation::new`.
fn builds_simulation(t: &[Token]) -> bool {
    t.windows(3).any(|w| {
        w[0] == Token::Ident("Simulation".into())
            && w[1] == Token::PathSep
            && w[2] == Token::Ident("new".into())
    })
}

/// The tokens with every item under `#[cfg(test)]` left out (up to its closing brace or `;`).
fn without_test_items(t: Vec<Token>) -> Vec<Token> {
    let attr: Vec<Token> = tokens("#[cfg(test)]");
    let mut out = Vec::new();
    let mut i = 0;
    while i < t.len() {
        if t[i..].starts_with(&attr) {
            i = item_end(&t, i + attr.len());
        } else {
            out.push(t[i].clone());
            i += 1;
        }
    }
    out
}

/// The index after the item starting at `i`: after its first `{ ... }` block (nested braces
/// counted) or its `;`, whichever comes first.
fn item_end(t: &[Token], mut i: usize) -> usize {
    let mut depth = 0usize;
    while i < t.len() {
        match t[i] {
            Token::Punct('{') => depth += 1,
            Token::Punct('}') if depth > 0 => {
                depth -= 1;
                if depth == 0 {
                    return i + 1;
                }
            }
            Token::Punct(';') if depth == 0 => return i + 1,
            _ => {}
        }
        i += 1;
    }
    i
}
