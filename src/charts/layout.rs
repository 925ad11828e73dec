//! Laying out the axes around the plot: which ticks each axis gets and how much room the labels
//! and titles need, from conservatively estimated text extents (see `text.rs`), so that no label
//! overlaps another, the titles or the plot, and none is cut by the canvas edge.
//!
//! Each axis takes the smallest nice step with no more ticks than its length allows at a
//! comfortable spacing (matplotlib's `MaxNLocator`), sparser if its labels would collide, and
//! denser again if that leaves fewer than 4 ticks (3 on a chart under 250 CSS px that way).

use super::error::ChartError;
use super::figure::Figure;
use super::log_scale;
use super::range::AxisRange;
use super::text::{line_height, text_width, Rect};
use super::theme::Theme;
use super::ticks::{
    candidate_steps, compact_ticks_for_step, labelable, tick_count, ticks_for_step, AxisTicks,
};
use super::titles::{self, Title};

/// Charts shorter than this (CSS px) in a direction may show 3 ticks that way instead of 4.
pub const SHORT_CHART_PX: f64 = 250.0;

/// Comfortable spacing of ticks in CSS px: x labels are wide, y labels are one line high.
const X_SPACING_PX: f64 = 90.0;
const Y_SPACING_PX: f64 = 45.0;

/// Device-pixel sizes of the parts around the plot, for a theme.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Metrics {
    pub scale: f64,
    pub tick_font: f64,
    pub tick_h: f64,
    pub title_h: f64,
    /// Tick mark length.
    pub mark: f64,
    /// Space between a tick mark, its label and the title.
    pub gap: f64,
    /// Space kept free along the area's edges.
    pub edge: f64,
    /// Least horizontal space between two x labels.
    pub x_space: f64,
    /// Least vertical space between two y labels.
    pub y_space: f64,
}

impl Metrics {
    pub fn new(theme: &Theme) -> Metrics {
        let tick_font = theme.px(theme.tick_px);
        let title_font = theme.px(theme.label_px);
        Metrics {
            scale: theme.scale,
            tick_font,
            tick_h: line_height(tick_font),
            title_h: line_height(title_font),
            mark: theme.px(5.0),
            // x labels start below the lowest y label's box (half a line below the plot).
            gap: theme
                .px(4.0)
                .max(line_height(tick_font) / 2.0 - theme.px(5.0) + theme.px(2.0)),
            edge: theme.px(4.0),
            x_space: theme.px(10.0),
            y_space: theme.px(2.0),
        }
    }

    /// Height below the plot: tick marks, x labels, an x title `title` px thick.
    fn bottom(&self, title: f64) -> f64 {
        self.mark + self.gap + self.tick_h + self.gap + title + self.edge
    }

    /// Space above the plot, so the top y label stays clear of the legend.
    fn top_margin(&self) -> f64 {
        (self.tick_h / 2.0 + self.scale * 2.0).max(self.scale * 8.0)
    }

    /// Width left of the plot for y labels `widest` px wide and a y title `title` px thick.
    fn left(&self, widest: f64, title: f64) -> f64 {
        let title = if title > 0.0 { title + self.gap } else { 0.0 };
        self.edge + title + widest + self.gap + self.mark
    }
}

/// Where everything around the plot goes: the gutters (device px), the ranges (automatic ones
/// may be widened to whole steps so that a short axis still gets its ticks), each axis's ticks
/// and titles.
#[derive(Debug, Clone)]
pub(crate) struct MeshLayout {
    pub metrics: Metrics,
    pub left: u32,
    pub right: u32,
    pub top_margin: u32,
    pub bottom: u32,
    pub ranges: (AxisRange, AxisRange),
    pub x: AxisTicks,
    pub y: AxisTicks,
    pub x_title: Title,
    pub y_title: Title,
}

impl MeshLayout {
    /// The plot's size on an area of `area` px with `top` px used above the chart.
    pub fn plot_size(&self, area: (u32, u32), top: u32) -> Result<(u32, u32), ChartError> {
        plot_size(
            area,
            self.left + self.right,
            top + self.top_margin + self.bottom,
        )
    }
}

