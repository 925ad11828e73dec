//! The spacetime diagram of the delayed models: position across, time up, the world lines of
//! both masses and the light signals that carry the spring force from one to the other.

use super::figure::{Figure, Marker, Series, SeriesStyle};

/// One light signal, from the source mass at its retarded time to the test mass now; each
/// event is (x, τ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightSignal {
    /// Emission event (x_source(r), r).
    pub source: (f64, f64),
    /// Reception event (x_test(τ), τ).
    pub test: (f64, f64),
}

/// The signals received by the test mass at every `every`-th sample: at `tau[i]` it is at
/// `x_test[i]` and feels the source where it was at the retarded time `r[i]`, its position
/// interpolated linearly in the source's column. Before the first sample the source is taken
/// at its first position (held at rest before release); samples whose retarded time is not
/// finite or lies after the last sample are skipped. `tau` must increase.
pub fn light_signals(
    tau: &[f64],
    x_test: &[f64],
    r: &[f64],
    x_source: &[f64],
    every: usize,
) -> Vec<LightSignal> {
    let n = tau.len().min(x_test.len()).min(r.len()).min(x_source.len());
    (0..n)
        .step_by(every.max(1))
        .filter_map(|i| {
            let xs = interpolate(&tau[..n], &x_source[..n], r[i])?;
            let test = (x_test[i], tau[i]);
            (test.0.is_finite() && test.1.is_finite()).then_some(LightSignal {
                source: (xs, r[i]),
                test,
            })
        })
        .collect()
}

/// Linear interpolation of `y(t)` at `at`; the first value before the start, `None` after
/// the end or for a non-finite time.
fn interpolate(t: &[f64], y: &[f64], at: f64) -> Option<f64> {
    if !at.is_finite() || t.is_empty() {
        return None;
    }
    let k = t.partition_point(|s| *s < at);
    if k == 0 {
        return Some(y[0]);
    }
    if k == t.len() {
        return (at == t[k - 1]).then(|| y[k - 1]);
    }
    let (t0, t1, y0, y1) = (t[k - 1], t[k], y[k - 1], y[k]);
    let w = if t1 > t0 { (at - t0) / (t1 - t0) } else { 1.0 };
    Some(y0 + w * (y1 - y0))
}

/// The spacetime diagram: x across, τ up, the world lines of mass 1 and, if given, mass 2
/// (as (x, τ) points) and the light signals as separate segments: `signals` thin, `now` (the
/// signals received at the cursor) bold, their emission events marked. Both axes fit the
/// data (x scaled to the motion, so the world lines fill the plot even when the run is long
/// against the separation); set the ranges to show a window.
pub fn spacetime(
    mass1: Vec<(f64, f64)>,
    mass2: Option<Vec<(f64, f64)>>,
    signals: &[LightSignal],
    now: &[LightSignal],
) -> Figure {
    let rays = |signals: &[LightSignal]| -> Vec<(f64, f64)> {
        signals
            .iter()
            .flat_map(|s| [s.source, s.test, (f64::NAN, f64::NAN)])
            .collect()
    };
    let mut fig = Figure::new("Spacetime diagram", "position x", "time τ")
        .with_series(Series::new("mass 1", mass1, SeriesStyle::solid(0)));
    if let Some(mass2) = mass2 {
        fig = fig.with_series(Series::new("mass 2", mass2, SeriesStyle::solid(1)));
    }
    if !signals.is_empty() {
        let thin = SeriesStyle::solid(2).with_width(0.8);
        fig = fig.with_series(Series::new("", rays(signals), thin));
    }
    let emitted: Vec<(f64, f64)> = now.iter().map(|s| s.source).collect();
    fig.with_series(Series::new(
        "light signals now",
        rays(now),
        SeriesStyle::solid(2).with_width(2.0),
    ))
    .with_series(Series::new(
        "",
        emitted,
        SeriesStyle::markers(2, Marker::Square).with_width(1.0),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signals_from_a_static_source_run_at_light_speed() {
        let tau: Vec<f64> = (0..1000).map(|i| i as f64 * 0.01).collect();
        let x1: Vec<f64> = tau.iter().map(|t| 0.5 + 0.1 * t.sin()).collect();
        let x2 = vec![-1.0; tau.len()];
        let r: Vec<f64> = tau.iter().zip(&x1).map(|(t, x)| t - (x + 1.0)).collect();
        let signals = light_signals(&tau, &x1, &r, &x2, 50);
        assert_eq!(signals.len(), 20);
        for s in &signals {
            let (dx, dt) = (s.test.0 - s.source.0, s.test.1 - s.source.1);
            assert!((dx.abs() - dt).abs() < 1e-12, "slope {dx} / {dt}");
        }
    }

    #[test]
    fn interpolation_is_exact_for_a_uniformly_moving_source() {
        let tau: Vec<f64> = (0..100).map(|i| i as f64 * 0.1).collect();
        let x2: Vec<f64> = tau.iter().map(|t| -2.0 + 0.3 * t).collect();
        assert!((interpolate(&tau, &x2, 4.537).unwrap() - (-2.0 + 0.3 * 4.537)).abs() < 1e-12);
        assert_eq!(interpolate(&tau, &x2, -3.0), Some(-2.0));
        assert_eq!(interpolate(&tau, &x2, 100.0), None);
        assert_eq!(interpolate(&tau, &x2, f64::NAN), None);
        assert_eq!(interpolate(&[], &[], 1.0), None);
    }

    #[test]
    fn spacetime_has_world_lines_and_signal_segments_fitted_to_the_motion() {
        let world = |x: f64| vec![(x, 0.0), (x, 1.0), (x, 2.0)];
        let s = LightSignal {
            source: (-1.0, 0.0),
            test: (1.0, 2.0),
        };
        let fig = spacetime(world(1.0), Some(world(-1.0)), &[s, s], &[s]);
        assert!(!fig.equal_aspect && fig.x_range.is_none() && fig.y_range.is_none());
        let labels: Vec<&str> = fig.series.iter().map(|s| s.label.as_str()).collect();
        assert_eq!(labels, ["mass 1", "mass 2", "", "light signals now", ""]);
        assert_eq!(fig.series[0].points[2], (1.0, 2.0));
        assert_eq!(
            fig.series[2].points.len(),
            6,
            "two thin segments with their breaks"
        );
        assert_eq!(fig.series[3].points.len(), 3);
        assert_eq!(
            fig.series[4].points,
            vec![(-1.0, 0.0)],
            "the emission event"
        );
        assert_eq!(spacetime(world(0.0), None, &[], &[]).series.len(), 3);
    }
}
