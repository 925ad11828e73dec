//! Steps-per-second benchmark of every model and method (filled in with the core).

fn main() {}