fn plot_size(area: (u32, u32), across: u32, down: u32) -> Result<(u32, u32), ChartError> {
    let w = i64::from(area.0) - i64::from(across);
    let h = i64::from(area.1) - i64::from(down);
    if w < 16 || h < 16 {
        return Err(ChartError::TooSmall {
            width: area.0,
            height: area.1,
        });
    }
    Ok((w as u32, h as u32))
}

/// A first guess of the plot's size (for fitting ranges before the labels are known).
pub(crate) fn guess_plot_size(
    theme: &Theme,
    area: (u32, u32),
    top: u32,
) -> Result<(u32, u32), ChartError> {
    let m = Metrics::new(theme);
    let left = m.left(text_width("−0.00", m.tick_font), m.title_h).ceil() as u32;
    let down = top + (m.top_margin() + m.bottom(m.title_h)).ceil() as u32;
    plot_size(area, left + theme.px_i(12.0, 1) as u32, down)
}

/// The fewest ticks an axis `chart_px` device px long must show.
fn min_count(m: &Metrics, chart_px: u32) -> usize {
    if f64::from(chart_px) / m.scale < SHORT_CHART_PX {
        3
    } else {
        4
    }
}

/// The ticks of one axis `len_px` long: the smallest nice step with at most `target` ticks
/// whose labels `fit`, made denser while fewer than `min` and the labels still fit.
fn choose(
    (lo, hi): AxisRange,
    target: usize,
    min: usize,
    fits: &dyn Fn(&AxisTicks) -> bool,
) -> AxisTicks {
    let Some((lo, hi)) = labelable(lo, hi) else {
        return AxisTicks::none();
    };
    let steps = candidate_steps(lo, hi);
    let counts: Vec<usize> = steps.iter().map(|s| tick_count(lo, hi, *s)).collect();
    // The plain labels if they fit, else the compact ones (the power of ten in the title).
    let labelled = |i: usize| {
        let plain = ticks_for_step(lo, hi, steps[i]).filter(|t| fits(t));
        plain.or_else(|| compact_ticks_for_step(lo, hi, steps[i]).filter(|t| fits(t)))
    };
    let first = counts
        .iter()
        .position(|c| (1..=target.max(min)).contains(c));
    let Some((mut i, mut best)) =
        first.and_then(|f| (f..steps.len()).find_map(|i| labelled(i).map(|t| (i, t))))
    else {
        return AxisTicks::none();
    };
    while counts[i] < min && i > 0 && counts[i - 1] > counts[i] {
        match labelled(i - 1) {
            Some(t) => (i, best) = (i - 1, t),
            None => break,
        }
    }
    best
}

/// The estimated widths of an axis's labels.
fn widths(m: &Metrics, t: &AxisTicks) -> Vec<f64> {
    t.labels
        .iter()
        .map(|l| text_width(l, m.tick_font))
        .collect()
}

/// Pixels per data unit of an axis `len_px` long showing `range`.
fn per_unit((lo, hi): AxisRange, len_px: f64) -> f64 {
    len_px / (hi - lo)
}

/// The y ticks for a plot `plot_h` px high on a chart `chart_h` px high.
fn y_ticks(m: &Metrics, y: AxisRange, plot_h: f64, chart_h: u32) -> AxisTicks {
    let ppu = per_unit(y, plot_h);
    let fits = |t: &AxisTicks| {
        t.step
            .is_some_and(|s| s.value() * ppu >= m.tick_h + m.y_space)
    };
    let target = (plot_h / (Y_SPACING_PX * m.scale)) as usize + 1;
    choose(y, target, min_count(m, chart_h), &fits)
}

