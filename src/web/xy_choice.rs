//! The graph-anything plot's choice of axes: which of the run's quantities
//! ([`crate::quantity::Quantity`], named as the CSV names its columns) goes across and which
//! up, how each axis is titled and what it measures, and the link's `&xy=x1,p1` read and
//! written. Plain data, tested natively.

use crate::quantity::Quantity;
use crate::trace::Column;

use super::chapter::Chapter;
use super::display_units::Dimension;
use super::view_choice::LeftOut;

/// The quantities along the horizontal (`x`) and vertical (`y`) axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct XyAxes {
    /// Across.
    pub x: Quantity,
    /// Up.
    pub y: Quantity,
}

impl Default for XyAxes {
    /// Mass 1's momentum against its position: the phase portrait every model has.
    fn default() -> XyAxes {
        XyAxes {
            x: Quantity::Column(Column::X1),
            y: Quantity::Column(Column::P1),
        }
    }
}

impl XyAxes {
    /// What a chapter's graph starts with: the delay against x₁ where every run's force is
    /// retarded (a plot no other one shows), else the phase portrait (chapter 4's chain, beside
    /// model R, has no retarded time).
    pub fn default_for(chapter: Chapter) -> XyAxes {
        if chapter.model().is_retarded() && chapter != Chapter::SpringBody {
            XyAxes {
                x: Quantity::Column(Column::X1),
                y: Quantity::Delay1,
            }
        } else {
            XyAxes::default()
        }
    }

    /// What the two axes measure, for the page's units.
    pub fn dimensions(self) -> (Dimension, Dimension) {
        (dimension(self.x), dimension(self.y))
    }
}

/// The quantities a chapter's graph offers: those of its model (a run of another model, such
/// as the chain beside model R, is drawn where it has both chosen quantities).
pub fn offered(chapter: Chapter) -> Vec<Quantity> {
    Quantity::offered(chapter.model())
}

/// An axis title: what the quantity is, then its symbol.
pub fn label(q: Quantity) -> &'static str {
    words(q).0
}

/// The quantity's symbol alone, for the plot's title.
pub fn symbol(q: Quantity) -> &'static str {
    words(q).1
}

/// (axis title, symbol).
fn words(q: Quantity) -> (&'static str, &'static str) {
    match q {
        Quantity::Column(c) => match c {
            Column::Tau => ("time τ", "τ"),
            Column::X1 => ("position x₁", "x₁"),
            Column::V1 => ("velocity v₁ / c", "v₁"),
            Column::P1 => ("momentum p₁", "p₁"),
            Column::X2 => ("position x₂", "x₂"),
            Column::V2 => ("velocity v₂ / c", "v₂"),
            Column::P2 => ("momentum p₂", "p₂"),
            Column::R1 => ("retarded time r₁", "r₁"),
            Column::R2 => ("retarded time r₂", "r₂"),
            Column::Energy => ("energy E", "E"),
        },
        Quantity::Delay1 => ("delay τ − r₁", "τ − r₁"),
        Quantity::Delay2 => ("delay τ − r₂", "τ − r₂"),
        Quantity::Separation => ("separation x₁ − x₂", "x₁ − x₂"),
    }
}

/// What the quantity measures.
pub fn dimension(q: Quantity) -> Dimension {
    match q {
        Quantity::Column(Column::X1 | Column::X2) | Quantity::Separation => Dimension::Length,
        Quantity::Column(Column::V1 | Column::V2) => Dimension::Velocity,
        Quantity::Column(Column::P1 | Column::P2) => Dimension::Momentum,
        Quantity::Column(Column::Energy) => Dimension::Energy,
        _ => Dimension::Time,
    }
}

