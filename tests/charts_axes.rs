//! The axes the charts draw, over a battery of ranges and sizes, read back from the SVG by the
//! independent reader in `svg_axes` (issue 10, point 1); and that reader catches what it must.
#![cfg(not(target_arch = "wasm32"))]

mod svg_axes;

use relativistic_springs::charts::{to_log_y, to_svg_with, Figure, Series, SeriesStyle, Theme};

/// A line from (x0, y0) to (x1, y1) through 50 points, its ranges fitted by the chart.
fn line(x: (f64, f64), y: (f64, f64)) -> Figure {
    let points = (0..50)
        .map(|i| {
            let s = f64::from(i) / 49.0;
            (x.0 + s * (x.1 - x.0), y.0 + s * (y.1 - y.0))
        })
        .collect();
    Figure::new("A line", "time τ", "position x")
        .with_series(Series::new("", points, SeriesStyle::solid(0)))
        .with_legend(false)
}

/// Ranges a student meets: tiny, huge, negative, straddling zero, narrow and far from zero.
const RANGES: &[(f64, f64)] = &[
    (0.0, 1.0),
    (0.0, 1e-12),
    (-3e-12, 1e-12),
    (0.0, 1e12),
    (-1e12, 0.0),
    (-2e-5, -1e-5),
    (-1.5, 0.5),
    (1000.0001, 1000.0002),
    (999.9, 1000.1),
    (-1000.0002, -1000.0001),
    (1.0, 1.0 + 1e-11),
    (120.0, 140.0),
    (0.001, 0.002),
    (4e7, 4.00002e7),
    (-1e300, 1e300),
    (1e-300, 3e-300),
    (0.0, 40_000_000.0),
    (2.0, 2.0),
    (0.0, 0.0),
    (-7.0, -7.0),
    (3.3, 3.3000000000000003),
];

fn report(fig: &Figure, size: (u32, u32), theme: &Theme, what: &str) -> Vec<String> {
    match to_svg_with(fig, size.0, size.1, theme) {
        Ok(svg) => svg_axes::problems(&svg)
            .into_iter()
            .map(|p| format!("{what} at {size:?}: {p}"))
            .collect(),
        Err(e) => vec![format!("{what} at {size:?}: {e}")],
    }
}

