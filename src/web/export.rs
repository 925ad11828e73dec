//! Export of what a widget shows: a recorded run as CSV with the columns of `springs simulate`,
//! and a plot as an SVG document drawn by the same chart code as the canvas (`charts::to_svg`).
//!
//! The text-making parts name no browser API and are tested natively; the `Widget` methods the
//! page's export buttons call exist only on wasm32.

use plotters::prelude::{IntoDrawingArea, SVGBackend};

use crate::charts::{
    draw, mark_clipped, nice_bounds, reduce_to_columns, ChartError, Figure, Theme,
};

use crate::csv::{sample_columns, trace_csv};

use super::chapter::PlotKind;
use super::plot_figure::{panel_figure, PanelAsk};
use super::runner::View;
use super::selection::Pick;
use crate::experiment::Run;

/// Columns per pixel of an exported plot's width: finer than the page, so print stays smooth.
const SVG_COLUMNS_PER_PX: u32 = 2;

/// The CSV of one run: the columns `springs simulate` writes for its model.
pub fn run_csv(run: &Run) -> String {
    trace_csv(run.trace(), sample_columns(run.params().is_two_mass()))
}

/// Reduces every series of `fig` to a few points per column of a `width` px plot (the drawn
/// envelope is unchanged; an SVG of a 10^5-point run stays small).
fn reduce_for_print(fig: &mut Figure, width: u32) {
    let xs = fig.series.iter().flat_map(|s| s.points.iter()).map(|p| p.0);
    let finite = xs.filter(|x| x.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
        (lo.min(x), hi.max(x))
    });
    let range = fig.x_range.unwrap_or((lo, hi));
    let columns = width.saturating_mul(SVG_COLUMNS_PER_PX);
    for s in &mut fig.series {
        s.points = reduce_to_columns(&s.points, range, columns);
    }
}

/// A panel's figure as the page shows it, ready for print: its clipped run (if any) set aside,
/// with the y axis fitted to the others and the run marked where it leaves the plot.
fn print_figure(kind: PlotKind, picks: &[Pick], view: &View, ask: &PanelAsk, width: u32) -> Figure {
    let pf = panel_figure(kind, picks, view, ask);
    let bounds = pf.clipped.and_then(|_| pf.fit_bounds());
    let mut fig = pf.fig;
    if let (Some(run), Some((lo, hi))) = (pf.clipped, bounds) {
        let y = nice_bounds(lo, hi);
        fig.y_range = Some(y);
        fig.soft_ranges.1 = true;
        let x = fig
            .x_range
            .or_else(|| crate::charts::data_bounds(&fig, None).0);
        if let Some(x) = x {
            mark_clipped(&mut fig, run, x, y);
        }
    }
    reduce_for_print(&mut fig, width);
    fig
}

/// The plot `kind` as `view` shows it (cursor, time window), each of `panels` (the runs each
/// panel shows, asked as `asks` says) side by side, as an SVG document of `width` × `height`
/// px.
pub fn plot_svg(
    kind: PlotKind,
    panels: &[Vec<Pick>],
    view: &View,
    asks: &[PanelAsk],
    (width, height): (u32, u32),
) -> Result<String, ChartError> {
    if width > 20_000 || height > 20_000 {
        return Err(ChartError::TooLarge { width, height });
    }
    let theme = Theme::light().with_svg_fonts();
    let count = panels.len().max(1);
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        let areas = root.split_evenly((1, count));
        let each = width / count as u32;
        for (i, (picks, area)) in panels.iter().zip(&areas).enumerate() {
            let ask = asks.get(i).copied().unwrap_or_default();
            draw(&print_figure(kind, picks, view, &ask, each), area, &theme)?;
        }
        root.present()
            .map_err(|e| ChartError::Backend(e.to_string()))?;
    }
    Ok(out)
}

#[cfg(target_arch = "wasm32")]
mod wasm {
    use wasm_bindgen::prelude::*;

    use super::super::widget::Widget;
    use super::{plot_svg, run_csv};

    fn js_error(message: String) -> JsValue {
        js_sys::Error::new(&message).into()
    }

    #[wasm_bindgen]
    impl Widget {
        /// Run `run` (0 = the main one) as CSV text, with the columns of `springs simulate`.
        pub fn export_csv(&self, run: usize) -> Result<String, JsValue> {
            let runs = self.export_runs();
            let count = runs.len();
            runs.get(run)
                .map(run_csv)
                .ok_or_else(|| js_error(format!("run {run}: this widget has {count} runs")))
        }

