//! The handles a reader can take on the scene's main lane (`drag`): a ring where a speed
//! handle sits at rest at the release, and a dashed ring round the handle that has the
//! keyboard's focus or is being dragged.

use web_sys::CanvasRenderingContext2d;

use super::drag::{Handle, MainLane};
use super::scene_parts::{ring, Paint};
use super::track::MASS_R;

/// Which handles to draw, and how.
pub struct Shown<'a> {
    /// The handles offered.
    pub handles: &'a [Handle],
    /// The focused or dragged one.
    pub focus: Option<Handle>,
    /// The lane shows the release (the cursor at 0, or a release being set): rest rings show.
    pub at_release: bool,
}

/// Draws the handles of `main`, whose masses move at speeds `v`, in layout px.
pub fn draw_handles(
    ctx: &CanvasRenderingContext2d,
    main: &MainLane,
    v: [f64; 2],
    shown: &Shown,
    paint: &Paint,
) {
    for &h in shown.handles.iter().filter(|h| h.mass() < main.masses) {
        let k = h.mass();
        // No arrow is drawn below this speed (`TrackMap::arrow_tip`): the ring stands in.
        let at_rest = !v[k].is_finite() || v[k].abs() < 1e-4;
        if matches!(h, Handle::Speed(_)) && shown.at_release && at_rest {
            ring(ctx, main.spots.tips[k], 4.5, &paint.ink, 1.5 * paint.line);
        }
    }
    if let Some(h) = shown.focus.filter(|h| h.mass() < main.masses) {
        let (at, r) = match h {
            Handle::Position(k) => (main.spots.masses[k.min(1)], MASS_R + 4.0),
            Handle::Speed(k) => (main.spots.tips[k.min(1)], 8.0),
        };
        ctx.save();
        let _ = ctx.set_line_dash(&js_sys::Array::of2(&4.0.into(), &3.0.into()));
        ring(ctx, at, r, &paint.ink, 2.0 * paint.line);
        ctx.restore();
    }
}
