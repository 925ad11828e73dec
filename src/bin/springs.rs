//! `springs`: the command-line front end of the physics core.

fn main() {
    eprintln!("springs: no commands yet");
    std::process::exit(2);
}
