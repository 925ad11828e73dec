//! Browser smoke tests of the wasm build (run by `wasm-pack test --headless --chrome`).
#![cfg(target_arch = "wasm32")]

use relativistic_springs::web::draw_spring_demo;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

wasm_bindgen_test_configure!(run_in_browser);

fn canvas(width: u32, height: u32) -> HtmlCanvasElement {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .expect("a document");
    let canvas: HtmlCanvasElement = document
        .create_element("canvas")
        .expect("canvas")
        .dyn_into()
        .expect("a canvas");
    canvas.set_width(width);
    canvas.set_height(height);
    canvas
}

fn pixel(canvas: &HtmlCanvasElement, x: f64, y: f64) -> Vec<u8> {
    let ctx: CanvasRenderingContext2d = canvas
        .get_context("2d")
        .unwrap()
        .unwrap()
        .dyn_into()
        .unwrap();
    ctx.get_image_data(x, y, 1.0, 1.0).unwrap().data().to_vec()
}

#[wasm_bindgen_test]
fn the_demo_draws_the_mass_at_the_end_of_the_spring() {
    let c = canvas(600, 160);
    draw_spring_demo(&c).expect("drawing succeeds");
    // The mass is the orange square just past 70% of the width, centred vertically.
    assert_eq!(
        &pixel(&c, 0.7 * 600.0 + 25.0, 80.0)[..3],
        &[0xd5, 0x5e, 0x00]
    );
    // The background stays the page colour far from the drawing.
    assert_eq!(&pixel(&c, 595.0, 5.0)[..3], &[0xfd, 0xfd, 0xfb]);
}
