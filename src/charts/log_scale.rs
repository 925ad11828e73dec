//! A logarithmic y axis: the figure's y values are replaced by their log10 (so ranges,
//! clipping, reduction and drawing all work unchanged on a linear axis of exponents), and the
//! axis is labelled as a reader expects a log axis to be, by decades: 10⁻³, 10⁻², ... and, when
//! few decades are shown, 2×10⁻³ and 5×10⁻³ between them (matplotlib's `LogLocator` with
//! `subs=(1, 2, 5)`, labelled as its `LogFormatterSciNotation` does).

use super::decimal::superscript;
use super::figure::Figure;
use super::range::AxisRange;
use super::ticks::AxisTicks;

/// Most decades a log axis shows below the top of its data: a quantity that is exactly zero
/// now and then (a conserved energy's error) would otherwise stretch the axis to 10⁻¹⁶.
pub const LOG_DECADES: f64 = 8.0;

/// log10(2) and log10(5): the places of the 2× and 5× ticks within a decade.
const LOG2: f64 = std::f64::consts::LOG10_2;
const LOG5: f64 = 0.698_970_004_336_018_8;

/// log10 of a positive finite value; `None` for zero, negatives and non-finite values (they
/// have no place on a log axis).
fn log10(v: f64) -> Option<f64> {
    (v.is_finite() && v > 0.0).then(|| v.log10())
}

/// Puts `fig`'s y axis on a log scale: every y value becomes its log10; points with y ≤ 0
/// (or not finite) become line breaks in a line series and are dropped from marker-only
/// ones; horizontal reference lines at y ≤ 0 are dropped; an explicit y range becomes the
/// log of its positive part (or automatic when it has none). When the data spans more than
/// [`LOG_DECADES`], the range is set to the top `LOG_DECADES` of it (soft: the axis may round
/// it out). Calling it on a figure already on a log scale changes nothing.
pub fn to_log_y(fig: &mut Figure) {
    if fig.y_log {
        return;
    }
    fig.y_log = true;
    for s in &mut fig.series {
        let gap = (f64::NAN, f64::NAN);
        let line = s.style.line;
        s.points = s
            .points
            .iter()
            .filter_map(|&(x, y)| match log10(y) {
                Some(l) => Some((x, l)),
                None => line.then_some(gap),
            })
            .collect();
    }
    fig.hlines = std::mem::take(&mut fig.hlines)
        .into_iter()
        .filter_map(|(y, label)| log10(y).map(|l| (l, label)))
        .collect();
    fig.y_range = fig.y_range.and_then(|(lo, hi)| {
        let hi = log10(hi)?;
        Some((log10(lo).unwrap_or(hi - LOG_DECADES), hi))
    });
    if fig.y_range.is_none() {
        fig.y_range = deep_range(fig);
        fig.soft_ranges.1 |= fig.y_range.is_some();
    }
}

/// The top [`LOG_DECADES`] of the figure's (log) y data, padded a little, when the data spans
/// more than that; `None` otherwise (the range is then fitted as usual).
fn deep_range(fig: &Figure) -> Option<AxisRange> {
    let ys = fig
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p.0.is_finite())
        .map(|p| p.1)
        .filter(|y| y.is_finite());
    let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
        (lo.min(y), hi.max(y))
    });
    (hi - lo > LOG_DECADES).then_some((hi - LOG_DECADES, hi + 0.05 * LOG_DECADES))
}

/// The label of the tick at 10^`e` × `mantissa` (1, 2 or 5): "10⁻³", "2×10⁻³".
fn decade_label(e: i32, mantissa: u32) -> String {
    let power = format!("10{}", superscript(e));
    if mantissa == 1 {
        power
    } else {
        format!("{mantissa}×{power}")
    }
}

