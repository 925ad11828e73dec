//! The chain's shape over a run, for the scene: the trace records only the two masses, so the
//! scene would have nothing to draw the spring's coils from at a past cursor. A run of the chain
//! keeps, besides its trace, the displacements of a few evenly spaced points of the chain (the
//! two masses and up to [`SHAPE_POINTS`] − 2 beads between them) at times [`ShapeLog::spacing`]
//! apart, thinned like the trace (every other shape, twice the spacing) when [`MAX_SHAPES`] are
//! kept, and its newest shape always. Plain numbers, no browser: tested natively.

use crate::experiment::Run;

/// Points of the chain kept per shape, the two masses included: enough for the coil's turns
/// to bunch and spread visibly, few enough to copy on every chunk of steps.
pub const SHAPE_POINTS: usize = 33;
/// Shapes kept before the log thins itself (33 points each: about 1 MB of numbers).
pub const MAX_SHAPES: usize = 4096;
/// Time between kept shapes at the start: a frame at the default speed covers about 0.03.
const FIRST_SPACING: f64 = 0.01;

/// One shape: the displacements of the sampled points (mass 1 first, mass 2 last).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shape<'a> {
    /// The time of the shape.
    pub tau: f64,
    /// Displacement of each sampled point, in the order of [`ShapeLog::fractions`].
    pub x: &'a [f64],
    /// The largest departure from a uniform stretch ([`departure`]) of any shape the run has
    /// taken up to this one: what the scene's magnification is chosen from, so that it stays
    /// put while the wave runs to and fro instead of jumping with each frame's shape.
    pub largest: f64,
}

/// The chain's shapes over one run.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeLog {
    /// Which of the chain's points are sampled (0 = mass 1, N + 1 = mass 2).
    indices: Vec<usize>,
    /// N + 1: a point's index over it is its fraction of the way from mass 1 to mass 2.
    segments: usize,
    /// Times of the kept shapes, increasing.
    taus: Vec<f64>,
    /// The kept shapes' displacements, one row of `indices.len()` per time.
    rows: Vec<f64>,
    /// The largest departure of any shape taken up to each kept one.
    largest: Vec<f64>,
    /// Time between kept shapes.
    spacing: f64,
    /// Steps per chunk of advancing (about `spacing`).
    chunk: u64,
    /// The newest shape, kept whatever the spacing, and the largest departure up to it.
    latest_tau: f64,
    latest: Vec<f64>,
    latest_largest: f64,
}

impl ShapeLog {
    /// The log of `run`, if it is a chain, with its release as the first shape.
    pub fn of(run: &Run) -> Option<ShapeLog> {
        let x = run.simulation().chain_positions()?;
        let points = x.len();
        let wanted = SHAPE_POINTS.min(points);
        let last = points - 1;
        let indices: Vec<usize> = (0..wanted)
            .map(|k| (k * last + (wanted - 1) / 2) / (wanted - 1).max(1))
            .collect();
        let dt = run.params().dt;
        let mut log = ShapeLog {
            segments: last,
            taus: Vec::new(),
            rows: Vec::new(),
            largest: Vec::new(),
            spacing: FIRST_SPACING.max(dt),
            chunk: 1,
            latest_tau: f64::NEG_INFINITY,
            latest: Vec::new(),
            latest_largest: 0.0,
            indices,
        };
        log.chunk = log.chunk_for(dt);
        log.observe(run);
        Some(log)
    }

    fn chunk_for(&self, dt: f64) -> u64 {
        ((self.spacing / dt).round() as u64).max(1)
    }

    /// Time between kept shapes now.
    pub fn spacing(&self) -> f64 {
        self.spacing
    }

    /// Shapes kept.
    pub fn len(&self) -> usize {
        self.taus.len()
    }

    /// True when nothing is kept (never, after [`ShapeLog::of`]).
    pub fn is_empty(&self) -> bool {
        self.taus.is_empty()
    }

