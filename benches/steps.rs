//! The native benchmark (`cargo bench --bench steps`, i.e. `make bench`): steps per second for
//! every model and method, work against error for the thesis schemes and the accurate one on
//! the delayed and combined models, and peak memory over 10^7 steps. One thread, release build.
//!
//! A plain bench binary (harness = false): each measurement is the best of a few repeats, so a
//! neighbour process on the shared machine slows a repeat, not the result. Pass `quick` as an
//! argument (`cargo bench --bench steps -- quick`) for a short smoke run, `chain` for the chain's
//! table alone.

use relativistic_springs::models::chain::Chain;
use relativistic_springs::{Method, Model, Params, Simulation, Stiffness};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// One benchmark case: a model, a method and the workload it runs.
struct Case {
    model: Model,
    stiffness: Stiffness,
    method: Method,
    a: f64,
    dt: f64,
    steps: u64,
    /// Rest length L (model R for delayed/combined; the chain's length).
    length: f64,
    /// The chain's beads.
    beads: Option<usize>,
}

impl Case {
    fn params(&self) -> Params {
        Params {
            model: self.model,
            stiffness: self.stiffness,
            a: self.a,
            dt: self.dt,
            method: self.method,
            length: self.length,
            beads: self.beads,
            ..Params::default()
        }
    }

    fn name(&self) -> String {
        let stiff = match self.stiffness {
            Stiffness::Plain => "",
            Stiffness::RestFrame => "+rest-frame",
        };
        let body = match (self.beads, self.length) {
            (Some(n), l) => format!(" L={l} N={n}"),
            (None, l) if l > 0.0 => format!(" L={l}"),
            _ => String::new(),
        };
        format!("{}{stiff}{body}", self.model)
    }
}

/// The workloads: the one-mass models at a = 1 over 10^6 steps; the two-mass ones on the
/// thesis's own figure runs (2.2a: a = 0.001, dt = 0.005, 35 000 steps; 3.2: a = 0.5,
/// dt = 0.001, 30 000 steps), which every method completes. Beyond the thesis: the delayed model
/// with rest length L = 0.5 (model R) from a = 1e-4 to tau = 25 at dt = 0.001, and the chain at
/// L = 1, N = 256, a = 0.01 with dt = 0.001 (a quarter of its stability limit 0.00389) over
/// 10^6 steps.
fn cases(quick: bool) -> Vec<Case> {
    let scale = if quick { 10 } else { 1 };
    let mut out = Vec::new();
    for &model in Model::ALL {
        let (a, dt, steps) = match model {
            Model::Classical | Model::Relativistic => (1.0, 0.001, 1_000_000 / scale),
            // Fig. 2.2 (a): the thesis scheme stays below light speed over the whole run.
            Model::Delayed => (0.001, 0.005, 35_000),
            Model::Combined => (0.5, 0.001, 30_000),
            Model::Chain => (0.01, 0.001, 1_000_000 / scale),
        };
        let (length, beads) = match model {
            Model::Chain => (1.0, Some(256)),
            _ => (0.0, None),
        };
        let stiffnesses: &[Stiffness] = if model.is_relativistic() {
            &[Stiffness::Plain, Stiffness::RestFrame]
        } else {
            &[Stiffness::Plain]
        };
        for &stiffness in stiffnesses {
            for &method in Method::ALL {
                let case = Case {
                    model,
                    stiffness,
                    method,
                    a,
                    dt,
                    steps,
                    length,
                    beads,
                };
                if case.params().validate().is_ok() {
                    out.push(case);
                }
            }
        }
    }
    // Model R grows like exp(0.209 tau) at L = 0.5: from a = 1e-4 it stays below 0.02 (and far
    // below light speed) up to tau = 25.
    out.push(Case {
        model: Model::Delayed,
        stiffness: Stiffness::Plain,
        method: Method::Accurate,
        a: 1e-4,
        dt: 0.001,
        steps: 25_000,
        length: 0.5,
        beads: None,
    });
    out
}