/// The axes a link's `xy` value `text` ("x1,p1": across, then up) asks of `chapter`'s graph,
/// and what was left out with why. A name the chapter's runs lack leaves that axis as it was;
/// one name alone, or none, changes nothing; names past the second are left out.
pub fn choose_axes(chapter: Chapter, text: &str, from: XyAxes) -> (XyAxes, Vec<LeftOut>) {
    let offered = offered(chapter);
    // Loops and pushes rather than collects: less code in the page's wasm.
    let mut names = String::new();
    for q in &offered {
        if !names.is_empty() {
            names.push_str(", ");
        }
        names.push_str(q.name());
    }
    let mut left_out = Vec::new();
    let mut leave = |name: &str, reason: String| {
        left_out.push(LeftOut {
            name: name.to_string(),
            reason,
        })
    };
    if !text.contains(',') {
        let reason = "needs two column names, across then up, as in x1,p1".to_string();
        leave(text, reason);
        return (from, left_out);
    }
    let mut axes = from;
    for (i, name) in text.split(',').map(str::trim).enumerate() {
        let found = offered.iter().copied().find(|q| q.name() == name);
        match (i, found) {
            (0, Some(q)) => axes.x = q,
            (1, Some(q)) => axes.y = q,
            (0 | 1, None) => leave(
                name,
                format!("not a column of this chapter's runs (they have {names})"),
            ),
            _ => leave(name, "only two names are used: across, then up".into()),
        }
    }
    (axes, left_out)
}

/// The link's `xy` value for `axes`: empty when it is the chapter's own choice.
pub fn xy_value(chapter: Chapter, axes: XyAxes) -> String {
    if axes == XyAxes::default_for(chapter) {
        return String::new();
    }
    format!("{},{}", axes.x.name(), axes.y.name())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reasons(left: &[LeftOut]) -> Vec<(&str, &str)> {
        left.iter()
            .map(|l| (l.name.as_str(), l.reason.as_str()))
            .collect()
    }

    #[test]
    fn a_link_names_the_axes_across_then_up_with_the_csv_column_names() {
        let start = XyAxes::default_for(Chapter::Delayed);
        assert_eq!(start.y, Quantity::Delay1);
        let (axes, left) = choose_axes(Chapter::Delayed, "x1,p1", start);
        assert_eq!(axes, XyAxes::default());
        assert!(left.is_empty());
        assert_eq!(xy_value(Chapter::Delayed, axes), "x1,p1");
        assert_eq!(xy_value(Chapter::Delayed, start), "");
        let (axes, _) = choose_axes(Chapter::Combined, " tau , separation", start);
        assert_eq!(
            (axes.x.name(), axes.y.name()),
            ("tau", "separation"),
            "spaces around names are dropped"
        );
    }

    #[test]
    fn unknown_single_and_extra_names_are_left_out_with_a_reason() {
        let start = XyAxes::default_for(Chapter::Intro);
        // A two-mass column in a one-mass chapter is not offered: that axis stays.
        let (axes, left) = choose_axes(Chapter::Intro, "x2,energy", start);
        assert_eq!(axes.x, start.x);
        assert_eq!(axes.y, Quantity::Column(Column::Energy));
        let why = reasons(&left);
        assert_eq!(why.len(), 1);
        assert_eq!(
            why[0],
            (
                "x2",
                "not a column of this chapter's runs (they have tau, x1, v1, p1, energy)"
            )
        );
        let (axes, left) = choose_axes(Chapter::Delayed, "x1", start);
        assert_eq!(axes, start, "one name changes nothing");
        assert_eq!(
            reasons(&left),
            [("x1", "needs two column names, across then up, as in x1,p1")]
        );
        let (axes, left) = choose_axes(Chapter::Combined, "x1,v1,p1", start);
        assert_eq!(axes.y, Quantity::Column(Column::V1));
        assert_eq!(
            reasons(&left),
            [("p1", "only two names are used: across, then up")]
        );
    }

    #[test]
    fn titles_symbols_and_dimensions() {
        assert_eq!(label(Quantity::Delay1), "delay τ − r₁");
        assert_eq!(symbol(Quantity::Delay1), "τ − r₁");
        assert_eq!(symbol(Quantity::Separation), "x₁ − x₂");
        assert_eq!(symbol(Quantity::Column(Column::P1)), "p₁");
        assert_eq!(symbol(Quantity::Column(Column::V2)), "v₂");
        let axes = XyAxes::default_for(Chapter::Combined);
        assert_eq!(axes.dimensions(), (Dimension::Length, Dimension::Time));
        assert_eq!(
            dimension(Quantity::Column(Column::Energy)),
            Dimension::Energy
        );
        // Every offered quantity of every chapter has a title of its own.
        for c in Chapter::ALL {
            let mut titles: Vec<&str> = offered(c).into_iter().map(label).collect();
            let n = titles.len();
            titles.dedup();
            assert_eq!(titles.len(), n, "{c:?}");
        }
    }
}
