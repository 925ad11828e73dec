//! The `springs` command-line tool: `simulate` streams a run as CSV, `figures` writes the thesis's
//! figures. The binary (`src/bin/springs.rs`) only wires stdin/stdout and exit codes to [`run`].
//!
//! Exit codes: 0 success (also when stdout is closed early, e.g. `| head`), 1 a run that failed
//! after starting (the state ran away), 2 invalid arguments. Every error is one line.

pub mod args;
pub mod csv;
pub mod figures_cmd;
pub mod simulate;

use std::ffi::OsString;
use std::fmt;
use std::io::{self, Write};

/// Exit code for invalid arguments (as with most Unix tools).
pub const EXIT_USAGE: u8 = 2;
/// Exit code for a run that failed after it started.
pub const EXIT_FAILURE: u8 = 1;

/// A failure of the tool: the exit code and one line for stderr.
#[derive(Debug)]
pub struct CliError {
    /// Process exit code.
    pub code: u8,
    /// One human-readable line, without the `springs: ` prefix.
    pub message: String,
    /// True when the cause is a closed stdout: the caller should exit quietly.
    pub broken_pipe: bool,
}

impl CliError {
    /// An invalid-argument error (exit code 2).
    pub fn usage(message: impl Into<String>) -> CliError {
        CliError {
            code: EXIT_USAGE,
            message: one_line(message.into()),
            broken_pipe: false,
        }
    }

    /// A failure after the arguments were accepted (exit code 1).
    pub fn failure(message: impl Into<String>) -> CliError {
        CliError {
            code: EXIT_FAILURE,
            message: one_line(message.into()),
            broken_pipe: false,
        }
    }
}

/// Keeps a message to one line, whatever a lower layer put in it.
fn one_line(s: String) -> String {
    if s.contains('\n') {
        s.split_whitespace().collect::<Vec<_>>().join(" ")
    } else {
        s
    }
}

impl From<io::Error> for CliError {
    fn from(e: io::Error) -> CliError {
        let broken_pipe = e.kind() == io::ErrorKind::BrokenPipe;
        CliError {
            code: EXIT_FAILURE,
            message: one_line(format!("writing the output failed: {e}")),
            broken_pipe,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for CliError {}

/// The top-level usage text.
pub fn usage() -> String {
    format!(
        "springs {} — the relativistic harmonic oscillator from the command line\n\
         (after D. P. Clark, Relativistic Springs, Reed College 2011)\n\n\
         Usage:\n  springs simulate --model MODEL --a A --dt DT --tau T [options]   CSV on stdout\n  \
         springs figures --out DIR                                          the thesis figures\n  \
         springs --help | springs COMMAND --help | springs --version\n\n\
         Exit codes: 0 success, 1 a run failed after starting, 2 invalid arguments.\n",
        env!("CARGO_PKG_VERSION")
    )
}

/// Runs the tool on `args` (without the program name), writing results to `out` and
/// informative notes (not errors) to `note`.
pub fn run(
    args: impl IntoIterator<Item = OsString>,
    out: &mut dyn Write,
    note: &mut dyn Write,
) -> Result<(), CliError> {
    let args = args::to_strings(args)?;
    let Some((command, rest)) = args.split_first() else {
        return Err(CliError::usage(
            "missing command: use `springs simulate ...` or `springs figures --out DIR` \
             (`springs --help` for more)",
        ));
    };
    match command.as_str() {
        "simulate" => simulate::main(rest, out, note),
        "figures" => figures_cmd::main(rest, out),
        "--help" | "-h" | "help" => Ok(out.write_all(usage().as_bytes())?),
        "--version" | "-V" => Ok(writeln!(out, "springs {}", env!("CARGO_PKG_VERSION"))?),
        other => Err(CliError::usage(format!(
            "unknown command '{other}' (allowed: simulate, figures, --help, --version)"
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run_words(s: &str) -> (Result<(), CliError>, String) {
        let mut out = Vec::new();
        let r = run(
            s.split_whitespace().map(OsString::from),
            &mut out,
            &mut io::sink(),
        );
        (r, String::from_utf8_lossy(&out).into_owned())
    }

    #[test]
    fn help_and_unknown_commands() {
        let (r, text) = run_words("--help");
        assert!(r.is_ok());
        assert!(text.contains("springs simulate"));
        let (r, _) = run_words("simulat");
        let e = r.unwrap_err();
        assert_eq!(e.code, EXIT_USAGE);
        assert!(e.message.starts_with("unknown command 'simulat'"));
        let (r, _) = run_words("");
        assert!(r.unwrap_err().message.starts_with("missing command"));
    }

    #[test]
    fn messages_stay_on_one_line() {
        let e = CliError::failure("two\nlines");
        assert_eq!(e.message, "two lines");
    }
}
