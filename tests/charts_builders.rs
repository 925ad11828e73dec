//! The plot builders: what each figure holds, and that every one renders (also from empty or
//! broken input) to well-formed SVG.
#![cfg(not(target_arch = "wasm32"))]

use std::f64::consts::PI;

use relativistic_springs::analysis::exact::COUPLED_FREQUENCY;
use relativistic_springs::charts::*;

fn parse_ok(fig: &Figure) -> String {
    let svg = to_svg(fig, 640, 400).unwrap_or_else(|e| panic!("{}: {e}", fig.title));
    roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{}: {e}", fig.title));
    svg
}

fn grid(n: usize, step: f64) -> Vec<f64> {
    (0..n).map(|i| i as f64 * step).collect()
}

/// A world line: (x, τ) points.
fn world(tau: &[f64], x: &[f64]) -> Vec<(f64, f64)> {
    x.iter().copied().zip(tau.iter().copied()).collect()
}

fn all_builders(tau: &[f64], x: &[f64], pairs: &[(f64, f64)]) -> Vec<Figure> {
    let signals = light_signals(tau, x, tau, x, 10);
    vec![
        position_velocity(tau, x, x),
        energy(tau, x),
        phase_portrait(x, x, "velocity v"),
        period_amplitude(tau, x, x, x, Some((1.0, 7.38))),
        amplitude_envelope(pairs, pairs, Some(3.0)),
        spectrum(tau, x, Some(0.22)),
        delay(tau, x, x),
        half_period(
            &[Curve::pairs("plain", pairs)],
            &[Curve::pairs("prediction", pairs)],
        ),
        speed_fraction(tau, x, x),
        spacetime(world(tau, x), Some(world(tau, x)), &signals, &signals),
    ]
}

#[test]
fn every_builder_renders_good_empty_and_broken_data() {
    let tau = grid(500, 0.02);
    let x: Vec<f64> = tau.iter().map(|t| 0.4 * t.cos()).collect();
    let pairs: Vec<(f64, f64)> = tau.iter().zip(&x).map(|(t, x)| (*t, x.abs())).collect();
    for fig in all_builders(&tau, &x, &pairs) {
        let svg = parse_ok(&fig);
        assert!(
            svg.contains(&fig.title.replace('&', "&amp;")),
            "{}",
            fig.title
        );
    }
    for fig in all_builders(&[], &[], &[]) {
        parse_ok(&fig);
    }
    let bad = [f64::NAN, f64::INFINITY, 1.0, f64::NEG_INFINITY];
    let bad_pairs = [(f64::NAN, 1.0), (2.0, f64::INFINITY)];
    for fig in all_builders(&bad, &bad, &bad_pairs) {
        parse_ok(&fig);
    }
}

#[test]
fn position_velocity_and_delay_hold_the_columns() {
    let tau = [0.0, 1.0, 2.0];
    let fig = position_velocity(&tau, &[1.0, 0.5, 0.0], &[0.0, -0.5]);
    assert_eq!(fig.series.len(), 2);
    assert_eq!(fig.series[1].points, vec![(0.0, 0.0), (1.0, -0.5)]);
    let d = delay(&tau, &[-0.5, 0.25, 1.0], &[]);
    assert_eq!(d.series.len(), 1);
    assert_eq!(
        d.series[0].points,
        vec![(0.0, 0.5), (1.0, 0.75), (2.0, 1.0)]
    );
    assert_eq!(delay(&tau, &tau, &tau).series.len(), 2);
}

#[test]
fn energy_plots_the_change_and_names_the_relative_drift() {
    let fig = energy(&[0.0, 1.0, 2.0], &[2.0, 2.004, 1.998]);
    let dy: Vec<f64> = fig.series[0].points.iter().map(|p| p.1).collect();
    assert_eq!(dy[0], 0.0);
    assert!((dy[1] - 0.004).abs() < 1e-12 && (dy[2] + 0.002).abs() < 1e-12);
    assert!(
        fig.title.contains("E₀ = 2.000000") && fig.title.contains("2.00×10⁻³"),
        "{}",
        fig.title
    );
}

#[test]
fn phase_portrait_marks_the_last_finite_state() {
    let fig = phase_portrait(
        &[1.0, 0.0, -1.0, f64::NAN],
        &[0.0, -1.0, 0.0, 0.0],
        "momentum p",
    );
    assert_eq!(fig.y_label, "momentum p");
    assert_eq!(fig.series[1].points, vec![(-1.0, 0.0)]);
    assert_eq!(fig.series[1].style.marker, Some(Marker::Circle));
}

#[test]
fn period_amplitude_keeps_the_exact_curve_and_run_in_view() {
    let a = grid(101, 0.1);
    let exact: Vec<f64> = a
        .iter()
        .map(|a| 2.0 * PI + 4.0 * a * a / (1.0 + a))
        .collect();
    let small: Vec<f64> = a
        .iter()
        .map(|a| 2.0 * PI * (1.0 + 3.0 * a * a / 16.0))
        .collect();
    let large: Vec<f64> = a.iter().map(|a| 4.0 * a + 4.0 / a).collect();
    let fig = period_amplitude(&a, &exact, &small, &large, Some((1.7, 9.1366)));
    assert_eq!(fig.series.len(), 4);
    assert!(
        fig.series[2].style.dashed && fig.series[3].style.dashed && !fig.series[0].style.dashed
    );
    assert_eq!(fig.series[1].points, vec![(1.7, 9.1366)]);
    let (lo, hi) = fig.y_range.unwrap();
    let top = exact.iter().copied().fold(0.0, f64::max);
    assert!(
        lo < 2.0 * PI && hi > top && hi < 1.2 * top,
        "{lo} {hi} (exact max {top})"
    );
    assert_eq!(fig.hlines, vec![(2.0 * PI, "2π (classical)".to_string())]);
}