/// The x ticks for a plot `plot_w` px wide on a chart `chart_w` px wide.
fn x_ticks(m: &Metrics, x: AxisRange, plot_w: f64, chart_w: u32) -> AxisTicks {
    let ppu = per_unit(x, plot_w);
    let fits = |t: &AxisTicks| {
        let gap = t.step.map_or(0.0, |s| s.value() * ppu);
        let w = widths(m, t);
        w.windows(2).all(|p| gap >= (p[0] + p[1]) / 2.0 + m.x_space)
    };
    let target = (plot_w / (X_SPACING_PX * m.scale)) as usize + 1;
    choose(x, target, min_count(m, chart_w), &fits)
}

/// An automatic range widened to whole multiples of its ticks' step, when it has fewer ticks
/// than `min` (a short axis whose labels only fit at a step of half its span).
fn widened((lo, hi): AxisRange, ticks: &AxisTicks, auto: bool, min: usize) -> Option<AxisRange> {
    let step = ticks.step?.value();
    let wide = ((lo / step).floor() * step, (hi / step).ceil() * step);
    (auto && ticks.values.len() < min && wide.0.is_finite() && wide.1.is_finite()).then_some(wide)
}

/// The y range and ticks of a log axis (`y` in decades): automatic ranges in whole decades.
fn log_y_axis(
    m: &Metrics,
    y: AxisRange,
    plot_h: f64,
    chart_h: u32,
    auto: bool,
) -> (AxisRange, AxisTicks) {
    let y = if auto { log_scale::whole_decades(y) } else { y };
    let target = (plot_h / (Y_SPACING_PX * m.scale)) as usize + 1;
    let least = m.tick_h + m.y_space;
    (
        y,
        log_scale::log_ticks(y, plot_h, least, target, min_count(m, chart_h)),
    )
}

/// The y range and ticks for a plot `plot_h` px high on a chart `chart_h` px high.
fn y_axis(
    m: &Metrics,
    y: AxisRange,
    plot_h: f64,
    (chart_h, log): (u32, bool),
    auto: bool,
) -> (AxisRange, AxisTicks) {
    if log {
        return log_y_axis(m, y, plot_h, chart_h, auto);
    }
    let ticks = y_ticks(m, y, plot_h, chart_h);
    if let Some(wide) = widened(y, &ticks, auto, min_count(m, chart_h)) {
        let more = y_ticks(m, wide, plot_h, chart_h);
        if more.values.len() > ticks.values.len() {
            return (wide, more);
        }
    }
    (y, ticks)
}

/// The x range and ticks for a plot `plot_w` px wide on a chart `chart_w` px wide.
fn x_axis(
    m: &Metrics,
    x: AxisRange,
    plot_w: f64,
    chart_w: u32,
    auto: bool,
) -> (AxisRange, AxisTicks) {
    let ticks = x_ticks(m, x, plot_w, chart_w);
    if let Some(wide) = widened(x, &ticks, auto, min_count(m, chart_w)) {
        let more = x_ticks(m, wide, plot_w, chart_w);
        if more.values.len() > ticks.values.len() {
            return (wide, more);
        }
    }
    (x, ticks)
}

/// What the mesh has to fit in: the area's size, the height `top` taken above the chart
/// (title and legend), and the boxes of the texts there.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Room<'a> {
    pub area: (u32, u32),
    pub top: u32,
    pub taken: &'a [Rect],
}

/// Lays out the mesh of `fig` drawn with ranges `x`, `y` in `room`.
pub(crate) fn layout(
    fig: &Figure,
    theme: &Theme,
    room: Room,
    ranges: (AxisRange, AxisRange),
) -> Result<MeshLayout, ChartError> {
    let m = Metrics::new(theme);
    let free =
        |range: Option<AxisRange>, soft: bool| !fig.equal_aspect && (range.is_none() || soft);
    let auto = (
        free(fig.x_range, fig.soft_ranges.0),
        free(fig.y_range, fig.soft_ranges.1),
    );
    // A first look at the x axis, for its title's height: the ticks at a guessed width.
    let (guess_w, _) = guess_plot_size(theme, room.area, room.top)?;
    let (_, first) = x_axis(&m, ranges.0, f64::from(guess_w), room.area.0, auto.0);
    let across = f64::from(room.area.0) - 2.0 * m.edge;
    let mut x_title = titles::fit(theme, &fig.x_label, &first, across);
    let mut mesh = pass(fig, theme, room, ranges, auto, &x_title)?;
    if mesh.x_title.lines.len() != x_title.lines.len() {
        x_title = mesh.x_title.clone();
        mesh = pass(fig, theme, room, ranges, auto, &x_title)?;
    }
    Ok(mesh)
}

