//! Export of what a widget shows: a recorded run as CSV with the columns of `springs simulate`,
//! and a plot as an SVG document or a PNG image for slides, drawn by the same chart code as the
//! canvas in the page's theme and units. The PNG is drawn afresh at [`png_scale`] device pixels
//! per CSS pixel (at least 2, the screen's devicePixelRatio when higher), not copied from the
//! canvas.
//!
//! The text-making parts name no browser API and are tested natively; the `Widget` methods the
//! page's export buttons call exist only on wasm32.

use plotters::coord::Shift;
use plotters::prelude::{DrawingArea, DrawingBackend, IntoDrawingArea, SVGBackend};

use crate::charts::{
    draw, mark_clipped, nice_bounds, reduce_to_columns, ChartError, Figure, Theme,
};

use super::chapter::PlotKind;
#[cfg(test)]
use super::display_units::UnitSystem;
use super::ghosts::ghosted_figure;
use super::kept_runs::KeptRuns;
use super::plot_figure::PanelAsk;
use super::runner::View;
use super::selection::Pick;

/// Columns per pixel of an exported plot's width: finer than the page, so print stays smooth.
const SVG_COLUMNS_PER_PX: u32 = 2;
/// Fewest device pixels per CSS pixel of an exported PNG: sharp on slides and HiDPI screens.
pub const MIN_PNG_SCALE: f64 = 2.0;
/// Most device pixels per CSS pixel of an exported PNG.
pub const MAX_PNG_SCALE: f64 = 4.0;
/// Largest side of an exported PNG in device pixels (a canvas much larger fails to encode).
pub const MAX_PNG_SIDE: u32 = 8192;

/// Device pixels per CSS pixel of an exported PNG on a screen of `dpr`: at least
/// [`MIN_PNG_SCALE`], the screen's own ratio when higher, at most [`MAX_PNG_SCALE`].
pub fn png_scale(dpr: f64) -> f64 {
    if dpr.is_finite() {
        dpr.clamp(MIN_PNG_SCALE, MAX_PNG_SCALE)
    } else {
        MIN_PNG_SCALE
    }
}

/// The size in device pixels of a PNG of a `css` (width, height) plot at `scale`, or a message
/// saying why not when a side would be empty or over [`MAX_PNG_SIDE`].
pub fn png_size(css: (f64, f64), scale: f64) -> Result<(u32, u32), String> {
    let (w, h) = ((css.0 * scale).round(), (css.1 * scale).round());
    let fits = |v: f64| v.is_finite() && (1.0..=f64::from(MAX_PNG_SIDE)).contains(&v);
    if fits(w) && fits(h) {
        Ok((w as u32, h as u32))
    } else {
        Err(format!(
            "a PNG of {} × {} CSS px at {scale}× would be {w} × {h} pixels: each side must be \
             from 1 to {MAX_PNG_SIDE} pixels",
            css.0, css.1
        ))
    }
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
fn print_figure(
    kind: PlotKind,
    picks: &[Pick],
    shown: &Shown,
    ask: &PanelAsk,
    width: u32,
) -> Figure {
    let pf = ghosted_figure(kind, picks, shown.kept, shown.view, ask);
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

/// What an export shows: each panel's runs, the view (cursor, time window) and what each
/// panel is asked to show (zoom, log scale, units).
#[derive(Clone, Copy)]
pub struct Shown<'a> {
    /// The runs of each panel, side by side.
    pub panels: &'a [Vec<Pick<'a>>],
    /// The cursor and time window.
    pub view: &'a View,
    /// What each panel is asked to show.
    pub asks: &'a [PanelAsk],
    /// The kept runs, drawn as ghosts in every panel (`ghosts.rs`), if any.
    pub kept: Option<&'a KeptRuns>,
}

/// Draws plot `kind` as `shown` on `root` (any backend, `width` device px wide), in `theme`.
pub fn draw_plot<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    kind: PlotKind,
    shown: Shown,
    width: u32,
    theme: &Theme,
) -> Result<(), ChartError> {
    let backend = |e: plotters::drawing::DrawingAreaErrorKind<DB::ErrorType>| {
        ChartError::Backend(e.to_string())
    };
    root.fill(&theme.background).map_err(backend)?;
    let count = shown.panels.len().max(1);
    let areas = root.split_evenly((1, count));
    let each = width / count as u32;
    for (i, (picks, area)) in shown.panels.iter().zip(&areas).enumerate() {
        let ask = shown.asks.get(i).copied().unwrap_or_default();
        draw(&print_figure(kind, picks, &shown, &ask, each), area, theme)?;
    }
    root.present().map_err(backend)
}

