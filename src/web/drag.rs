//! Setting a release by hand on the scene (issue 11): which handle a pointer is on (mass 1,
//! mass 2, or the tip of a velocity arrow, a ring at the mass when it starts at rest), and the
//! value a handle dragged to a pixel sets, snapped to a round step and stopped at the
//! setting's limits. The map between pixels and positions is the scene's track map
//! ([`TrackMap`]), frozen while the drag lasts so that the mass stays under the pointer; pulled
//! past the end of the track, the scale widens (from then on the mass follows the pointer's
//! movement). Plain numbers, no browser: tested natively.

use super::energy_scale::decimal;
use super::scene_layout::LaneLayout;
use super::setting_specs::setting;
use super::track::{nice_extent, TrackMap, ARROW_PX_PER_C, MASS_R};

/// What a pointer or a key can take hold of on the main run's lane.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Handle {
    /// Mass 1 (0) or mass 2 (1): its release position.
    Position(usize),
    /// The tip of mass 1's (0) or mass 2's (1) velocity arrow: its start speed.
    Speed(usize),
}

impl Handle {
    /// Every handle, in the order Tab reaches them.
    pub const ALL: [Handle; 4] = [
        Handle::Position(0),
        Handle::Speed(0),
        Handle::Position(1),
        Handle::Speed(1),
    ];

    /// The setting it changes (`Settings::set`'s name).
    pub fn setting(self) -> &'static str {
        match self {
            Handle::Position(0) => "a",
            Handle::Position(_) => "x2",
            Handle::Speed(0) => "v1",
            Handle::Speed(_) => "v2",
        }
    }

    /// Its name for the page (`mass1`, `speed2`, ...).
    pub fn id(self) -> &'static str {
        match self {
            Handle::Position(0) => "mass1",
            Handle::Position(_) => "mass2",
            Handle::Speed(0) => "speed1",
            Handle::Speed(_) => "speed2",
        }
    }

    /// The handle called `id`, if there is one.
    pub fn parse(id: &str) -> Option<Handle> {
        Handle::ALL.into_iter().find(|h| h.id() == id)
    }

    /// The mass it belongs to: 0 or 1.
    pub fn mass(self) -> usize {
        match self {
            Handle::Position(k) | Handle::Speed(k) => k.min(1),
        }
    }
}

/// The handles a chapter offers: those whose setting is one of its shown `fields`.
pub fn offered(fields: &[&str]) -> Vec<Handle> {
    Handle::ALL
        .into_iter()
        .filter(|h| fields.contains(&h.setting()))
        .collect()
}

/// Where a lane's handles are drawn (layout px): each mass's centre and each speed handle (the
/// arrow's tip, or over mass 1 / under mass 2 at the mass's place when it is at rest).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Spots {
    /// Mass 1's and mass 2's centres.
    pub masses: [(f64, f64); 2],
    /// Mass 1's and mass 2's speed handles.
    pub tips: [(f64, f64); 2],
}

/// The spots of a lane whose masses are at pixels `px` with speeds `v`.
pub fn spots(lane: &LaneLayout, px: [f64; 2], v: [f64; 2]) -> Spots {
    let tip = |k: usize| {
        let x = lane.track.arrow_tip(px[k], v[k]).unwrap_or(px[k]);
        (x, lane.arrow_y(k + 1))
    };
    Spots {
        masses: [(px[0], lane.rails[0]), (px[1], lane.rails[1])],
        tips: [tip(0), tip(1)],
    }
}

/// How far from a mass's centre (px) a press still takes it; a finger gets more room.
pub fn grab_radius(touch: bool) -> f64 {
    if touch {
        MASS_R + 12.0
    } else {
        MASS_R + 5.0
    }
}