/// CPU time this thread has run, from /proc/thread-self/schedstat (Linux). On a shared
/// machine it excludes the time other processes held the core; its granularity can be a
/// scheduler tick (4 ms here), so it is only read over long stretches.
fn thread_cpu_time() -> Option<Duration> {
    let stat = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: u64 = stat.split_whitespace().next()?.parse().ok()?;
    Some(Duration::from_nanos(ns))
}

/// Repeated runs of one workload: how many, their total thread CPU time, their best wall time.
struct Measured {
    runs: u32,
    cpu_total: Option<Duration>,
    best_wall: Duration,
}

impl Measured {
    /// Steps per second of CPU time (over all runs) and of wall time (best run).
    fn rates(&self, steps: u64) -> (Option<f64>, f64) {
        let total = steps as f64 * f64::from(self.runs);
        let cpu = self
            .cpu_total
            .filter(|d| !d.is_zero())
            .map(|d| total / d.as_secs_f64());
        (cpu, steps as f64 / self.best_wall.as_secs_f64().max(1e-9))
    }

    /// Mean CPU time of one run (best wall time if CPU time is unavailable).
    fn per_run(&self) -> Duration {
        self.cpu_total
            .filter(|d| !d.is_zero())
            .map_or(self.best_wall, |d| d / self.runs)
    }
}

/// Repeats `run` (which times its own stepping and returns the wall time) until `budget` of
/// wall time is spent and at least 3 runs are done.
fn measure(
    budget: Duration,
    mut run: impl FnMut() -> Result<Duration, String>,
) -> Result<Measured, String> {
    let cpu0 = thread_cpu_time();
    let (mut runs, mut spent, mut best_wall) = (0, Duration::ZERO, Duration::MAX);
    while runs < 3 || spent < budget {
        let wall = run()?;
        best_wall = best_wall.min(wall);
        spent += wall;
        runs += 1;
    }
    let cpu_total = thread_cpu_time()
        .zip(cpu0)
        .map(|(b, a)| b.saturating_sub(a));
    Ok(Measured {
        runs,
        cpu_total,
        best_wall,
    })
}

/// Steps a fresh simulation `steps` times; returns the wall time of the stepping alone.
fn run_steps(p: &Params, steps: u64) -> Result<Duration, String> {
    Ok(run_workload(p, steps)?.0)
}

/// The steps one run of a workload takes: `steps` fixed steps, or for the two-mass adaptive
/// method as many as it needs to cover the same time, steps x dt (a fixed count of adaptive
/// steps would run far past the fixed runs, to wherever the growing motion stops it).
fn run_workload(p: &Params, steps: u64) -> Result<(Duration, u64), String> {
    let mut sim = Simulation::new(p).map_err(|e| e.to_string())?;
    let adaptive = p.method == Method::Adaptive && p.is_two_mass();
    let start = Instant::now();
    if adaptive {
        let end = steps as f64 * p.dt;
        while sim.tau() < end {
            sim.step().map_err(|e| e.to_string())?;
        }
    } else {
        sim.advance(steps).map_err(|e| e.to_string())?;
    }
    let wall = start.elapsed();
    black_box(sim.sample());
    Ok((wall, sim.steps()))
}

fn print_throughput(quick: bool) {
    let budget = Duration::from_millis(if quick { 50 } else { 700 });
    println!("## Steps per second, one thread (CPU: mean thread CPU time over the repeats; wall: best repeat)\n");
    println!("| model | method | resolves to | a | dt | steps/run | M steps/s (CPU) | M steps/s (wall) |");
    println!("|---|---|---|---|---|---|---|---|");
    for case in cases(quick) {
        let resolved = case
            .params()
            .resolved_method()
            .map(|m| m.to_string())
            .unwrap_or_default();
        // Adaptive two-mass rows cover the fixed rows' time: their own step count.
        let steps = run_workload(&case.params(), case.steps).map_or(case.steps, |r| r.1);
        let measured = measure(budget, || run_steps(&case.params(), case.steps));
        let rate = match measured.map(|m| m.rates(steps)) {
            Ok((cpu, wall)) => format!(
                "{} | {:.2}",
                cpu.map_or("-".into(), |r| format!("{:.2}", r / 1e6)),
                wall / 1e6
            ),
            Err(e) => format!("failed: {e} | -"),
        };
        println!(
            "| {} | {} | {resolved} | {} | {} | {} | {rate} |",
            case.name(),
            case.method,
            case.a,
            case.dt,
            steps
        );
    }
    println!();
}

