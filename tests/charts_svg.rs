//! SVG output of the charts module: well-formed, complete, robust to bad data, and the same
//! whether drawn in one layer or as axes plus series.
#![cfg(not(target_arch = "wasm32"))]

use plotters::prelude::*;
use relativistic_springs::charts::{
    draw, draw_axes, draw_series, draw_series_dashing, to_svg, to_svg_with, ChartError, Figure,
    Marker, Series, SeriesStyle, Theme,
};

/// Parses the SVG (panicking with the parser's message if it is not well-formed XML).
fn parse(svg: &str) -> roxmltree::Document<'_> {
    roxmltree::Document::parse(svg).unwrap_or_else(|e| panic!("not well-formed: {e}\n{svg}"))
}

fn texts(doc: &roxmltree::Document) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(|t| t.trim().to_string()))
        .collect()
}

/// The `points` attributes of the polylines stroked in `colour`.
fn polylines<'a>(doc: &'a roxmltree::Document, colour: RGBColor) -> Vec<&'a str> {
    let hex = format!("#{:02X}{:02X}{:02X}", colour.0, colour.1, colour.2);
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(hex.as_str()))
        .filter_map(|n| n.attribute("points"))
        .collect()
}

fn sine(n: usize, phase: f64) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| (i as f64 * 0.1, (i as f64 * 0.1 + phase).sin()))
        .collect()
}

fn three_series() -> Figure {
    (0..3)
        .fold(
            Figure::new("Position & <velocity>", "τ", "x, v"),
            |f, i| {
                f.with_series(Series::new(
                    format!("s{i}"),
                    sine(200, i as f64),
                    SeriesStyle::solid(i),
                ))
            },
        )
        .with_legend(false)
}

#[test]
fn svg_is_well_formed_with_title_labels_and_one_polyline_per_series() {
    let svg = to_svg(&three_series(), 640, 360).unwrap();
    let doc = parse(&svg);
    let t = texts(&doc);
    for want in ["Position & <velocity>", "τ", "x, v"] {
        assert!(t.iter().any(|s| s == want), "{want:?} missing from {t:?}");
    }
    let theme = Theme::light();
    for i in 0..3 {
        let lines = polylines(&doc, theme.colour(i));
        assert_eq!(lines.len(), 1, "series {i}");
        assert_eq!(
            lines[0].split_whitespace().count(),
            200,
            "series {i} points"
        );
    }
}

#[test]
fn legend_lists_every_labelled_series_once() {
    let fig = three_series().with_legend(true);
    let doc_svg = to_svg(&fig, 640, 360).unwrap();
    let doc = parse(&doc_svg);
    let t = texts(&doc);
    for i in 0..3 {
        assert_eq!(t.iter().filter(|s| *s == &format!("s{i}")).count(), 1);
        // the legend sample plus the data line
        assert_eq!(polylines(&doc, Theme::light().colour(i)).len(), 2);
    }
}

#[test]
fn data_at_the_range_corners_lands_on_the_plot_corners() {
    let fig = Figure::new("", "x", "y")
        .with_series(Series::new(
            "",
            vec![(0.0, -1.0), (2.0, 3.0)],
            SeriesStyle::solid(0),
        ))
        .with_x_range(0.0, 2.0)
        .with_y_range(-1.0, 3.0);
    let mut svg = String::new();
    let frame = {
        let root = SVGBackend::with_string(&mut svg, (500, 300)).into_drawing_area();
        draw(&fig, &root, &Theme::light()).unwrap()
    };
    let (left, top, w, h) = frame.plot_rect();
    let doc = parse(&svg);
    let want = format!(
        "{},{} {},{}",
        left,
        top + h as i32 - 1,
        left + w as i32 - 1,
        top
    );
    let drawn: Vec<&str> = polylines(&doc, Theme::light().colour(0))
        .into_iter()
        .map(str::trim)
        .collect();
    assert_eq!(drawn, vec![want.as_str()]);
    assert_eq!(frame.x_range(), (0.0, 2.0));
    assert!(frame.matches(&fig));
}