/// The handle of `handles` nearest to (`x`, `y`) within `radius` px (speed handles within
/// 0.7 of it: they sit close above or below their mass), if any.
pub fn hit(spots: &Spots, handles: &[Handle], x: f64, y: f64, radius: f64) -> Option<Handle> {
    let distance = |h: Handle| {
        let (at, reach) = match h {
            Handle::Position(k) => (spots.masses[k.min(1)], radius),
            Handle::Speed(k) => (spots.tips[k.min(1)], 0.7 * radius),
        };
        let d = (x - at.0).hypot(y - at.1);
        (d <= reach).then_some(d / reach)
    };
    handles
        .iter()
        .filter_map(|&h| distance(h).map(|d| (h, d)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(h, _)| h)
}

/// The round step (1, 2 or 5 times a power of ten) at least `per_px`, a pixel's worth: what a
/// dragged value snaps to.
pub fn snap_step(per_px: f64) -> f64 {
    let per_px = if per_px.is_finite() && per_px > 0.0 {
        per_px
    } else {
        1.0
    };
    let power = per_px.log10().floor() as i32;
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| decimal(m, power))
        .find(|&s| s >= per_px * (1.0 - 1e-12))
        .unwrap_or(decimal(1.0, power + 1))
}

/// `v` rounded to a whole number of `step`s, as the nearest double to that decimal (0.3, not
/// 0.30000000000000004), so the field shows the round number.
pub fn snap(v: f64, step: f64) -> f64 {
    let n = (v / step).round();
    if step >= 1.0 {
        n * step
    } else {
        n / (1.0 / step).round()
    }
}

/// `v` kept within the limits of setting `name` (an open limit is stayed a `step` inside),
/// and whether it had to be moved.
pub fn clamp_to_setting(name: &str, v: f64, step: f64) -> (f64, bool) {
    let Some(spec) = setting(name) else {
        return (v, false);
    };
    let inside = if spec.open { step } else { 0.0 };
    // The limits as round numbers too (0.95, not 0.9499999999999999).
    let (lo, hi) = (snap(spec.min + inside, step), snap(spec.max - inside, step));
    let kept = v.clamp(lo, hi);
    (kept, kept != v)
}

/// A drag in progress: the handle, the map it uses and the value it has reached.
#[derive(Debug, Clone, PartialEq)]
pub struct Drag {
    /// What is dragged.
    pub handle: Handle,
    /// The track's map, frozen at the start (widened when the mass is pulled past its end).
    pub track: TrackMap,
    /// Drawn position minus the setting's value (half the rest length, see `drawn_positions`).
    pub offset: f64,
    /// The value reached (snapped, within the setting's limits).
    pub value: f64,
    /// The value reached with no limit: differs from `value` when the drag hit a limit.
    pub wanted: f64,
    /// The pixel at which the map's position `anchor.1` lies.
    anchor: (f64, f64),
}

impl Drag {
    /// Starts dragging `handle`, whose setting is `value` now, on a lane drawn with `track`.
    pub fn start(handle: Handle, track: TrackMap, offset: f64, value: f64) -> Drag {
        Drag {
            handle,
            track,
            offset,
            value,
            wanted: value,
            anchor: (track.centre, 0.0),
        }
    }

    /// The step the value snaps to: a pixel's worth of position or speed.
    pub fn step(&self) -> f64 {
        match self.handle {
            Handle::Position(_) => snap_step(1.0 / self.track.px_per_unit),
            Handle::Speed(_) => snap_step(1.0 / ARROW_PX_PER_C),
        }
    }

    /// The pointer is at pixel `px` along the track; `mass_px` is where the dragged speed's
    /// mass is drawn. Returns the value reached.
    pub fn pointer_at(&mut self, px: f64, mass_px: f64) -> f64 {
        let wanted = match self.handle {
            Handle::Position(_) => self.position_at(px) - self.offset,
            Handle::Speed(_) => (px - mass_px) / ARROW_PX_PER_C,
        };
        self.set(wanted)
    }

    /// Moves the value by `steps` snap steps (the arrow keys), returning it.
    pub fn nudge(&mut self, steps: f64) -> f64 {
        let wanted = self.value + steps * self.step();
        if let Handle::Position(_) = self.handle {
            self.widen_for(wanted + self.offset, self.track.to_px(wanted + self.offset));
        }
        self.set(wanted)
    }