/// The length the y title may take: from below the texts above the chart that reach into its
/// column (two lines thick) down to the plot's bottom, and at least the plot's height.
fn y_title_room(m: &Metrics, room: Room, plot: (f64, f64)) -> f64 {
    let column = (m.edge, m.edge + 2.0 * m.title_h + m.gap);
    let lo = room
        .taken
        .iter()
        .filter(|r| r.0 < column.1 + m.gap && r.2 > column.0 - m.gap)
        .map(|r| r.3 + m.gap)
        .fold(m.edge, f64::max);
    (plot.1 + m.mark - lo).max(plot.1 - plot.0)
}

/// One pass of the layout with the x title's height taken from `x_title`.
fn pass(
    fig: &Figure,
    theme: &Theme,
    room: Room,
    (x, y): (AxisRange, AxisRange),
    auto: (bool, bool),
    x_title: &Title,
) -> Result<MeshLayout, ChartError> {
    let (area, top) = (room.area, room.top);
    let m = Metrics::new(theme);
    let top_margin = m.top_margin().ceil() as u32;
    let bottom = m.bottom(x_title.thickness(theme)).ceil() as u32;
    let (_, plot_h) = plot_size(area, 32, top + top_margin + bottom)?;
    let plot_h = f64::from(plot_h);
    let (y, y_ticks) = y_axis(&m, y, plot_h, (area.1, fig.y_log), auto.1);
    let plot_top = f64::from(top + top_margin);
    let y_room = y_title_room(&m, room, (plot_top, plot_top + plot_h));
    let y_title = titles::fit(theme, &fig.y_label, &y_ticks, y_room);

    let widest = widths(&m, &y_ticks).into_iter().fold(0.0, f64::max);
    let mut left = m.left(widest, y_title.thickness(theme)).ceil();
    let mut right = theme.px(12.0).ceil();
    let (mut x_now, mut x_ticks_now) = (x, AxisTicks::none());
    // The end labels hang over the plot's sides: widen the gutters until they fit (the ticks
    // may change with the plot's width, so try again; it settles in a step or two).
    for _ in 0..4 {
        let plot_w = f64::from(area.0) - left - right;
        if plot_w < 16.0 {
            break;
        }
        (x_now, x_ticks_now) = x_axis(&m, x, plot_w, area.0, auto.0);
        let w = widths(&m, &x_ticks_now);
        let at = |v: f64| left + (v - x_now.0) * per_unit(x_now, plot_w);
        let need_left = match (x_ticks_now.values.first(), w.first()) {
            (Some(v), Some(w)) => m.edge + w / 2.0 - at(*v) + left,
            _ => 0.0,
        };
        let need_right = match (x_ticks_now.values.last(), w.last()) {
            (Some(v), Some(w)) => at(*v) + w / 2.0 + m.edge - f64::from(area.0),
            _ => 0.0,
        };
        let (l, r) = (
            left.max(need_left.ceil()),
            right.max((right + need_right).ceil()),
        );
        if l == left && r == right {
            break;
        }
        (left, right) = (l, r);
    }
    let room = f64::from(area.0) - 2.0 * m.edge;
    Ok(MeshLayout {
        metrics: m,
        left: left as u32,
        right: right as u32,
        top_margin,
        bottom,
        ranges: (x_now, y),
        x_title: titles::fit(theme, &fig.x_label, &x_ticks_now, room),
        x: x_ticks_now,
        y: y_ticks,
        y_title,
    })
}