/// The ticks inside `[lo, hi]` (in decades) of one candidate: every `every`-th decade, or
/// (`every` = 0) each decade with its 2× and 5×.
fn candidate(lo: f64, hi: f64, every: i32) -> Vec<(f64, String)> {
    let fuzz = 1e-9;
    let (first, last) = ((lo - fuzz).floor() as i64, (hi + fuzz).ceil() as i64);
    if last - first > 4000 {
        return Vec::new();
    }
    let mut out = Vec::new();
    for e in first..=last {
        let e = e as i32;
        let subs: &[(u32, f64)] = if every == 0 {
            &[(1, 0.0), (2, LOG2), (5, LOG5)]
        } else if e.rem_euclid(every) == 0 {
            &[(1, 0.0)]
        } else {
            &[]
        };
        for &(m, offset) in subs {
            let at = f64::from(e) + offset;
            if at >= lo - fuzz && at <= hi + fuzz {
                out.push((at, decade_label(e, m)));
            }
        }
    }
    out
}

/// The smallest gap (in decades) between neighbouring ticks of a candidate.
fn least_gap(every: i32) -> f64 {
    if every == 0 {
        LOG2 // 1× to 2× and 5× to 10× (2× to 5× is wider)
    } else {
        f64::from(every)
    }
}

/// The ticks of a log axis over `[lo, hi]` (decades) that is `len_px` long: the sparsest
/// candidate (1, 2, 5, 10, ... decades apart) with at most `target` ticks whose neighbours
/// are at least `least_px` apart, made denser (down to each decade with its 2× and 5×) while
/// it has fewer than `min` ticks. No factor and no offset: the labels are the values.
pub fn log_ticks(
    (lo, hi): AxisRange,
    len_px: f64,
    least_px: f64,
    target: usize,
    min: usize,
) -> AxisTicks {
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return AxisTicks::none();
    }
    let per_decade = len_px / (hi - lo);
    let fits = |every: i32| least_gap(every) * per_decade >= least_px;
    let everies = [0, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000];
    // Densest first: the first that holds no more than the target count.
    let mut i = everies
        .iter()
        .position(|&e| fits(e) && candidate(lo, hi, e).len() <= target.max(min))
        .unwrap_or(everies.len() - 1);
    while candidate(lo, hi, everies[i]).len() < min && i > 0 && fits(everies[i - 1]) {
        i -= 1;
    }
    let ticks = candidate(lo, hi, everies[i]);
    AxisTicks {
        values: ticks.iter().map(|t| t.0).collect(),
        labels: ticks.into_iter().map(|t| t.1).collect(),
        ..AxisTicks::none()
    }
}