/// The plot `kind` as `shown`, each panel side by side, as an SVG document of `width` ×
/// `height` px in `theme`.
pub fn plot_svg(
    kind: PlotKind,
    shown: Shown,
    (width, height): (u32, u32),
    theme: &Theme,
) -> Result<String, ChartError> {
    if width > 20_000 || height > 20_000 {
        return Err(ChartError::TooLarge { width, height });
    }
    let theme = theme.clone().with_svg_fonts();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        draw_plot(&root, kind, shown, width, &theme)?;
    }
    Ok(out)
}

#[cfg(target_arch = "wasm32")]
mod wasm {
    use plotters::prelude::IntoDrawingArea;
    use plotters_canvas::CanvasBackend;
    use wasm_bindgen::prelude::*;
    use web_sys::HtmlCanvasElement;

    use super::super::chapter::PlotKind;
    use super::super::plot_figure::PanelAsk;
    use super::super::widget::Widget;
    use super::{draw_plot, plot_svg, png_scale, png_size, Shown};
    use crate::csv_parts::run_csv;
    use crate::experiment::Run;

    fn js_error(message: String) -> JsValue {
        js_sys::Error::new(&message).into()
    }

    #[wasm_bindgen]
    impl Widget {
        /// Run `run` (0 = the main one; past the runs shown, the kept runs in the order kept)
        /// as CSV text, with the columns of `springs simulate`.
        pub fn export_csv(&self, run: usize) -> Result<String, JsValue> {
            self.export_run(run).map(run_csv)
        }

        /// Plot `plot` (in page order) as an SVG document of `width` × `height` px, as shown now
        /// (the runs shown, in panels or overlaid, zoomed, on a log axis as on the page).
        pub fn export_svg(&self, plot: usize, width: u32, height: u32) -> Result<String, JsValue> {
            let (kind, asks) = self.plot_asks(plot)?;
            let panels = self.export_selection().panels(kind, self.export_runs());
            let view = self.export_view();
            let shown = Shown {
                panels: &panels,
                view: &view,
                asks: &asks,
                kept: Some(self.export_kept()),
            };
            plot_svg(kind, shown, (width, height), self.export_theme())
                .map_err(|e| js_error(e.to_string()))
        }

        /// Device pixels per CSS pixel of a PNG export on this screen (at least 2).
        pub fn export_png_scale(&self) -> f64 {
            png_scale(super::super::surface::device_pixel_ratio())
        }

        /// Draws plot `plot` as shown now onto `canvas` (not on the page) for a PNG: a plot of
        /// `width` × `height` CSS px at [`Widget::export_png_scale`] device pixels per CSS
        /// pixel, in the page's theme and units, on its background. The canvas is resized.
        pub fn export_png(
            &self,
            plot: usize,
            canvas: HtmlCanvasElement,
            width: f64,
            height: f64,
        ) -> Result<(), JsValue> {
            let (kind, asks) = self.plot_asks(plot)?;
            let scale = self.export_png_scale();
            let (w, h) = png_size((width, height), scale).map_err(js_error)?;
            canvas.set_width(w);
            canvas.set_height(h);
            let panels = self.export_selection().panels(kind, self.export_runs());
            let view = self.export_view();
            let shown = Shown {
                panels: &panels,
                view: &view,
                asks: &asks,
                kept: Some(self.export_kept()),
            };
            let theme = self.export_theme().clone().with_scale(scale);
            let backend = CanvasBackend::with_canvas_object(canvas)
                .ok_or_else(|| js_error("the export canvas has no 2d context".into()))?;
            draw_plot(&backend.into_drawing_area(), kind, shown, w, &theme)
                .map_err(|e| js_error(e.to_string()))
        }

        /// The plots' short names (for file names), in page order.
        pub fn export_plot_names(&self) -> Vec<String> {
            self.export_plot_kinds()
                .iter()
                .map(|&k| k.name().to_string())
                .collect()
        }

        /// The runs' legend labels, main run first, then the kept runs' (the CSV menu).
        pub fn export_run_labels(&self) -> Vec<String> {
            let mut labels = Vec::new();
            for r in self.export_runs() {
                labels.push(r.spec().label.clone());
            }
            for k in self.export_kept().runs() {
                labels.push(k.label.clone());
            }
            labels
        }
    }

    impl Widget {
        /// Run `run` as [`Widget::export_csv`] numbers them, or why there is none.
        pub(in crate::web) fn export_run(&self, run: usize) -> Result<&Run, JsValue> {
            let runs = self.export_runs();
            let kept = self.export_kept();
            let count = runs.len();
            let found = match run.checked_sub(count) {
                None => runs.get(run),
                Some(k) => kept.get(k).map(|k| &k.run),
            };
            found.ok_or_else(|| {
                js_error(format!(
                    "run {run}: this widget has {count} runs and {} kept runs",
                    kept.len()
                ))
            })
        }

