//! Reducing a long series to what a plot of a given pixel width can show: per run of points in
//! one pixel column, the first, the lowest, the highest and the last. The drawn envelope is
//! exactly that of the full series, and a line through the kept points enters and leaves each
//! column where the full line does.

use crate::order::insertion_sort_by;

/// Reduces `points` for a plot whose x axis spans `x_range` over `pixel_width` device pixels.
///
/// Consecutive points falling in the same pixel column are replaced by at most four of them
/// (first, minimum y, maximum y, last, in their original order). Points left or right of
/// `x_range` are treated as two extra columns, so lines entering the plot keep their direction.
/// Non-finite points are line breaks and are kept as one `(NaN, NaN)` each (repeats merged).
/// For a series with increasing x this leaves at most 4 points per column; for others (a
/// phase portrait) it still never loses a column's extremes. An invalid range or zero width
/// returns the points unchanged.
pub fn reduce_to_columns(
    points: &[(f64, f64)],
    x_range: (f64, f64),
    pixel_width: u32,
) -> Vec<(f64, f64)> {
    let Some(columns) = Columns::new(x_range, pixel_width) else {
        return points.to_vec();
    };
    let mut state = State::new(columns);
    points
        .iter()
        .enumerate()
        .for_each(|(i, p)| state.push(i, *p));
    state.finish()
}

/// `reduce_to_columns` on two columns (a trace's struct of arrays), without zipping them first;
/// the longer column is cut to the shorter's length.
pub fn reduce_xy(x: &[f64], y: &[f64], x_range: (f64, f64), pixel_width: u32) -> Vec<(f64, f64)> {
    let Some(columns) = Columns::new(x_range, pixel_width) else {
        return x.iter().copied().zip(y.iter().copied()).collect();
    };
    // The rows of one column at a time, by index: the same points `State` keeps (the first,
    // the lowest, the highest and the last of each run of rows in one column; a break at each
    // non-finite point), without carrying every point through it. Chapter 4's energy plot
    // reduces 75 000 values each time it is drawn: 3-5 ms in wasm through `State`.
    let n = x.len().min(y.len());
    let finite = |i: usize| x[i].is_finite() && y[i].is_finite();
    let mut out = Vec::new();
    let mut i = 0;
    while i < n {
        if !finite(i) {
            if out.last().is_some_and(|q: &(f64, f64)| !q.0.is_nan()) {
                out.push((f64::NAN, f64::NAN));
            }
            i += 1;
            continue;
        }
        let column = columns.of(x[i]);
        let (mut lo, mut hi, mut j) = (i, i, i + 1);
        while j < n && finite(j) && columns.of(x[j]) == column {
            if y[j] < y[lo] {
                lo = j;
            }
            if y[j] > y[hi] {
                hi = j;
            }
            j += 1;
        }
        let mut kept = [i, lo, hi, j - 1];
        insertion_sort_by(&mut kept, |a, b| a < b);
        let mut prev = None;
        for k in kept {
            if prev != Some(k) {
                out.push((x[k], y[k]));
                prev = Some(k);
            }
        }
        i = j;
    }
    trim_break(out)
}

/// `reduce_xy` for a series that grows between calls (a live trace): it keeps the reduced
/// columns and reads only the new rows, so a frame costs O(new rows), not O(all rows).
///
/// It starts over by itself when the range or width changes, when the columns got shorter,
/// or when the last row it read is no longer where it was (a trace that halved itself).
#[derive(Debug, Clone, Default)]
pub struct ColumnReducer {
    state: Option<State>,
    read: usize,
    last_x: f64,
}

impl ColumnReducer {
    /// A reducer that has read nothing.
    pub fn new() -> ColumnReducer {
        ColumnReducer::default()
    }

    /// Reads the rows added since the last call and returns the reduced series, the same as
    /// `reduce_xy(x, y, x_range, pixel_width)` would.
    pub fn update(
        &mut self,
        x: &[f64],
        y: &[f64],
        x_range: (f64, f64),
        pixel_width: u32,
    ) -> Vec<(f64, f64)> {
        let Some(columns) = Columns::new(x_range, pixel_width) else {
            self.state = None;
            return reduce_xy(x, y, x_range, pixel_width);
        };
        let n = x.len().min(y.len());
        let same_rows = self.read <= n
            && (self.read == 0 || x[self.read - 1].to_bits() == self.last_x.to_bits());
        match &self.state {
            Some(s) if s.columns == columns && same_rows => {}
            _ => {
                self.state = Some(State::new(columns));
                self.read = 0;
            }
        }
        let Some(state) = self.state.as_mut() else {
            return Vec::new();
        };
        for i in self.read..n {
            state.push(i, (x[i], y[i]));
        }
        if n > 0 {
            self.read = n;
            self.last_x = x[n - 1];
        }
        state.snapshot()
    }
}

/// The mapping from x to pixel columns.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Columns {
    lo: f64,
    hi: f64,
    per_unit: f64,
    width: i64,
}

