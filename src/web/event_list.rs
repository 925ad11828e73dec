//! The events the page lists: every run's events up to the cursor, one entry per kind of event
//! and run (the first, with how often its kind happened, as [`crate::events::summary`] counts),
//! ordered by time, each in the core's own sentence; and their marks on the time plots.
//!
//! Nothing after the cursor is listed or marked: a finished run scrubbed back shows only what
//! has happened by then.

use crate::charts::{Figure, Marker, Series, SeriesStyle};
use crate::events::{counted_sentence, summary, Event};
use crate::experiment::Run;
use crate::order::sort_by_time;

use super::selection::Pick;

/// One entry of the list.
#[derive(Debug, Clone, PartialEq)]
pub struct Listed {
    /// The run it happened in (an index into the runs shown).
    pub run: usize,
    /// The first event of its kind in that run.
    pub event: Event,
    /// How often events of its kind happened in that run up to the cursor.
    pub count: usize,
}

impl Listed {
    /// Its sentence, with how often it happened.
    pub fn sentence(&self) -> String {
        counted_sentence(&self.event, self.count)
    }
}

/// Every run's events up to `tau`, ordered by time (ties in the runs' order).
pub fn listed(runs: &[Run], tau: f64) -> Vec<Listed> {
    let mut out: Vec<Listed> = runs
        .iter()
        .enumerate()
        .flat_map(|(run, r)| {
            // A run that stopped records why at the time of the step it could not take, just
            // past its last state: at its end, that is shown too.
            let until = if r.stopped().is_some() && tau >= r.tau() {
                f64::INFINITY
            } else {
                tau
            };
            summary(r.events(), until)
                .into_iter()
                .map(move |(event, count)| Listed { run, event, count })
        })
        .collect();
    // Built run by run: ties in time keep the runs' order.
    sort_by_time(&mut out, |l| l.event.tau);
    out
}

/// Adds a mark for each event listed at the cursor `tau` whose time lies in the plot's x
/// `window` to a time plot of `runs`: a thin dashed vertical line in the run's colour across
/// that run's own data in the window, with a small square at its top, both marked as the
/// run's (so its legend hides them with it and an outlier run's range stays its own). The
/// marks span data already drawn, so they never widen the plot's ranges; on a log axis they
/// are added after the conversion, across the finite (log) values.
pub fn mark_events(fig: &mut Figure, runs: &[Pick], tau: f64, window: (f64, f64)) {
    for p in runs {
        let Some((lo, hi)) = run_bounds(fig, p.id, window) else {
            continue;
        };
        for item in listed(std::slice::from_ref(p.run), tau) {
            let t = item.event.tau;
            if t < window.0 || t > window.1 {
                continue;
            }
            let line = SeriesStyle::dashed(p.colour).with_width(1.0);
            fig.series
                .push(Series::new("", vec![(t, lo), (t, hi)], line).of_run(p.id));
            let top = SeriesStyle::markers(p.colour, Marker::Square);
            fig.series
                .push(Series::new("", vec![(t, hi)], top).of_run(p.id));
        }
    }
}

/// The y extent of run `id`'s finite points in the x `window`, within the figure's explicit
/// y range if it has one.
fn run_bounds(fig: &Figure, id: usize, window: (f64, f64)) -> Option<(f64, f64)> {
    let ys = fig
        .series
        .iter()
        .filter(|s| s.run == Some(id))
        .flat_map(|s| s.points.iter())
        .filter(|&&(x, y)| x >= window.0 && x <= window.1 && y.is_finite())
        .map(|&(_, y)| y);
    let (mut lo, mut hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
        (lo.min(y), hi.max(y))
    });
    if let Some((a, b)) = fig.y_range {
        (lo, hi) = (lo.max(a), hi.min(b));
    }
    (lo <= hi).then_some((lo, hi))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::web::chapter::Chapter;
    use crate::web::runner::Runner;
    use crate::web::settings::Settings;

    fn figure_2_2() -> Runner {
        let mut s = Settings::new(Chapter::Delayed);
        s.set("preset", "fig2.2").expect("preset");
        Runner::new(s.runs(), s.steps).expect("runs")
    }

    #[test]
    fn only_what_happened_by_the_cursor_is_listed_in_order_once_per_kind() {
        let mut r = figure_2_2();
        let all = listed(r.runs(), r.view_tau());
        assert!(!all.is_empty(), "run (c) passes light speed");
        assert!(all.windows(2).all(|p| p[0].event.tau <= p[1].event.tau));
        for (i, a) in all.iter().enumerate() {
            let twin = all[..i]
                .iter()
                .any(|b| b.run == a.run && b.event.same_kind(&a.event));
            assert!(!twin, "{a:?} listed twice");
        }
        // Run (c), a = 0.05: light speed near tau = 48.5 with the accurate method
        // (docs/physics.md §Erratum 3).
        let light = &all[0];
        assert_eq!(light.run, 2);
        assert!((light.event.tau - 48.5).abs() < 0.1, "{}", light.event.tau);
        assert!(light
            .sentence()
            .starts_with("Both masses reached light speed"));
        r.seek(0.0);
        assert!(
            listed(r.runs(), r.view_tau()).is_empty(),
            "nothing at tau = 0"
        );
        r.seek(light.event.tau);
        let now = listed(r.runs(), r.view_tau());
        assert_eq!(
            now.first().map(|l| l.event),
            Some(light.event),
            "seeking there lists it"
        );
    }

    #[test]
    fn marks_sit_at_the_events_inside_the_data_and_only_up_to_the_cursor() {
        use crate::charts::data_bounds;
        let r = figure_2_2();
        let picks = crate::web::selection::all(r.runs());
        let c = picks[2];
        let plain = || {
            let points = c
                .run
                .xy(crate::trace::Column::Tau, crate::trace::Column::X1);
            let series = Series::new("c", points, SeriesStyle::solid(2)).of_run(c.id);
            Figure::new("x", "τ", "x").with_series(series)
        };
        let window = (0.0, r.head_tau());
        let mut fig = plain();
        let bounds = data_bounds(&fig, Some(window));
        mark_events(&mut fig, &[c], r.head_tau(), window);
        let count = listed(std::slice::from_ref(c.run), r.head_tau()).len();
        assert!(count > 0);
        assert_eq!(fig.series.len(), 1 + 2 * count);
        assert_eq!(
            data_bounds(&fig, Some(window)),
            bounds,
            "marks never widen the ranges"
        );
        let first = &fig.series[1];
        assert_eq!(
            first.points[0].0,
            listed(r.runs(), r.head_tau())[0].event.tau
        );
        assert!(first.style.dashed && first.style.colour == 2);
        assert_eq!(first.run, Some(2), "the legend hides a run's marks with it");
        let mut fig = plain();
        mark_events(&mut fig, &[c], 10.0, window);
        assert_eq!(fig.series.len(), 1, "nothing has happened by tau = 10");
    }
}
