//! Canvas surfaces that stay sharp: the backing store follows the canvas's CSS size times
//! `devicePixelRatio`, re-measured every frame so window resizes and zoom are picked up.

use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// A canvas with its 2d context and the size its backing store was last given.
pub struct Surface {
    /// The canvas element.
    pub canvas: HtmlCanvasElement,
    /// Its 2d context.
    pub ctx: CanvasRenderingContext2d,
    /// Device pixels per CSS pixel when last fitted.
    pub dpr: f64,
    /// The backing store's size last measured: device pixels across and down, and the pixel
    /// ratio they are for.
    wanted: (u32, u32, f64),
}

/// The current `devicePixelRatio` (1 when there is no window or the value is odd).
pub fn device_pixel_ratio() -> f64 {
    let dpr = web_sys::window().map_or(1.0, |w| w.device_pixel_ratio());
    if dpr.is_finite() && dpr > 0.0 {
        dpr.min(8.0)
    } else {
        1.0
    }
}

impl Surface {
    /// Wraps a canvas; fails only if the canvas has no 2d context.
    pub fn new(canvas: HtmlCanvasElement) -> Result<Surface, JsValue> {
        let ctx = canvas
            .get_context("2d")?
            .ok_or_else(|| JsValue::from_str("this canvas has no 2d context"))?
            .dyn_into::<CanvasRenderingContext2d>()?;
        Ok(Surface {
            canvas,
            ctx,
            dpr: 1.0,
            wanted: (0, 0, 1.0),
        })
    }

    /// Sizes the backing store to CSS size × dpr. Returns true when it changed (a changed
    /// backing store is cleared by the browser, so everything on it must be redrawn).
    pub fn fit(&mut self) -> bool {
        self.measure();
        self.resize()
    }

    /// Measures the size the backing store should have for the canvas's CSS size now. That
    /// lays the page out if anything changed since its last layout, and resizing a canvas is
    /// such a change: several canvases are all measured first, then resized
    /// ([`Surface::resize`]), for one layout instead of one each.
    pub fn measure(&mut self) {
        let dpr = device_pixel_ratio();
        let css_w = f64::from(self.canvas.client_width().max(1));
        let css_h = f64::from(self.canvas.client_height().max(1));
        self.wanted = (
            (css_w * dpr).round() as u32,
            (css_h * dpr).round() as u32,
            dpr,
        );
    }

    /// Gives the backing store the size last measured; true when it changed.
    pub fn resize(&mut self) -> bool {
        let (w, h, dpr) = self.wanted;
        let changed = w != self.canvas.width() || h != self.canvas.height() || dpr != self.dpr;
        if changed {
            self.canvas.set_width(w);
            self.canvas.set_height(h);
            self.dpr = dpr;
        }
        changed
    }

    /// Size of the backing store in device pixels.
    pub fn device_size(&self) -> (u32, u32) {
        (self.canvas.width(), self.canvas.height())
    }

    /// Size in CSS pixels (the backing store divided by dpr).
    pub fn css_size(&self) -> (f64, f64) {
        let (w, h) = self.device_size();
        (f64::from(w) / self.dpr, f64::from(h) / self.dpr)
    }

    /// Sets the transform so that drawing happens in CSS pixels.
    pub fn use_css_pixels(&self) -> Result<(), JsValue> {
        self.ctx
            .set_transform(self.dpr, 0.0, 0.0, self.dpr, 0.0, 0.0)
    }
}