        fn plot_asks(&self, plot: usize) -> Result<(PlotKind, Vec<PanelAsk>), JsValue> {
            let count = self.export_plot_kinds().len();
            self.export_plot(plot)
                .ok_or_else(|| js_error(format!("plot {plot}: this widget has {count} plots")))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::Run;

    use crate::web::selection::all;

    fn svg(
        kind: PlotKind,
        runs: &[Run],
        view: &View,
        size: (u32, u32),
    ) -> Result<String, ChartError> {
        svg_as(
            kind,
            runs,
            view,
            size,
            (&Theme::light(), UnitSystem::Natural),
        )
    }

    fn svg_as(
        kind: PlotKind,
        runs: &[Run],
        view: &View,
        size: (u32, u32),
        (theme, units): (&Theme, UnitSystem),
    ) -> Result<String, ChartError> {
        let asks = [PanelAsk {
            units,
            ..PanelAsk::default()
        }];
        let shown = Shown {
            panels: &[all(runs)],
            view,
            asks: &asks,
            kept: None,
        };
        plot_svg(kind, shown, size, theme)
    }

    #[test]
    fn every_plot_of_a_chapter_exports_as_an_svg_document() {
        use crate::web::chapter::Chapter;
        use crate::web::runner::Runner;
        use crate::web::settings::Settings;
        for chapter in [Chapter::Relativistic, Chapter::Delayed, Chapter::SpringBody] {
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
        // The page's theme goes into the export: the dark background and text colours.
        let dark = Theme::dark();
        let (runs, view) = (runner.runs(), runner.view());
        let doc = svg_as(
            PlotKind::Position,
            runs,
            &view,
            (480, 260),
            (&dark, UnitSystem::Natural),
        );
        let hex = |c: plotters::style::RGBColor| format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2);
        let upper = doc.expect("drawn").to_uppercase();
        assert!(upper.contains(&hex(dark.background)), "dark background");
        assert!(upper.contains(&hex(dark.text)), "dark theme's text colour");
        assert!(
            !upper.contains("#FFFFFF"),
            "no white left from the light theme"
        );
        // And the page's units: an SVG in SI names seconds and metres.
        let si = UnitSystem::parse("si", "1", "1").expect("SI");
        let doc = svg_as(
            PlotKind::Position,
            runs,
            &view,
            (480, 260),
            (&Theme::light(), si),
        );
        let doc = doc.expect("drawn");
        assert!(doc.contains("time t (s)") && doc.contains("position x (m)"));
    }

    #[test]
    fn a_png_is_at_least_twice_the_css_size_and_the_screen_ratio_when_higher() {
        assert_eq!(png_scale(1.0), 2.0);
        assert_eq!(png_scale(1.5), 2.0);
        assert_eq!(png_scale(2.0), 2.0);
        assert_eq!(png_scale(3.0), 3.0);
        assert_eq!(png_scale(f64::NAN), MIN_PNG_SCALE);
        assert_eq!(png_scale(20.0), MAX_PNG_SCALE);
        assert_eq!(png_size((378.0, 270.0), 2.0).expect("fits"), (756, 540));
        assert_eq!(png_size((378.4, 270.2), 3.0).expect("fits"), (1135, 811));
        for bad in [
            (5000.0, 300.0),
            (0.0, 300.0),
            (f64::NAN, 300.0),
            (-4.0, 10.0),
        ] {
            let err = png_size(bad, 2.0).expect_err("refused");
            assert!(
                err.contains("each side must be from 1 to 8192 pixels"),
                "{err}"
            );
        }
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
        let view = r.view();
        let asks = [ask; 3];
        let shown = Shown {
            panels: &panels,
            view: &view,
            asks: &asks,
            kept: None,
        };
        let doc = plot_svg(PlotKind::Position, shown, (1200, 300), &Theme::light()).expect("drawn");
        for label in ["(a) a = 0.001", "(b) a = 0.01", "(c) a = 0.05"] {
            assert!(
                doc.contains(&format!("Position: {label}")),
                "panel title {label}"
            );
        }
        let overlaid = Selection::new(3, Layout::Overlay).panels(PlotKind::Position, r.runs());
        let asks = [PanelAsk::default()];
        let shown = Shown {
            panels: &overlaid,
            asks: &asks,
            ..shown
        };
        let doc = plot_svg(PlotKind::Position, shown, (600, 300), &Theme::light()).expect("drawn");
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
