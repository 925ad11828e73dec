//! `springs`: the command-line front end of the physics core (see `springs --help`).
//!
//! All the work is in `relativistic_springs::cli`; this file connects it to the process:
//! buffered stdout, one line on stderr for an error, the exit code, and a panic hook that turns
//! an internal bug into one line too (never a backtrace, whatever `RUST_BACKTRACE` says).

#[cfg(not(target_arch = "wasm32"))]
use relativistic_springs::cli;
#[cfg(not(target_arch = "wasm32"))]
use std::io::{self, BufWriter, Write};
#[cfg(not(target_arch = "wasm32"))]
use std::process::ExitCode;

/// The tool is native only; `wasm-pack test` still compiles every target for wasm32, so there
/// the binary is an empty program.
#[cfg(target_arch = "wasm32")]
fn main() {}

/// Exit code for an internal error (a bug): distinct from 1 (run failed) and 2 (bad arguments).
#[cfg(not(target_arch = "wasm32"))]
const EXIT_INTERNAL: i32 = 70;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> ExitCode {
    std::panic::set_hook(Box::new(|info| {
        let _ = writeln!(
            io::stderr(),
            "springs: internal error (please report): {}",
            one_line(&info.to_string())
        );
        // Exit here so that neither the default hook's backtrace nor an abort message follows.
        std::process::exit(EXIT_INTERNAL);
    }));
    let stdout = io::stdout();
    let mut out = BufWriter::with_capacity(1 << 16, stdout.lock());
    let result = cli::run(std::env::args_os().skip(1), &mut out, &mut io::stderr());
    let result = result.and_then(|()| out.flush().map_err(cli::CliError::from));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // The reader went away (`springs simulate ... | head`): that is not an error.
        Err(e) if e.broken_pipe => ExitCode::SUCCESS,
        Err(e) => {
            let _ = writeln!(io::stderr(), "springs: {e}");
            ExitCode::from(e.code)
        }
    }
}

/// Joins a multi-line panic message into one line.
#[cfg(not(target_arch = "wasm32"))]
fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}