#[test]
fn envelope_shows_the_blow_up_line_only_when_near() {
    let measured: Vec<(f64, f64)> = grid(50, 3.0)
        .iter()
        .map(|t| (*t, 0.01 / (1.0 - 0.04 * t / (3.0 * PI))))
        .collect();
    let near = amplitude_envelope(&measured, &measured, Some(3.0 * PI / 0.04));
    assert_eq!(near.vlines.len(), 1);
    assert!((near.vlines[0].0 - 235.619).abs() < 1e-3 && near.vlines[0].1.contains("235.6"));
    let far = amplitude_envelope(&measured[..10], &measured[..10], Some(3.0 * PI / 0.04));
    assert!(
        far.vlines.is_empty() && far.title.contains("off scale"),
        "{}",
        far.title
    );
    let (lo, hi) = near.y_range.unwrap();
    assert!(lo == 0.0 && hi > measured[49].1, "{lo} {hi}");
}

#[test]
fn spectrum_marks_root_two_over_two_pi_and_zooms_to_it() {
    assert!((COUPLED_FREQUENCY - 0.225079).abs() < 1e-6);
    let f = grid(1000, 0.01);
    let p: Vec<f64> = f
        .iter()
        .map(|f| 1.0 / (1.0 + ((f - 0.225) * 100.0).powi(2)))
        .collect();
    let fig = spectrum(&f, &p, Some(0.2251));
    assert_eq!(fig.vlines[0].0, COUPLED_FREQUENCY);
    assert_eq!(fig.x_range, Some((0.0, 5.0 * COUPLED_FREQUENCY)));
    let top = p.iter().copied().fold(0.0, f64::max);
    assert!((top - 0.8).abs() < 1e-9, "grid misses the peak: {top}");
    assert_eq!(fig.series[1].points, vec![(0.2251, top)]);
}

#[test]
fn half_period_styles_measured_solid_and_predictions_dashed() {
    let pts = [(1.0, 2.2), (3.0, 2.3)];
    let fig = half_period(
        &[
            Curve::pairs("plain κ = 1", &pts),
            Curve::pairs("rest frame κ = √(1 − v²)", &pts),
        ],
        &[
            Curve::pairs("thesis prediction", &pts),
            Curve::pairs("adiabatic", &pts).styled(SeriesStyle::solid(6)),
        ],
    );
    let styles: Vec<(usize, bool)> = fig
        .series
        .iter()
        .map(|s| (s.style.colour, s.style.dashed))
        .collect();
    assert_eq!(styles, vec![(0, false), (1, false), (2, true), (6, false)]);
    assert!(fig.series[0].style.marker.is_some());
}

#[test]
fn speed_fraction_shows_light_speed_when_it_matters() {
    let tau = [0.0, 1.0];
    let fast = speed_fraction(&tau, &[0.0, -0.95], &[0.0, 0.9]);
    assert_eq!(fast.hlines, vec![(1.0, "c".to_string())]);
    assert_eq!(fast.series[0].points[1], (1.0, 0.95));
    let slow = speed_fraction(&tau, &[0.0, 0.001], &[]);
    assert!(
        slow.hlines.is_empty() && slow.title.contains("1.00×10⁻³"),
        "{}",
        slow.title
    );
    assert_eq!(slow.series.len(), 1);
}

/// At equal scales (which the page's diagram does not use, as its x is scaled to the motion,
/// but a figure may ask for) light signals are drawn at 45°.
#[test]
fn spacetime_light_signals_are_drawn_at_45_degrees() {
    let tau = grid(400, 0.01);
    let x1: Vec<f64> = tau.iter().map(|t| 0.6 + 0.2 * (3.0 * t).sin()).collect();
    let x2 = vec![-0.6; tau.len()];
    let r: Vec<f64> = tau.iter().zip(&x1).map(|(t, x)| t - (x + 0.6)).collect();
    let signals = light_signals(&tau, &x1, &r, &x2, 40);
    let fig =
        spacetime(world(&tau, &x1), Some(world(&tau, &x2)), &signals, &[]).with_equal_aspect();
    let svg = to_svg(&fig, 700, 500).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let c = Theme::light().colour(2);
    let hex = format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2);
    let mut checked = 0;
    for n in doc
        .descendants()
        .filter(|n| n.attribute("stroke") == Some(hex.as_str()))
    {
        let pts: Vec<(f64, f64)> = n
            .attribute("points")
            .unwrap_or("")
            .split_whitespace()
            .filter_map(|p| p.split_once(','))
            .filter_map(|(a, b)| Some((a.parse().ok()?, b.parse().ok()?)))
            .collect();
        if pts.len() == 2 && (pts[1].1 - pts[0].1).abs() > 20.0 {
            let (dx, dy) = ((pts[1].0 - pts[0].0).abs(), (pts[1].1 - pts[0].1).abs());
            assert!(
                (dx - dy).abs() <= 2.0,
                "signal drawn with slope {dx} px / {dy} px"
            );
            checked += 1;
        }
    }
    assert!(checked >= 5, "{checked} signals checked");
}