        /// Plot `plot` (in page order) as an SVG document of `width` × `height` px, as shown now
        /// (the runs shown, in panels or overlaid, zoomed, on a log axis as on the page).
        pub fn export_svg(&self, plot: usize, width: u32, height: u32) -> Result<String, JsValue> {
            let count = self.export_plot_kinds().len();
            let (kind, asks) = self
                .export_plot(plot)
                .ok_or_else(|| js_error(format!("plot {plot}: this widget has {count} plots")))?;
            let panels = self.export_selection().panels(kind, self.export_runs());
            plot_svg(kind, &panels, &self.export_view(), &asks, (width, height))
                .map_err(|e| js_error(e.to_string()))
        }

        /// The plots' short names (for file names), in page order.
        pub fn export_plot_names(&self) -> Vec<String> {
            self.export_plot_kinds()
                .iter()
                .map(|&k| k.name().to_string())
                .collect()
        }

        /// The runs' legend labels, main run first.
        pub fn export_run_labels(&self) -> Vec<String> {
            self.export_runs()
                .iter()
                .map(|r| r.spec().label.clone())
                .collect()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::web::selection::all;

    fn svg(
        kind: PlotKind,
        runs: &[Run],
        view: &View,
        size: (u32, u32),
    ) -> Result<String, ChartError> {
        plot_svg(kind, &[all(runs)], view, &[PanelAsk::default()], size)
    }

    #[test]
    fn every_plot_of_a_chapter_exports_as_an_svg_document() {
        use crate::web::chapter::Chapter;
        use crate::web::runner::Runner;
        use crate::web::settings::Settings;
        for chapter in [Chapter::Relativistic, Chapter::Delayed] {
            let settings = Settings::new(chapter);
            let runner = Runner::new(settings.runs(), 400).expect("the default runs start");
            for &kind in chapter.plots() {
                let svg = svg(kind, runner.runs(), &runner.view(), (480, 260)).expect("drawn");
                assert!(
                    svg.starts_with("<svg width=\"480\" height=\"260\""),
                    "{kind:?}"
                );
                assert!(
                    svg.contains("<polyline") || svg.contains("<path"),
                    "{kind:?} has lines"
                );
            }
        }
        let settings = Settings::new(Chapter::Delayed);
        let runner = Runner::new(settings.runs(), 400).expect("the default runs start");
        let drawn = svg(
            PlotKind::Position,
            runner.runs(),
            &runner.view(),
            (480, 260),
        );
        assert!(drawn.expect("drawn").contains("Position"));
        let huge = svg(
            PlotKind::Position,
            runner.runs(),
            &runner.view(),
            (50_000, 260),
        );
        assert!(huge.is_err(), "an absurd size is an error, not a panic");
    }

    #[test]
    fn panels_export_side_by_side_and_a_clipped_run_is_marked() {
        use crate::web::chapter::Chapter;
        use crate::web::runner::Runner;
        use crate::web::selection::{Layout, Selection};
        use crate::web::settings::Settings;
        let mut s = Settings::new(Chapter::Delayed);
        s.set("preset", "fig2.2").expect("preset");
        s.set("method", "accurate").expect("method");
        let r = Runner::new(s.runs(), 12_000).expect("runs");
        let sel = Selection::new(3, Layout::Panels);
        let panels = sel.panels(PlotKind::Position, r.runs());
        let ask = PanelAsk {
            panelled: true,
            ..PanelAsk::default()
        };
        let doc = plot_svg(
            PlotKind::Position,
            &panels,
            &r.view(),
            &[ask; 3],
            (1200, 300),
        )
        .expect("drawn");
        for label in ["(a) a = 0.001", "(b) a = 0.01", "(c) a = 0.05"] {
            assert!(
                doc.contains(&format!("Position: {label}")),
                "panel title {label}"
            );
        }
        let overlaid = Selection::new(3, Layout::Overlay).panels(PlotKind::Position, r.runs());
        let doc = plot_svg(
            PlotKind::Position,
            &overlaid,
            &r.view(),
            &[PanelAsk::default()],
            (600, 300),
        )
        .expect("drawn");
        assert!(
            doc.contains(crate::charts::CLIPPED_NOTE),
            "the legend says (c) is clipped"
        );
        assert!(doc.matches("<polygon").count() >= 2, "edge markers");
    }

    #[test]
    fn print_reduction_keeps_a_long_series_small_and_its_extremes() {
        use crate::charts::{Series, SeriesStyle};
        let points: Vec<(f64, f64)> = (0..100_000)
            .map(|i| (i as f64 * 1e-3, (i as f64 * 1e-3).sin()))
            .collect();
        let mut fig =
            Figure::new("t", "x", "y").with_series(Series::new("s", points, SeriesStyle::solid(0)));
        reduce_for_print(&mut fig, 400);
        let kept = &fig.series[0].points;
        assert!(kept.len() <= 4 * 800 + 16, "{} points kept", kept.len());
        let max = kept.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        assert!((max - 1.0).abs() < 1e-9, "the peak survives: {max}");
    }
}