/// x1 at time `tau` of a run with step `dt` (tau/dt must be whole), and the CPU time of one
/// run (measured over repeats for at least `budget`).
fn x1_at(
    base: &Params,
    dt: f64,
    method: Method,
    tau: f64,
    budget: Duration,
) -> Result<(f64, Duration), String> {
    let p = Params {
        dt,
        method,
        ..base.clone()
    };
    let steps = (tau / dt).round() as u64;
    let mut sim = Simulation::new(&p).map_err(|e| e.to_string())?;
    sim.advance(steps).map_err(|e| e.to_string())?;
    let measured = measure(budget, || run_steps(&p, steps))?;
    Ok((sim.sample().x1, measured.per_run()))
}

/// Work against error on one model: the thesis scheme and the accurate one at halving dt,
/// against a converged accurate run at dt = 1e-4 (its own error estimated against 2e-4).
fn print_work_error(title: &str, base: &Params, tau: f64, quick: bool) {
    let once = Duration::ZERO;
    let reference = x1_at(base, 1e-4, Method::Accurate, tau, once);
    let check = x1_at(base, 2e-4, Method::Accurate, tau, once);
    let (Ok((x_ref, _)), Ok((x_chk, _))) = (reference, check) else {
        println!("{title}: the reference run failed\n");
        return;
    };
    println!("### {title}, x1 at tau = {tau}\n");
    println!(
        "Reference: accurate method, dt = 1e-4, x1 = {x_ref:.15}; \
         |x1(dt = 2e-4) - x1(dt = 1e-4)| = {:.1e}.\n",
        (x_chk - x_ref).abs()
    );
    println!("| method | dt | steps | CPU time (ms) | error abs(x1 - x1_ref) |");
    println!("|---|---|---|---|---|");
    let budget = Duration::from_millis(if quick { 20 } else { 300 });
    let dts: &[f64] = if quick {
        &[0.02, 0.01]
    } else {
        &[0.02, 0.01, 0.005, 0.0025, 0.00125, 0.000625]
    };
    for method in [Method::Thesis, Method::Accurate] {
        for &dt in dts {
            let line = match x1_at(base, dt, method, tau, budget) {
                Ok((x, t)) => format!("{:.3} | {:.2e}", t.as_secs_f64() * 1e3, (x - x_ref).abs()),
                Err(e) => format!("- | failed: {e}"),
            };
            println!("| {method} | {dt} | {} | {line} |", (tau / dt).round());
        }
    }
    println!();
}

/// Peak resident memory (VmHWM) in kB, from /proc/self/status (Linux only).
fn peak_rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Peak RSS before a run and after 10^6 and 10^7 steps (or `total`), with the largest |x1|
/// and the retarded lag tau - r1 at the end: the history a two-mass run must keep spans the lag.
fn print_memory_row(name: &str, p: &Params, total: u64) {
    let Ok(mut sim) = Simulation::new(p) else {
        println!("| {name} | invalid parameters | | | | |");
        return;
    };
    let before = peak_rss_kb().unwrap_or(0);
    let (mut done, mut max_x, mut marks) = (0, 0.0f64, Vec::new());
    while done < total {
        let chunk = 100_000.min(total - done);
        if let Err(e) = sim.advance(chunk) {
            marks.push(format!("stopped at {done} steps: {e}"));
            break;
        }
        done += chunk;
        max_x = max_x.max(sim.sample().x1.abs());
        if done == 1_000_000 || done == total {
            marks.push(format!("{}", peak_rss_kb().unwrap_or(0)));
        }
    }
    let s = sim.sample();
    println!(
        "| {name} | {before} | {} | {:.3e} | {max_x:.4} | {:.4} |",
        marks.join(" → "),
        s.tau,
        s.tau - s.r1
    );
}

