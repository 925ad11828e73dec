//! Reference lines across the plot (light speed, a blow-up time, a limit), dashed, each
//! labelled at its top (vertical lines) or right end (horizontal ones), inside the plot.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::figure::Figure;
use super::labels::LabelKind;
use super::range::AxisRange;
use super::sketch::Sketch;
use super::text::text_width;
use super::theme::Theme;

/// The dashes of the straight line from `a` to `b` (device px): `dash` on, `space` off.
fn dashes(a: (i32, i32), b: (i32, i32), dash: i32, space: i32) -> Vec<Vec<(i32, i32)>> {
    let (dx, dy) = (f64::from(b.0 - a.0), f64::from(b.1 - a.1));
    let length = dx.hypot(dy);
    let at = |s: f64| {
        let f = if length > 0.0 { s / length } else { 0.0 };
        (
            (f64::from(a.0) + f * dx).round() as i32,
            (f64::from(a.1) + f * dy).round() as i32,
        )
    };
    let (dash, period) = (f64::from(dash.max(1)), f64::from((dash + space).max(1)));
    let mut out = Vec::new();
    let mut s = 0.0;
    while s < length {
        out.push(vec![at(s), at((s + dash).min(length))]);
        s += period;
    }
    out
}

/// Sketches the reference lines of `fig` shown in the ranges `(x, y)`, at the pixels `to_px`
/// gives, with their labels.
pub(crate) fn sketch_reference_lines(
    sketch: &mut Sketch,
    fig: &Figure,
    to_px: &dyn Fn(f64, f64) -> (i32, i32),
    theme: &Theme,
    (x, y): (AxisRange, AxisRange),
) {
    let style = ShapeStyle {
        color: theme.reference.to_rgba(),
        filled: false,
        stroke_width: theme.stroke(1.0),
    };
    let (dash, space) = (theme.px_i(5.0, 1), theme.px_i(4.0, 1));
    let off = f64::from(theme.px_i(4.0, 1));
    let inside = |v: f64, (lo, hi): AxisRange| v.is_finite() && v >= lo && v <= hi;
    let line = |a: (i32, i32), b: (i32, i32), sketch: &mut Sketch| {
        for piece in dashes(a, b, dash, space) {
            sketch.path(piece, style);
        }
    };
    for (vx, label) in fig.vlines.iter().filter(|(v, _)| inside(*v, x)) {
        let (top, bottom) = (to_px(*vx, y.1), to_px(*vx, y.0));
        line(bottom, top, sketch);
        // A label goes right of its line where it fits before the plot's right edge (its width
        // estimated generously, as for the legend), else left of it, to stay inside the plot.
        let width = text_width(label, theme.px(theme.tick_px));
        let room_right = f64::from(to_px(x.1, y.1).0 - top.0) - off;
        let room_left = f64::from(top.0 - to_px(x.0, y.1).0) - off;
        let left_of = width > room_right && room_left > room_right;
        let (dx, h) = if left_of {
            (-off, HPos::Right)
        } else {
            (off, HPos::Left)
        };
        let at = (f64::from(top.0) + dx, f64::from(top.1) + off);
        sketch.coloured(
            theme,
            LabelKind::Reference,
            label,
            theme.reference,
            Pos::new(h, VPos::Top),
            at,
        );
    }
    for (hy, label) in fig.hlines.iter().filter(|(v, _)| inside(*v, y)) {
        let (left, right) = (to_px(x.0, *hy), to_px(x.1, *hy));
        line(left, right, sketch);
        // Labels of lines in the top part of the plot go below them, to stay inside it.
        let below = *hy > y.0 + 0.6 * (y.1 - y.0);
        let (dy, v) = if below {
            (off, VPos::Top)
        } else {
            (-off, VPos::Bottom)
        };
        let at = (f64::from(right.0) - off, f64::from(right.1) + dy);
        sketch.coloured(
            theme,
            LabelKind::Reference,
            label,
            theme.reference,
            Pos::new(HPos::Right, v),
            at,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dashes_cover_the_line_in_steps_of_dash_and_space() {
        let d = dashes((0, 0), (0, 20), 5, 4);
        assert_eq!(
            d,
            vec![
                vec![(0, 0), (0, 5)],
                vec![(0, 9), (0, 14)],
                vec![(0, 18), (0, 20)]
            ]
        );
        assert_eq!(dashes((3, 3), (3, 3), 5, 4), Vec::<Vec<(i32, i32)>>::new());
    }
}