#[test]
fn every_range_reads_well_at_every_size() {
    let mut bad = Vec::new();
    for &(lo, hi) in RANGES {
        for size in [(960, 540), (640, 260), (390, 240), (320, 200)] {
            bad.extend(report(
                &line((0.0, 10.0), (lo, hi)),
                size,
                &Theme::light(),
                &format!("y {lo}..{hi}"),
            ));
            bad.extend(report(
                &line((lo, hi), (0.0, 1.0)),
                size,
                &Theme::light(),
                &format!("x {lo}..{hi}"),
            ));
        }
    }
    assert!(
        bad.is_empty(),
        "{} problems:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

/// The chart of a line over x in [0, 10] and y in [−1.5, 0.5] at 640 × 360.
/// Positive ranges a log axis meets: many decades, a few, less than one, far beyond the
/// deepest decades shown, huge.
const LOG_RANGES: &[(f64, f64)] = &[
    (1e-12, 1.0),
    (1e-3, 1e-2),
    (2.1e-3, 4.9e-3),
    (0.5, 50.0),
    (1e-16, 1e-5),
    (1e3, 1e9),
    (1e-300, 1e300),
    (7.0, 7.0),
];

#[test]
fn log_axes_read_as_decades_at_every_size() {
    let mut bad = Vec::new();
    for &(lo, hi) in LOG_RANGES {
        // A geometric sweep from lo to hi, then the axis on a log scale.
        let points = (0..50)
            .map(|i| {
                let s = f64::from(i) / 49.0;
                (
                    s * 10.0,
                    10f64.powf(lo.log10() + s * (hi.log10() - lo.log10())),
                )
            })
            .collect();
        let mut fig = Figure::new("A growth", "time τ", "|E − E₀| / E₀")
            .with_series(Series::new("", points, SeriesStyle::solid(0)))
            .with_legend(false);
        to_log_y(&mut fig);
        for size in [(960, 540), (640, 260), (390, 240), (320, 200)] {
            let what = format!("log y {lo:e}..{hi:e}");
            bad.extend(report(&fig, size, &Theme::light(), &what));
            let svg = to_svg_with(&fig, size.0, size.1, &Theme::light()).expect("drawn");
            let chart = svg_axes::read(&svg).expect("read");
            let ticks = svg_axes::axes(&chart).y_ticks;
            if !ticks
                .iter()
                .all(|t| svg_axes::log_label_number(&t.text).is_some())
            {
                let texts: Vec<&str> = ticks.iter().map(|t| t.text.as_str()).collect();
                bad.push(format!("{what} at {size:?}: not powers of ten: {texts:?}"));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "{} problems:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

fn good_svg() -> String {
    to_svg_with(&line((0.0, 10.0), (-1.5, 0.5)), 640, 360, &Theme::light()).expect("an SVG")
}

/// `svg` with the `<text>` whose content is `label` (the first one) changed by `edit`, which
/// gets the element's opening tag and content.
fn edit_text(svg: &str, label: &str, edit: impl Fn(&str, &str) -> String) -> String {
    let content = format!(">\n{label}\n</text>");
    let end = svg
        .find(&content)
        .unwrap_or_else(|| panic!("{label:?} in the SVG"));
    let start = svg[..end].rfind("<text").expect("its opening tag");
    let edited = edit(&svg[start..end], label);
    format!("{}{}{}", &svg[..start], edited, &svg[end + content.len()..])
}

/// The good chart broken in ways a student would trip on, each named.
fn broken(svg: &str) -> Vec<(&'static str, String)> {
    let y_label = "0.0"; // a y tick (x ticks have no decimals on [0, 10])
    vec![
        (
            "minus zero",
            edit_text(svg, y_label, |tag, _| format!("{tag}>\n−0.0\n</text>")),
        ),
        (
            "a hyphen for minus",
            edit_text(svg, "−1.0", |tag, _| format!("{tag}>\n-1.0\n</text>")),
        ),
        (
            "two ticks the same",
            edit_text(svg, "0.5", |tag, _| format!("{tag}>\n0.0\n</text>")),
        ),
        (
            "uneven decimals",
            edit_text(svg, "0.5", |tag, _| format!("{tag}>\n0.50\n</text>")),
        ),
        (
            "too many decimals",
            svg.replace(">\n−1.5\n<", ">\n−1.50\n<")
                .replace(">\n−1.0\n<", ">\n−1.00\n<")
                .replace(">\n−0.5\n<", ">\n−0.50\n<")
                .replace(">\n0.0\n<", ">\n0.00\n<")
                .replace(">\n0.5\n<", ">\n0.50\n<"),
        ),
        (
            "small text",
            edit_text(svg, "4", |tag, l| {
                format!(
                    "{}>\n{l}\n</text>",
                    tag.replace("font-size=\"12\"", "font-size=\"10\"")
                )
            }),
        ),
        ("a label over its neighbour", {
            let x6 = svg_axes::read(svg)
                .unwrap()
                .texts
                .iter()
                .find(|t| t.text == "6")
                .unwrap()
                .x;
            edit_text(svg, "4", |tag, l| {
                let start = tag.find(" x=\"").unwrap() + 4;
                let len = tag[start..].find('"').unwrap();
                format!(
                    "{}{}{}>\n{l}\n</text>",
                    &tag[..start],
                    x6 - 8.0,
                    &tag[start + len..]
                )
            })
        }),
        (
            "a label off the canvas",
            edit_text(svg, "10", |tag, l| {
                format!("{}>\n{l}\n</text>", tag.replacen(" x=\"", " x=\"9", 1))
            }),
        ),
        (
            "a caret factor",
            svg.replace("position x", "position x  (× 10^-3)"),
        ),
    ]
}

#[test]
fn the_reader_catches_what_a_student_would_trip_on() {
    let svg = good_svg();
    assert_eq!(
        svg_axes::problems(&svg),
        Vec::<String>::new(),
        "the good chart reads well"
    );
    let cases = broken(&svg);

    for (what, broken) in cases {
        assert!(
            !svg_axes::problems(&broken).is_empty(),
            "the reader misses {what}"
        );
    }
}

/// A busy chart: a long title, a legend of five runs, long axis labels, a reference line.
fn busy(y: (f64, f64)) -> Figure {
    (0..5)
        .fold(
            Figure::new(
                "Relative energy change of five runs, thesis scheme against the accurate one",
                "time τ (units of √(m/k))",
                "(E − E₀) / E₀",
            ),
            |f, i| {
                let run = line(
                    (0.0, 60.0 + f64::from(i)),
                    (y.0, y.1 * (1.0 - 0.1 * f64::from(i))),
                );
                f.with_series(Series::new(
                    format!("run {i}: a = 0.{i}"),
                    run.series[0].points.clone(),
                    SeriesStyle::solid(i as usize),
                ))
            },
        )
        .with_hline(y.0 / 2.0 + y.1 / 2.0, "middle")
}

#[test]
fn busy_charts_read_well_at_phone_and_hidpi_sizes() {
    let mut bad = Vec::new();
    for y in [
        (-2e-5, 0.0),
        (0.0, 4e7),
        (1000.0001, 1000.0002),
        (-1.5, 0.5),
    ] {
        for size in [(960, 540), (640, 300), (390, 260)] {
            for scale in [1.0, 2.0, 3.0] {
                let theme = Theme::light().with_scale(scale);
                let px = (
                    (f64::from(size.0) * scale) as u32,
                    (f64::from(size.1) * scale) as u32,
                );
                let what = format!("y {y:?} scale {scale}");
                // The reader's sizes are device px: the 250 px rule applies to CSS px.
                let css = |p: String| {
                    !(scale > 1.0 && p.contains("labelled ticks, want 4") && size.1 < 250)
                };
                bad.extend(
                    report(&busy(y), px, &theme, &what)
                        .into_iter()
                        .filter(|p| css(p.clone())),
                );
            }
        }
    }
    assert!(
        bad.is_empty(),
        "{} problems:\n{}",
        bad.len(),
        bad.join("\n")
    );
}