    /// Each sampled point's fraction of the way from mass 1 (0) to mass 2 (1) along the chain.
    pub fn fractions(&self) -> impl Iterator<Item = f64> + '_ {
        let n = self.segments.max(1) as f64;
        self.indices.iter().map(move |&j| j as f64 / n)
    }

    /// Takes the run's shape now: always as the newest, and kept when `spacing` has passed
    /// since the last kept one (thinning first when the log is full).
    pub fn observe(&mut self, run: &Run) {
        let Some(x) = run.simulation().chain_positions() else {
            return;
        };
        let tau = run.tau();
        self.latest.clear();
        self.latest.extend(self.indices.iter().map(|&j| x[j]));
        self.latest_tau = tau;
        let now = departure(self.fractions(), &self.latest);
        self.latest_largest = self.latest_largest.max(now);
        // A billionth of a step of slack: n chunks of dt reach n dt give or take rounding.
        let due = self
            .taus
            .last()
            .is_none_or(|&t| tau >= t + self.spacing - 1e-9 * run.params().dt);
        if !due {
            return;
        }
        if self.taus.len() >= MAX_SHAPES {
            self.thin(run.params().dt);
        }
        self.taus.push(tau);
        self.rows.extend_from_slice(&self.latest);
        self.largest.push(self.latest_largest);
    }

    /// Keeps every other shape (the release among them) and doubles the spacing.
    fn thin(&mut self, dt: f64) {
        let width = self.indices.len();
        let kept: Vec<usize> = (0..self.taus.len()).step_by(2).collect();
        self.taus = kept.iter().map(|&i| self.taus[i]).collect();
        self.rows = kept
            .iter()
            .flat_map(|&i| self.rows[i * width..(i + 1) * width].iter().copied())
            .collect();
        self.largest = kept.iter().map(|&i| self.largest[i]).collect();
        self.spacing *= 2.0;
        self.chunk = self.chunk_for(dt);
    }

    /// The shape to draw at `tau`: the newest if `tau` is at or past it, else the last kept
    /// at or before `tau` (the release before any).
    pub fn at(&self, tau: f64) -> Option<Shape<'_>> {
        if tau >= self.latest_tau && !self.latest.is_empty() {
            return Some(Shape {
                tau: self.latest_tau,
                x: &self.latest,
                largest: self.latest_largest,
            });
        }
        let i = self.taus.partition_point(|&t| t <= tau).saturating_sub(1);
        let width = self.indices.len();
        let x = self.rows.get(i * width..(i + 1) * width)?;
        Some(Shape {
            tau: *self.taus.get(i)?,
            x,
            largest: *self.largest.get(i)?,
        })
    }

    /// Advances `run` by up to `steps` steps in chunks, taking its shape after each. Returns
    /// the steps taken.
    pub fn advance(&mut self, run: &mut Run, steps: u64) -> u64 {
        let mut taken = 0;
        while taken < steps {
            let want = self.chunk.min(steps - taken);
            let got = run.advance(want);
            taken += got;
            self.observe(run);
            if got < want {
                break;
            }
        }
        taken
    }

    /// Advances `run` until its time reaches `tau`, at most `max_steps` steps, in chunks,
    /// taking its shape after each (see [`Run::advance_until`]). Returns the steps taken.
    pub fn advance_until(&mut self, run: &mut Run, tau: f64, max_steps: u64) -> u64 {
        let mut taken = 0;
        while taken < max_steps {
            let got = run.advance_until(tau, self.chunk.min(max_steps - taken));
            taken += got;
            if got == 0 {
                break;
            }
            self.observe(run);
        }
        taken
    }
}

/// The largest departure of the sampled displacements `x` (at `fractions` of the way from
/// mass 1 to mass 2, masses first and last) from the uniform stretch between the masses.
pub fn departure(fractions: impl Iterator<Item = f64>, x: &[f64]) -> f64 {
    let (Some(&x1), Some(&x2)) = (x.first(), x.last()) else {
        return 0.0;
    };
    fractions
        .zip(x)
        .map(|(f, y)| (y - (x1 + f * (x2 - x1))).abs())
        .fold(0.0_f64, f64::max)
}

/// How much the scene magnifies the beads' departure from a uniform stretch, so that the
/// coils' bunching shows: a compression wave strains the chain by about v/c (1 % after a kick
/// of 0.01), a tenth of a pixel on a track that shows the whole spring. A departure of
/// `largest` (see [`departure`]) is drawn as about a third of the spacing of `points` sampled
/// points on a chain of rest length `length`; the factor is rounded down to 1, 2 or 5 times a
/// power of ten (so it changes in steps), at least 1 (never shrunk) and at most 10⁴.
pub fn gain_for(largest: f64, points: usize, length: f64) -> f64 {
    let spacing = length / (points.max(2) - 1) as f64;
    let wanted = spacing / 3.0 / largest;
    if !(wanted.is_finite() && wanted > 1.0) {
        return 1.0;
    }
    let wanted = wanted.min(1e4);
    let power = 10f64.powi(wanted.log10().floor() as i32);
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * power)
        .find(|&g| g <= wanted)
        .unwrap_or(power)
        .max(1.0)
}

