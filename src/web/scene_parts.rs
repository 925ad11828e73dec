//! The scene's drawing primitives on a 2d canvas context, in CSS px: lines, the coil of a
//! spring between any two points, the wall, masses, ghosts, light pulses, velocity arrows, the
//! light-speed gauge and the scale bar. Colours and sizes come from the theme ([`Paint`]).

use std::f64::consts::TAU;

use wasm_bindgen::JsValue;
use web_sys::CanvasRenderingContext2d;

use crate::charts::{css, Theme};

use super::scene_layout::{Rect, WALL_HALF};
use super::track::MASS_R;

/// The theme's colours as CSS strings and the scene's text size.
pub struct Paint {
    /// Canvas background.
    pub background: String,
    /// Text and arrows.
    pub ink: String,
    /// The spring and the wall.
    pub muted: String,
    /// Rails and the gauge's empty part.
    pub faint: String,
    /// Faster than light, and warnings.
    pub warning: String,
    /// Light signals.
    pub signal: String,
    /// Line widths are multiplied by this.
    pub line: f64,
    /// Text size in the layout's px (12; a theme with larger text zooms the whole scene).
    pub font_px: f64,
    /// Font family.
    pub family: &'static str,
    theme: Theme,
}

impl Paint {
    /// The scene's paint for `theme`.
    pub fn new(theme: &Theme) -> Paint {
        Paint {
            background: css(theme.background),
            ink: css(theme.text),
            muted: css(theme.axis),
            faint: css(theme.grid),
            warning: css(theme.warning),
            signal: css(theme.signal),
            line: theme.line_factor.clamp(1.0, 3.0),
            font_px: 12.0,
            family: theme.font_family,
            theme: theme.clone(),
        }
    }

    /// The colour of run (or series) `i`.
    pub fn run(&self, i: usize) -> String {
        css(self.theme.colour(i))
    }

    /// A CSS font of the text size times `scale`, optionally bold.
    pub fn font(&self, scale: f64, bold: bool) -> String {
        let weight = if bold { "bold " } else { "" };
        format!(
            "{weight}{}px {}",
            (self.font_px * scale).max(12.0),
            self.family
        )
    }
}

/// A straight line.
pub fn line(
    ctx: &CanvasRenderingContext2d,
    from: (f64, f64),
    to: (f64, f64),
    colour: &str,
    w: f64,
) {
    ctx.set_stroke_style_str(colour);
    ctx.set_line_width(w);
    ctx.begin_path();
    ctx.move_to(from.0, from.1);
    ctx.line_to(to.0, to.1);
    ctx.stroke();
}

/// Text at `(x, y)` (baseline), aligned "left", "center" or "right".
pub fn text(
    ctx: &CanvasRenderingContext2d,
    s: &str,
    (x, y): (f64, f64),
    font: &str,
    colour: &str,
    align: &str,
) -> Result<(), JsValue> {
    ctx.set_font(font);
    ctx.set_text_align(align);
    ctx.set_fill_style_str(colour);
    ctx.fill_text(s, x, y)
}

/// A spring's coil from `a` to `b` (any direction): a straight lead at each end and zigzag
/// turns in between, about one turn per 9 px (2 to 14), so it reads as a spring at any length
/// and never bunches into a solid bar.
pub fn coil(ctx: &CanvasRenderingContext2d, a: (f64, f64), b: (f64, f64), colour: &str, w: f64) {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = dx.hypot(dy);
    if !(len.is_finite() && len > 1.0) {
        return;
    }
    let (ux, uy) = (dx / len, dy / len);
    let (nx, ny) = (-uy, ux);
    let lead = (len / 5.0).min(6.0);
    let body = len - 2.0 * lead;
    let turns = (body / 9.0).round().clamp(2.0, 14.0) as u32;
    let half_turns = 2 * turns;
    ctx.set_stroke_style_str(colour);
    ctx.set_line_width(w);
    ctx.begin_path();
    ctx.move_to(a.0, a.1);
    ctx.line_to(a.0 + ux * lead, a.1 + uy * lead);
    for k in 1..half_turns {
        let along = lead + body * f64::from(k) / f64::from(half_turns);
        let side = if k % 2 == 0 { -6.0 } else { 6.0 };
        ctx.line_to(a.0 + ux * along + nx * side, a.1 + uy * along + ny * side);
    }
    ctx.line_to(b.0 - ux * lead, b.1 - uy * lead);
    ctx.line_to(b.0, b.1);
    ctx.stroke();
}