    fn set(&mut self, wanted: f64) -> f64 {
        let step = self.step();
        self.wanted = snap(wanted, step);
        self.value = clamp_to_setting(self.handle.setting(), self.wanted, step).0;
        self.value
    }

    /// The drawn position under pixel `px`: the frozen map's, until the pointer passes the end
    /// of the track; then the scale widens and the position follows the pointer's movement.
    fn position_at(&mut self, px: f64) -> f64 {
        let x = self.anchor.1 + (px - self.anchor.0) / self.track.px_per_unit;
        self.widen_for(x, px);
        x
    }

    /// Widens the map (to half again as much as `x`) when `x`, at pixel `px`, is past its end.
    fn widen_for(&mut self, x: f64, px: f64) {
        if x.is_finite() && x.abs() > self.track.extent {
            let t = self.track;
            self.track = TrackMap::new(t.left, t.right, nice_extent(1.5 * x.abs()));
            self.anchor = (px, x);
        }
    }

    /// Whether the value had to stop at a limit of its setting.
    pub fn at_limit(&self) -> bool {
        self.value != self.wanted
    }
}

/// A release shown while it is set by hand: the track's half-width, where the masses are
/// drawn (positions with any rest length added, see `drawn_positions`) and their speeds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Preview {
    /// The track's half-width (the drag's frozen map's).
    pub extent: f64,
    /// Drawn positions of mass 1 and mass 2.
    pub drawn: [f64; 2],
    /// Speeds of mass 1 and mass 2.
    pub v: [f64; 2],
}

