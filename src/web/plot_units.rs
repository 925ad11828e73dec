//! The plots in the units the page shows (`display_units`): what each axis of each plot
//! measures, and a figure converted to SI (values, reference lines, ranges and axis titles).
//! Nondimensional figures are left exactly as built.

use crate::charts::Figure;

use super::chapter::PlotKind;
use super::display_units::{significant, Dimension, UnitSystem};
use super::xy_choice::XyAxes;

/// What the x and y axes of plot `kind` measure (the graph's: those of its `xy` axes), as `fig` was built (the energy plot shows
/// E − E₀ for one run but a ratio when runs are compared; the phase portrait shows v or p).
pub fn axis_dimensions(kind: PlotKind, fig: &Figure, xy: XyAxes) -> (Dimension, Dimension) {
    use Dimension::*;
    match kind {
        PlotKind::Position | PlotKind::Envelope => (Time, Length),
        PlotKind::Velocity => (Time, Velocity),
        PlotKind::Energy if fig.y_label.contains("/ E₀") => (Time, Ratio),
        PlotKind::Energy | PlotKind::EnergySplit => (Time, Energy),
        PlotKind::Growth => (Time, Length),
        PlotKind::Phase if fig.y_label.starts_with("momentum") => (Length, Momentum),
        PlotKind::Phase => (Length, Velocity),
        PlotKind::PeriodAmplitude => (Length, Time),
        PlotKind::Spectrum => (Frequency, Ratio),
        PlotKind::Delay | PlotKind::HalfPeriod => (Time, Time),
        PlotKind::Spacetime => (Length, LightTime),
        PlotKind::Xy => xy.dimensions(),
    }
}

fn scale_range(range: &mut Option<(f64, f64)>, f: f64) {
    if let Some((lo, hi)) = range {
        *range = Some((*lo * f, *hi * f));
    }
}

/// Converts `fig`, built for plot `kind`, to `units`: every point, reference line and fixed
/// range times its axis's factor, and the axis titles in that system ("time t (s)").
pub fn in_units(fig: &mut Figure, kind: PlotKind, xy: XyAxes, units: &UnitSystem) {
    if !units.is_si() {
        return;
    }
    let (dx, dy) = axis_dimensions(kind, fig, xy);
    let (fx, fy) = (units.factor(dx), units.factor(dy));
    // On a log axis the figure holds log10 y: a factor is a shift there.
    let y = |v: f64| if fig.y_log { v + fy.log10() } else { v * fy };
    for s in &mut fig.series {
        for p in &mut s.points {
            *p = (p.0 * fx, y(p.1));
        }
    }
    for line in &mut fig.vlines {
        line.0 *= fx;
    }
    for line in &mut fig.hlines {
        line.0 = y(line.0);
    }
    scale_range(&mut fig.x_range, fx);
    fig.y_range = fig.y_range.map(|(lo, hi)| (y(lo), y(hi)));
    fig.x_label = units.axis_title(&fig.x_label, dx);
    fig.y_label = units.axis_title(&fig.y_label, dy);
    if kind == PlotKind::Xy {
        fig.title = fig.title.replace('τ', "t"); // "t − r₁ against x₁", as its axes read
    }
    if kind == PlotKind::Energy {
        let f = units.factor(Dimension::Energy);
        let unit = units.unit(Dimension::Energy);
        for quantity in ["E₀ = ", "max |E − E₀| = "] {
            fig.title = quantity_in_units(&fig.title, quantity, f, unit);
        }
    }
}

/// `title` with the number after `quantity` (up to a comma or the end) times `factor`, followed
/// by `unit`: the release energy the energy plot's title quotes ("E₀ = 0.005000") in joules.
/// A title without that quantity, or whose number does not parse, is returned unchanged.
fn quantity_in_units(title: &str, quantity: &str, factor: f64, unit: &str) -> String {
    let Some(start) = title.find(quantity).map(|i| i + quantity.len()) else {
        return title.to_string();
    };
    let end = title[start..].find(',').map_or(title.len(), |i| start + i);
    match read_number(&title[start..end]) {
        Some(v) => {
            let shown = if v == 0.0 {
                "0".to_string()
            } else {
                significant(v * factor, 4)
            };
            format!("{}{shown} {unit}{}", &title[..start], &title[end..])
        }
        None => title.to_string(),
    }
}