fn print_memory(quick: bool) {
    let total = if quick { 1_000_000 } else { 10_000_000 };
    println!("## Peak memory (VmHWM, kB) over {total} steps\n");
    println!("| run | before | after 10^6 → 10^7 steps | tau at end | max abs(x1) | lag tau - r1 at end |");
    println!("|---|---|---|---|---|---|");
    let run = |model, stiffness, method, a, dt| Params {
        model,
        stiffness,
        method,
        a,
        dt,
        ..Params::default()
    };
    let plain = Stiffness::Plain;
    print_memory_row(
        "relativistic, accurate, a = 1, dt = 0.001",
        &run(Model::Relativistic, plain, Method::Accurate, 1.0, 0.001),
        total,
    );
    print_memory_row(
        "delayed, accurate, a = 1e-4, dt = 0.001",
        &run(Model::Delayed, plain, Method::Accurate, 1e-4, 0.001),
        total,
    );
    print_memory_row(
        "delayed, thesis, a = 1e-4, dt = 0.001",
        &run(Model::Delayed, plain, Method::Thesis, 1e-4, 0.001),
        total,
    );
    print_memory_row(
        "combined, accurate, a = 1e-4, dt = 0.001",
        &run(Model::Combined, plain, Method::Accurate, 1e-4, 0.001),
        total,
    );
    print_memory_row(
        "combined, thesis, a = 1e-4, dt = 0.001",
        &run(Model::Combined, plain, Method::Thesis, 1e-4, 0.001),
        total,
    );
    print_memory_row(
        "combined, accurate, a = 0.5, dt = 0.001",
        &run(Model::Combined, plain, Method::Accurate, 0.5, 0.001),
        total,
    );
    println!();
}

/// The chain (model C) against its number of beads: L = 1, a = 0.01, dt a quarter of each
/// chain's stability limit, through `Simulation` (so the events are watched every step).
fn print_chain(quick: bool) {
    let budget = Duration::from_millis(if quick { 50 } else { 700 });
    println!("## The chain against its number of beads (L = 1, a = 0.01, dt = limit / 4)\n");
    println!(
        "| beads N | dt | steps/run | M steps/s (CPU) | M steps/s (wall) | M point-steps/s (CPU) |"
    );
    println!("|---|---|---|---|---|---|");
    for beads in [16, 64, 256, 1024] {
        let chain = Chain { length: 1.0, beads };
        let dt = 0.25 * chain.stability_limit();
        let steps = match (quick, beads) {
            (true, _) => 20_000,
            (false, 1024) => 250_000,
            _ => 1_000_000,
        };
        let p = Params {
            model: Model::Chain,
            length: 1.0,
            beads: Some(beads),
            a: 0.01,
            dt,
            ..Params::default()
        };
        let row = match measure(budget, || run_steps(&p, steps)).map(|m| m.rates(steps)) {
            Ok((cpu, wall)) => {
                let per_point = cpu.map_or("-".into(), |r| {
                    format!("{:.0}", r * (beads + 2) as f64 / 1e6)
                });
                let cpu = cpu.map_or("-".into(), |r| format!("{:.2}", r / 1e6));
                format!("{cpu} | {:.2} | {per_point}", wall / 1e6)
            }
            Err(e) => format!("failed: {e} | - | -"),
        };
        println!("| {beads} | {dt:.3e} | {steps} | {row} |");
    }
    println!();
}

fn main() {
    // `cargo bench` passes `--bench`; anything else we ignore except `quick` and `chain` (only
    // the chain's table).
    let quick = std::env::args().any(|a| a == "quick");
    println!(
        "# springs native benchmark{}\n",
        if quick { " (quick)" } else { "" }
    );
    if std::env::args().any(|a| a == "chain") {
        print_chain(quick);
        return;
    }
    print_throughput(quick);
    print_chain(quick);
    println!("## Work against error\n");
    let base = |model, a| Params {
        model,
        a,
        ..Params::default()
    };
    print_work_error(
        "Delayed model, a = 0.01",
        &base(Model::Delayed, 0.01),
        50.0,
        quick,
    );
    print_work_error(
        "Combined model, a = 0.5",
        &base(Model::Combined, 0.5),
        20.0,
        quick,
    );
    print_memory(quick);
}
