//! The spacetime diagram of a two-mass run: by default the whole recorded run up to the
//! cursor, with x scaled to the motion so that the world lines fill the plot however long the
//! run is against the masses' separation; or (`recent`) only the last few periods, in pages
//! that move on by half a page so the axes change rarely. The light signals that carry the
//! spring's pull to each mass at the cursor (from the other mass at its retarded time) are
//! drawn bold, with their emission events marked; the recent view adds earlier signals, thin.

use crate::analysis::reference::reference_period;
use crate::charts::{
    self, light_signals, reduce_xy, Figure, LightSignal, Marker, Series, SeriesStyle,
};
use crate::history::hermite;
use crate::trace::Column;

use super::recording::upto;
use super::selection::{Pick, GHOST_ID};

/// Reference periods the recent view shows.
pub const RECENT_PERIODS: f64 = 3.0;

/// Rows each world line is reduced to (min and max kept per row of time): more than any plot
/// is tall in device pixels.
const WORLD_ROWS: u32 = 1024;

/// Thin signals the recent view draws across its window.
const RECENT_SIGNALS: usize = 12;

/// The steps a half-width takes (times a power of ten): each at most 1.25 times the last, so
/// the world lines always fill at least four fifths of the plot's width, and a growing swing
/// changes the axes (text, which costs) only at these steps.
const HALF_WIDTHS: [f64; 14] = [
    1.0, 1.2, 1.4, 1.6, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0,
];

/// The smallest half-width of [`HALF_WIDTHS`] at or above `v` (> 0).
fn half_width(v: f64) -> f64 {
    // Divided by a positive power of ten below 1, so 3 / 10 is the double nearest 0.3.
    let k = v.log10().floor() as i32;
    let scale = |m: f64| {
        if k >= 0 {
            m * 10f64.powi(k)
        } else {
            m / 10f64.powi(-k)
        }
    };
    HALF_WIDTHS
        .iter()
        .map(|&m| scale(m))
        .find(|&h| h >= v)
        .unwrap_or(scale(10.0)) // not reached: the steps end at ten times the decade
}

/// World line `x` over time `t` reduced along time, as (x, τ) points.
fn world_line(t: &[f64], x: &[f64]) -> Vec<(f64, f64)> {
    let span = match (t.first(), t.last()) {
        (Some(&a), Some(&b)) if b > a => (a, b),
        _ => return x.iter().copied().zip(t.iter().copied()).collect(),
    };
    reduce_xy(t, x, span, WORLD_ROWS)
        .into_iter()
        .map(|(t, x)| (x, t))
        .collect()
}

/// The source's position at time `at` from its rows (times `t`, positions `x`, velocities
/// `v`): cubic Hermite between the two rows around it, so the bold signal leaves the source
/// where it was to fourth order even between the long, uneven rows of the adaptive method.
fn source_at(t: &[f64], x: &[f64], v: &[f64], at: f64) -> Option<f64> {
    let k = t.partition_point(|s| *s < at);
    let (t0, t1) = (*t.get(k.checked_sub(1)?)?, *t.get(k)?);
    if t1 <= t0 {
        return None;
    }
    let (n0, n1) = ([x[k - 1], v[k - 1]], [x[k], v[k]]);
    Some(hermite(n0, n1, t1 - t0, (at - t0) / (t1 - t0)).x)
}

/// The signals the test mass receives at the last of the rows `t` (it is at `x_test`, the
/// source's retarded time is `r`, its rows `source` = positions and velocities): one, or none
/// when it cannot be placed.
fn received_now(
    t: &[f64],
    x_test: &[f64],
    r: &[f64],
    source: (&[f64], &[f64]),
) -> Vec<LightSignal> {
    let last = t.len().saturating_sub(1);
    let every = last.max(1); // rows 0 and `last`
    light_signals(t, x_test, r, source.0, every)
        .into_iter()
        .filter(|s| t.get(last) == Some(&s.test.1))
        .map(|mut s| {
            if let Some(x) = source_at(t, source.0, source.1, s.source.1) {
                s.source.0 = x;
            }
            s
        })
        .collect()
}

/// A kept run's pick id and the world lines of its two masses, as (x, τ) points.
type GhostLines = (usize, Vec<(f64, f64)>, Vec<(f64, f64)>);