#[test]
fn two_layers_draw_the_same_series_as_one() {
    let fig = three_series().with_vline(3.0, "line");
    let theme = Theme::light();
    let single = to_svg_with(&fig, 600, 300, &theme).unwrap();
    let (mut axes_svg, mut series_svg) = (String::new(), String::new());
    {
        let axes_area = SVGBackend::with_string(&mut axes_svg, (600, 300)).into_drawing_area();
        let overlay = SVGBackend::with_string(&mut series_svg, (600, 300)).into_drawing_area();
        let t = theme.clone().with_svg_fonts();
        let frame = draw_axes(&fig, &axes_area, &t).unwrap();
        draw_series(&fig, &overlay, &frame, &t).unwrap();
    }
    let (one, axes, over) = (parse(&single), parse(&axes_svg), parse(&series_svg));
    assert!(texts(&over).is_empty(), "the series layer draws no text");
    assert!(!texts(&axes).is_empty());
    for i in 0..3 {
        let c = theme.colour(i);
        assert!(polylines(&axes, c).is_empty());
        assert_eq!(polylines(&over, c), polylines(&one, c));
    }
}

#[test]
fn series_on_an_area_of_another_size_is_an_error() {
    let fig = three_series();
    let (mut a, mut b) = (String::new(), String::new());
    let frame = {
        let area = SVGBackend::with_string(&mut a, (400, 300)).into_drawing_area();
        draw_axes(&fig, &area, &Theme::light()).unwrap()
    };
    let area = SVGBackend::with_string(&mut b, (401, 300)).into_drawing_area();
    let err = draw_series(&fig, &area, &frame, &Theme::light()).unwrap_err();
    assert!(matches!(err, ChartError::FrameMismatch { .. }), "{err}");
}

#[test]
fn nan_infinite_and_empty_series_draw_an_empty_or_partial_chart() {
    let mut broken = sine(50, 0.0);
    broken[10] = (f64::NAN, 0.0);
    broken[20] = (1.0, f64::INFINITY);
    let fig = Figure::new("bad data", "x", "y")
        .with_series(Series::new("empty", vec![], SeriesStyle::solid(0)))
        .with_series(Series::new(
            "nan",
            vec![(f64::NAN, f64::NAN); 4],
            SeriesStyle::solid(1),
        ))
        .with_series(Series::new("broken", broken, SeriesStyle::solid(2)))
        .with_series(Series::new(
            "dots",
            vec![(f64::NAN, 1.0), (1.0, 0.5)],
            SeriesStyle::markers(3, Marker::Circle),
        ))
        .with_vline(f64::NAN, "nowhere")
        .with_legend(false);
    let svg = to_svg(&fig, 400, 300).unwrap();
    let doc = parse(&svg);
    let theme = Theme::light();
    assert!(polylines(&doc, theme.colour(0)).is_empty());
    assert!(polylines(&doc, theme.colour(1)).is_empty());
    let pieces = polylines(&doc, theme.colour(2));
    assert_eq!(pieces.len(), 3, "two breaks give three pieces");
    let circles = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .count();
    assert_eq!(circles, 1);
    let only_nan = Figure::new("t", "x", "y").with_series(Series::new(
        "n",
        vec![(f64::NAN, 0.0)],
        SeriesStyle::solid(0),
    ));
    parse(&to_svg(&only_nan, 300, 200).unwrap());
}

#[test]
fn bad_ranges_and_sizes_are_errors_not_panics() {
    let fig = three_series().with_x_range(1.0, f64::INFINITY);
    assert!(matches!(
        to_svg(&fig, 400, 300),
        Err(ChartError::InvalidRange { axis: "x", .. })
    ));
    for (w, h) in [(0, 0), (10, 300), (400, 10)] {
        let err = to_svg(&three_series(), w, h).unwrap_err();
        assert!(matches!(err, ChartError::TooSmall { .. }), "{w}x{h}: {err}");
    }
    assert!(matches!(
        to_svg(&three_series(), 50_000, 300),
        Err(ChartError::TooLarge { .. })
    ));
    let huge = Figure::new("", "", "").with_series(Series::new(
        "",
        vec![(0.0, -1e308), (1.0, 1e308)],
        SeriesStyle::solid(0),
    ));
    assert!(to_svg(&huge, 300, 200).is_err());
}

/// The `stroke-width` of the series' polylines and the title's `font-size`.
fn widths(svg: &str, colour: RGBColor, title: &str) -> (Vec<String>, String) {
    let doc = parse(svg);
    let hex = format!("#{:02X}{:02X}{:02X}", colour.0, colour.1, colour.2);
    let strokes = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(hex.as_str()))
        .filter_map(|n| n.attribute("stroke-width").map(str::to_string))
        .collect();
    let font = doc
        .descendants()
        .find(|n| n.has_tag_name("text") && n.text().map(str::trim) == Some(title))
        .and_then(|n| n.attribute("font-size").map(str::to_string))
        .unwrap_or_default();
    (strokes, font)
}

