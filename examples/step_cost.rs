//! The per-step cost of one workload, for comparing two commits of the core (BENCHMARKS.md,
//! "Against d8549e2"): `cargo run --release --example step_cost -- MODEL METHOD REPS` runs REPS
//! fresh simulations of a fixed number of steps and prints the rate. It uses only the API that
//! d8549e2 already had, so the same file builds at both ends of the comparison, and its runs are
//! deterministic, so `valgrind --tool=cachegrind` counts the same instructions every time.

use relativistic_springs::{Method, Model, Params, Simulation};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: step_cost classical|relativistic|delayed|combined leapfrog|rk4|thesis REPS";
    let [model, method, reps] = args.as_slice() else {
        eprintln!("{usage}");
        std::process::exit(2);
    };
    let model = match model.as_str() {
        "classical" => Model::Classical,
        "relativistic" => Model::Relativistic,
        "delayed" => Model::Delayed,
        "combined" => Model::Combined,
        _ => {
            eprintln!("{usage}");
            std::process::exit(2);
        }
    };
    let method = match method.as_str() {
        "thesis" => Method::Thesis,
        "rk4" => Method::Rk4,
        "leapfrog" => Method::Leapfrog,
        _ => {
            eprintln!("{usage}");
            std::process::exit(2);
        }
    };
    let Ok(reps) = reps.parse::<u32>() else {
        eprintln!("{usage} (REPS a whole number)");
        std::process::exit(2);
    };
    // The workloads of `make bench`: figure 2.2 (a), figure 3.2, one-mass at a = 1.
    let (a, dt, steps): (f64, f64, u64) = match model {
        Model::Delayed => (0.001, 0.005, 35_000),
        Model::Combined => (0.5, 0.001, 30_000),
        _ => (1.0, 0.001, 1_000_000),
    };
    let params = Params {
        model,
        method,
        a,
        dt,
        ..Params::default()
    };
    let start = std::time::Instant::now();
    for _ in 0..reps {
        let mut sim = match Simulation::new(&params) {
            Ok(sim) => sim,
            Err(e) => {
                eprintln!("step_cost: {e}");
                std::process::exit(2);
            }
        };
        if let Err(e) = sim.advance(steps) {
            eprintln!("step_cost: {e}");
            std::process::exit(1);
        }
        std::hint::black_box(sim.sample());
    }
    let seconds = start.elapsed().as_secs_f64();
    println!(
        "{:.2} M steps/s",
        (steps as f64 * f64::from(reps)) / seconds / 1e6
    );
}