/// The spacetime diagram of the first run picked, up to the cursor `tau`, with the world lines
/// of any kept runs picked (from [`GHOST_ID`] on) for `web::ghosts` to grey.
pub fn spacetime(runs: &[Pick], tau: f64, recent: bool) -> Figure {
    let Some(p) = runs.first() else {
        return Figure::default();
    };
    let run = p.run;
    let col = |c: Column| upto(run, tau, c);
    let (t, x1, x2) = (col(Column::Tau), col(Column::X1), col(Column::X2));
    let params = run.params();
    let period = reference_period(params, params.a.abs()).0;
    let window = (RECENT_PERIODS * period).max(1e-6);
    let range = recent.then(|| charts::paged_window(tau, window));
    let start = range.map_or(0, |(lo, _)| t.partition_point(|&s| s < lo));
    let extent = x1[start..]
        .iter()
        .chain(&x2[start..])
        .filter(|x| x.is_finite())
        .fold(1e-9_f64, |m, x| m.max(x.abs()));
    // Kept runs (`web::ghosts`): their world lines over the same time, in the same frame.
    let ghosts: Vec<GhostLines> = runs
        .iter()
        .filter(|g| g.id >= GHOST_ID)
        .map(|g| {
            let gt = upto(g.run, tau, Column::Tau);
            let from = range.map_or(0, |(lo, _)| gt.partition_point(|&s| s < lo));
            let line = |c: Column| world_line(&gt[from..], &upto(g.run, tau, c)[from..]);
            (g.id, line(Column::X1), line(Column::X2))
        })
        .collect();
    let extent = ghosts
        .iter()
        .flat_map(|(_, a, b)| a.iter().chain(b))
        .filter(|p| p.0.is_finite())
        .fold(extent, |m, p| m.max(p.0.abs()));
    // A signal received in the window left its source at most 2·extent earlier (the masses are
    // never further apart): the rows from there on are all the signals need.
    let first = t[start..].first().copied().unwrap_or(0.0);
    let from = t.partition_point(|&s| s < first - 2.2 * extent);
    let (ts, r1, r2) = (
        &t[from..],
        &col(Column::R1)[from..],
        &col(Column::R2)[from..],
    );
    let (s1, s2) = (&x1[from..], &x2[from..]);
    let (v1, v2) = (&col(Column::V1)[from..], &col(Column::V2)[from..]);
    let mut now = received_now(ts, s1, r1, (s2, v2));
    now.extend(received_now(ts, s2, r2, (s1, v1)));
    let mut thin = Vec::new();
    if recent {
        let every = ((t.len() - start) / RECENT_SIGNALS).max(1);
        thin = light_signals(ts, s1, r1, s2, every);
        thin.extend(light_signals(ts, s2, r2, s1, every));
        thin.retain(|s| s.test.1 >= first);
    }
    let (w1, w2) = (
        world_line(&t[start..], &x1[start..]),
        world_line(&t[start..], &x2[start..]),
    );
    let mut fig = charts::spacetime(w1, Some(w2), &thin, &now);
    fig.series[0].style.colour = p.colour;
    fig.series[1].style.colour = p.colour + 1;
    // The two masses now, at the top of their world lines.
    if let (Some(&now_t), Some(&a), Some(&b)) = (t.last(), x1.last(), x2.last()) {
        for (x, colour) in [(a, p.colour), (b, p.colour + 1)] {
            let style = SeriesStyle::markers(colour, Marker::Circle);
            fig.series.push(Series::new("", vec![(x, now_t)], style));
        }
    }
    for s in &mut fig.series {
        s.run = Some(p.id);
    }
    for (id, g1, g2) in ghosts {
        let label = runs
            .iter()
            .find(|g| g.id == id)
            .map(|g| g.run.spec().label.clone());
        for (points, name) in [(g1, label.unwrap_or_default()), (g2, String::new())] {
            let mut s = Series::new(name, points, SeriesStyle::solid(0));
            s.run = Some(id);
            fig.series.push(s);
        }
    }
    if let Some((lo, hi)) = range {
        fig = fig.with_y_range(lo, hi);
    }
    // x scaled to the motion shown, about the equilibrium.
    let h = half_width(1.05 * extent);
    fig.with_x_range(-h, h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::web::chapter::Chapter;
    use crate::web::runner::Runner;
    use crate::web::selection::all;
    use crate::web::settings::Settings;

    /// The time of the main run's last row at or before `tau`.
    fn run_row_tau(r: &Runner, tau: f64) -> f64 {
        let run = &r.runs()[0];
        run.column(Column::Tau)[run.row_at(tau)]
    }

    /// Chapter 2's run (a = 0.05, adaptive) to time `tau`.
    fn delayed_run(tau: f64) -> Runner {
        let mut r = Runner::new(Settings::new(Chapter::Delayed).runs(), 0).expect("runs");
        r.advance_live_until(tau, u64::MAX);
        r
    }

    #[test]
    fn the_whole_run_is_shown_and_its_world_lines_fill_the_x_range() {
        let r = delayed_run(100.0); // a = 0.05
        let tau = r.view_tau();
        let fig = spacetime(&all(r.runs()), tau, false);
        let mass1 = &fig.series[0].points;
        let (lo_t, hi_t) = mass1
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
        // Up to the last row at or before the cursor (live, a run may be a step ahead of it).
        let last = run_row_tau(&r, tau);
        assert!(
            lo_t == 0.0 && hi_t == last && tau - last < 0.5,
            "from release to the cursor: {lo_t}..{hi_t} ({tau})"
        );
        assert!(
            mass1.len() <= 4 * WORLD_ROWS as usize + 8,
            "reduced: {}",
            mass1.len()
        );
        assert!(
            fig.y_range.is_none() && !fig.equal_aspect,
            "time: fitted as the run grows"
        );
        let widest = mass1.iter().fold(0.0_f64, |m, p| m.max(p.0.abs()));
        let x1 = r.runs()[0].trace().column(Column::X1);
        let true_widest = x1.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        assert_eq!(widest, true_widest, "the reduction keeps the extremes");
        // x fits the motion: the widest swing fills four fifths of the half-width or more.
        let (lo, hi) = fig.x_range.expect("x fitted to the motion");
        assert_eq!(lo, -hi);
        assert!(
            widest <= hi && widest >= 0.8 * hi / 1.05,
            "{widest} in ±{hi}"
        );
    }

    #[test]
    fn the_signals_at_the_cursor_leave_the_other_mass_at_its_retarded_time() {
        let r = delayed_run(20.0);
        let run = &r.runs()[0];
        let tau = r.view_tau();
        let fig = spacetime(&all(r.runs()), tau, false);
        let now = fig
            .series
            .iter()
            .find(|s| s.label == "light signals now")
            .expect("signals");
        let segments: Vec<&[(f64, f64)]> = now
            .points
            .split(|p| p.0.is_nan())
            .filter(|s| !s.is_empty())
            .collect();
        assert_eq!(segments.len(), 2, "one to each mass");
        // The last row at or before the cursor (live, the run may be a step ahead of it).
        let row = run.row_at(tau);
        let at = run.column(Column::Tau)[row];
        let (x1, x2) = (run.column(Column::X1)[row], run.column(Column::X2)[row]);
        let (r1, r2) = (run.column(Column::R1)[row], run.column(Column::R2)[row]);
        assert_eq!(segments[0][1], (x1, at), "received by mass 1 now");
        assert!((segments[0][0].1 - r1).abs() < 1e-12, "sent at r₁");
        assert_eq!(segments[1][1], (x2, at));
        assert!((segments[1][0].1 - r2).abs() < 1e-12);
        for seg in &segments {
            // Light: the distance covered equals the time taken (c = 1).
            let (dx, dt) = (seg[1].0 - seg[0].0, seg[1].1 - seg[0].1);
            assert!((dx.abs() - dt).abs() < 1e-6, "{dx} {dt}");
        }
    }

    #[test]
    fn half_widths_step_by_at_most_a_quarter() {
        assert_eq!(half_width(0.29), 0.3);
        assert_eq!(half_width(0.3), 0.3);
        assert_eq!(half_width(0.031), 0.035);
        assert_eq!(half_width(1.7e6), 2e6);
        assert_eq!(half_width(9.0), 10.0);
        for k in 1..200 {
            let v = 1e-4 * 1.07f64.powi(k);
            let h = half_width(v);
            assert!(h >= v && h <= 1.25 * v * (1.0 + 1e-12), "{v} -> {h}");
        }
    }

    #[test]
    fn the_recent_view_shows_a_few_periods_in_pages() {
        let r = delayed_run(100.0);
        let tau = r.view_tau();
        let fig = spacetime(&all(r.runs()), tau, true);
        let (lo, hi) = fig.y_range.expect("a window");
        let period = crate::analysis::exact::COUPLED_FREQUENCY.recip();
        assert!(
            (hi - lo - RECENT_PERIODS * period).abs() < 1e-9,
            "{lo} {hi}"
        );
        assert!(lo < tau && tau <= hi);
        assert!(fig.series[0].points.iter().all(|p| p.1 >= lo - 0.01));
        assert!(
            fig.series
                .iter()
                .any(|s| s.label.is_empty() && s.style.line && s.points.len() > 6),
            "earlier signals, thin"
        );
    }
}