#[test]
fn theme_scale_doubles_line_widths_and_font_sizes() {
    let fig = three_series();
    let one = to_svg_with(&fig, 600, 300, &Theme::light()).unwrap();
    let two = to_svg_with(&fig, 1200, 600, &Theme::light().with_scale(2.0)).unwrap();
    let c = Theme::light().colour(0);
    let (s1, f1) = widths(&one, c, "Position & <velocity>");
    let (s2, f2) = widths(&two, c, "Position & <velocity>");
    assert_eq!(s1, vec!["2"]);
    assert_eq!(s2, vec!["4"]);
    let (f1, f2): (f64, f64) = (f1.parse().unwrap(), f2.parse().unwrap());
    assert!(
        (f1 - 16.0).abs() < 1e-9 && (f2 - 32.0).abs() < 1e-9,
        "{f1} {f2}"
    );
}

#[test]
fn dashed_series_and_markers_are_drawn() {
    let fig = Figure::new("", "", "")
        .with_series(Series::new("limit", sine(100, 0.0), SeriesStyle::dashed(1)))
        .with_series(Series::new(
            "now",
            vec![(1.0, 0.5), (2.0, 0.1)],
            SeriesStyle::markers(0, Marker::Square),
        ))
        .with_legend(false);
    let doc_s = to_svg(&fig, 500, 300).unwrap();
    let doc = parse(&doc_s);
    assert!(
        polylines(&doc, Theme::light().colour(1)).len() > 10,
        "dashes"
    );
    let hex = "#0072B2";
    let squares = doc
        .descendants()
        .filter(|n| n.has_tag_name("rect") && n.attribute("fill") == Some(hex))
        .count();
    assert_eq!(squares, 2);
}

/// A backend with dashes of its own (a canvas) is asked to set them around each dashed series
/// and then strokes each piece of the curve once; without, plotters draws every dash as a line
/// of its own. The solid series is drawn the same either way.
#[test]
fn a_backend_with_its_own_dashes_strokes_a_dashed_curve_in_one_path() {
    let fig = Figure::new("t", "x", "y")
        .with_series(Series::new("solid", sine(400, 0.0), SeriesStyle::solid(0)))
        .with_series(Series::new(
            "dashed",
            sine(400, 1.0),
            SeriesStyle::dashed(1),
        ))
        .with_legend(false);
    let theme = Theme::light().with_svg_fonts();
    let (mut axes_svg, mut plotters_dashes, mut own_dashes) =
        (String::new(), String::new(), String::new());
    let mut asked: Vec<Vec<f64>> = Vec::new();
    {
        let axes = SVGBackend::with_string(&mut axes_svg, (600, 300)).into_drawing_area();
        let frame = draw_axes(&fig, &axes, &theme).unwrap();
        let plain = SVGBackend::with_string(&mut plotters_dashes, (600, 300)).into_drawing_area();
        draw_series(&fig, &plain, &frame, &theme).unwrap();
        let own = SVGBackend::with_string(&mut own_dashes, (600, 300)).into_drawing_area();
        let mut set = |pattern: &[f64]| asked.push(pattern.to_vec());
        draw_series_dashing(&fig, &own, &frame, &theme, Some(&mut set)).unwrap();
    }
    let (dash, gap) = (f64::from(theme.px_i(7.0, 1)), f64::from(theme.px_i(5.0, 1)));
    assert_eq!(
        asked,
        vec![vec![dash, gap], vec![]],
        "set before the dashed series, cleared after"
    );
    let (plain, own) = (parse(&plotters_dashes), parse(&own_dashes));
    let dashed = theme.colour(1);
    let lines = |doc: &roxmltree::Document| {
        polylines(doc, dashed).len() + doc.descendants().filter(|n| n.has_tag_name("line")).count()
    };
    assert_eq!(
        polylines(&own, dashed).len(),
        1,
        "one path for the whole dashed curve"
    );
    assert!(lines(&plain) > 20, "plotters' dashes: {}", lines(&plain));
    assert_eq!(
        polylines(&own, theme.colour(0)),
        polylines(&plain, theme.colour(0))
    );
}