/// A number as the charts print one: plain ("0.005000") or scientific with a superscript
/// power ("1.2×10⁻⁵", see `charts::decimal::scientific`).
fn read_number(text: &str) -> Option<f64> {
    let text = text.trim();
    let Some((mantissa, power)) = text.split_once("×10") else {
        return crate::number::parse_decimal(text).ok();
    };
    let m = crate::number::parse_decimal(mantissa).ok()?;
    Some(m * 10f64.powi(crate::charts::parse_superscript(power)?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::units::{Units, SPEED_OF_LIGHT};
    use crate::web::chapter::Chapter;
    use crate::web::figures::{build, Options};
    use crate::web::runner::Runner;
    use crate::web::selection::all;
    use crate::web::settings::Settings;

    #[test]
    fn the_energy_titles_quote_the_release_energy_in_joules() {
        let f = 2.0;
        assert_eq!(
            quantity_in_units(
                "Energy: E₀ = 0.005000, max |E − E₀|/E₀ = 1.2×10⁻⁸",
                "E₀ = ",
                f,
                "J"
            ),
            "Energy: E₀ = 0.01000 J, max |E − E₀|/E₀ = 1.2×10⁻⁸"
        );
        let zero = quantity_in_units("Energy: E₀ = 0, max |E − E₀| = 0.25", "E₀ = ", f, "J");
        assert_eq!(zero, "Energy: E₀ = 0 J, max |E − E₀| = 0.25");
        assert_eq!(
            quantity_in_units(&zero, "max |E − E₀| = ", f, "J"),
            "Energy: E₀ = 0 J, max |E − E₀| = 0.5000 J"
        );
        let tiny = quantity_in_units("max |E − E₀| = 1.5×10⁻⁵", "max |E − E₀| = ", f, "J");
        assert_eq!(tiny, "max |E − E₀| = 3.000×10⁻⁵ J");
        assert_eq!(read_number("2.5×10¹²"), Some(2.5e12));
        assert_eq!(read_number("2.5×10x"), None);
        assert_eq!(quantity_in_units("Position", "E₀ = ", f, "J"), "Position");
        assert_eq!(quantity_in_units("E₀ = many", "E₀ = ", f, "J"), "E₀ = many");
    }

    fn si(mass: f64, k: f64) -> UnitSystem {
        UnitSystem::Si(Units::new(mass, k).expect("valid units"))
    }

    #[test]
    fn a_position_plot_in_si_reads_metres_against_seconds() {
        let runner = Runner::new(Settings::new(Chapter::Relativistic).runs(), 500).expect("runs");
        let (runs, view) = (runner.runs(), runner.view());
        let natural = build(PlotKind::Position, &all(runs), &view, Options::default());
        // 4 kg on 1 N/m: t0 = 2 s, x0 = 2 c s.
        let units = si(4.0, 1.0);
        let mut fig = natural.clone();
        in_units(&mut fig, PlotKind::Position, XyAxes::default(), &units);
        assert_eq!(fig.x_label, "time t (s)");
        assert_eq!(fig.y_label, "position x (m)");
        for (a, b) in natural.series.iter().zip(&fig.series) {
            for (p, q) in a.points.iter().zip(&b.points) {
                assert!((q.0 - 2.0 * p.0).abs() <= 1e-12 * q.0.abs());
                assert!((q.1 - 2.0 * SPEED_OF_LIGHT * p.1).abs() <= 1e-9 * q.1.abs().max(1.0));
            }
        }
        let (lo, hi) = natural.x_range.expect("a time window");
        assert_eq!(fig.x_range, Some((2.0 * lo, 2.0 * hi)));
        let mut same = natural.clone();
        in_units(
            &mut same,
            PlotKind::Position,
            XyAxes::default(),
            &UnitSystem::Natural,
        );
        assert_eq!(
            same, natural,
            "natural units leave the figure exactly as built"
        );
    }

    #[test]
    fn every_plot_of_every_chapter_names_its_si_units() {
        let units = si(1.0, 1.0);
        for chapter in Chapter::ALL {
            let runner = Runner::new(Settings::new(chapter).runs(), 800).expect("runs");
            for &kind in chapter.plots() {
                let mut fig = build(
                    kind,
                    &all(runner.runs()),
                    &runner.view(),
                    Options::default(),
                );
                let (dx, dy) = axis_dimensions(kind, &fig, XyAxes::default());
                in_units(&mut fig, kind, XyAxes::default(), &units);
                for (label, d) in [(&fig.x_label, dx), (&fig.y_label, dy)] {
                    let unit = units.unit(d);
                    assert!(label.ends_with(&format!("({unit})")) || unit.is_empty());
                    assert!(!label.contains('τ'), "{chapter:?} {kind:?}: {label}");
                    assert!(!label.contains(" / c"), "{chapter:?} {kind:?}: {label}");
                }
            }
        }
    }

    #[test]
    fn on_a_log_axis_a_factor_is_a_shift() {
        let mut fig = Figure::new("t", "time τ", "amplitude A");
        fig.y_log = true;
        fig.series.push(crate::charts::Series::new(
            "a",
            vec![(1.0, -2.0)],
            crate::charts::SeriesStyle::solid(0),
        ));
        fig.y_range = Some((-3.0, 0.0));
        in_units(
            &mut fig,
            PlotKind::Envelope,
            XyAxes::default(),
            &si(1.0, 1.0),
        );
        let shift = SPEED_OF_LIGHT.log10();
        assert!((fig.series[0].points[0].1 - (shift - 2.0)).abs() < 1e-12);
        assert_eq!(fig.y_range, Some((shift - 3.0, shift)));
    }

    #[test]
    fn the_velocity_plot_moves_its_light_speed_lines_to_c_in_metres_per_second() {
        let mut s = Settings::new(Chapter::Intro);
        s.set("a", "1.5").expect("a fast release");
        let runner = Runner::new(s.runs(), 800).expect("runs");
        let mut fig = build(
            PlotKind::Velocity,
            &all(runner.runs()),
            &runner.view(),
            Options::default(),
        );
        assert!(fig.hlines.iter().any(|l| l.0 == 1.0), "drawn at v = c");
        in_units(
            &mut fig,
            PlotKind::Velocity,
            XyAxes::default(),
            &si(1.0, 1.0),
        );
        assert!(fig.hlines.iter().any(|l| l.0 == SPEED_OF_LIGHT));
        assert_eq!(fig.y_label, "velocity v (m/s)");
    }
}