/// The main run's lane as last drawn: the scene's zoom (layout px = CSS px / zoom), its
/// layout, where its handles are, and how many masses it has.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MainLane {
    /// CSS px per layout px.
    pub zoom: f64,
    /// The lane.
    pub lane: LaneLayout,
    /// Its handles' places.
    pub spots: Spots,
    /// 1 or 2.
    pub masses: usize,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::web::scene_layout::{layout, LaneSpec};

    #[test]
    fn handles_name_their_settings_and_read_back() {
        for h in Handle::ALL {
            assert_eq!(Handle::parse(h.id()), Some(h));
        }
        assert_eq!(Handle::parse("mass3"), None);
        assert_eq!(
            offered(&["a", "v1", "dt"]),
            [Handle::Position(0), Handle::Speed(0)]
        );
        assert_eq!(offered(&["a"]), [Handle::Position(0)]);
    }

    #[test]
    fn steps_are_round_and_a_pixel_or_more() {
        for (per_px, want) in [
            (0.00037, 0.0005),
            (0.025, 0.05),
            (1.0, 1.0),
            (0.2, 0.2),
            (3e-7, 5e-7),
        ] {
            assert!((snap_step(per_px) / want - 1.0).abs() < 1e-12, "{per_px}");
        }
        assert_eq!(snap(0.30001, 0.05), 0.3);
        assert_eq!(snap(0.0417, 0.0005), 0.0415);
        assert_eq!(snap(-1.26, 0.5), -1.5);
        assert_eq!(snap(12.4, 2.0), 12.0);
    }

    #[test]
    fn limits_are_the_settings_own() {
        assert_eq!(clamp_to_setting("v1", 1.3, 0.05), (0.95, true));
        assert_eq!(clamp_to_setting("v1", -0.5, 0.05), (-0.5, false));
        assert_eq!(clamp_to_setting("a", 25.0, 0.5), (20.0, true));
    }

    fn lane(width: f64, extent: f64) -> LaneLayout {
        let spec = LaneSpec {
            two_mass: true,
            extent,
        };
        layout(width, &[spec]).lanes[0]
    }

    #[test]
    fn a_mass_stays_under_the_pointer_and_the_value_snaps() {
        for width in [390.0, 800.0, 1340.0] {
            let l = lane(width, 0.05);
            let t = l.track;
            let mut drag = Drag::start(Handle::Position(0), t, 0.0, 0.05);
            for x in [0.0412, -0.02, 0.0] {
                let got = drag.pointer_at(t.to_px(x), 0.0);
                assert!(
                    (got - x).abs() <= drag.step() / 2.0 + 1e-15,
                    "{width}: {got} for {x}"
                );
                assert_eq!(got, snap(got, drag.step()));
                // The same pixel gives back the same value: the map is frozen.
                assert_eq!(drag.pointer_at(t.to_px(x), 0.0), got);
            }
            assert_eq!(drag.track, t, "no widening inside the track");
        }
    }

    #[test]
    fn pulled_past_the_end_the_scale_widens_and_the_value_keeps_growing() {
        let t = lane(800.0, 0.05).track;
        let mut drag = Drag::start(Handle::Position(0), t, 0.0, 0.05);
        let end = t.to_px(0.05);
        let mut last = drag.pointer_at(end, 0.0);
        for k in 1..=40 {
            let v = drag.pointer_at(end + f64::from(k) * 10.0, 0.0);
            assert!(v >= last, "grows: {v} after {last}");
            last = v;
        }
        assert!(last > 0.1, "{last}");
        assert!(drag.track.extent > t.extent && drag.track.extent >= last);
        // And back: moving the pointer back brings the value down with it.
        let back = drag.pointer_at(end, 0.0);
        assert!(back < last);
    }

    #[test]
    fn a_speed_is_the_arrow_length_and_stops_short_of_light_speed() {
        let l = lane(800.0, 0.05);
        let from = l.track.to_px(0.05);
        let mut drag = Drag::start(Handle::Speed(0), l.track, 0.0, 0.0);
        assert_eq!(drag.pointer_at(from + 0.5 * ARROW_PX_PER_C, from), 0.5);
        assert!(!drag.at_limit());
        assert_eq!(drag.pointer_at(from + 1.5 * ARROW_PX_PER_C, from), 0.95);
        assert!(drag.at_limit() && drag.wanted == 1.5);
        assert_eq!(drag.pointer_at(from - 2.0 * ARROW_PX_PER_C, from), -0.95);
    }

    #[test]
    fn keys_move_by_steps_and_widen_the_scale() {
        let t = lane(800.0, 0.05).track;
        let mut drag = Drag::start(Handle::Position(1), t, 0.0, -0.05);
        let step = drag.step();
        assert_eq!(drag.nudge(1.0), snap(-0.05 + step, step));
        for _ in 0..200 {
            drag.nudge(-10.0);
        }
        assert!(drag.value < -0.5 && drag.track.extent >= drag.value.abs());
    }

    #[test]
    fn the_nearest_handle_within_reach_is_taken() {
        let l = lane(800.0, 0.05);
        let px = [l.track.to_px(0.05), l.track.to_px(-0.05)];
        let s = spots(&l, px, [0.0, 0.5]);
        let all = Handle::ALL;
        let r = grab_radius(false);
        assert_eq!(
            hit(&s, &all, px[0] + 3.0, l.rails[0], r),
            Some(Handle::Position(0))
        );
        assert_eq!(
            hit(&s, &all, px[1], l.rails[1] - 2.0, r),
            Some(Handle::Position(1))
        );
        // Mass 1 at rest: its speed ring sits over it; mass 2's arrow tip is half c to the right.
        assert_eq!(
            hit(&s, &all, px[0], l.arrow_y(1), r),
            Some(Handle::Speed(0))
        );
        let tip = px[1] + 0.5 * ARROW_PX_PER_C;
        assert_eq!(hit(&s, &all, tip, l.arrow_y(2), r), Some(Handle::Speed(1)));
        assert_eq!(hit(&s, &all, l.track.centre, l.rails[0] - 60.0, r), None);
        // A handle not offered is never taken.
        let above = l.arrow_y(1) + 4.0;
        assert_eq!(
            hit(&s, &[Handle::Position(0)], px[0], above, r),
            Some(Handle::Position(0))
        );
        assert_eq!(hit(&s, &all, px[0], above, r), Some(Handle::Speed(0)));
    }
}
