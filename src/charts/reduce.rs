//! Reducing a long series to what a plot of a given pixel width can show: per run of points in
//! one pixel column, the first, the lowest, the highest and the last. The drawn envelope is
//! exactly that of the full series, and a line through the kept points enters and leaves each
//! column where the full line does.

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
    reduce_by(points.len(), |i| points[i], x_range, pixel_width)
}

/// `reduce_to_columns` on two columns (a trace's struct of arrays), without zipping them first;
/// the longer column is cut to the shorter's length.
pub fn reduce_xy(x: &[f64], y: &[f64], x_range: (f64, f64), pixel_width: u32) -> Vec<(f64, f64)> {
    reduce_by(x.len().min(y.len()), |i| (x[i], y[i]), x_range, pixel_width)
}

fn reduce_by<F: Fn(usize) -> (f64, f64)>(
    n: usize,
    point: F,
    x_range: (f64, f64),
    pixel_width: u32,
) -> Vec<(f64, f64)> {
    let (lo, hi) = x_range;
    if !(lo.is_finite() && hi.is_finite() && lo < hi && (hi - lo).is_finite()) || pixel_width == 0 {
        return (0..n).map(point).collect();
    }
    let mut out = Vec::with_capacity(n.min(4 * pixel_width as usize + 16));
    let mut run: Option<Run> = None;
    for i in 0..n {
        let (x, y) = point(i);
        if !(x.is_finite() && y.is_finite()) {
            if let Some(r) = run.take() {
                r.emit(&point, &mut out);
            }
            if out.last().is_some_and(|p: &(f64, f64)| !p.0.is_nan()) {
                out.push((f64::NAN, f64::NAN));
            }
            continue;
        }
        let c = column_of(x, x_range, pixel_width);
        match run.as_mut() {
            Some(r) if r.column == c => r.add(i, y),
            _ => {
                if let Some(r) = run.replace(Run::start(c, i, y)) {
                    r.emit(&point, &mut out);
                }
            }
        }
    }
    if let Some(r) = run {
        r.emit(&point, &mut out);
    }
    if out.last().is_some_and(|p| p.0.is_nan()) {
        out.pop();
    }
    out
}

/// The pixel column of `x` on a plot spanning `lo..=hi` over `width` columns: -1 left of it,
/// `width` right of it.
fn column_of(x: f64, (lo, hi): (f64, f64), width: u32) -> i64 {
    if x < lo {
        -1
    } else if x > hi {
        i64::from(width)
    } else {
        (((x - lo) / (hi - lo) * f64::from(width)) as i64).min(i64::from(width) - 1)
    }
}

/// Indices of the kept points of one run of consecutive points in one column.
struct Run {
    column: i64,
    first: usize,
    last: usize,
    min: (usize, f64),
    max: (usize, f64),
}

impl Run {
    fn start(column: i64, i: usize, y: f64) -> Run {
        Run {
            column,
            first: i,
            last: i,
            min: (i, y),
            max: (i, y),
        }
    }

    fn add(&mut self, i: usize, y: f64) {
        self.last = i;
        if y < self.min.1 {
            self.min = (i, y);
        }
        if y > self.max.1 {
            self.max = (i, y);
        }
    }

    fn emit<F: Fn(usize) -> (f64, f64)>(&self, point: &F, out: &mut Vec<(f64, f64)>) {
        let mut idx = [self.first, self.min.0, self.max.0, self.last];
        idx.sort_unstable();
        let mut prev = None;
        for i in idx {
            if prev != Some(i) {
                out.push(point(i));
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
            let c =
                (((x - range.0) / (range.1 - range.0) * f64::from(w)) as usize).min(w as usize - 1);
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
    fn degenerate_inputs_do_not_panic() {
        assert!(reduce_to_columns(&[], (0.0, 1.0), 100).is_empty());
        let pts = [(0.0, 1.0), (f64::NAN, f64::NAN), (1.0, 2.0)];
        assert_eq!(reduce_to_columns(&pts, (1.0, 1.0), 100).len(), 3);
        assert_eq!(reduce_to_columns(&pts, (0.0, 1.0), 0).len(), 3);
        let only_nan = [(f64::NAN, 1.0); 5];
        assert!(reduce_to_columns(&only_nan, (0.0, 1.0), 10).is_empty());
    }
}