/// A spring with a body (the chain) through `points`, mass 1's end first: its turns sit at
/// the sampled beads, alternately either side of the line between the ends, so they bunch
/// where the chain is compressed and spread where it is stretched.
pub fn chain_coil(ctx: &CanvasRenderingContext2d, points: &[(f64, f64)], colour: &str, w: f64) {
    let (Some(&a), Some(&b)) = (points.first(), points.last()) else {
        return;
    };
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = dx.hypot(dy);
    if !(len.is_finite() && len > 1.0) {
        return;
    }
    let (nx, ny) = (-dy / len, dx / len);
    ctx.set_stroke_style_str(colour);
    ctx.set_line_width(w);
    ctx.begin_path();
    ctx.move_to(a.0, a.1);
    let inner = points.len().saturating_sub(1);
    for (k, p) in points.iter().enumerate().skip(1) {
        let side = match k {
            _ if k == inner => 0.0,
            _ if k % 2 == 0 => -6.0,
            _ => 6.0,
        };
        ctx.line_to(p.0 + nx * side, p.1 + ny * side);
    }
    ctx.stroke();
}

/// The wall a one-mass spring is fixed to, its face at `x`, centred on the rail at `y`.
pub fn wall(ctx: &CanvasRenderingContext2d, x: f64, y: f64, paint: &Paint) {
    ctx.set_fill_style_str(&paint.muted);
    ctx.fill_rect(x - 6.0, y - WALL_HALF, 6.0, 2.0 * WALL_HALF);
    for k in 0..6 {
        let yy = y - WALL_HALF + f64::from(k) * 8.0;
        line(
            ctx,
            (x - 6.0, yy + 8.0),
            (x - 13.0, yy + 2.0),
            &paint.muted,
            1.0,
        );
    }
}

/// A mass: a filled disc with a ring in the background colour, so it stands out from the
/// spring and from a ghost behind it.
pub fn mass(
    ctx: &CanvasRenderingContext2d,
    x: f64,
    y: f64,
    colour: &str,
    paint: &Paint,
) -> Result<(), JsValue> {
    ctx.begin_path();
    ctx.arc(x, y, MASS_R, 0.0, TAU)?;
    ctx.set_fill_style_str(colour);
    ctx.fill();
    ctx.set_stroke_style_str(&paint.background);
    ctx.set_line_width(1.5);
    ctx.stroke();
    Ok(())
}

/// Where a test mass sees its partner now (the partner at the retarded time): a dashed ring.
pub fn ghost(
    ctx: &CanvasRenderingContext2d,
    x: f64,
    y: f64,
    colour: &str,
    paint: &Paint,
) -> Result<(), JsValue> {
    ctx.save();
    ctx.set_line_dash(&js_sys::Array::of2(&3.0.into(), &3.0.into()))?;
    ctx.begin_path();
    ctx.arc(x, y, MASS_R + 2.0, 0.0, TAU)?;
    ctx.set_stroke_style_str(colour);
    ctx.set_line_width(1.3 * paint.line);
    ctx.stroke();
    ctx.restore();
    Ok(())
}

/// A plain ring of radius `r`: a speed handle at rest, or the ring round a focused handle.
pub fn ring(ctx: &CanvasRenderingContext2d, at: (f64, f64), r: f64, colour: &str, width: f64) {
    ctx.begin_path();
    let _ = ctx.arc(at.0, at.1, r, 0.0, TAU);
    ctx.set_stroke_style_str(colour);
    ctx.set_line_width(width);
    ctx.stroke();
}

