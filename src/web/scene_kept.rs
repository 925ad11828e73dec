//! The kept runs in the scene (issue 11, point 2): each kept run's masses at the cursor's time,
//! drawn as thin grey rings on the main run's rails, so the reader sees where the kept run was
//! at this moment beside where the live run is.

use std::f64::consts::TAU;

use wasm_bindgen::JsValue;
use web_sys::CanvasRenderingContext2d;

use crate::charts::{css, Theme};

use super::kept_runs::KeptRuns;
use super::scene_layout::LaneLayout;
use super::scene_parts::Paint;
use super::track::{drawn_positions, MASS_R};

/// Draws every kept run's masses at time `tau` on the main `lane` (a kept run with one mass
/// on the first rail only), grey in `theme`.
pub fn draw_kept(
    ctx: &CanvasRenderingContext2d,
    lane: &LaneLayout,
    kept: &KeptRuns,
    tau: f64,
    theme: &Theme,
    paint: &Paint,
) -> Result<(), JsValue> {
    let grey = css(theme.ghost());
    for k in kept.runs() {
        let x1 = k.x1_at(tau);
        let (d1, d2) = drawn_positions(k.run.params(), x1, k.x2_at(tau).unwrap_or(x1));
        let mut at = vec![(lane.track.to_px(d1), lane.rails[0])];
        if k.x2_at(tau).is_some() && lane.rails[1] != lane.rails[0] {
            at.push((lane.track.to_px(d2), lane.rails[1]));
        }
        for (x, y) in at {
            ctx.begin_path();
            ctx.arc(x, y, MASS_R + 1.0, 0.0, TAU)?;
            ctx.set_stroke_style_str(&grey);
            ctx.set_line_width(1.2 * paint.line);
            ctx.stroke();
        }
    }
    Ok(())
}
