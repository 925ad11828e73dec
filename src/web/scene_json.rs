//! What the scene drew, as JSON on its canvas (`data-scene`): the layout of each lane and where
//! its masses, arrows, spring and scale bar went, with the energies its bars show. Tools and
//! the end-to-end tests read it (two masses apart, arrows on the canvas) instead of guessing
//! from pixels. Plain text, no browser: tested natively.

use super::scene_layout::{Rect, SceneLayout};
use super::track::MASS_R;

/// The energies a lane's bars show (nondimensional, units of m c²).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LaneEnergy {
    /// Each part's symbol and value.
    pub parts: Vec<(&'static str, f64)>,
    /// Their total now.
    pub total: f64,
    /// The total at release.
    pub release: f64,
    /// Whether the bars are on a log axis.
    pub log: bool,
}

/// What one lane drew (CSS px).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DrawnLane {
    /// Centres of the masses, mass 1 first.
    pub masses: Vec<(f64, f64)>,
    /// Velocity arrows: (from, tip, height).
    pub arrows: Vec<(f64, f64, f64)>,
    /// The spring's ends.
    pub spring: ((f64, f64), (f64, f64)),
    /// The scale bar: its length as shown, and in px.
    pub scale: (f64, f64),
    /// The bars' energies.
    pub energy: LaneEnergy,
}

/// A JSON number (null when not finite).
fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v:e}")
    } else {
        "null".to_string()
    }
}

fn list(items: impl IntoIterator<Item = String>) -> String {
    format!("[{}]", items.into_iter().collect::<Vec<_>>().join(","))
}

fn pair(p: (f64, f64)) -> String {
    list([num(p.0), num(p.1)])
}

fn rect(r: &Rect) -> String {
    list([num(r.x), num(r.y), num(r.w), num(r.h)])
}

fn lane_json(lane: &super::scene_layout::LaneLayout, d: &DrawnLane) -> String {
    let parts = d
        .energy
        .parts
        .iter()
        .map(|(s, v)| format!("[\"{s}\",{}]", num(*v)));
    let arrows = d
        .arrows
        .iter()
        .map(|a| list([num(a.0), num(a.1), num(a.2)]));
    let energy = format!(
        "{{\"parts\":{},\"total\":{},\"release\":{},\"log\":{}}}",
        list(parts),
        num(d.energy.total),
        num(d.energy.release),
        d.energy.log
    );
    let fields = [
        ("area", rect(&lane.area)),
        ("masses", list(d.masses.iter().copied().map(pair))),
        ("r", num(MASS_R)),
        ("track", pair((lane.track.left, lane.track.right))),
        ("extent", num(lane.track.extent)),
        ("arrows", list(arrows)),
        ("spring", list([pair(d.spring.0), pair(d.spring.1)])),
        ("gauge", rect(&lane.gauge)),
        ("bars", rect(&lane.bars)),
        ("scale", pair(d.scale)),
        ("energy", energy),
    ];
    let inner: Vec<String> = fields.iter().map(|(k, v)| format!("\"{k}\":{v}")).collect();
    format!("{{{}}}", inner.join(","))
}

/// The scene's layout and what each lane drew, as one JSON object. Its coordinates are the
/// layout's: CSS px divided by `zoom` (1 but for a theme with larger text).
pub fn scene_json(scene: &SceneLayout, drawn: &[DrawnLane], zoom: f64) -> String {
    let lanes = scene.lanes.iter().zip(drawn).map(|(l, d)| lane_json(l, d));
    format!(
        "{{\"width\":{},\"height\":{},\"zoom\":{},\"wide\":{},\"lanes\":{}}}",
        num(scene.width),
        num(scene.height),
        num(zoom),
        scene.wide,
        list(lanes)
    )
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use crate::web::scene_layout::{layout, LaneSpec};

    #[test]
    fn the_scene_reads_back_as_json() {
        let scene = layout(
            390.0,
            &[LaneSpec {
                two_mass: true,
                extent: 0.05,
            }],
        );
        let drawn = DrawnLane {
            masses: vec![(100.0, 44.0), (250.5, 72.0)],
            arrows: vec![(100.0, 60.0, 27.0)],
            spring: ((250.5, 72.0), (100.0, 44.0)),
            scale: (0.02, 61.5),
            energy: LaneEnergy {
                parts: vec![("K₁", 1e-3), ("U", f64::NAN)],
                total: 0.005,
                release: 0.005,
                log: false,
            },
        };
        let json = scene_json(&scene, &[drawn], 1.25);
        let v: serde_json::Value = serde_json::from_str(&json).expect("valid JSON");
        assert_eq!(v["width"], 390.0);
        assert_eq!(v["wide"], false);
        assert_eq!(v["zoom"], 1.25);
        let lane = &v["lanes"][0];
        assert_eq!(lane["masses"][1][0], 250.5);
        assert_eq!(lane["r"], MASS_R);
        assert_eq!(lane["extent"], 0.05);
        assert_eq!(lane["energy"]["parts"][0][0], "K₁");
        assert!(
            lane["energy"]["parts"][1][1].is_null(),
            "NaN is written as null"
        );
        assert_eq!(lane["gauge"].as_array().map(Vec::len), Some(4));
    }
}