/// An automatic log range widened to whole decades (a range within one decade would show at
/// most two of its 1, 2, 5 ticks).
pub fn whole_decades((lo, hi): AxisRange) -> AxisRange {
    let (a, b) = ((lo + 1e-9).floor(), (hi - 1e-9).ceil());
    if a.is_finite() && b.is_finite() && a < b {
        (a, b)
    } else {
        (lo.floor(), lo.floor() + 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::charts::figure::{Series, SeriesStyle};

    #[test]
    fn values_become_exponents_and_non_positive_ones_gaps() {
        let mut fig = Figure::new("t", "x", "y")
            .with_series(Series::new(
                "line",
                vec![(0.0, 1e-3), (1.0, 0.0), (2.0, 100.0), (3.0, -5.0)],
                SeriesStyle::solid(0),
            ))
            .with_series(Series::new(
                "dots",
                vec![(0.0, 10.0), (1.0, -1.0)],
                SeriesStyle::markers(1, crate::charts::Marker::Circle),
            ))
            .with_hline(1.0, "one")
            .with_hline(0.0, "zero");
        to_log_y(&mut fig);
        let line = &fig.series[0].points;
        assert_eq!(line.len(), 4);
        assert!((line[0].1 + 3.0).abs() < 1e-12 && (line[2].1 - 2.0).abs() < 1e-12);
        assert!(
            line[1].0.is_nan() && line[3].1.is_nan(),
            "zero and negative: gaps"
        );
        assert_eq!(fig.series[1].points, vec![(0.0, 1.0)], "markers dropped");
        assert_eq!(fig.hlines, vec![(0.0, "one".to_string())]);
        assert!(fig.y_log && fig.y_range.is_none());
        let before = fig.clone();
        to_log_y(&mut fig);
        assert_eq!(
            format!("{fig:?}"),
            format!("{before:?}"),
            "idempotent (NaN gaps: compare as text)"
        );
    }

    #[test]
    fn an_explicit_range_is_taken_to_logs_and_deep_data_is_cut_to_the_top_decades() {
        let mut fig = Figure::new("t", "x", "y").with_y_range(0.0, 1000.0);
        to_log_y(&mut fig);
        assert_eq!(fig.y_range, Some((3.0 - LOG_DECADES, 3.0)));
        let deep: Vec<(f64, f64)> = (0..20).map(|k| (f64::from(k), 10f64.powi(-k))).collect();
        let mut fig =
            Figure::new("t", "x", "y").with_series(Series::new("s", deep, SeriesStyle::solid(0)));
        to_log_y(&mut fig);
        let (lo, hi) = fig.y_range.expect("cut");
        assert!((lo + LOG_DECADES).abs() < 1e-12 && hi > 0.0 && fig.soft_ranges.1);
    }

    #[test]
    fn decades_are_labelled_with_superscripts_and_sparser_on_long_axes() {
        let t = log_ticks((-6.0, 0.0), 300.0, 20.0, 8, 4);
        assert_eq!(
            t.labels,
            ["10⁻⁶", "10⁻⁵", "10⁻⁴", "10⁻³", "10⁻²", "10⁻¹", "10⁰"]
        );
        assert_eq!(t.exponent, 0);
        assert!(t.offset_text.is_empty());
        let long = log_ticks((-16.0, 4.0), 200.0, 20.0, 5, 3);
        assert_eq!(long.labels, ["10⁻¹⁵", "10⁻¹⁰", "10⁻⁵", "10⁰"]);
        assert!(long.values.iter().all(|v| v.fract() == 0.0));
    }

    #[test]
    fn a_short_range_gets_the_two_and_five_ticks() {
        let t = log_ticks((-3.0, -1.0), 250.0, 20.0, 6, 4);
        assert_eq!(
            t.labels,
            [
                "10⁻³",
                "2×10⁻³",
                "5×10⁻³",
                "10⁻²",
                "2×10⁻²",
                "5×10⁻²",
                "10⁻¹"
            ]
        );
        for (v, l) in t.values.iter().zip(&t.labels) {
            let value = 10f64.powf(*v);
            let (m, e) = l.split_once("10").expect("a power of ten");
            let m: f64 = m.trim_end_matches('×').parse().unwrap_or(1.0);
            let e = e
                .replace('⁻', "-")
                .chars()
                .map(|c| {
                    "⁰¹²³⁴⁵⁶⁷⁸⁹"
                        .chars()
                        .position(|d| d == c)
                        .map_or(c, |d| char::from(b'0' + d as u8))
                })
                .collect::<String>();
            let expected = m * 10f64.powi(e.parse().expect("exponent"));
            assert!((value / expected - 1.0).abs() < 1e-9, "{l} at {v}");
        }
        assert_eq!(whole_decades((-2.7, -2.2)), (-3.0, -2.0));
        assert_eq!(whole_decades((-3.0, -1.0)), (-3.0, -1.0));
    }

    #[test]
    fn bad_ranges_give_no_ticks() {
        assert!(log_ticks((1.0, 1.0), 100.0, 20.0, 5, 3).values.is_empty());
        assert!(log_ticks((f64::NAN, 1.0), 100.0, 20.0, 5, 3)
            .values
            .is_empty());
        assert!(log_ticks((0.0, 1e9), 100.0, 20.0, 5, 3).values.len() <= 5);
    }
}
