//! Reading a run's recording for the plots and readouts: the rows up to the cursor or in the
//! view's window, long columns reduced to pixel columns, the recent zero crossings, and the
//! chart style of a run.

use crate::analysis::crossings::zero_crossings_with_velocity;
use crate::charts::{reduce_xy, Figure, Marker, Series, SeriesStyle};
use crate::trace::Column;

use super::runner::View;
use crate::experiment::Run;

/// The recorded rows of `run` up to time `tau`: a column's slice.
pub fn upto(run: &Run, tau: f64, column: Column) -> &[f64] {
    let end = run.row_at(tau) + 1;
    &run.trace().column(column)[..end]
}

/// Pixel columns a plot of the whole recording is reduced to before it is built: more than
/// any plot is wide in device pixels, so the drawn envelope is exact, and the figure (its
/// ranges, its final reduction) then handles a few thousand points however long the run.
const HISTORY_COLUMNS: u32 = 2048;

/// Columns `x`, `y` reduced to [`HISTORY_COLUMNS`] columns over their own x span (min and
/// max kept per column), as two columns again.
pub fn history(x: &[f64], y: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let span = match (x.first(), x.last()) {
        (Some(&a), Some(&b)) if b > a => (a, b),
        _ => return (x.to_vec(), y.to_vec()),
    };
    reduce_xy(x, y, span, HISTORY_COLUMNS).into_iter().unzip()
}

/// Column `y` against times `t` (increasing) on an even grid of as many points over the same
/// span, by linear interpolation: (the grid's spacing, the values). Rows already even (a
/// fixed-step run) come back as they are, to rounding.
pub fn uniform(t: &[f64], y: &[f64]) -> (f64, Vec<f64>) {
    let n = t.len().min(y.len());
    let (Some(&first), Some(&last)) = (t.first(), t.get(n.wrapping_sub(1))) else {
        return (0.0, Vec::new());
    };
    if n < 2 || last <= first {
        return (0.0, y[..n].to_vec());
    }
    let spacing = (last - first) / (n - 1) as f64;
    let mut j = 0;
    let values = (0..n)
        .map(|k| {
            let at = first + k as f64 * spacing;
            while j + 2 < n && t[j + 1] <= at {
                j += 1;
            }
            let span = t[j + 1] - t[j];
            let f = if span > 0.0 { (at - t[j]) / span } else { 0.0 };
            y[j] + f.clamp(0.0, 1.0) * (y[j + 1] - y[j])
        })
        .collect();
    (spacing, values)
}

/// The rows of `run` in the view's window up to its cursor: a column's slice.
pub fn span<'a>(run: &'a Run, view: &View, column: Column) -> &'a [f64] {
    let (start, end) = rows(run, view);
    &run.trace().column(column)[start..end]
}

/// The rows `start..end` of a run's trace in the view's window, up to the cursor.
pub fn rows(run: &Run, view: &View) -> (usize, usize) {
    let end = run.row_at(view.tau) + 1;
    let start = run.trace().column(Column::Tau)[..end].partition_point(|&t| t < view.from);
    (start, end)
}

/// A run's style: palette colour by index, dashed if it is a comparison run.
pub fn run_style(i: usize, run: &Run) -> SeriesStyle {
    let style = if run.spec().comparison {
        SeriesStyle::dashed(i)
    } else {
        SeriesStyle::solid(i)
    };
    style.with_width(1.6)
}

/// Marks the series of `fig` made from curves in the order of `owners` as showing those runs.
pub fn tag(fig: &mut Figure, owners: &[usize]) {
    for (s, &id) in fig.series.iter_mut().zip(owners) {
        s.run = Some(id);
    }
}

/// Rows a readout looks back over: enough for several periods once the trace has thinned
/// itself, and cheap however long the run.
pub const RECENT_ROWS: usize = 4096;

/// Zero crossings of mass 1 in the recent rows before `end` (all rows if those hold fewer
/// than three crossings, i.e. less than a period).
pub fn recent_crossings(run: &Run, end: usize) -> Vec<f64> {
    let t = run.trace();
    let cols = |start: usize| {
        (
            &t.column(Column::Tau)[start..end],
            &t.column(Column::X1)[start..end],
            &t.column(Column::V1)[start..end],
        )
    };
    let (taus, x1, v1) = cols(end.saturating_sub(RECENT_ROWS));
    let recent = zero_crossings_with_velocity(taus, x1, v1);
    if recent.len() >= 3 || end <= RECENT_ROWS {
        return recent;
    }
    let (taus, x1, v1) = cols(0);
    zero_crossings_with_velocity(taus, x1, v1)
}

/// A marker at the last point of every series that has one, in its colour and run.
pub fn mark_ends(fig: &mut Figure) {
    let ends: Vec<Series> = fig
        .series
        .iter()
        .filter_map(|s| {
            let p = *s.points.last()?;
            let style = SeriesStyle::markers(s.style.colour, Marker::Circle);
            Some(Series {
                label: String::new(),
                points: vec![p],
                style,
                run: s.run,
            })
        })
        .collect();
    fig.series.extend(ends);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniform_puts_uneven_rows_on_an_even_grid() {
        // y = 3t - 1 sampled unevenly: linear interpolation is exact on a line.
        let t = [0.0, 0.1, 0.5, 0.6, 2.0];
        let y: Vec<f64> = t.iter().map(|t| 3.0 * t - 1.0).collect();
        let (spacing, even) = uniform(&t, &y);
        assert_eq!(spacing, 0.5);
        for (k, v) in even.iter().enumerate() {
            let want = 3.0 * (k as f64 * 0.5) - 1.0;
            assert!((v - want).abs() < 1e-12, "{k}: {v} against {want}");
        }
        let (s, same) = uniform(&[0.0, 1.0, 2.0], &[5.0, 6.0, 8.0]);
        assert_eq!((s, same), (1.0, vec![5.0, 6.0, 8.0]));
        assert_eq!(uniform(&[], &[]), (0.0, vec![]));
    }

    #[test]
    fn history_keeps_the_extremes_of_a_long_column() {
        let x: Vec<f64> = (0..100_000).map(f64::from).collect();
        let y: Vec<f64> = x.iter().map(|t| (t * 0.37).sin()).collect();
        let (hx, hy) = history(&x, &y);
        assert!(hx.len() <= 4 * HISTORY_COLUMNS as usize + 8, "{}", hx.len());
        let max = hy.iter().copied().fold(f64::MIN, f64::max);
        let true_max = y.iter().copied().fold(f64::MIN, f64::max);
        assert_eq!(max, true_max);
        assert_eq!((hx[0], *hx.last().expect("points")), (0.0, 99_999.0));
    }
}