impl Columns {
    fn new((lo, hi): (f64, f64), width: u32) -> Option<Columns> {
        let per_unit = f64::from(width) / (hi - lo);
        let ok = lo.is_finite() && hi.is_finite() && lo < hi && per_unit.is_finite();
        (ok && width > 0).then_some(Columns {
            lo,
            hi,
            per_unit,
            width: i64::from(width),
        })
    }

    /// The column of `x`: -1 left of the range, `width` right of it.
    fn of(&self, x: f64) -> i64 {
        if x < self.lo {
            -1
        } else if x > self.hi {
            self.width
        } else {
            (((x - self.lo) * self.per_unit) as i64).min(self.width - 1)
        }
    }
}

/// The reduction so far: finished output and the open run of the current column.
#[derive(Debug, Clone)]
struct State {
    columns: Columns,
    out: Vec<(f64, f64)>,
    run: Option<Run>,
}

impl State {
    fn new(columns: Columns) -> State {
        State {
            columns,
            out: Vec::new(),
            run: None,
        }
    }

    fn push(&mut self, i: usize, p: (f64, f64)) {
        if !(p.0.is_finite() && p.1.is_finite()) {
            if let Some(r) = self.run.take() {
                r.emit(&mut self.out);
            }
            if self.out.last().is_some_and(|q| !q.0.is_nan()) {
                self.out.push((f64::NAN, f64::NAN));
            }
            return;
        }
        let c = self.columns.of(p.0);
        match self.run.as_mut() {
            Some(r) if r.column == c => r.add(i, p),
            _ => {
                if let Some(r) = self.run.replace(Run::start(c, i, p)) {
                    r.emit(&mut self.out);
                }
            }
        }
    }

    /// The output with the open run emitted, leaving the state as it is.
    fn snapshot(&self) -> Vec<(f64, f64)> {
        let mut out = Vec::with_capacity(self.out.len() + 4);
        out.extend_from_slice(&self.out);
        if let Some(r) = &self.run {
            r.emit(&mut out);
        }
        trim_break(out)
    }

    fn finish(mut self) -> Vec<(f64, f64)> {
        if let Some(r) = self.run.take() {
            r.emit(&mut self.out);
        }
        trim_break(self.out)
    }
}

fn trim_break(mut out: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    if out.last().is_some_and(|p| p.0.is_nan()) {
        out.pop();
    }
    out
}

/// The kept points (with their indices, for order) of one run of points in one column.
#[derive(Debug, Clone, Copy)]
struct Run {
    column: i64,
    first: (usize, (f64, f64)),
    last: (usize, (f64, f64)),
    min: (usize, (f64, f64)),
    max: (usize, (f64, f64)),
}

impl Run {
    fn start(column: i64, i: usize, p: (f64, f64)) -> Run {
        Run {
            column,
            first: (i, p),
            last: (i, p),
            min: (i, p),
            max: (i, p),
        }
    }

    fn add(&mut self, i: usize, p: (f64, f64)) {
        self.last = (i, p);
        if p.1 < self.min.1 .1 {
            self.min = (i, p);
        }
        if p.1 > self.max.1 .1 {
            self.max = (i, p);
        }
    }