/// A light pulse on its way.
pub fn pulse(ctx: &CanvasRenderingContext2d, x: f64, y: f64, paint: &Paint) {
    let r = 4.5;
    ctx.set_fill_style_str(&paint.signal);
    ctx.begin_path();
    ctx.move_to(x, y - r);
    ctx.line_to(x + r, y);
    ctx.line_to(x, y + r);
    ctx.line_to(x - r, y);
    ctx.close_path();
    ctx.fill();
}

/// A velocity arrow at height `y` from `from` to `tip` (already clamped to the track); faster
/// than light in the warning colour.
pub fn arrow(
    ctx: &CanvasRenderingContext2d,
    from: f64,
    tip: f64,
    y: f64,
    fast: bool,
    paint: &Paint,
) {
    let colour = if fast { &paint.warning } else { &paint.ink };
    let dir = (tip - from).signum();
    let head = 6.0_f64.min((tip - from).abs());
    line(
        ctx,
        (from, y),
        (tip - dir * head, y),
        colour,
        2.0 * paint.line,
    );
    ctx.set_fill_style_str(colour);
    ctx.begin_path();
    ctx.move_to(tip, y);
    ctx.line_to(tip - dir * head, y - 4.5);
    ctx.line_to(tip - dir * head, y + 4.5);
    ctx.close_path();
    ctx.fill();
}

/// The light-speed gauge in `area`: |v|/c as text and on a bar from 0 to 1.5 c, with a mark at c.
pub fn gauge(
    ctx: &CanvasRenderingContext2d,
    area: &Rect,
    speed: f64,
    colour: &str,
    paint: &Paint,
) -> Result<(), JsValue> {
    // Negated, so that a speed that is not a number is drawn as past light speed.
    let fast = speed.partial_cmp(&1.0) != Some(std::cmp::Ordering::Less);
    let frac = if speed.is_finite() {
        (speed / 1.5).clamp(0.0, 1.0)
    } else {
        1.0
    };
    let (x, w) = (area.x, area.w - 4.0);
    let bar_y = area.y + 16.0;
    ctx.set_fill_style_str(&paint.faint);
    ctx.fill_rect(x, bar_y, w, 9.0);
    ctx.set_fill_style_str(if fast { &paint.warning } else { colour });
    ctx.fill_rect(x, bar_y, w * frac, 9.0);
    let c = x + w / 1.5;
    line(
        ctx,
        (c, bar_y - 3.0),
        (c, bar_y + 12.0),
        &paint.ink,
        1.5 * paint.line,
    );
    let shown = if speed.is_finite() {
        format!("|v|/c = {speed:.3}")
    } else {
        "|v|/c = ∞".into()
    };
    let ink = if fast { &paint.warning } else { &paint.ink };
    text(
        ctx,
        &shown,
        (x, area.y + 12.0),
        &paint.font(1.0, fast),
        ink,
        "left",
    )?;
    text(
        ctx,
        "c",
        (c + 3.0, area.bottom()),
        &paint.font(1.0, false),
        &paint.ink,
        "left",
    )
}

/// The scale bar: a line `px` long from `(x, y)` with end ticks, and its length as text after it.
pub fn scale_bar(
    ctx: &CanvasRenderingContext2d,
    (x, y): (f64, f64),
    px: f64,
    label: &str,
    paint: &Paint,
) -> Result<(), JsValue> {
    let w = 1.5 * paint.line;
    line(ctx, (x, y), (x + px, y), &paint.ink, w);
    line(ctx, (x, y - 4.0), (x, y + 4.0), &paint.ink, w);
    line(ctx, (x + px, y - 4.0), (x + px, y + 4.0), &paint.ink, w);
    text(
        ctx,
        label,
        (x + px + 6.0, y + 4.5),
        &paint.font(1.0, false),
        &paint.ink,
        "left",
    )
}