/// Where the scene draws the sampled points of `x`: the uniform stretch between the masses
/// plus `gain` times each point's departure from it (the masses themselves as they are).
pub fn magnified(fractions: &[f64], x: &[f64], gain: f64) -> Vec<f64> {
    let (Some(&x1), Some(&x2)) = (x.first(), x.last()) else {
        return Vec::new();
    };
    fractions
        .iter()
        .zip(x)
        .map(|(f, y)| {
            let uniform = x1 + f * (x2 - x1);
            uniform + gain * (y - uniform)
        })
        .collect()
}

/// Advances `run` by `steps`, through its shape log if it has one.
pub fn advance(run: &mut Run, shape: Option<&mut ShapeLog>, steps: u64) -> u64 {
    match shape {
        Some(log) => log.advance(run, steps),
        None => run.advance(steps),
    }
}

/// Advances `run` to `tau` (at most `max_steps`), through its shape log if it has one.
pub fn advance_until(run: &mut Run, shape: Option<&mut ShapeLog>, tau: f64, max: u64) -> u64 {
    match shape {
        Some(log) => log.advance_until(run, tau, max),
        None => run.advance_until(tau, max),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::{Recording, RunSpec};
    use crate::params::{Model, Params};

    fn chain_run(beads: usize, v1: f64) -> Run {
        let params = Params {
            model: Model::Chain,
            a: if v1 == 0.0 { 0.01 } else { 0.0 },
            x2: (v1 != 0.0).then_some(0.0),
            v1,
            length: 1.0,
            beads: Some(beads),
            dt: 0.002,
            ..Params::default()
        };
        Run::new(RunSpec::new(params, "c"), Recording::bounded(1 << 12)).expect("valid")
    }

    /// A departure of 1e-4 at the middle of a chain of length 1 sampled at 33 points (spacing
    /// 1/32): wanted 1/96 / 1e-4 = 104, rounded down to 100; the magnified middle is then 100
    /// times as far from the uniform stretch, the masses where they are; a uniform stretch
    /// is not magnified, nor is a wild one shrunk.
    #[test]
    fn the_bunching_gain_makes_a_small_wave_visible_in_round_steps() {
        let f: Vec<f64> = (0..33).map(|k| f64::from(k) / 32.0).collect();
        let gain = |x: &[f64]| gain_for(departure(f.iter().copied(), x), x.len(), 1.0);
        let uniform: Vec<f64> = f.iter().map(|f| 0.01 - 0.02 * f).collect();
        assert_eq!(departure(f.iter().copied(), &uniform), 0.0);
        assert_eq!(gain(&uniform), 1.0);
        let mut bent = uniform.clone();
        bent[16] += 1e-4;
        assert!((departure(f.iter().copied(), &bent) - 1e-4).abs() < 1e-15);
        assert_eq!(gain(&bent), 100.0);
        let drawn = magnified(&f, &bent, gain(&bent));
        assert!(
            (drawn[16] - uniform[16] - 1e-2).abs() < 1e-12,
            "{}",
            drawn[16]
        );
        assert_eq!((drawn[0], drawn[32]), (bent[0], bent[32]));
        bent[16] -= 6e-4; // 5e-4 the other way: 1/96 / 5e-4 = 20.8, rounded down to 20
        assert_eq!(gain(&bent), 20.0);
        bent[16] += 0.5;
        assert_eq!(gain(&bent), 1.0, "never shrunk");
        assert_eq!(departure(f.iter().copied(), &[]), 0.0);
        assert_eq!(gain_for(0.0, 33, 1.0), 1.0, "nothing to magnify");
        assert_eq!(gain_for(1e-12, 33, 1.0), 1e4, "at most 10^4");
    }

    /// The magnification is chosen from the largest departure so far, not the shape's own: it
    /// only ever steps down while the wave runs to and fro (it jumped between 20, 50, 100 and
    /// 500 from one frame to the next when each shape chose its own), and a past cursor shows
    /// the largest departure up to its shape.
    #[test]
    fn the_largest_departure_so_far_only_grows_and_is_kept_with_each_shape() {
        let mut run = chain_run(256, 0.01);
        let mut log = ShapeLog::of(&run).expect("a chain");
        let f: Vec<f64> = log.fractions().collect();
        let (mut before, mut own_changes, mut kept_changes) = (0.0, 0, 0);
        let (mut own_before, mut gain_before) = (0.0, 0.0);
        for _ in 0..400 {
            log.advance(&mut run, 5); // 0.01 a frame
            let shape = log.at(run.tau()).expect("newest");
            let own = departure(f.iter().copied(), shape.x);
            assert!(
                shape.largest >= before && shape.largest >= own,
                "{} < {before} or {own}",
                shape.largest
            );
            before = shape.largest;
            let own_gain = gain_for(own, f.len(), 1.0);
            let gain = gain_for(shape.largest, f.len(), 1.0);
            assert!(
                gain_before == 0.0 || gain <= gain_before,
                "{gain} after {gain_before}"
            );
            own_changes += usize::from(own_before != 0.0 && own_gain != own_before);
            kept_changes += usize::from(gain_before != 0.0 && gain != gain_before);
            (own_before, gain_before) = (own_gain, gain);
        }
        assert!(
            own_changes > 2 * kept_changes,
            "{own_changes} vs {kept_changes}"
        );
        // At a past cursor: the largest up to the shape kept there, which is at most now's.
        let past = log.at(1.0).expect("kept");
        assert!(
            past.largest > 0.0 && past.largest <= before,
            "{} vs {before}",
            past.largest
        );
        let release = log.at(0.0).expect("release");
        assert_eq!(
            release.largest, 0.0,
            "a uniform stretch at release: the kick comes at tau = 0"
        );
    }

    #[test]
    fn the_sampled_points_run_evenly_from_mass_one_to_mass_two() {
        let run = chain_run(256, 0.0);
        let log = ShapeLog::of(&run).expect("a chain");
        let f: Vec<f64> = log.fractions().collect();
        assert_eq!(f.len(), SHAPE_POINTS);
        assert_eq!((f[0], f[SHAPE_POINTS - 1]), (0.0, 1.0));
        assert!(f
            .windows(2)
            .all(|w| (w[1] - w[0] - 1.0 / 32.0).abs() < 1.0 / 257.0));
        // Released uniformly stretched from 0.01 to -0.01: each point at its share of it.
        let shape = log.at(0.0).expect("the release");
        for (x, f) in shape.x.iter().zip(&f) {
            assert!((x - (0.01 - 0.02 * f)).abs() < 1e-15, "{x} at {f}");
        }
        // Fewer beads than points: every point of the chain.
        let few = ShapeLog::of(&chain_run(5, 0.0)).expect("a chain");
        assert_eq!(few.fractions().count(), 7);
        assert!(ShapeLog::of(
            &Run::new(RunSpec::new(Params::default(), "one mass"), Recording::OFF).expect("valid")
        )
        .is_none());
    }

    /// The shape kept at a past time is the chain's own there: against a second run of the
    /// same chain stopped at that time. After a kick the front has not reached the middle
    /// at tau = 0.4 (it moves at light speed, 1), and mass 1 has moved.
    #[test]
    fn a_kept_shape_is_the_chains_state_at_its_time_and_thinning_keeps_the_release() {
        let mut run = chain_run(256, 0.01);
        let mut log = ShapeLog::of(&run).expect("a chain");
        assert_eq!(log.advance(&mut run, 1000), 1000);
        let mut again = chain_run(256, 0.01);
        again.advance(200); // tau = 0.4
        let x = again.simulation().chain_positions().expect("chain");
        let shape = log.at(0.4 + 1e-9).expect("kept");
        assert!((shape.tau - 0.4).abs() < 1e-9, "{}", shape.tau);
        let middle = SHAPE_POINTS / 2;
        assert_eq!(shape.x[middle], x[log.indices[middle]]);
        assert_eq!(shape.x[0], x[0]);
        assert!(
            shape.x[0] > 1e-3 && shape.x[middle].abs() < 1e-9,
            "{:?}",
            shape.x
        );
        // At the head: the newest state.
        let head = log.at(run.tau()).expect("newest");
        assert_eq!(head.x[0], run.simulation().chain_positions().expect("c")[0]);
        // Long enough to thin: bounded, the spacing doubled, the release still first.
        let before = log.spacing();
        let mut live = log.clone();
        live.advance_until(&mut run, 2.0 + MAX_SHAPES as f64 * before, u64::MAX);
        assert!(live.len() <= MAX_SHAPES && live.spacing() >= 2.0 * before);
        assert_eq!(live.at(0.0).expect("release").tau, 0.0);
    }
}