    fn emit(&self, out: &mut Vec<(f64, f64)>) {
        let mut kept = [self.first, self.min, self.max, self.last];
        insertion_sort_by(&mut kept, |a, b| a.0 < b.0);
        let mut prev = None;
        for (i, p) in kept {
            if prev != Some(i) {
                out.push(p);
                prev = Some(i);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic pseudo-random numbers in [0, 1) (64-bit LCG), so the test is reproducible.
    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    fn column_extremes(pts: &[(f64, f64)], range: (f64, f64), w: u32) -> Vec<Option<(f64, f64)>> {
        let mut cols = vec![None; w as usize];
        for &(x, y) in pts.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
            if x < range.0 || x > range.1 {
                continue;
            }
            let c = Columns::new(range, w).map_or(0, |c| c.of(x)) as usize;
            let e: &mut Option<(f64, f64)> = &mut cols[c];
            *e = Some(e.map_or((y, y), |(lo, hi)| (lo.min(y), hi.max(y))));
        }
        cols
    }

    fn check_envelope(pts: &[(f64, f64)], range: (f64, f64), w: u32) -> Vec<(f64, f64)> {
        let out = reduce_to_columns(pts, range, w);
        assert_eq!(
            column_extremes(pts, range, w),
            column_extremes(&out, range, w)
        );
        out
    }

    #[test]
    fn monotone_series_keeps_envelope_with_at_most_four_points_per_column() {
        let mut seed = 7;
        let n = 100_000;
        let pts: Vec<(f64, f64)> = (0..n)
            .map(|i| {
                let t = i as f64 * 0.01;
                (
                    t,
                    (t * 3.0).sin() * (1.0 + t * 0.01) + 0.2 * (lcg(&mut seed) - 0.5),
                )
            })
            .collect();
        let range = (50.0, 900.0); // points on both sides of the range too
        for w in [1, 7, 800, 3000] {
            let out = check_envelope(&pts, range, w);
            assert!(
                out.len() <= 4 * (w as usize + 2),
                "{} points for {w} columns",
                out.len()
            );
        }
        let out = reduce_to_columns(&pts, (0.0, 1000.0), 800);
        assert!(out.len() <= 3200 && out.len() >= 1600, "{}", out.len());
        let (xs, ys): (Vec<f64>, Vec<f64>) = pts.iter().copied().unzip();
        assert_eq!(reduce_xy(&xs, &ys, (0.0, 1000.0), 800), out);
        assert_eq!(out.first(), pts.first());
        assert_eq!(out.last(), pts.last());
    }

    #[test]
    fn non_monotone_and_broken_series_keep_envelope() {
        let mut seed = 99;
        let mut pts: Vec<(f64, f64)> = (0..20_000)
            .map(|i| ((i as f64 * 0.05).cos() * 2.0, lcg(&mut seed) * 4.0 - 2.0))
            .collect();
        pts[10] = (f64::NAN, 0.0);
        pts[11] = (0.0, f64::INFINITY);
        pts[5000] = (f64::NAN, f64::NAN);
        let out = check_envelope(&pts, (-2.0, 2.0), 300);
        assert_eq!(out.iter().filter(|p| p.0.is_nan()).count(), 2);
        assert!(out.len() < pts.len());
    }

    #[test]
    fn incremental_reduction_equals_the_one_shot_and_restarts_when_needed() {
        let mut seed = 3;
        let x: Vec<f64> = (0..50_000).map(|i| i as f64 * 0.002).collect();
        let y: Vec<f64> = x.iter().map(|t| t.sin() + 0.1 * lcg(&mut seed)).collect();
        let (range, w) = ((0.0, 120.0), 640);
        let mut r = ColumnReducer::new();
        for n in [0, 1, 7, 333, 10_000, 10_001, 49_999, 50_000] {
            assert_eq!(
                r.update(&x[..n], &y[..n], range, w),
                reduce_xy(&x[..n], &y[..n], range, w)
            );
        }
        // a trace that halved itself: every other row, fewer rows than were read
        let (hx, hy): (Vec<f64>, Vec<f64>) =
            x.iter().zip(&y).step_by(2).map(|(a, b)| (*a, *b)).unzip();
        assert_eq!(r.update(&hx, &hy, range, w), reduce_xy(&hx, &hy, range, w));
        // new range
        assert_eq!(
            r.update(&hx, &hy, (0.0, 60.0), w),
            reduce_xy(&hx, &hy, (0.0, 60.0), w)
        );
        assert_eq!(r.update(&hx, &hy, (0.0, 0.0), w).len(), hx.len());
    }

    /// The one-shot reduction reads the rows a column at a time; `State` (the incremental
    /// reducer's) takes them one by one: the same points, on sorted and unsorted series with
    /// breaks, ties and points outside the range.
    #[test]
    fn the_one_shot_reduction_keeps_what_the_point_by_point_one_keeps() {
        let mut seed = 17;
        let mut cases: Vec<(Vec<f64>, Vec<f64>)> = Vec::new();
        let x: Vec<f64> = (0..30_000).map(|i| i as f64 * 0.004 - 10.0).collect();
        cases.push((x.clone(), x.iter().map(|t| (3.0 * t).sin()).collect()));
        let mut y: Vec<f64> = x.iter().map(|_| (lcg(&mut seed) * 8.0).floor()).collect(); // ties
        y[7] = f64::NAN;
        y[8] = f64::NAN;
        y[20_000] = f64::NEG_INFINITY;
        cases.push((x.clone(), y));
        let wild: Vec<f64> = (0..5000).map(|_| lcg(&mut seed) * 300.0 - 100.0).collect();
        cases.push((wild.clone(), wild.iter().map(|_| lcg(&mut seed)).collect()));
        for (x, y) in &cases {
            for (range, w) in [((0.0, 100.0), 640), ((-10.0, 110.0), 7), ((5.0, 6.0), 2048)] {
                let mut state = State::new(Columns::new(range, w).expect("columns"));
                for (i, p) in x.iter().copied().zip(y.iter().copied()).enumerate() {
                    state.push(i, p);
                }
                let by_point = state.finish();
                let one_shot = reduce_xy(x, y, range, w);
                assert_eq!(one_shot.len(), by_point.len(), "{range:?} {w}");
                assert!(
                    one_shot
                        .iter()
                        .zip(&by_point)
                        .all(|(a, b)| a.0.to_bits() == b.0.to_bits()
                            && a.1.to_bits() == b.1.to_bits()),
                    "{range:?} {w}"
                );
            }
        }
    }

    #[test]
    fn degenerate_inputs_do_not_panic() {
        assert!(reduce_to_columns(&[], (0.0, 1.0), 100).is_empty());
        let pts = [(0.0, 1.0), (f64::NAN, f64::NAN), (1.0, 2.0)];
        assert_eq!(reduce_to_columns(&pts, (1.0, 1.0), 100).len(), 3);
        assert_eq!(reduce_to_columns(&pts, (0.0, 1.0), 0).len(), 3);
        let only_nan = [(f64::NAN, 1.0); 5];
        assert!(reduce_to_columns(&only_nan, (0.0, 1.0), 10).is_empty());
    }
}
