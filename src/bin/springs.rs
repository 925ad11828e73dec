//! `springs`: the command-line front end of the physics core (see `springs --help`).
//!
//! All the work is in `relativistic_springs::cli`; this file connects it to the process:
//! buffered stdout, one line on stderr for an error, the exit code, and a panic hook that turns
//! an internal bug into one line too (never a backtrace, whatever `RUST_BACKTRACE` says).

use relativistic_springs::cli;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

/// Exit code for an internal error (a bug): distinct from 1 (run failed) and 2 (bad arguments).
const EXIT_INTERNAL: i32 = 70;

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
fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}
