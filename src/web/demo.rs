//! The first sign of life the lead wrote for the e2e harness: a spring drawn on a canvas.
//! Kept for `tests/web_smoke.rs`; the page itself uses [`super::widget::Widget`].

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// Draws a wall, a coil spring and a mass on `canvas` (the page's first sign of life).
#[wasm_bindgen]
pub fn draw_spring_demo(canvas: &HtmlCanvasElement) -> Result<(), JsValue> {
    let ctx: CanvasRenderingContext2d = canvas
        .get_context("2d")?
        .ok_or("the canvas has no 2d context")?
        .dyn_into()?;
    let (w, h) = (f64::from(canvas.width()), f64::from(canvas.height()));
    ctx.set_fill_style_str("#fdfdfb");
    ctx.fill_rect(0.0, 0.0, w, h);
    ctx.set_fill_style_str("#555");
    ctx.fill_rect(10.0, 0.2 * h, 12.0, 0.6 * h);
    ctx.set_stroke_style_str("#0072b2");
    ctx.set_line_width(2.0);
    ctx.begin_path();
    let (start, end, turns) = (22.0, 0.7 * w, 12);
    ctx.move_to(start, h / 2.0);
    for i in 1..=2 * turns {
        let x = start + (end - start) * f64::from(i) / f64::from(2 * turns);
        let y = h / 2.0 + if i % 2 == 0 { -18.0 } else { 18.0 };
        ctx.line_to(x, y);
    }
    ctx.line_to(end, h / 2.0);
    ctx.stroke();
    ctx.set_fill_style_str("#d55e00");
    ctx.fill_rect(end, h / 2.0 - 25.0, 50.0, 50.0);
    Ok(())
}
