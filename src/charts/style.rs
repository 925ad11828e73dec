//! The styles every part of a chart shares: the coordinate system, text and line styles from
//! the theme, and the markers both the legend and the series draw.

use plotters::coord::types::RangedCoordf64;
use plotters::coord::CoordTranslate;
use plotters::prelude::*;
use plotters::style::text_anchor::Pos;

use super::error::{backend, ChartError};
use super::figure::{Marker, SeriesStyle};
use super::theme::Theme;

/// The coordinate system of every chart.
pub(crate) type Coord = Cartesian2d<RangedCoordf64, RangedCoordf64>;

/// A text style of `size_px` CSS px in `colour`, anchored at `pos`.
pub(crate) fn text_style(
    theme: &Theme,
    size_px: f64,
    colour: RGBColor,
    pos: Pos,
) -> TextStyle<'static> {
    TextStyle {
        font: FontDesc::new(
            FontFamily::Name(theme.font_family),
            theme.px(size_px) * theme.backend_font_factor,
            FontStyle::Normal,
        ),
        color: colour.to_backend_color(),
        pos,
    }
}

/// The line style of a series.
pub(crate) fn line_style(theme: &Theme, style: &SeriesStyle) -> ShapeStyle {
    ShapeStyle {
        color: theme.colour(style.colour).to_rgba(),
        filled: false,
        stroke_width: theme.stroke(style.width),
    }
}

/// Draws `marker` of radius `r` device pixels at each point (in the area's coordinates).
pub(crate) fn draw_markers<DB, CT, I>(
    area: &DrawingArea<DB, CT>,
    points: I,
    marker: Marker,
    r: i32,
    style: ShapeStyle,
) -> Result<(), ChartError>
where
    DB: DrawingBackend,
    CT: CoordTranslate,
    CT::From: Clone + 'static,
    I: IntoIterator<Item = CT::From>,
{
    let filled = style.filled();
    for at in points {
        let drawn = match marker {
            Marker::Circle => area.draw(&(EmptyElement::at(at) + Circle::new((0, 0), r, filled))),
            Marker::Square => {
                area.draw(&(EmptyElement::at(at) + Rectangle::new([(-r, -r), (r, r)], filled)))
            }
            Marker::Cross => area.draw(
                &(EmptyElement::at(at)
                    + PathElement::new(vec![(-r, -r), (r, r)], style)
                    + PathElement::new(vec![(-r, r), (r, -r)], style)),
            ),
            // The tip on the point (the plot's edge), the body inside the plot.
            Marker::Up => area.draw(
                &(EmptyElement::at(at)
                    + Polygon::new(vec![(0, 0), (-r, 2 * r), (r, 2 * r)], filled)),
            ),
            Marker::Down => area.draw(
                &(EmptyElement::at(at)
                    + Polygon::new(vec![(0, 0), (-r, -2 * r), (r, -2 * r)], filled)),
            ),
        };
        drawn.map_err(backend)?;
    }
    Ok(())
}
